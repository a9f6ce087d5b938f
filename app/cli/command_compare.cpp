#include "app/cli/cli_values.h"
#include "app/cli/commands.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/experiment/experiment_json.h"
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"

#include <nlohmann/json.hpp>
#include <ostream>

namespace ardrone::cli {

namespace {

NumericDomain settlingDomain()
{
    NumericDomain domain = positiveUpTo(1.0);
    domain.maxOpen = true;
    return domain;
}

std::string metricsLine(const char* label, const experiment::ResponseMetrics& m)
{
    std::string line = label;
    line.resize(12, ' ');
    return line + "overshoot " + formatNumber(m.overshootPercent, 3) + " %, rise " +
           formatNumber(m.riseTime, 3) + " s, settling " + formatNumber(m.settlingTime, 3) +
           " s, peak " + formatNumber(m.peak, 4) + " m, final " + formatNumber(m.finalValue, 4) +
           " m, steady-state error " + formatNumber(m.steadyStateError, 3) + " m\n";
}

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    if (!args.has("data"))
        throw InputError("--data FILE.mat is required");
    const std::string path = args.text("data");

    const auto inferred = experiment::inferFromFileName(path);
    sim::HoverExperiment experiment;
    if (args.has("kp"))
        experiment.kp = args.number("kp", 0.0);
    else if (inferred)
        experiment.kp = inferred->kp;
    else
        throw InputError("--kp is required (the file name '" + path +
                         "' is not height_step_<kp>_<step2>.mat)");
    if (args.has("steps"))
        experiment.steps = parseStepsOption(args.text("steps"), "--steps");
    else if (inferred)
        experiment.steps = inferred->steps;
    else if (const auto row = experiment::table1Row(experiment.kp))
        experiment.steps = experiment::table1Steps(*row);
    else
        throw InputError("--steps is required (e.g. --steps 5:1.0,15:0.25)");

    experiment::ComparisonOptions options;
    if (args.has("window"))
        options.window = io::parseWindowText(args.text("window"), "--window");
    options.settlingThreshold = args.number("settling", experiment::kDefaultSettlingThreshold);

    const io::FlightRecord flight = io::readFlightFile(path);
    io::checkStepsInFlight(flight, experiment.steps, "--data " + path);

    const experiment::FlightComparison comparison =
        experiment::compareWithFlight(flight, experiment, options);

    if (args.has("json")) {
        nlohmann::json json = experiment::comparisonToJson(comparison);
        json["kp"] = experiment.kp;
        json["steps"] = experiment::stepsToJson(experiment.steps, experiment.controllerPeriod);
        json["parameters_from_file_name"] = !args.has("kp") || !args.has("steps");
        writeJson(out, json);
        return 0;
    }
    const io::FlightWindow& w = comparison.flightWindow;
    out << "flight      " << path << " (" << flight.time.size() << " samples)\n"
        << "experiment  k_p " << formatNumber(experiment.kp) << ", steps "
        << experiment::formatSteps(experiment.steps) << " (kit simulation)\n"
        << "airborne    from " << formatNumber(w.airborneStart) << " s (take-off "
        << formatNumber(w.takeoffTime) << " s), landing from " << formatNumber(w.landingStart)
        << " s\n"
        << "window      " << formatNumber(comparison.windowStart) << " .. "
        << formatNumber(comparison.windowEnd) << " s (" << comparison.time.size() << " samples)\n"
        << "fit         " << formatNumber(comparison.fitPercent, 4) << " % (simulation), "
        << formatNumber(comparison.theoryFitPercent, 4) << " % (theory)\n"
        << "rmse        " << formatNumber(comparison.rmse, 4) << " m (simulation), "
        << formatNumber(comparison.theoryRmse, 4) << " m (theory)\n"
        << metricsLine("flight", comparison.flightMetrics)
        << metricsLine("simulation", comparison.simulationMetrics)
        << metricsLine("theory", comparison.theoryMetrics) << "theory      scheme 1, k_d/m "
        << formatNumber(comparison.theory.kdOverMass, 4) << " 1/s, g_v "
        << formatNumber(comparison.theory.velocityGain, 4) << ": w_n "
        << formatNumber(comparison.theory.naturalFrequency, 4) << " rad/s, zeta "
        << formatNumber(comparison.theory.dampingRatio, 4) << "\n";
    for (const std::string& note : w.notes)
        out << "note: " << note << "\n";
    for (const std::string& warning : comparison.warnings)
        out << "warning: " << warning << "\n";
    return 0;
}

} // namespace

const Command compareCommand = {
    "compare",
    "kit simulation against a real flight: fit %, RMSE, step metrics (handout 3.1, 3.2)",
    "--data FILE.mat [--kp K] [--steps T:A,...] [--window A:B] [--json]",
    {
        valueOption("data", "FILE.mat", "flight record (Simulink Structure With Time)"),
        numberOption("kp", "K",
                     "proportional gain (default: from a file name height_step_<kp>_<step2>)",
                     domains::gain()),
        valueOption("steps", "T:A,...",
                    "cumulative reference steps, time [s] : amplitude [m] (default: from the "
                    "file name, 5:1,15:<step2>)"),
        valueOption("window", "A:B",
                    "comparison window [s] (default: 0.2 s before the second step to 0.2 s "
                    "before the landing)"),
        numberOption("settling", "F", "settling band, fraction of the step (default 0.05)",
                     settlingDomain()),
        flagOption("json", "print fit_percent, rmse, airborne, landing, window and the metrics of "
                           "flight, simulation and theory as JSON"),
    },
    &run};

} // namespace ardrone::cli
