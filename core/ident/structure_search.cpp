#include "core/ident/structure_search.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/ident/parallel_work.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ardrone::ident {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxSearchPoles = 4;
constexpr double kHeldOutLead = 0.5; ///< s of the held-out segment before its step
constexpr int kMaxSearchZeros = 2;

std::string plural(int count, const char* one, const char* many)
{
    return std::to_string(count) + " " + (count == 1 ? one : many);
}

double mean(const std::vector<double>& values)
{
    return values.empty()
               ? 0.0
               : std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

/// sum_i N_i (ln MSE_i + ln 2 pi + 1) + 2 k + 2 k (k + 1) / (N - k - 1).
double totalAicc(const IdentificationResult& fit, int k)
{
    double logLikelihoodTerm = 0.0;
    int samples = 0;
    for (const FlightIdentification& f : fit.flights) {
        const double n = double(f.quality.samples);
        logLikelihoodTerm += n * (std::log(f.quality.mse) + std::log(2.0 * kPi) + 1.0);
        samples += f.quality.samples;
    }
    return logLikelihoodTerm + 2.0 * k + 2.0 * k * (k + 1.0) / (double(samples) - k - 1.0);
}

/// Model parameters of all the flights' models (the derived k_d of scheme 1 not counted).
int freeParameters(const IdentificationResult& fit)
{
    if (fit.greyBox) {
        int k = 0;
        for (const NamedParameter& p : fit.greyBox->params)
            k += p.name == "kd" ? 0 : 1;
        return k;
    }
    int k = 0;
    for (const FlightIdentification& f : fit.flights)
        k += f.quality.freeParameters;
    return k;
}

std::vector<FitWarning> blockingWarnings(const IdentificationResult& fit)
{
    std::vector<FitWarning> out;
    const auto add = [&out](const std::string& who, const std::vector<FitWarning>& list) {
        for (const FitWarning& w : list) // a fault of the data is every candidate's
            if (w.severity == kWarningSeverity && !isNavdataWarning(w))
                out.push_back({w.code, who + w.message, w.severity});
    };
    add("joint model: ", fit.warnings);
    for (const FlightIdentification& f : fit.flights)
        add(f.name + ": ", f.warnings);
    return out;
}

/// Each flight's model predicting its held-out step.
std::vector<double> heldOutStepFits(const IdentificationResult& fit,
                                    const std::vector<FlightData>& steps)
{
    std::vector<double> fits;
    for (std::size_t i = 0; i < steps.size() && i < fit.flights.size(); ++i) {
        const FlightData& step = steps[i];
        try {
            if (fit.greyBox)
                fits.push_back(predictGreyBox(fit.greyBox->model, step).fitPercent);
            else
                fits.push_back(predictTransferFunction(fit.flights[i].transferFunction->model,
                                                       step.reference, step.height, step.sampleTime)
                                   .fitPercent);
        } catch (const InputError& error) {
            throw InputError("the held-out step of '" + step.name + "': " + error.what());
        }
    }
    return fits;
}

SearchCandidate evaluate(const StructureSearchRequest& request, const StructureSpec& spec,
                         const ProgressCallback& progress)
{
    SearchCandidate c;
    c.structure = spec;
    c.name = structureName(spec);
    c.description = describeStructure(spec);
    IdentificationRequest fitRequest;
    fitRequest.flights = request.flights;
    fitRequest.structure = spec;
    fitRequest.mass = request.mass;
    fitRequest.maxDelay = request.maxDelay;
    fitRequest.crossValidate =
        request.crossValidate && spec.kind == StructureKind::GreyBox && request.flights.size() >= 2;
    fitRequest.threads = 1; // the candidates run side by side
    fitRequest.progress = progress;
    try {
        const IdentificationResult fit = identify(fitRequest);
        c.freeParameters = freeParameters(fit);
        std::vector<double> fits;
        for (const FlightIdentification& f : fit.flights) {
            fits.push_back(f.fitPercent);
            if (f.validationFitPercent)
                c.crossValidationFits.push_back(*f.validationFitPercent);
        }
        c.estimationFitPercent = mean(fits);
        if (!c.crossValidationFits.empty())
            c.crossValidationFit = mean(c.crossValidationFits);
        c.heldOutStepFits = heldOutStepFits(fit, request.heldOutSteps);
        if (!c.heldOutStepFits.empty())
            c.heldOutStepFit = mean(c.heldOutStepFits);
        c.aicc = totalAicc(fit, c.freeParameters);
        c.warnings = blockingWarnings(fit);
    } catch (const Cancelled&) {
        throw;
    } catch (const std::exception& error) {
        c.failure = error.what();
    }
    return c;
}

/// Simpler first: fewer parameters, then no delay, then fewer zeros.
bool simpler(const SearchCandidate& a, const SearchCandidate& b)
{
    if (a.freeParameters != b.freeParameters)
        return a.freeParameters < b.freeParameters;
    if (a.structure.estimateDelay != b.structure.estimateDelay)
        return !a.structure.estimateDelay;
    return a.structure.numZeros < b.structure.numZeros;
}

void propose(StructureSearchResult& result)
{
    std::optional<double> best;
    for (const SearchCandidate& c : result.candidates)
        if (c.failure.empty() && c.validationFit)
            best = std::max(best.value_or(-1e300), *c.validationFit);
    if (!best) {
        result.proposal = "No candidate has a " + result.validationBasis +
                          " fit: give flights "
                          "with a held-out step, or cross-validation with grey-box candidates.";
        return;
    }
    for (int i = 0; i < int(result.candidates.size()); ++i) {
        const SearchCandidate& c = result.candidates[std::size_t(i)];
        if (!c.failure.empty() || !c.validationFit || !c.warnings.empty() ||
            *c.validationFit < *best - kSearchFitSlack)
            continue;
        if (result.proposed < 0 || simpler(c, result.candidates[std::size_t(result.proposed)]))
            result.proposed = i;
    }
    if (result.proposed < 0) {
        result.proposal = "Every candidate within " + std::to_string(int(kSearchFitSlack)) +
                          " point of the best validation fit has a warning: no structure is "
                          "proposed; read the warnings.";
        return;
    }
    const SearchCandidate& p = result.candidates[std::size_t(result.proposed)];
    result.proposal = p.name + " (" + p.description + "): the simplest structure (" +
                      plural(p.freeParameters, "parameter", "parameters") +
                      ") without a warning whose " + result.validationBasis + " fit (" +
                      formatNumber(*p.validationFit, 3) + " %) is within 1 point of the best (" +
                      formatNumber(*best, 3) + " %).";
}

} // namespace

