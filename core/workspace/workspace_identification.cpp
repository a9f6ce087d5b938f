#include "core/workspace/workspace_identification.h"

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/workspace/workspace.h"
#include "core/workspace/workspace_section.h"

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

namespace ardrone::io {

using nlohmann::json;

namespace {

using Section = WorkspaceSection;
using ident::CrossValidationFold;
using ident::FitQuality;
using ident::FitWarning;
using ident::FlightIdentification;
using ident::GreyBoxFlight;
using ident::GreyBoxModel;
using ident::GreyBoxResult;
using ident::NamedParameter;
using ident::ResidualAnalysis;
using ident::TfFitResult;

constexpr int kMaxCount = std::numeric_limits<int>::max();
constexpr double kMaxStoredTime = 1e6;    ///< s, sample and window times
constexpr double kMaxStoredMass = 1e6;    ///< kg
constexpr double kMaxStoredDelay = 100.0; ///< s
/// The joint fit's flights are the result flights' grey-box parts: stored once.
const char* const kSameAsResultFlights = "sameAsResultFlights";
const char* const kInfinity = "inf";
const char* const kMinusInfinity = "-inf";

// ---- writing ----

/// A double that keeps NaN (null) and the infinities ("inf", "-inf").
json real(double x)
{
    if (std::isnan(x))
        return nullptr;
    if (std::isinf(x))
        return x > 0.0 ? kInfinity : kMinusInfinity;
    return x;
}

json reals(const std::vector<double>& values)
{
    json list = json::array();
    for (double x : values)
        list.push_back(real(x));
    return list;
}

/// Complex numbers as [re, im] pairs.
json complexes(const std::vector<std::complex<double>>& values)
{
    json list = json::array();
    for (const std::complex<double>& z : values)
        list.push_back({real(z.real()), real(z.imag())});
    return list;
}

json matrix(const Eigen::MatrixXd& m)
{
    json rows = json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        json row = json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j)
            row.push_back(real(m(i, j)));
        rows.push_back(std::move(row));
    }
    return rows;
}

json transferFunctionJson(const lti::TransferFunction& tf)
{
    return {{"num", reals(tf.num.coefficients())},
            {"den", reals(tf.den.coefficients())},
            {"delay", real(tf.delay)},
            {"sampleTime", real(tf.sampleTime)},
            {"delaySamples", tf.delaySamples}};
}

json residualsJson(const ResidualAnalysis& r)
{
    return {{"autoLags", r.autoLags},
            {"autocorrelation", reals(r.autocorrelation)},
            {"autocorrelationBand", real(r.autocorrelationBand)},
            {"crossLags", r.crossLags},
            {"crossCorrelation", reals(r.crossCorrelation)},
            {"crossCorrelationBand", real(r.crossCorrelationBand)},
            {"autocorrelationOutside", r.autocorrelationOutside},
            {"crossCorrelationOutside", r.crossCorrelationOutside},
            {"whiteResiduals", r.whiteResiduals},
            {"independentOfInput", r.independentOfInput}};
}

json transferFunctionFitJson(const TfFitResult& tf)
{
    return {{"model", transferFunctionJson(tf.model)},
            {"numeratorStd", reals(tf.numeratorStd)},
            {"denominatorStd", reals(tf.denominatorStd)},
            {"delayStd", real(tf.delayStd)},
            {"covariance", matrix(tf.covariance)},
            {"poles", complexes(tf.poles)},
            {"zeros", complexes(tf.zeros)},
            {"simulated", reals(tf.simulated)},
            {"residuals", reals(tf.residuals)},
            {"fitPercent", real(tf.fitPercent)},
            {"residualStd", real(tf.residualStd)},
            {"freeResponseCoordinates", reals(tf.freeResponseCoordinates)},
            {"residualAnalysis", residualsJson(tf.residualAnalysis)},
            {"iterations", tf.iterations},
            {"evaluations", tf.evaluations}};
}

