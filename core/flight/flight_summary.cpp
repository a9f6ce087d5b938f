#include "core/flight/flight_summary.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/io/csv_writer.h"
#include "core/io/output_file.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace ardrone::flight {

namespace {
std::string milliseconds(double ms)
{
    return formatNumber(ms, 3) + " ms";
}

std::string scheduleLine(const char* what, const TickTimingSummary& t)
{
    return std::string(what) + " " + std::to_string(t.ticks) + ": late median " +
           milliseconds(t.medianLateMs) + ", p99 " + milliseconds(t.p99LateMs) + ", max " +
           milliseconds(t.maxLateMs) + "; " + std::to_string(t.lateTicks) + " late (> " +
           milliseconds(kLateTickThreshold * 1000.0) + "), " + std::to_string(t.skipped) +
           " skipped";
}

nlohmann::json scheduleJson(const TickTimingSummary& t)
{
    return {{"ticks", t.ticks},
            {"median_late_ms", t.medianLateMs},
            {"p99_late_ms", t.p99LateMs},
            {"max_late_ms", t.maxLateMs},
            {"late_ticks", t.lateTicks},
            {"skipped", t.skipped},
            {"longest_gap_ms", t.longestGapMs}};
}
} // namespace

std::vector<std::string> timingLines(const FlightTiming& timing)
{
    return {scheduleLine("controller ticks", timing.controller),
            scheduleLine("command cycles", timing.commands) + "; longest gap between command " +
                "datagrams " + milliseconds(timing.commands.longestGapMs)};
}

std::vector<std::string> linkLines(const LinkStatistics& s)
{
    std::string rejects;
    for (std::size_t i = 1; i < s.rejectedBy.size(); ++i)
        if (s.rejectedBy[i] > 0)
            rejects += std::string(rejects.empty() ? "" : ", ") +
                       protocol::rejectName(protocol::NavdataReject(i)) + " " +
                       std::to_string(s.rejectedBy[i]);
    std::vector<std::string> lines = {
        "navdata packets " + std::to_string(s.accepted) + " accepted, " + std::to_string(s.missed) +
            " missed (sequence gaps), " + std::to_string(s.rejected) + " rejected" +
            (rejects.empty() ? "" : " (" + rejects + ")"),
        "AT commands " + std::to_string(s.commandsSent) + " in " +
            std::to_string(s.commandDatagrams) + " datagrams; navdata_demo requested " +
            std::to_string(s.demoRequests) + " time(s)"};
    if (s.latencyMs > 0.0)
        lines.push_back("CONFIG round trip " + milliseconds(s.latencyMs));
    if (s.foreignDatagrams > 0)
        lines.push_back(std::to_string(s.foreignDatagrams) +
                        " datagram(s) on the navdata port from another sender than the drone "
                        "(ignored)");
    return lines;
}

nlohmann::json timingJson(const FlightTiming& timing)
{
    return {{"controller", scheduleJson(timing.controller)},
            {"commands", scheduleJson(timing.commands)}};
}

nlohmann::json linkJson(const LinkStatistics& s)
{
    nlohmann::json rejects = nlohmann::json::object();
    for (std::size_t i = 1; i < s.rejectedBy.size(); ++i)
        if (s.rejectedBy[i] > 0)
            rejects[protocol::rejectName(protocol::NavdataReject(i))] = s.rejectedBy[i];
    return {{"accepted", s.accepted},          {"missed", s.missed},
            {"rejected", s.rejected},          {"rejected_by_reason", rejects},
            {"loss_percent", s.lossPercent},   {"latency_ms", s.latencyMs},
            {"commands_sent", s.commandsSent}, {"command_datagrams", s.commandDatagrams},
            {"demo_requests", s.demoRequests}, {"foreign_datagrams", s.foreignDatagrams}};
}

nlohmann::json outcomeJson(const FlightOutcome& outcome)
{
    return {{"aborted", outcome.aborted},
            {"reason", outcome.reason},
            {"recording", outcome.recordedFile},
            {"recording_errors", outcome.recordingErrors},
            {"controller_samples", outcome.controllerSamples},
            {"timing", timingJson(outcome.timing)}};
}

void writeTickFile(const std::string& path, const TickSchedule& schedule)
{
    io::CsvWriter csv;
    csv.row({"planned_s", "actual_s", "late_ms"});
    for (std::size_t i = 0; i < schedule.planned().size(); ++i) {
        csv.number(schedule.planned()[i])
            .number(schedule.actual()[i])
            .number((schedule.actual()[i] - schedule.planned()[i]) * 1000.0);
        csv.endRow();
    }
    io::writeFileAtomically(path, csv.take());
}

void writeTimingFile(const std::string& path, const FlightOutcome& outcome)
{
    io::writeFileAtomically(path, outcomeJson(outcome).dump(2) + "\n");
}

} // namespace ardrone::flight