FlightData heldOutStep(const io::FlightRecord& record, double kp,
                       const std::vector<sim::HoverStep>& steps, double windowStart)
{
    if (steps.empty() || record.time.size() < 2)
        throw InputError(record.sourcePath + ": no reference step to hold out");
    const double ts = record.time[1] - record.time[0];
    // From half a second before the step: the samples must see the step arrive.
    const double start = std::max(record.time.front(), steps.front().time - kHeldOutLead);
    const double end = windowStart - 0.5 * ts;
    if (end - steps.front().time < 10.0 * ts) // at least 10 samples after the step
        throw InputError(record.sourcePath + ": the identification window starts at " +
                         formatNumber(windowStart, 4) +
                         " s, which leaves no held-out step after the first step at " +
                         formatNumber(start, 4) + " s");
    std::vector<sim::HoverStep> before; // the steps the held-out samples see
    for (const sim::HoverStep& step : steps)
        if (step.time < end)
            before.push_back(step);
    return prepareFlight(record, kp, before, start, end);
}

std::vector<StructureSpec> defaultSearchCandidates()
{
    std::vector<StructureSpec> list;
    for (int poles = 1; poles <= kMaxSearchPoles; ++poles)
        for (int zeros = 0; zeros <= std::min(kMaxSearchZeros, poles); ++zeros)
            for (bool delay : {false, true}) {
                StructureSpec s;
                s.numPoles = poles;
                s.numZeros = zeros;
                s.estimateDelay = delay;
                list.push_back(s);
            }
    // scheme1 first, then the inner loops in the table's order; not those fitted from several
    // starts (the two-resonance loop's 24 would double the search's time: asked for by name)
    list.push_back(parseStructure("scheme1"));
    for (const GreyBoxStructure& grey : greyBoxStructures())
        if (grey.shape != PlantShape::Scheme1 && !fitsFromSeveralStarts(grey))
            list.push_back(parseStructure(grey.name));
    return list;
}

std::string describeStructure(const StructureSpec& spec)
{
    if (spec.kind == StructureKind::GreyBox)
        return spec.greyBoxStructure().words;
    return plural(spec.numPoles, "pole", "poles") + ", " +
           (spec.numZeros == 0 ? std::string("no zero") : plural(spec.numZeros, "zero", "zeros")) +
           (spec.estimateDelay ? ", delay" : "");
}

StructureSearchResult searchStructures(const StructureSearchRequest& request)
{
    if (request.flights.empty())
        throw InputError("structure search: no flights given");
    if (!request.heldOutSteps.empty() && request.heldOutSteps.size() != request.flights.size())
        throw InputError("structure search: " + std::to_string(request.heldOutSteps.size()) +
                         " held-out steps for " + std::to_string(request.flights.size()) +
                         " flights");
    const std::vector<StructureSpec> candidates =
        request.candidates.empty() ? defaultSearchCandidates() : request.candidates;
    StructureSearchResult result;
    const bool leaveOneOut = request.crossValidate && request.flights.size() >= 2;
    result.validationBasis = leaveOneOut ? "leave-one-flight-out" : "held-out step";
    result.candidates.resize(candidates.size());
    const auto task = [&](int i, const ProgressCallback& progress) {
        SearchCandidate c = evaluate(request, candidates[std::size_t(i)], progress);
        if (c.failure.empty())
            c.validationFit = leaveOneOut ? c.crossValidationFit : c.heldOutStepFit;
        result.candidates[std::size_t(i)] = std::move(c);
    };
    runInParallel(int(candidates.size()), request.threads, task, request.progress);
    std::stable_sort(result.candidates.begin(), result.candidates.end(),
                     [](const SearchCandidate& a, const SearchCandidate& b) {
                         const double fa = a.validationFit.value_or(-1e300);
                         const double fb = b.validationFit.value_or(-1e300);
                         return fa > fb;
                     });
    propose(result);
    return result;
}

} // namespace ardrone::ident
