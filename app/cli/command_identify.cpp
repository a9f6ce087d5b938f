#include "app/cli/cli_values.h"
#include "app/cli/commands.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/common/json_eigen.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/ident/altimeter_dead_band.h"
#include "core/ident/identification.h"
#include "core/ident/parameter_equality.h"
#include "core/ident/structure_search.h"
#include "core/io/output_file.h"
#include "core/model/parameters.h"
#include "core/workspace/workspace.h"

#include <QCryptographicHash>
#include <QFile>

#include <algorithm>
#include <cctype>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

namespace ardrone::cli {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

/// [s]: the delay search and the simulation's delay buffer grow with it.
constexpr double kMaxEstimatedDelay = 5.0;
/// Most --candidates of a search (the default list has 29): each is a fit of seconds.
constexpr std::size_t kMaxCandidates = 40;

/// One --data argument: FILE[:kp=K][:steps=T:A,...][:window=A:B|auto].
struct DataSpec {
    std::string path;
    std::optional<double> kp;
    std::optional<std::vector<sim::HoverStep>> steps;
    std::optional<std::string> window;
};

DataSpec parseDataSpec(const std::string& text, const NumericDomain& kpDomain)
{
    static const std::vector<std::string> keys = {":kp=", ":steps=", ":window="};
    std::vector<std::pair<std::size_t, std::string>> marks;
    for (const std::string& key : keys) {
        const std::size_t at = text.find(key);
        if (at != std::string::npos) {
            if (text.find(key, at + 1) != std::string::npos)
                throw InputError("--data '" + text + "': '" + key.substr(1) + "' given twice");
            marks.emplace_back(at, key);
        }
    }
    std::sort(marks.begin(), marks.end());
    DataSpec spec;
    spec.path = text.substr(0, marks.empty() ? text.size() : marks.front().first);
    if (spec.path.empty())
        throw InputError("--data '" + text + "': the file name is missing");
    for (std::size_t i = 0; i < marks.size(); ++i) {
        const std::size_t begin = marks[i].first + marks[i].second.size();
        const std::size_t end = i + 1 < marks.size() ? marks[i + 1].first : text.size();
        const std::string value = text.substr(begin, end - begin);
        const std::string& key = marks[i].second;
        if (key == ":kp=")
            spec.kp = kpDomain.check(value, "--data " + spec.path + ": kp");
        else if (key == ":steps=")
            spec.steps = parseStepsOption(value, "--data " + spec.path + ": steps");
        else
            spec.window = value;
    }
    return spec;
}

/// One flight's identification window, and its held-out first step when asked for.
struct LoadedFlight {
    ident::FlightData window;
    std::optional<ident::FlightData> heldOutStep;
    std::string path;
    std::vector<sim::HoverStep> steps;
    ident::NavdataRepeats airborne;      ///< from take-off to touch-down
    std::vector<double> airborneHeights; ///< [m] the same span
    std::vector<bool> airborneStale;     ///< per sample of it (staleSamples)
};

/// A flight file: the lab's MAT layout, or a CSV recording (`fly` writes those) by extension.
io::FlightRecord readFlight(const std::string& path)
{
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return extension == ".csv" ? io::readFlightCsv(path) : io::readFlightFile(path);
}

LoadedFlight loadFlight(const DataSpec& spec, const std::string& windowText, bool withHeldOutStep)
{
    const io::FlightRecord record = readFlight(spec.path);
    const auto inferred = experiment::inferFromFileName(spec.path);
    double kp = 0.0;
    if (spec.kp)
        kp = *spec.kp;
    else if (inferred)
        kp = inferred->kp;
    else
        throw InputError("--data " + spec.path +
                         ": kp=K is required (the file name is not "
                         "height_step_<kp>_<step2>.mat)");
    std::vector<sim::HoverStep> steps;
    if (spec.steps)
        steps = *spec.steps;
    else if (inferred)
        steps = inferred->steps;
    else
        throw InputError("--data " + spec.path +
                         ": steps=T:A,... is required (e.g. steps=5:1.0,15:0.25)");
    if (steps.empty())
        throw InputError("--data " + spec.path + ": no reference steps");
    io::checkStepsInFlight(record, steps, "--data " + spec.path);
    double start = 0.0, end = 0.0;
    if (windowText.empty() || windowText == "auto") {
        const double lastStep = steps.back().time;
        const io::FlightWindow w = io::detectFlightWindow(record, lastStep);
        start = w.identificationStart;
        end = w.identificationEnd;
    } else {
        const auto [a, b] = io::parseWindowText(windowText, "--window for " + spec.path);
        const io::FlightWindow w = io::overrideIdentificationWindow(
            record, io::detectFlightWindow(record, steps.back().time), a, b);
        start = w.identificationStart;
        end = w.identificationEnd;
    }
    LoadedFlight loaded{ident::prepareFlight(record, kp, steps, start, end),
                        std::nullopt,
                        spec.path,
                        steps,
                        {},
                        {},
                        {}};
    if (withHeldOutStep)
        loaded.heldOutStep = ident::heldOutStep(record, kp, steps, start);
    const io::FlightWindow airborne = io::detectFlightWindow(record, steps.back().time);
    const auto [first, last] =
        io::windowIndices(record, airborne.airborneStart, airborne.touchdownTime);
    const std::vector<bool> stale = ident::staleSamples(record);
    const std::vector<bool> airborneStale(stale.begin() + long(first),
                                          stale.begin() + long(last) + 1);
    loaded.airborne =
        ident::navdataRepeats(airborneStale,
                              std::vector<double>(record.time.begin() + long(first),
                                                  record.time.begin() + long(last) + 1),
                              ident::staleSamplesDetectable(record));
    loaded.airborneHeights.assign(record.height.begin() + long(first),
                                  record.height.begin() + long(last) + 1);
    loaded.airborneStale = airborneStale;
    return loaded;
}

json complexes(const std::vector<std::complex<double>>& values)
{
    return complexListToJson(values);
}

json warningsJson(const std::vector<ident::FitWarning>& warnings)
{
    return ident::fitWarningsToJson(warnings);
}

/// MATLAB's Report.Fit fields, and the parameter correlations.
json qualityJson(const ident::FitQuality& q)
{
    json correlation = json::array();
    for (Eigen::Index i = 0; i < q.correlation.rows(); ++i) {
        std::vector<double> row(std::size_t(q.correlation.cols()));
        for (Eigen::Index k = 0; k < q.correlation.cols(); ++k)
            row[std::size_t(k)] = q.correlation(i, k);
        correlation.push_back(row);
    }
    return {{"samples", q.samples},
            {"free_parameters", q.freeParameters},
            {"mse", q.mse},
            {"fpe", q.fpe},
            {"aic", q.aic},
            {"aicc", q.aicc},
            {"bic", q.bic},
            {"parameter_names", q.parameterNames},
            {"correlation", correlation}};
}

json paramsJson(const std::vector<ident::NamedParameter>& params)
{
    json list = json::array();
    for (const ident::NamedParameter& p : params)
        list.push_back({{"name", p.name}, {"value", p.value}, {"std", p.std}, {"unit", p.unit}});
    return list;
}

json residualJson(const ident::ResidualAnalysis& r)
{
    return {{"autocorrelation", r.autocorrelation},
            {"autocorrelation_band", r.autocorrelationBand},
            {"cross_correlation_lags", r.crossLags},
            {"cross_correlation", r.crossCorrelation},
            {"cross_correlation_band", r.crossCorrelationBand},
            {"autocorrelation_outside", r.autocorrelationOutside},
            {"cross_correlation_outside", r.crossCorrelationOutside},
            {"white", r.whiteResiduals},
            {"independent_of_input", r.independentOfInput}};
}

json navdataJson(const ident::NavdataRepeats& n)
{
    return {{"stale_detectable", n.detectable},
            {"samples", n.samples},
            {"stale_samples", n.repeats},
            {"stale_percent", n.samples > 0 ? 100.0 * n.repeats / n.samples : 0.0},
            {"freezes", n.freezes},
            {"frozen_samples", n.frozen},
            {"longest_freeze_samples", n.longestRun},
            {"longest_freeze_start", n.longestStart},
            {"longest_freeze_seconds", n.longestDuration}};
}

json tfJson(const lti::TransferFunction& tf)
{
    return {{"num", tf.num.coefficients()}, {"den", tf.den.coefficients()}, {"delay", tf.delay}};
}

json resultJson(const ident::IdentificationResult& result,
                const std::vector<ident::FlightData>& flights)
{
    json out;
    out["structure"] = ident::structureName(result.structure);
    json list = json::array();
    for (std::size_t i = 0; i < result.flights.size(); ++i) {
        const ident::FlightIdentification& f = result.flights[i];
        json j;
        j["file"] = f.name;
        j["kp"] = f.kp;
        j["window"] = {flights[i].time.front(), flights[i].time.back()};
        j["samples"] = flights[i].time.size();
        j["fit_percent"] = f.fitPercent;
        j["navdata"] = navdataJson(f.navdata);
        if (f.transferFunction) {
            const ident::TfFitResult& t = *f.transferFunction;
            json m = tfJson(t.model);
            m["num_std"] = t.numeratorStd;
            m["den_std"] = t.denominatorStd;
            m["delay_std"] = t.delayStd;
            m["poles"] = complexes(t.poles);
            m["zeros"] = complexes(t.zeros);
            j["model"] = m;
        } else if (result.greyBox) {
            json m = tfJson(*result.innerLoop);
            m["params"] = paramsJson(result.greyBox->params);
            m["offset"] = f.greyBox->offset;
            j["model"] = m;
            j["max_abs_command"] = f.greyBox->maxAbsCommand;
            j["saturated_samples"] = f.greyBox->saturatedSamples;
        }
        j["closed_loop"] = {{"poles", complexes(f.closedLoop.poles)},
                            {"zeros", complexes(f.closedLoop.zeros)},
                            {"damping_ratio", f.closedLoop.dampingRatio},
                            {"root_locus_poles", complexes(f.closedLoop.rootLocusPoles)},
                            {"root_locus_damping_ratio", f.closedLoop.rootLocusDampingRatio}};
        j["residuals"] = residualJson(f.residualAnalysis);
        j["quality"] = qualityJson(f.quality);
        j["warnings"] = warningsJson(f.warnings);
        if (f.validationFitPercent)
            j["validation_fit_percent"] = *f.validationFitPercent;
        list.push_back(j);
    }
    out["flights"] = list;
    if (result.greyBox) {
        out["model"] = {{"params", paramsJson(result.greyBox->params)},
                        {"inner_loop", tfJson(*result.innerLoop)},
                        {"iterations", result.greyBox->iterations},
                        {"simulations", result.greyBox->simulations}};
    }
    if (!result.crossValidation.empty()) {
        json folds = json::array();
        for (const ident::CrossValidationFold& c : result.crossValidation)
            folds.push_back({{"held_out", c.heldOut},
                             {"kp", c.kp},
                             {"validation_fit_percent", c.validationFitPercent},
                             {"estimation_fit_percent", c.estimationFitPercent},
                             {"params", paramsJson(c.params)}});
        out["cross_validation"] = folds;
    }
    out["summary"] = result.summary;
    out["warnings"] = warningsJson(result.warnings);
    return out;
}

json searchJson(const ident::StructureSearchResult& result)
{
    json list = json::array();
    for (const ident::SearchCandidate& c : result.candidates) {
        json j = {{"structure", c.name},
                  {"description", c.description},
                  {"free_parameters", c.freeParameters},
                  {"estimation_fit_percent", c.estimationFitPercent},
                  {"held_out_step_fits", c.heldOutStepFits},
                  {"cross_validation_fits", c.crossValidationFits},
                  {"aicc", c.aicc},
                  {"warnings", warningsJson(c.warnings)}};
        j["held_out_step_fit"] = c.heldOutStepFit ? json(*c.heldOutStepFit) : json();
        j["cross_validation_fit"] = c.crossValidationFit ? json(*c.crossValidationFit) : json();
        j["validation_fit"] = c.validationFit ? json(*c.validationFit) : json();
        if (!c.failure.empty())
            j["failure"] = c.failure;
        list.push_back(j);
    }
    return {{"validation_basis", result.validationBasis},
            {"candidates", list},
            {"proposed", result.proposed >= 0
                             ? json(result.candidates[std::size_t(result.proposed)].name)
                             : json()},
            {"proposal", result.proposal}};
}

std::string fitText(const std::optional<double>& fit)
{
    return fit ? formatNumber(*fit, 4) : std::string("-");
}

void printSearch(const ident::StructureSearchResult& result, std::ostream& out)
{
    out << "structure              k   fit %   held-out step fit %   leave-one-flight-out fit %   "
           "AICc   warnings   (ranked by "
        << result.validationBasis << ")\n";
    for (const ident::SearchCandidate& c : result.candidates) {
        out << c.name << std::string(c.name.size() < 22 ? 22 - c.name.size() : 1, ' ');
        if (!c.failure.empty()) {
            out << " failed: " << c.failure << "\n";
            continue;
        }
        out << " " << c.freeParameters << "  " << formatNumber(c.estimationFitPercent, 4) << "  "
            << fitText(c.heldOutStepFit) << "  " << fitText(c.crossValidationFit) << "  "
            << formatNumber(c.aicc, 6) << "  " << c.warnings.size() << "\n";
    }
    out << "proposal  " << result.proposal << "\n";
}

std::vector<LoadedFlight> loadFlights(const CliArgs& args, bool withHeldOutSteps)
{
    const std::vector<std::string> data = args.all("data");
    if (data.empty())
        throw InputError("--data FILE.mat[:kp=K][:steps=T:A,...] is required");
    if (data.size() > io::kMaxWorkspaceFlights)
        throw InputError("--data given " + std::to_string(data.size()) +
                         " times, above the limit of " + std::to_string(io::kMaxWorkspaceFlights) +
                         " flights (as for a workspace)");
    std::vector<std::string> windows;
    if (args.has("window")) {
        windows = splitOptionList(args.text("window"), ',', "--window", io::kMaxWorkspaceFlights);
        if (windows.size() != 1 && windows.size() != data.size())
            throw InputError(
                "--window: give one window A:B (or auto) for all flights, or one per --data (" +
                std::to_string(data.size()) + "), comma separated");
    }
    std::vector<LoadedFlight> flights;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const DataSpec spec = parseDataSpec(data[i], domains::gain());
        if (spec.window && args.has("window"))
            throw InputError("--window and :window= in --data " + spec.path +
                             " exclude each other: give each flight's window in one place");
        std::string window = windows.empty() ? "auto" : windows[windows.size() == 1 ? 0 : i];
        if (spec.window)
            window = *spec.window;
        flights.push_back(loadFlight(spec, window, withHeldOutSteps));
    }
    return flights;
}