/// The indices of the stale samples.
std::vector<std::size_t> staleIndices(const std::vector<bool>& stale)
{
    std::vector<std::size_t> indices;
    for (std::size_t k = 0; k < stale.size(); ++k)
        if (stale[k])
            indices.push_back(k);
    return indices;
}

json navdataJson(const ident::NavdataRepeats& n)
{
    return {{"detectable", n.detectable},
            {"samples", n.samples},
            {"repeats", n.repeats},
            {"freezes", n.freezes},
            {"frozen", n.frozen},
            {"longestRun", n.longestRun},
            {"longestStart", real(n.longestStart)},
            {"longestDuration", real(n.longestDuration)}};
}

json greyBoxFlightJson(const GreyBoxFlight& f)
{
    return {{"name", f.name},
            {"kp", real(f.kp)},
            {"offset", real(f.offset)},
            {"time", reals(f.time)},
            {"measured", reals(f.measured)},
            {"simulated", reals(f.simulated)},
            {"residuals", reals(f.residuals)},
            {"fitPercent", real(f.fitPercent)},
            {"maxAbsCommand", real(f.maxAbsCommand)},
            {"saturatedSamples", f.saturatedSamples},
            {"staleSamples", staleIndices(f.stale)},
            {"residualAnalysis", residualsJson(f.residualAnalysis)}};
}

json parametersJson(const std::vector<NamedParameter>& params)
{
    json list = json::array();
    for (const NamedParameter& p : params)
        list.push_back(
            {{"name", p.name}, {"unit", p.unit}, {"value", real(p.value)}, {"std", real(p.std)}});
    return list;
}

/// The joint fit's flights, or kSameAsResultFlights when they are the result flights' own.
json jointFlightsJson(const GreyBoxResult& g, const std::vector<FlightIdentification>& perFlight)
{
    json flights = json::array();
    bool same = g.flights.size() == perFlight.size();
    for (std::size_t i = 0; i < g.flights.size(); ++i) {
        flights.push_back(greyBoxFlightJson(g.flights[i]));
        same =
            same && perFlight[i].greyBox && greyBoxFlightJson(*perFlight[i].greyBox) == flights[i];
    }
    return same && !flights.empty() ? json(kSameAsResultFlights) : flights;
}

/// {"structure": "inner-loop:osc", "parameters": {"K": .., "wn": .., "zeta": ..}, "delay": ..}
json greyBoxModelJson(const GreyBoxModel& m)
{
    json parameters = json::object();
    const ident::GreyBoxStructure& s = ident::greyBoxStructure(m.structure);
    for (std::size_t i = 0; i < s.parameters.size() && i < m.values.size(); ++i)
        parameters[s.parameters[i].name] = real(m.values[i]);
    return {{"structure", m.structure}, {"parameters", parameters}, {"delay", real(m.delay)}};
}

json greyBoxJson(const GreyBoxResult& g, const std::vector<FlightIdentification>& perFlight)
{
    return {{"model", greyBoxModelJson(g.model)},
            {"params", parametersJson(g.params)},
            {"covariance", matrix(g.covariance)},
            {"flights", jointFlightsJson(g, perFlight)},
            {"iterations", g.iterations},
            {"simulations", g.simulations},
            {"warnings", g.warnings}};
}

json warningsJson(const std::vector<FitWarning>& warnings)
{
    return ident::fitWarningsToJson(warnings);
}

json qualityJson(const FitQuality& q)
{
    return {{"samples", q.samples},
            {"freeParameters", q.freeParameters},
            {"mse", real(q.mse)},
            {"fpe", real(q.fpe)},
            {"aic", real(q.aic)},
            {"aicc", real(q.aicc)},
            {"bic", real(q.bic)},
            {"parameterNames", q.parameterNames},
            {"correlation", matrix(q.correlation)}};
}

