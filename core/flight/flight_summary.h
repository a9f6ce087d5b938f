#pragma once
/// \file A flight's summary for people and programs: the timing figures, the link's packets,
/// sequence gaps and rejects by reason, and the abort reason; as text lines, as JSON and as
/// the recording's BASE-timing.json.
#include "core/flight/flight_engine.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace ardrone::flight {

/// "controller ticks 462: late median 0.06 ms, p99 0.41 ms, max 0.9 ms; 0 late (> 10 ms), 0
/// skipped" and the same for the command stream with its longest gap.
std::vector<std::string> timingLines(const FlightTiming& timing);
/// "packets 451 accepted, 3 missed (sequence gaps), rejected 2 (checksum 2)", latency.
std::vector<std::string> linkLines(const LinkStatistics& statistics);

nlohmann::json timingJson(const FlightTiming& timing);
nlohmann::json linkJson(const LinkStatistics& statistics);
nlohmann::json outcomeJson(const FlightOutcome& outcome);

/// Writes planned_s, actual_s, late_ms of every scheduled run to a CSV, atomically.
void writeTickFile(const std::string& path, const TickSchedule& schedule);
/// Writes outcomeJson atomically to `path` (InputError naming the file on failure).
void writeTimingFile(const std::string& path, const FlightOutcome& outcome);

} // namespace ardrone::flight
