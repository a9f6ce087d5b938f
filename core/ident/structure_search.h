#pragma once
/// \file Choosing a structure (handout 3.3, "plausible structures"): every candidate is fitted
/// to the flights, judged on data it never saw, scored by AICc and checked for degenerate
/// features; the proposal is the simplest candidate within 1 percentage point of the best
/// validation fit that has no warning.
///
/// Validation: with cross-validation, leave-one-flight-out (the gain-independent structures);
/// otherwise each flight's held-out step (the first reference step, before the identification
/// window) predicted by the candidate fitted on the window. On the course's flights that step
/// includes the take-off, which no candidate models: there leave-one-flight-out is the test. AICc
/// over all flights with one noise level per flight: sum_i N_i (ln MSE_i + ln 2 pi + 1) + 2 k + 2 k
/// (k + 1) / (N - k - 1), k the model parameters of all the flights' models (per-flight transfer
/// functions: the sum; a grey box: its shared parameters), N the samples of all flights.
#include "core/common/progress.h"
#include "core/ident/identification.h"

#include <optional>
#include <string>
#include <vector>

namespace ardrone::ident {

/// Percentage points below the best validation fit that still count as "as good".
constexpr double kSearchFitSlack = 1.0;

struct StructureSearchRequest {
    std::vector<FlightData> flights;
    /// Per flight (same order), the samples of its held-out step; empty: no step validation.
    std::vector<FlightData> heldOutSteps;
    std::vector<StructureSpec> candidates; ///< empty: defaultSearchCandidates()
    bool crossValidate = false;            ///< leave-one-flight-out for grey-box candidates
    double mass = 0.0;
    double maxDelay = kDefaultMaxDelay;
    /// Candidates fitted side by side on this many threads (0: the machine's cores); the result
    /// is the same whatever the count.
    int threads = 0;
    ProgressCallback progress;
};

struct SearchCandidate {
    StructureSpec structure;
    std::string name;                         ///< parseStructure text
    std::string description;                  ///< plain words: "2 poles, no zero, delay"
    int freeParameters = 0;                   ///< k
    double estimationFitPercent = 0.0;        ///< mean over the flights
    std::vector<double> heldOutStepFits;      ///< per flight [%]
    std::optional<double> heldOutStepFit;     ///< mean
    std::vector<double> crossValidationFits;  ///< per held-out flight [%]
    std::optional<double> crossValidationFit; ///< mean
    double aicc = 0.0;
    std::vector<FitWarning> warnings; ///< severity "warning" only, each prefixed with its flight
    std::string failure;              ///< the fit failed: why (then nothing else holds)
    /// The fit the ranking uses (StructureSearchResult::validationBasis); none: not ranked.
    std::optional<double> validationFit;
};

struct StructureSearchResult {
    std::vector<SearchCandidate> candidates; ///< best validation fit first
    /// "leave-one-flight-out" with cross-validation and >= 2 flights (only gain-independent
    /// structures can predict another gain's flight), else "held-out step".
    std::string validationBasis;
    int proposed = -1;    ///< index into candidates, -1: none qualifies
    std::string proposal; ///< the proposal and its reason, in words
};

/// The flight's first reference step up to the identification window: [first step time - 0.5 s,
/// windowStart - Ts]. InputError naming the flight when that leaves fewer than 10 samples.
FlightData heldOutStep(const io::FlightRecord& record, double kp,
                       const std::vector<sim::HoverStep>& steps, double windowStart);

/// tf:NP,NZ for NP 1..4 and NZ 0..min(2, NP), with and without a delay, then scheme1 and every
/// inner-loop structure of greyBoxStructures().
std::vector<StructureSpec> defaultSearchCandidates();
/// Plain words for a structure: "2 poles, 1 zero, delay", "inner loop K/(s (tau s + 1)), a
/// zero, a speed limit, delay" (a grey box: its table row's words).
std::string describeStructure(const StructureSpec& spec);

/// InputError for no flights or a held-out list of another length; Cancelled if `progress`
/// returned false. A candidate whose fit fails is kept with its `failure`.
StructureSearchResult searchStructures(const StructureSearchRequest& request);

} // namespace ardrone::ident