json flightJson(const FlightIdentification& f)
{
    const ident::ClosedLoopPoles& c = f.closedLoop;
    json j = {{"name", f.name},
              {"kp", real(f.kp)},
              {"fitPercent", real(f.fitPercent)},
              {"closedLoop",
               {{"kp", real(c.kp)},
                {"poles", complexes(c.poles)},
                {"zeros", complexes(c.zeros)},
                {"rootLocusPoles", complexes(c.rootLocusPoles)},
                {"dampingRatio", real(c.dampingRatio)},
                {"rootLocusDampingRatio", real(c.rootLocusDampingRatio)}}},
              {"residualAnalysis", residualsJson(f.residualAnalysis)},
              {"navdata", navdataJson(f.navdata)},
              {"quality", qualityJson(f.quality)},
              {"warnings", warningsJson(f.warnings)}};
    if (f.transferFunction)
        j["transferFunction"] = transferFunctionFitJson(*f.transferFunction);
    if (f.greyBox)
        j["greyBox"] = greyBoxFlightJson(*f.greyBox);
    if (f.validationFitPercent)
        j["validationFitPercent"] = real(*f.validationFitPercent);
    return j;
}

json resultJson(const ident::IdentificationResult& r)
{
    json flights = json::array();
    for (const FlightIdentification& f : r.flights)
        flights.push_back(flightJson(f));
    json folds = json::array();
    for (const CrossValidationFold& c : r.crossValidation)
        folds.push_back({{"heldOut", c.heldOut},
                         {"kp", real(c.kp)},
                         {"validationFitPercent", real(c.validationFitPercent)},
                         {"estimationFitPercent", real(c.estimationFitPercent)},
                         {"params", parametersJson(c.params)}});
    json j = {{"structure", ident::structureName(r.structure)},
              {"flights", flights},
              {"crossValidation", folds},
              {"summary", r.summary},
              {"warnings", warningsJson(r.warnings)}};
    if (r.greyBox)
        j["greyBox"] = greyBoxJson(*r.greyBox, r.flights);
    if (r.innerLoop)
        j["innerLoop"] = transferFunctionJson(*r.innerLoop);
    return j;
}

// ---- reading (absent fields keep their defaults) ----

/// A double as real() writes it.
double realValue(const Section& s, const std::string& key, const json& value)
{
    if (value.is_null())
        return std::numeric_limits<double>::quiet_NaN();
    if (value.is_string() && value.get_ref<const std::string&>() == kInfinity)
        return std::numeric_limits<double>::infinity();
    if (value.is_string() && value.get_ref<const std::string&>() == kMinusInfinity)
        return -std::numeric_limits<double>::infinity();
    if (!value.is_number())
        s.refuse(key, "a number (null for NaN, \"inf\" or \"-inf\")", value);
    return value.get<double>();
}

void readReal(const Section& s, const std::string& key, double& out)
{
    if (const json* value = s.find(key))
        out = realValue(s, key, *value);
}

std::string itemKey(const std::string& key, std::size_t i)
{
    return key + "[" + std::to_string(i) + "]";
}

void readReals(const Section& s, const std::string& key, std::vector<double>& out,
               std::size_t maxItems = kMaxStoredSamples)
{
    const json* value = s.find(key);
    if (!value)
        return;
    s.checkArray(key, *value, maxItems, "numbers");
    out.clear();
    out.reserve(value->size());
    for (std::size_t i = 0; i < value->size(); ++i)
        out.push_back(realValue(s, itemKey(key, i), (*value)[i]));
}

void readIntegers(const Section& s, const std::string& key, std::vector<int>& out,
                  std::size_t maxItems = kMaxStoredListLength, long long lowest = -kMaxCount)
{
    const json* value = s.find(key);
    if (!value)
        return;
    s.checkArray(key, *value, maxItems, "integers");
    out.clear();
    for (std::size_t i = 0; i < value->size(); ++i) {
        const std::optional<long long> x = jsonInteger((*value)[i], lowest, kMaxCount);
        if (!x)
            s.refuse(itemKey(key, i), "an integer", (*value)[i]);
        out.push_back(int(*x));
    }
}