int runSearch(const CliArgs& args, std::ostream& out, std::ostream& err)
{
    ident::StructureSearchRequest request;
    if (args.has("candidates"))
        for (const std::string& text :
             splitOptionList(args.text("candidates"), ';', "--candidates", kMaxCandidates))
            request.candidates.push_back(ident::parseStructure(text));
    for (LoadedFlight& f : loadFlights(args, true)) {
        request.flights.push_back(std::move(f.window));
        request.heldOutSteps.push_back(std::move(*f.heldOutStep));
    }
    request.crossValidate = args.has("crossval");
    request.mass = args.number("mass", model::defaultParameters().mass);
    request.maxDelay = args.number("max-delay", ident::kDefaultMaxDelay);
    const ident::StructureSearchResult result = ident::searchStructures(request);
    if (args.has("json"))
        writeJson(out, searchJson(result));
    else
        printSearch(result, out);
    const auto fitted =
        std::find_if(result.candidates.begin(), result.candidates.end(),
                     [](const ident::SearchCandidate& c) { return c.failure.empty(); });
    if (fitted == result.candidates.end() && !result.candidates.empty()) {
        // Nothing fitted: a computation that failed, not a result (exit 4, as a failed fit).
        err << "ardrone-lab identify: every one of the " << result.candidates.size()
            << " candidate structures failed (" << result.candidates.front().name << ": "
            << result.candidates.front().failure << ")\n";
        return 4;
    }
    return 0;
}

