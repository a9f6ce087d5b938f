#pragma once
/// \file The Identification panel's last results in a workspace file, with what they were
/// computed from, so that a reopened workspace shows every table and plot at once and says when
/// the inputs have changed since.
///
/// Section "identificationResults": {"inputs": {"structure", "crossValidation", "mass",
/// "maxDelay", "flights": [{"path", "windowStart", "windowEnd", "firstSample", "sampleTime"}]},
/// "result": {"structure", "flights": [...], "greyBox", "innerLoop", "crossValidation",
/// "summary", "warnings"}}. Every double is kept to the last bit (shortest round-trip text);
/// NaN is written as null and +-infinity as "inf" / "-inf". A malformed field is refused naming
/// its path, as the rest of the workspace ("lab.json: field
/// 'identificationResults.result.flights[0].fitPercent' must be a number (got "x")").
#include "core/ident/identification.h"

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace ardrone::io {

/// Samples of one signal in a stored result, at most (the 4 MB file limit comes first).
constexpr std::size_t kMaxStoredSamples = 1u << 20;
/// Parameters, poles, lags, ... of one stored list, at most.
constexpr std::size_t kMaxStoredListLength = 4096;

/// One flight an identification was computed from.
struct IdentifiedFlightWorkspace {
    std::string path;         ///< as FlightWorkspace::path
    double windowStart = 0.0; ///< [s] the flight's identification window at the run
    double windowEnd = 0.0;   ///< [s]
    double firstSample = 0.0; ///< [s] time of the window's first sample
    double sampleTime = 0.0;  ///< [s]; the k-th identified sample is at firstSample + k T
};

/// What the results were computed from: the IdentificationRequest without its data.
struct IdentificationInputsWorkspace {
    std::string structure; ///< parseStructure's text ("inner-loop:zero")
    bool crossValidation = false;
    double mass = 0.0;                              ///< kg
    double maxDelay = ident::kDefaultMaxDelay;      ///< s
    std::vector<IdentifiedFlightWorkspace> flights; ///< one per result flight, in its order
};

struct IdentificationResultsWorkspace {
    IdentificationInputsWorkspace inputs;
    ident::IdentificationResult result;
};

nlohmann::json identificationResultsToJson(const IdentificationResultsWorkspace& results);
/// Validates as described above; `path` is the section's field path in messages.
IdentificationResultsWorkspace identificationResultsFromJson(const nlohmann::json& json,
                                                             const std::string& sourceName,
                                                             const std::string& path);

/// The times of a stored flight's `count` identified samples.
std::vector<double> identifiedSampleTimes(const IdentifiedFlightWorkspace& flight,
                                          std::size_t count);

/// What differs between the inputs the results were computed from and `now`, one phrase each
/// ("the structure (now tf:2,0)", "cross-validation (now on)", "the window of a.mat",
/// "a.mat is not loaded", "a.mat is not ticked", "b.mat is ticked"); empty when they are the
/// same. Flights of `computed` absent from `now` are "not loaded" unless in `loaded` (paths).
std::vector<std::string> identificationInputChanges(const IdentificationInputsWorkspace& computed,
                                                    const IdentificationInputsWorkspace& now,
                                                    const std::set<std::string>& loaded);

/// Equal when both are absent, the same object, or equal in every stored field.
bool sameIdentificationResults(const std::shared_ptr<const IdentificationResultsWorkspace>& a,
                               const std::shared_ptr<const IdentificationResultsWorkspace>& b);

} // namespace ardrone::io