void readComplexes(const Section& s, const std::string& key, std::vector<std::complex<double>>& out)
{
    const json* value = s.find(key);
    if (!value)
        return;
    s.checkArray(key, *value, kMaxStoredListLength, "[re, im] pairs");
    out.clear();
    for (std::size_t i = 0; i < value->size(); ++i) {
        const json& pair = (*value)[i];
        if (!pair.is_array() || pair.size() != 2)
            s.refuse(itemKey(key, i), "an [re, im] pair", pair);
        out.emplace_back(realValue(s, itemKey(key, i), pair[0]),
                         realValue(s, itemKey(key, i), pair[1]));
    }
}

void readMatrix(const Section& s, const std::string& key, Eigen::MatrixXd& out)
{
    const json* value = s.find(key);
    if (!value)
        return;
    s.checkArray(key, *value, kMaxStoredListLength, "rows");
    const std::size_t rows = value->size();
    const std::size_t cols = rows == 0 ? 0 : ((*value)[0].is_array() ? (*value)[0].size() : 0);
    out.resize(Eigen::Index(rows), Eigen::Index(cols));
    for (std::size_t i = 0; i < rows; ++i) {
        const json& row = (*value)[i];
        if (!row.is_array() || row.size() != cols)
            s.refuse(itemKey(key, i), "a row of " + std::to_string(cols) + " numbers", row);
        for (std::size_t j = 0; j < cols; ++j)
            out(Eigen::Index(i), Eigen::Index(j)) =
                realValue(s, itemKey(itemKey(key, i), j), row[j]);
    }
}

void readCount(const Section& s, const std::string& key, int& out)
{
    s.integer(key, out, 0, kMaxCount);
}

/// Two lists of one signal must be as long as each other.
void checkSameLength(const Section& s, const std::string& key, std::size_t size,
                     const std::string& other, std::size_t otherSize)
{
    if (size != otherSize)
        throw InputError(s.label(key) + " must have as many entries as '" + s.path(other) + "' (" +
                         std::to_string(otherSize) + ", got " + std::to_string(size) + ")");
}

lti::TransferFunction readTransferFunction(const Section& s)
{
    s.onlyKeys({"num", "den", "delay", "sampleTime", "delaySamples"});
    std::vector<double> num{0.0}, den{1.0};
    readReals(s, "num", num, kMaxStoredListLength);
    readReals(s, "den", den, kMaxStoredListLength);
    lti::TransferFunction tf;
    try {
        tf.num = lti::Polynomial(num);
        tf.den = lti::Polynomial(den);
        readReal(s, "delay", tf.delay);
        readReal(s, "sampleTime", tf.sampleTime);
        readCount(s, "delaySamples", tf.delaySamples);
        tf.validate();
    } catch (const InputError& e) {
        const std::string message = e.what();
        // Already naming its field: as it is; else the core's reason under this section's name.
        if (message.rfind(s.source() + ": field '", 0) == 0)
            throw;
        throw InputError(s.label("") + " is not a transfer function (" + message + ")");
    }
    return tf;
}

ResidualAnalysis readResiduals(const Section& s)
{
    ResidualAnalysis r;
    s.onlyKeys({"autoLags", "autocorrelation", "autocorrelationBand", "crossLags",
                "crossCorrelation", "crossCorrelationBand", "autocorrelationOutside",
                "crossCorrelationOutside", "whiteResiduals", "independentOfInput"});
    readIntegers(s, "autoLags", r.autoLags);
    readReals(s, "autocorrelation", r.autocorrelation, kMaxStoredListLength);
    readReal(s, "autocorrelationBand", r.autocorrelationBand);
    readIntegers(s, "crossLags", r.crossLags);
    readReals(s, "crossCorrelation", r.crossCorrelation, kMaxStoredListLength);
    readReal(s, "crossCorrelationBand", r.crossCorrelationBand);
    readCount(s, "autocorrelationOutside", r.autocorrelationOutside);
    readCount(s, "crossCorrelationOutside", r.crossCorrelationOutside);
    s.boolean("whiteResiduals", r.whiteResiduals);
    s.boolean("independentOfInput", r.independentOfInput);
    checkSameLength(s, "autocorrelation", r.autocorrelation.size(), "autoLags", r.autoLags.size());
    checkSameLength(s, "crossCorrelation", r.crossCorrelation.size(), "crossLags",
                    r.crossLags.size());
    return r;
}