/// (0, 1): a confidence level.
NumericDomain confidenceLevels()
{
    NumericDomain domain = positiveUpTo(1.0);
    domain.maxOpen = true;
    return domain;
}

json equalityJson(const ident::EqualityResult& r)
{
    json parameters = json::array();
    for (const ident::ParameterSpread& p : r.parameters) {
        json intervals = json::array();
        for (const auto& [low, high] : p.intervals)
            intervals.push_back({low, high});
        parameters.push_back({{"name", p.name},
                              {"unit", p.unit},
                              {"values", p.values},
                              {"stds", p.stds},
                              {"intervals", intervals},
                              {"pooled", p.pooled},
                              {"joint", p.joint},
                              {"joint_std", p.jointStd},
                              {"statistic", p.statistic},
                              {"degrees_of_freedom", p.degreesOfFreedom},
                              {"p_value", p.pValue},
                              {"differs", p.differs}});
    }
    return {{"flights", r.flights},
            {"kp", r.kps},
            {"parameters", parameters},
            {"statistic", r.statistic},
            {"degrees_of_freedom", r.degreesOfFreedom},
            {"p_value", r.pValue},
            {"equal", r.equal},
            {"summary", r.summary}};
}

void printEquality(const ident::EqualityResult& r, std::ostream& out)
{
    for (const ident::ParameterSpread& p : r.parameters) {
        out << "param      " << p.name << " [" << p.unit << "]  joint " << formatNumber(p.joint, 4)
            << "  p " << formatNumber(p.pValue, 3) << (p.differs ? "  differs" : "") << "\n";
        for (std::size_t i = 0; i < p.values.size(); ++i)
            out << "  k_p " << formatNumber(r.kps[i]) << "  " << formatNumber(p.values[i], 4)
                << " +- " << formatNumber(p.stds[i], 2) << "  ["
                << formatNumber(p.intervals[i].first, 4) << ", "
                << formatNumber(p.intervals[i].second, 4) << "]\n";
    }
    out << "summary    " << r.summary << "\n";
}

