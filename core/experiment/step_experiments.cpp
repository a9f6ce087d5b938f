#include "core/experiment/step_experiments.h"

#include "core/common/error.h"
#include "core/common/format.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace ardrone::experiment {

namespace {

constexpr double kGainMatchTolerance = 1e-9;

/// Whole-string decimal number, or nullopt.
std::optional<double> toNumber(const std::string& text)
{
    if (text.empty())
        return std::nullopt;
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::string trim(const std::string& text)
{
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos)
        return {};
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

} // namespace

const std::vector<Table1Row>& table1()
{
    static const std::vector<Table1Row> rows = {
        {0.5, 1.0, 1.0, "height_step_0_5_1_0.mat"},
        {1.0, 1.0, 0.5, "height_step_1_0_0_5.mat"},
        {2.4, 1.0, 0.25, "height_step_2_4_0_25.mat"},
        {3.2, 1.0, 0.2, "height_step_3_2_0_2.mat"},
    };
    return rows;
}

std::optional<Table1Row> table1Row(double kp)
{
    for (const Table1Row& row : table1())
        if (std::abs(row.kp - kp) <= kGainMatchTolerance)
            return row;
    return std::nullopt;
}

std::vector<sim::HoverStep> table1Steps(const Table1Row& row)
{
    return {{kFirstStepTime, row.firstStep}, {kSecondStepTime, row.secondStep}};
}

sim::HoverExperiment table1Experiment(const Table1Row& row, double duration)
{
    sim::HoverExperiment experiment;
    experiment.kp = row.kp;
    experiment.steps = table1Steps(row);
    experiment.duration = duration;
    return experiment;
}

std::vector<sim::HoverStep> parseSteps(const std::string& text, const std::string& what)
{
    std::vector<sim::HoverStep> steps;
    if (trim(text).empty())
        throw InputError(what +
                         ": empty step list (expected TIME:AMPLITUDE,... e.g. 5:1.0,15:0.25)");
    std::stringstream stream(text);
    std::string token;
    while (std::getline(stream, token, ',')) {
        const std::string item = trim(token);
        const auto colon = item.find(':');
        if (item.empty())
            throw InputError(what + ": empty entry in '" + text + "'");
        if (colon == std::string::npos)
            throw InputError("'" + item + "' in " + what +
                             ": expected TIME:AMPLITUDE (seconds:metres)");
        const std::string timeText = trim(item.substr(0, colon));
        const std::string amplitudeText = trim(item.substr(colon + 1));
        const auto time = toNumber(timeText);
        if (!time)
            throw InputError("'" + item + "' in " + what + ": time '" + timeText +
                             "' is not a number");
        const auto amplitude = toNumber(amplitudeText);
        if (!amplitude)
            throw InputError("'" + item + "' in " + what + ": amplitude '" + amplitudeText +
                             "' is not a number");
        if (!(*time >= 0.0 && *time <= kMaxStepTime))
            throw InputError("'" + item + "' in " + what + ": time must be 0.." +
                             formatNumber(kMaxStepTime) + " s");
        if (!(std::abs(*amplitude) <= kMaxStepAmplitude))
            throw InputError("'" + item + "' in " + what + ": amplitude must be -" +
                             formatNumber(kMaxStepAmplitude) + ".." +
                             formatNumber(kMaxStepAmplitude) + " m");
        if (!steps.empty() && *time <= steps.back().time)
            throw InputError("'" + item + "' in " + what +
                             ": step times must increase (previous step at " +
                             formatNumber(steps.back().time) + " s)");
        steps.push_back({*time, *amplitude});
    }
    if (!text.empty() && text.back() == ',')
        throw InputError(what + ": empty entry at the end of '" + text + "'");
    return steps;
}

std::string formatSteps(const std::vector<sim::HoverStep>& steps)
{
    std::string text;
    for (const sim::HoverStep& step : steps) {
        if (!text.empty())
            text += ",";
        text += formatNumber(step.time) + ":" + formatNumber(step.amplitude);
    }
    return text;
}

std::optional<InferredExperiment> inferFromFileName(const std::string& path)
{
    const std::string stem = std::filesystem::path(path).stem().string();
    const std::string prefix = "height_step_";
    if (stem.rfind(prefix, 0) != 0)
        return std::nullopt;
    std::vector<std::string> parts;
    std::stringstream stream(stem.substr(prefix.size()));
    std::string part;
    while (std::getline(stream, part, '_'))
        parts.push_back(part);
    if (parts.size() != 4)
        return std::nullopt;
    // A suffix after the last number: "0-live-20261223-213627".
    parts[3] = parts[3].substr(0, parts[3].find('-'));
    const auto kp = toNumber(parts[0] + "." + parts[1]);
    const auto step2 = toNumber(parts[2] + "." + parts[3]);
    if (!kp || !step2 || *kp <= 0.0)
        return std::nullopt;
    InferredExperiment inferred;
    inferred.kp = *kp;
    inferred.steps = {{kFirstStepTime, 1.0}, {kSecondStepTime, *step2}};
    return inferred;
}

std::optional<std::string> handoutFileStem(double kp, const std::vector<sim::HoverStep>& steps)
{
    // The steps inferFromFileName gives a name: 1 m at kFirstStepTime, then one at
    // kSecondStepTime.
    if (steps.size() != 2 || steps[0].time != kFirstStepTime || steps[0].amplitude != 1.0 ||
        steps[1].time != kSecondStepTime)
        return std::nullopt;
    // '_' as the decimal point, a whole number with "_0" (1 -> "1_0", as height_step_1_0_0_5).
    const auto part = [](double value) {
        std::string text = formatNumber(value);
        if (text.find('.') == std::string::npos)
            text += ".0";
        std::replace(text.begin(), text.end(), '.', '_');
        return text;
    };
    return "height_step_" + part(kp) + "_" + part(steps[1].amplitude);
}

SaturationCheck checkSaturation(double kp, const std::vector<sim::HoverStep>& steps, double limit)
{
    SaturationCheck check;
    check.limit = limit;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        StepDemand demand;
        demand.step = steps[i];
        demand.demand = std::abs(kp * steps[i].amplitude);
        demand.excess = demand.demand - limit;
        if (limit > 0.0 && demand.excess > 0.0) {
            check.saturates = true;
            std::ostringstream text;
            text << "step " << i + 1 << " (" << formatNumber(steps[i].amplitude) << " m at "
                 << formatNumber(steps[i].time) << " s): k_p x step = " << formatNumber(kp) << " x "
                 << formatNumber(std::abs(steps[i].amplitude)) << " = "
                 << formatNumber(demand.demand, 4) << " > " << formatNumber(limit)
                 << ", the command saturates (" << formatNumber(demand.excess, 4)
                 << " over the limit, " << formatNumber(100.0 * demand.excess / limit, 3)
                 << " %); steps up to " << formatNumber(largestUnsaturatedStep(kp, limit), 4)
                 << " m stay linear";
            check.warnings.push_back(text.str());
        }
        check.steps.push_back(demand);
    }
    return check;
}

double largestUnsaturatedStep(double kp, double limit)
{
    if (kp == 0.0)
        return std::numeric_limits<double>::infinity();
    return limit / std::abs(kp);
}

} // namespace ardrone::experiment