ResidualAnalysis readResidualsField(const Section& s)
{
    if (!s.find("residualAnalysis"))
        return {};
    return readResiduals(s.child("residualAnalysis"));
}

TfFitResult readTransferFunctionFit(const Section& s)
{
    TfFitResult tf;
    s.onlyKeys({"model", "numeratorStd", "denominatorStd", "delayStd", "covariance", "poles",
                "zeros", "simulated", "residuals", "fitPercent", "residualStd",
                "freeResponseCoordinates", "residualAnalysis", "iterations", "evaluations"});
    if (s.find("model"))
        tf.model = readTransferFunction(s.child("model"));
    readReals(s, "numeratorStd", tf.numeratorStd, kMaxStoredListLength);
    readReals(s, "denominatorStd", tf.denominatorStd, kMaxStoredListLength);
    readReal(s, "delayStd", tf.delayStd);
    readMatrix(s, "covariance", tf.covariance);
    readComplexes(s, "poles", tf.poles);
    readComplexes(s, "zeros", tf.zeros);
    readReals(s, "simulated", tf.simulated);
    readReals(s, "residuals", tf.residuals);
    readReal(s, "fitPercent", tf.fitPercent);
    readReal(s, "residualStd", tf.residualStd);
    readReals(s, "freeResponseCoordinates", tf.freeResponseCoordinates, kMaxStoredListLength);
    tf.residualAnalysis = readResidualsField(s);
    readCount(s, "iterations", tf.iterations);
    readCount(s, "evaluations", tf.evaluations);
    checkSameLength(s, "residuals", tf.residuals.size(), "simulated", tf.simulated.size());
    return tf;
}

GreyBoxFlight readGreyBoxFlight(const Section& s)
{
    GreyBoxFlight f;
    s.onlyKeys({"name", "kp", "offset", "time", "measured", "simulated", "residuals", "fitPercent",
                "maxAbsCommand", "saturatedSamples", "staleSamples", "residualAnalysis"});
    s.text("name", f.name);
    readReal(s, "kp", f.kp);
    readReal(s, "offset", f.offset);
    readReals(s, "time", f.time);
    readReals(s, "measured", f.measured);
    readReals(s, "simulated", f.simulated);
    readReals(s, "residuals", f.residuals);
    readReal(s, "fitPercent", f.fitPercent);
    readReal(s, "maxAbsCommand", f.maxAbsCommand);
    readCount(s, "saturatedSamples", f.saturatedSamples);
    f.residualAnalysis = readResidualsField(s);
    checkSameLength(s, "measured", f.measured.size(), "time", f.time.size());
    checkSameLength(s, "simulated", f.simulated.size(), "time", f.time.size());
    checkSameLength(s, "residuals", f.residuals.size(), "time", f.time.size());
    std::vector<int> stale; // absent in workspaces before the stale navdata were seen
    readIntegers(s, "staleSamples", stale, kMaxStoredSamples, 0);
    f.stale.assign(stale.empty() ? 0 : f.time.size(), false);
    for (std::size_t i = 0; i < stale.size(); ++i) {
        if (std::size_t(stale[i]) >= f.time.size())
            s.refuse(itemKey("staleSamples", i),
                     "a sample index below " + std::to_string(f.time.size()), stale[i]);
        f.stale[std::size_t(stale[i])] = true;
    }
    return f;
}

ident::NavdataRepeats readNavdata(const Section& s)
{
    ident::NavdataRepeats n;
    s.onlyKeys({"detectable", "samples", "repeats", "freezes", "frozen", "longestRun",
                "longestStart", "longestDuration"});
    s.boolean("detectable", n.detectable);
    readCount(s, "samples", n.samples);
    readCount(s, "repeats", n.repeats);
    readCount(s, "freezes", n.freezes);
    readCount(s, "frozen", n.frozen); // absent before the emulator's freeze statistics
    readCount(s, "longestRun", n.longestRun);
    readReal(s, "longestStart", n.longestStart);
    readReal(s, "longestDuration", n.longestDuration);
    return n;
}