int runEquality(const CliArgs& args, ident::IdentificationRequest request, std::ostream& out)
{
    ident::EqualityRequest equality;
    equality.identification = std::move(request);
    equality.confidence = args.number("confidence", 0.95);
    const ident::EqualityResult result = ident::testParameterEquality(equality);
    if (args.has("json"))
        writeJson(out, equalityJson(result));
    else
        printEquality(result, out);
    return 0;
}

/// The command as given: its options in the order of their declaration.
std::string commandLine(const CliArgs& args)
{
    const auto quote = [](const std::string& v) {
        return v.find_first_of(" '\"\\") == std::string::npos ? v : "'" + v + "'";
    };
    std::string line = "ardrone-lab identify";
    for (const OptionSpec& o : identifyCommand.options) {
        if (!args.has(o.name))
            continue;
        if (!o.takesValue) {
            line += " --" + o.name;
            continue;
        }
        for (const std::string& value : args.all(o.name))
            line += " --" + o.name + " " + quote(value);
    }
    return line;
}

std::string sha256Of(const std::string& path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        throw InputError("--save-model: cannot read '" + path + "' again for its sha256");
    return QCryptographicHash::hash(file.readAll(), QCryptographicHash::Sha256)
        .toHex()
        .toStdString();
}

std::string utcNow()
{
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

/// The stale navdata of the flights pooled: the isolated repeats per sample outside the
/// freezes, the freezes per second of flight (an emulator draws the two apart).
ordered_json pooledNavdata(const std::vector<LoadedFlight>& loaded)
{
    int samples = 0, repeats = 0, freezes = 0, frozen = 0, longest = 0, moving = 0, held = 0;
    int runs = 0;
    double seconds = 0.0;
    std::vector<ident::HeldHeights> heldPerFlight;
    for (const LoadedFlight& f : loaded) {
        heldPerFlight.push_back(ident::heldHeights(f.airborneHeights, f.airborneStale));
        moving += heldPerFlight.back().movingSamples;
        held += heldPerFlight.back().heldSamples;
        runs += heldPerFlight.back().runs;
        samples += f.airborne.samples;
        repeats += f.airborne.repeats;
        freezes += f.airborne.freezes;
        frozen += f.airborne.frozen;
        longest = std::max(longest, f.airborne.longestRun);
        seconds += f.airborne.samples * f.window.sampleTime;
    }
    const auto share = [](int part, int whole) { return whole > 0 ? double(part) / whole : 0.0; };
    const ident::HeldRunStatistics pooled = ident::pooledHeldRuns(heldPerFlight);
    return {{"what", "stale samples (every navdata channel equal to the previous sample's) from "
                     "take-off to touch-down of the flights above; stale_fraction leaves the "
                     "freezes' samples out"},
            {"stale_fraction", share(repeats - frozen, samples - frozen)},
            {"stale_height_fraction", pooled.share},
            {"stale_height_run_mean", pooled.meanRun},
            {"stale_height_longest_run", pooled.longestRun},
            {"stale_height_min_gap", pooled.minGap},
            {"stale_height_what",
             "heights held (equal to the sample before) while every other navdata channel is "
             "fresh, as a share of the samples where the drone moves " +
                 formatNumber(ident::kMovingHeightStep * 1000.0) +
                 " mm or more per sample: " + std::to_string(held) + " of " +
                 std::to_string(moving) + ", in " + std::to_string(runs) +
                 " runs of stale_height_run_mean samples on average, stale_height_longest_run at "
                 "most; stale_height_min_gap: the fewest samples from the start of one run to the "
                 "start of the next (a description of the flights: the emulator holds a height by "
                 "the altimeter's dead bands)"},
            {"stale_fraction_with_freezes", share(repeats, samples)},
            {"freezes_per_second", seconds > 0.0 ? freezes / seconds : 0.0},
            {"freeze_min_samples", ident::kFreezeSamples},
            {"freezes", freezes},
            {"longest_freeze_samples", longest},
            {"airborne_seconds", seconds}};
}

/// The altimeter of the flights: its resolution, the fit's noise and the dead bands.
ordered_json altimeterJson(const std::vector<LoadedFlight>& loaded, double noise)
{
    constexpr double kResolution = 0.001; // navdata's altitude: whole millimetres
    std::vector<std::vector<double>> heights;
    std::vector<std::vector<bool>> stale;
    for (const LoadedFlight& f : loaded) {
        heights.push_back(f.airborneHeights);
        stale.push_back(f.airborneStale);
    }
    const ident::DeadBandSearch search = ident::findAltimeterDeadBand(heights, stale, kResolution);
    ordered_json altimeter = {
        {"resolution", kResolution},
        {"noise_std", noise},
        {"what", "the white part of the fit's residuals, sqrt(mean(diff(r)^2)/2) "
                 "over consecutive fresh samples (the heights held while the drone moves "
                 "left out: navdata.stale_height_fraction), averaged over the flights"}};
    if (search.band.present()) {
        altimeter["dead_band_period"] = search.band.period;
        altimeter["dead_band_start"] = search.band.start;
        altimeter["dead_band_width"] = search.band.width;
    }
    altimeter["dead_band_what"] =
        "heights never shown: h with (h - dead_band_start) mod dead_band_period < "
        "dead_band_width [m] (absent: none found); while the drone is there the navdata "
        "repeat the last height shown. Found by folding the " +
        std::to_string(search.shownHeights) +
        " distinct fresh heights from take-off to touch-down modulo each period from " +
        formatNumber(ident::kDeadBandShortestPeriod * 1000.0) + " to " +
        formatNumber(ident::kDeadBandLongestPeriod * 1000.0) +
        " mm: the widest stretch never shown is " + formatNumber(100.0 * search.emptyShare, 3) +
        " % of " + formatNumber(search.bestPeriod * 1000.0, 4) +
        " mm (the widest empty arc: " + formatNumber(100.0 * search.medianArcShare, 3) +
        " % of the period, median over the periods); " + std::to_string(search.heldRunsAtBand) +
        " of the " + std::to_string(search.heldRuns) + " held-height runs straddle a band";
    return altimeter;
}

/// --save-model: the joint grey-box model with what it was made from (the emulator's
/// parameters, data/inner-loop-osc.json).
void saveModel(const CliArgs& args, const ident::IdentificationRequest& request,
               const ident::IdentificationResult& result, const std::vector<LoadedFlight>& loaded)
{
    const ident::GreyBoxResult& g = *result.greyBox;
    const ident::GreyBoxStructure& s = ident::greyBoxStructure(g.model.structure);
    ordered_json parameters = ordered_json::object();
    for (const ident::NamedParameter& p : g.params)
        parameters[p.name] = {{"value", p.value}, {"std", p.std}, {"unit", p.unit}};
    ordered_json flights = ordered_json::array();
    for (std::size_t i = 0; i < loaded.size(); ++i) {
        const ident::FlightIdentification& f = result.flights[i];
        const ident::ResidualNoise noise = ident::residualNoise(*f.greyBox);
        ordered_json steps = ordered_json::array();
        for (const sim::HoverStep& step : loaded[i].steps)
            steps.push_back({step.time, step.amplitude});
        ordered_json flight = {
            {"file", std::filesystem::path(loaded[i].path).filename().string()},
            {"sha256", sha256Of(loaded[i].path)},
            {"kp", f.kp},
            {"steps", steps},
            {"window", {loaded[i].window.time.front(), loaded[i].window.time.back()}},
            {"fit_percent", f.fitPercent},
            {"residual_rms", noise.rms},
            {"altimeter_noise", noise.white},
            {"held_heights_in_window", noise.heldHeights},
            {"navdata_window", navdataJson(f.navdata)},
            {"navdata_airborne", navdataJson(loaded[i].airborne)}};
        if (f.validationFitPercent)
            flight["validation_fit_percent"] = *f.validationFitPercent;
        flights.push_back(flight);
    }
    double noise = 0.0;
    for (const ident::FlightIdentification& f : result.flights)
        noise += ident::residualNoise(*f.greyBox).white / double(result.flights.size());
    const ordered_json model = {
        {"format", "ardrone-lab identified plant, version 1"},
        {"structure", s.name},
        {"words", s.words},
        {"transfer_function", s.transferFunction + " e^(-s delay)"},
        {"loop",
         {{"controller_period", sim::kKitControllerPeriod},
          {"command_saturation", sim::kKitCommandSaturation},
          {"kit_rate_transition", s.rateTransition},
          {"delay_meaning", s.rateTransition
                                ? "transport delay after the kit's one-period rate transition"
                                : "the loop's whole latency from the controller's sample to "
                                  "the drone's response"}}},
        {"parameters", parameters},
        {"altimeter", altimeterJson(loaded, noise)},
        {"navdata", pooledNavdata(loaded)},
        {"flights", flights},
        {"provenance",
         {{"command", commandLine(args)},
          {"date", utcNow()},
          {"program", std::string("ardrone-lab ") + ARDRONE_VERSION},
          {"max_delay", request.maxDelay},
          {"cross_validation", request.crossValidate}}}};
    io::writeFileAtomically(args.text("save-model"), model.dump(2) + "\n");
}

/// Options that would not act are refused before any flight is read.
void checkOptionsAct(const CliArgs& args, const std::optional<ident::StructureSpec>& structure)
{
    const bool search = args.has("structure-search");
    args.refuseTogether("structure", "structure-search", "the search fits --candidates");
    args.refuseTogether("equality", "structure-search", "the equality test fits one structure");
    args.refuseTogether("equality", "crossval", "the equality test fits each flight alone");
    args.requireContext("candidates", search, "with --structure-search");
    args.requireContext("confidence", args.has("equality"), "with --equality");
    args.requireContext("crossval", !search || args.all("data").size() >= 2,
                        "with two or more --data flights (leave-one-flight-out)");
    const bool greyBox = structure && structure->kind != ident::StructureKind::TransferFunction;
    args.requireContext("mass", search || greyBox,
                        "to grey-box structures (scheme1, inner-loop): k_d = (k_d/m) m");
    args.requireContext("max-delay", search || greyBox || (structure && structure->estimateDelay),
                        "to structures that estimate a delay (tf:NP,NZ,delay, grey-box)");
    args.requireContext("save-model", greyBox && !args.has("equality"),
                        "with a grey-box --structure (the joint model; not with --equality)");
}

int run(const CliArgs& args, std::ostream& out, std::ostream& err)
{
    const std::optional<ident::StructureSpec> structure =
        args.has("structure") ? std::optional(ident::parseStructure(args.text("structure")))
                              : std::nullopt;
    checkOptionsAct(args, structure);
    if (args.has("structure-search"))
        return runSearch(args, out, err);
    if (!structure)
        throw InputError(std::string("--structure is required: ") + ident::structureGrammar());
    ident::IdentificationRequest request;
    request.structure = *structure;
    request.crossValidate = args.has("crossval");
    request.mass = args.number("mass", model::defaultParameters().mass);
    request.maxDelay = args.number("max-delay", ident::kDefaultMaxDelay);
    const std::vector<LoadedFlight> loaded = loadFlights(args, false);
    for (const LoadedFlight& f : loaded)
        request.flights.push_back(f.window);
    if (args.has("equality"))
        return runEquality(args, std::move(request), out);
    const ident::IdentificationResult result = ident::identify(request);
    if (args.has("save-model"))
        saveModel(args, request, result, loaded);

    if (args.has("json")) {
        writeJson(out, resultJson(result, request.flights));
        return 0;
    }
    out << "structure  " << ident::structureName(result.structure) << "\n";
    for (const ident::FlightIdentification& f : result.flights) {
        out << "flight     " << f.name << "  k_p " << formatNumber(f.kp) << "  fit "
            << formatNumber(f.fitPercent, 4) << " %";
        if (f.validationFitPercent)
            out << "  validation fit " << formatNumber(*f.validationFitPercent, 4) << " %";
        out << "\n";
        for (const ident::FitWarning& warning : f.warnings)
            out << "  " << warning.severity << "  " << warning.code << ": " << warning.message
                << "\n";
        if (f.transferFunction)
            out << "  model    (" << f.transferFunction->model.num.toString() << ") / ("
                << f.transferFunction->model.den.toString() << ")  delay "
                << formatNumber(f.transferFunction->model.delay, 4) << " +- "
                << formatNumber(f.transferFunction->delayStd, 2) << " s\n";
    }
    if (result.greyBox)
        for (const ident::NamedParameter& p : result.greyBox->params)
            out << "param      " << p.name << " = " << formatNumber(p.value, 5) << " +- "
                << formatNumber(p.std, 2) << " " << p.unit << "\n";
    out << "summary    " << result.summary << "\n";
    for (const ident::FitWarning& warning : result.warnings)
        out << warning.severity << "    " << warning.code << ": " << warning.message << "\n";
    return 0;
}

} // namespace