std::vector<NamedParameter> readParameters(const Section& s, const std::string& key)
{
    std::vector<NamedParameter> params;
    s.objectArray(key, kMaxStoredListLength, [&params](const Section& item) {
        NamedParameter p;
        item.onlyKeys({"name", "unit", "value", "std"});
        item.text("name", p.name);
        item.text("unit", p.unit);
        readReal(item, "value", p.value);
        readReal(item, "std", p.std);
        params.push_back(p);
    });
    return params;
}

/// {"structure", "parameters": {name: value}, "delay"}, or the format before the table of
/// structures: {"structure": "scheme1" | "inner-loop", "kdOverMass", "gain", "lag",
/// "zeroInverse", "velocityLimit", "secondLag", "delay"} with 0 for an absent part, whose
/// options are the result's `structure`.
GreyBoxModel readGreyBoxModel(const Section& s, const ident::StructureSpec& resultStructure)
{
    GreyBoxModel m;
    std::string structure = m.structure;
    s.text("structure", structure);
    readReal(s, "delay", m.delay);
    if (s.find("parameters")) {
        s.onlyKeys({"structure", "parameters", "delay"});
        const ident::GreyBoxStructure* row = ident::findGreyBoxStructure(structure);
        if (!row)
            s.refuse("structure", "a grey-box structure (" + ident::structureGrammar() + ")",
                     structure);
        m.structure = row->name;
        const Section values = s.child("parameters");
        std::vector<std::string> names;
        for (const ident::PlantParameter& p : row->parameters)
            names.push_back(p.name);
        values.onlyKeys(std::set<std::string>(names.begin(), names.end()));
        for (const std::string& name : names) {
            values.required(name);
            m.values.push_back(0.0);
            readReal(values, name, m.values.back());
        }
        return m;
    }
    s.onlyKeys({"structure", "kdOverMass", "gain", "lag", "zeroInverse", "velocityLimit",
                "secondLag", "delay"});
    s.choice("structure", structure, {"scheme1", "inner-loop"});
    // The old fields by the table's parameter names.
    const std::map<std::string, std::string> legacy = {{"kd_over_m", "kdOverMass"},
                                                       {"K", "gain"},
                                                       {"tau", "lag"},
                                                       {"zero_inverse", "zeroInverse"},
                                                       {"velocity_limit", "velocityLimit"},
                                                       {"tau2", "secondLag"}};
    m.structure = resultStructure.kind == ident::StructureKind::GreyBox &&
                          resultStructure.greyBox.rfind(structure, 0) == 0
                      ? resultStructure.greyBox
                      : structure;
    const ident::GreyBoxStructure& row = ident::greyBoxStructure(m.structure);
    m.values = ident::startModel(m.structure).values;
    for (std::size_t i = 0; i < row.parameters.size(); ++i) {
        const auto key = legacy.find(row.parameters[i].name);
        if (key != legacy.end())
            readReal(s, key->second, m.values[i]);
    }
    return m;
}

GreyBoxResult readGreyBox(const Section& s, const std::vector<FlightIdentification>& perFlight,
                          const ident::StructureSpec& structure)
{
    GreyBoxResult g;
    s.onlyKeys(
        {"model", "params", "covariance", "flights", "iterations", "simulations", "warnings"});
    if (s.find("model"))
        g.model = readGreyBoxModel(s.child("model"), structure);
    g.params = readParameters(s, "params");
    readMatrix(s, "covariance", g.covariance);
    const json* flights = s.find("flights");
    if (flights && flights->is_string() &&
        flights->get_ref<const std::string&>() == kSameAsResultFlights) {
        for (std::size_t i = 0; i < perFlight.size(); ++i) {
            if (!perFlight[i].greyBox)
                throw InputError(s.label("flights") + " is \"" + kSameAsResultFlights +
                                 "\" but result flight " + std::to_string(i) +
                                 " has no grey-box part");
            g.flights.push_back(*perFlight[i].greyBox);
        }
    } else {
        s.objectArray("flights", kMaxWorkspaceFlights,
                      [&g](const Section& item) { g.flights.push_back(readGreyBoxFlight(item)); });
    }
    readCount(s, "iterations", g.iterations);
    readCount(s, "simulations", g.simulations);
    s.textArray("warnings", g.warnings, kMaxStoredListLength);
    return g;
}

std::vector<FitWarning> readWarnings(const Section& s, const std::string& key)
{
    std::vector<FitWarning> warnings;
    s.objectArray(key, kMaxStoredListLength, [&warnings](const Section& item) {
        FitWarning w;
        item.onlyKeys({"code", "message", "severity"});
        item.text("code", w.code);
        item.text("message", w.message);
        item.choice("severity", w.severity, {ident::kWarningSeverity, ident::kNoteSeverity});
        warnings.push_back(w);
    });
    return warnings;
}

FitQuality readQuality(const Section& s)
{
    FitQuality q;
    s.onlyKeys({"samples", "freeParameters", "mse", "fpe", "aic", "aicc", "bic", "parameterNames",
                "correlation"});
    readCount(s, "samples", q.samples);
    readCount(s, "freeParameters", q.freeParameters);
    readReal(s, "mse", q.mse);
    readReal(s, "fpe", q.fpe);
    readReal(s, "aic", q.aic);
    readReal(s, "aicc", q.aicc);
    readReal(s, "bic", q.bic);
    s.textArray("parameterNames", q.parameterNames, kMaxStoredListLength);
    readMatrix(s, "correlation", q.correlation);
    return q;
}

ident::ClosedLoopPoles readClosedLoop(const Section& s)
{
    ident::ClosedLoopPoles c;
    s.onlyKeys({"kp", "poles", "zeros", "rootLocusPoles", "dampingRatio", "rootLocusDampingRatio"});
    readReal(s, "kp", c.kp);
    readComplexes(s, "poles", c.poles);
    readComplexes(s, "zeros", c.zeros);
    readComplexes(s, "rootLocusPoles", c.rootLocusPoles);
    readReal(s, "dampingRatio", c.dampingRatio);
    readReal(s, "rootLocusDampingRatio", c.rootLocusDampingRatio);
    return c;
}

FlightIdentification readFlightResult(const Section& s)
{
    FlightIdentification f;
    s.onlyKeys({"name", "kp", "fitPercent", "transferFunction", "greyBox", "closedLoop",
                "validationFitPercent", "residualAnalysis", "navdata", "quality", "warnings"});
    s.text("name", f.name);
    readReal(s, "kp", f.kp);
    readReal(s, "fitPercent", f.fitPercent);
    if (s.find("transferFunction"))
        f.transferFunction = readTransferFunctionFit(s.child("transferFunction"));
    if (s.find("greyBox"))
        f.greyBox = readGreyBoxFlight(s.child("greyBox"));
    if (s.find("closedLoop"))
        f.closedLoop = readClosedLoop(s.child("closedLoop"));
    if (s.find("validationFitPercent")) {
        double validation = 0.0;
        readReal(s, "validationFitPercent", validation);
        f.validationFitPercent = validation;
    }
    f.residualAnalysis = readResidualsField(s);
    if (s.find("navdata"))
        f.navdata = readNavdata(s.child("navdata"));
    if (s.find("quality"))
        f.quality = readQuality(s.child("quality"));
    f.warnings = readWarnings(s, "warnings");
    return f;
}

ident::StructureSpec readStructure(const Section& s, const std::string& key)
{
    std::string text;
    s.text(key, text);
    try {
        return ident::parseStructure(text);
    } catch (const InputError& e) {
        throw InputError(s.label(key) + " is not a model structure (" + e.what() + ")");
    }
}