const Command identifyCommand = {
    "identify",
    "identify the closed-loop height dynamics from flights: transfer functions or grey-box "
    "inner loops, fit %, residuals, poles, cross-validation (handout 3.3)",
    "--data FILE.mat[:kp=K][:steps=T:A,...][:window=A:B] [--data ...] (--structure S | "
    "--structure-search [--candidates S;S;...]) [--equality [--confidence C]] [--window "
    "A:B|auto[,...]] [--crossval] [--json] [--save-model FILE]",
    {
        repeatedOption(
            "data", "FILE[:kp=K][:steps=T:A,...][:window=A:B]",
            "flight record (.mat, or a .csv recording); kp and steps may be left out for "
            "height_step_<kp>_<step2>.mat"),
        valueOption("structure", "S", ident::structureGrammar()),
        flagOption("structure-search",
                   "fit every candidate, rank by the held-out first steps' fit and AICc, and "
                   "propose the simplest without a warning within 1 point of the best"),
        valueOption("candidates", "S;S;...",
                    "structures for --structure-search, separated by ';' (default: tf orders "
                    "1-4 with 0-2 zeros, with and without delay, scheme1 and the inner-loop "
                    "variants)"),
        flagOption("equality",
                   "fit the grey-box structure to each flight alone and jointly, and test "
                   "whether all flights share its parameters (Wald test on the covariances)"),
        numberOption("confidence", "C", "confidence level of --equality (default 0.95)",
                     confidenceLevels()),
        valueOption("window", "A:B|auto",
                    "identification window [s] for all flights, or one per flight comma separated "
                    "(default auto: 0.2 s before the last step to 0.2 s before the landing)"),
        flagOption("crossval", "leave-one-flight-out cross-validation (grey-box structures)"),
        numberOption("mass", "M", "drone mass [kg] for k_d = (k_d/m) m (default: the model's)",
                     domains::mass()),
        numberOption("max-delay", "D", "upper bound of an estimated delay [s] (default 1)",
                     positiveUpTo(kMaxEstimatedDelay, "s")),
        flagOption("json", "print fit_percent, model, closed-loop poles, residual analysis, "
                           "stale navdata and validation_fit_percent as JSON"),
        valueOption("save-model", "FILE",
                    "write the grey-box model fitted to all flights, with its standard "
                    "deviations, the altimeter noise, the stale navdata and where it came from "
                    "(flights, sha256, command, date) as JSON: the emulator's parameters"),
    },
    &run};

} // namespace ardrone::cli