ident::IdentificationResult readResult(const Section& s)
{
    ident::IdentificationResult r;
    s.onlyKeys(
        {"structure", "flights", "greyBox", "innerLoop", "crossValidation", "summary", "warnings"});
    s.required("structure");
    r.structure = readStructure(s, "structure");
    s.objectArray("flights", kMaxWorkspaceFlights,
                  [&r](const Section& item) { r.flights.push_back(readFlightResult(item)); });
    if (s.find("greyBox"))
        r.greyBox = readGreyBox(s.child("greyBox"), r.flights, r.structure);
    if (s.find("innerLoop"))
        r.innerLoop = readTransferFunction(s.child("innerLoop"));
    s.objectArray("crossValidation", kMaxWorkspaceFlights, [&r](const Section& item) {
        CrossValidationFold c;
        item.onlyKeys({"heldOut", "kp", "validationFitPercent", "estimationFitPercent", "params"});
        item.text("heldOut", c.heldOut);
        readReal(item, "kp", c.kp);
        readReal(item, "validationFitPercent", c.validationFitPercent);
        readReal(item, "estimationFitPercent", c.estimationFitPercent);
        c.params = readParameters(item, "params");
        r.crossValidation.push_back(std::move(c));
    });
    s.text("summary", r.summary);
    r.warnings = readWarnings(s, "warnings");
    return r;
}

IdentificationInputsWorkspace readInputs(const Section& s)
{
    IdentificationInputsWorkspace in;
    s.onlyKeys({"structure", "crossValidation", "mass", "maxDelay", "flights"});
    s.required("structure");
    in.structure = ident::structureName(readStructure(s, "structure"));
    s.boolean("crossValidation", in.crossValidation);
    s.number("mass", in.mass, 0.0, kMaxStoredMass);
    s.number("maxDelay", in.maxDelay, 0.0, kMaxStoredDelay);
    s.objectArray("flights", kMaxWorkspaceFlights, [&in](const Section& item) {
        IdentifiedFlightWorkspace f;
        item.onlyKeys({"path", "windowStart", "windowEnd", "firstSample", "sampleTime"});
        f.path = item.checkedText("path", item.required("path"));
        item.number("windowStart", f.windowStart, 0.0, kMaxStoredTime);
        item.number("windowEnd", f.windowEnd, 0.0, kMaxStoredTime);
        item.number("firstSample", f.firstSample, 0.0, kMaxStoredTime);
        item.required("sampleTime");
        item.number("sampleTime", f.sampleTime, 0.0, kMaxStoredTime, true);
        in.flights.push_back(f);
    });
    return in;
}

} // namespace

json identificationResultsToJson(const IdentificationResultsWorkspace& results)
{
    const IdentificationInputsWorkspace& in = results.inputs;
    json flights = json::array();
    for (const IdentifiedFlightWorkspace& f : in.flights)
        flights.push_back({{"path", f.path},
                           {"windowStart", f.windowStart},
                           {"windowEnd", f.windowEnd},
                           {"firstSample", f.firstSample},
                           {"sampleTime", f.sampleTime}});
    return {{"inputs",
             {{"structure", in.structure},
              {"crossValidation", in.crossValidation},
              {"mass", in.mass},
              {"maxDelay", in.maxDelay},
              {"flights", flights}}},
            {"result", resultJson(results.result)}};
}

IdentificationResultsWorkspace identificationResultsFromJson(const json& document,
                                                             const std::string& sourceName,
                                                             const std::string& path)
{
    if (!document.is_object())
        Section(json::object(), sourceName, "").refuse(path, "an object", document);
    const Section s(document, sourceName, path);
    s.onlyKeys({"inputs", "result"});
    IdentificationResultsWorkspace results;
    results.inputs = readInputs(s.child("inputs"));
    results.result = readResult(s.child("result"));
    const std::size_t computed = results.inputs.flights.size();
    const std::size_t identified = results.result.flights.size();
    if (computed != identified)
        throw InputError(s.label("inputs.flights") + " must list one flight per result flight (" +
                         std::to_string(identified) + ", got " + std::to_string(computed) + ")");
    return results;
}

std::vector<double> identifiedSampleTimes(const IdentifiedFlightWorkspace& flight,
                                          std::size_t count)
{
    std::vector<double> times(count);
    for (std::size_t k = 0; k < count; ++k)
        times[k] = flight.firstSample + double(k) * flight.sampleTime;
    return times;
}

} // namespace ardrone::io
