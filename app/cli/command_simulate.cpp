#include "app/cli/cli_values.h"
#include "app/cli/commands.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/experiment/experiment_json.h"
#include "core/experiment/step_experiments.h"
#include "core/io/csv_writer.h"
#include "core/io/output_file.h"
#include "core/model/parameters.h"
#include "core/sim/hover_simulation.h"
#include "core/sim/nonlinear_plant.h"

#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

namespace ardrone::cli {

namespace {

/// [s]: 2 hours of the kit's 0.005 s plant step are 1.44e6 samples.
constexpr double kMaxDuration = 7200.0;

sim::PlantSolver parseSolver(const std::string& text)
{
    if (text == "euler" || text == "ode1")
        return sim::PlantSolver::KitEuler;
    if (text == "rk4" || text == "ode4")
        return sim::PlantSolver::Rk4;
    if (text == "exact" || text == "zoh")
        return sim::PlantSolver::Exact;
    throw InputError("--solver: '" + text + "' is not one of euler, rk4, exact");
}

/// The plant the options ask for; `kd`/`m` defaults: m from the model parameters, k_d = a m with
/// a = 5.82 1/s (ssH's lag pole).
sim::HoverPlant buildPlant(const CliArgs& args, double& controllerKd)
{
    const std::string kind = args.text("plant", "kit");
    controllerKd = 0.0;
    const sim::MatchedScheme1 matched = sim::matchedScheme1();
    const double defaultMass = model::defaultParameters().mass;
    const double mass = args.number("m", defaultMass);
    const double kd = args.number("kd", matched.kdOverMass * mass);
    if (kind == "kit") {
        if (args.has("kd") || args.has("m") || args.has("velocity-gain"))
            throw InputError("--kd, --m and --velocity-gain do not apply to --plant kit");
        return sim::kitPlant();
    }
    if (kind == "scheme1")
        return sim::scheme1Plant(kd, mass, args.number("velocity-gain", 1.0));
    if (kind == "scheme2") {
        if (args.has("velocity-gain"))
            throw InputError("--velocity-gain does not apply to --plant scheme2");
        controllerKd = kd;
        return sim::scheme2Plant(mass);
    }
    if (kind == "nonlinear") {
        sim::NonlinearHoverOptions options;
        options.parameters.mass = mass;
        options.kdOverMass = kd / mass;
        options.velocityGain = args.number("velocity-gain", matched.velocityGain);
        if (!(options.kdOverMass > 0.0))
            throw InputError("--kd and --m must be > 0");
        return sim::nonlinearPlant(options);
    }
    throw InputError("--plant: '" + kind + "' is not one of kit, scheme1, scheme2, nonlinear");
}

void writeCsv(std::ostream& out, const sim::HoverResult& result)
{
    io::CsvWriter csv;
    csv.row({"time", "h_ref", "h", "w_cmd"});
    csv.writeTo(out);
    for (std::size_t i = 0; i < result.time.size(); ++i) {
        csv.number(result.time[i])
            .number(result.heightReference[i])
            .number(result.height[i])
            .number(result.command[i])
            .endRow();
        csv.writeTo(out);
    }
}

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    args.requireContext("json", args.text("csv") != "-",
                        "without --csv - (stdout carries the CSV)");
    sim::HoverExperiment experiment;
    if (args.has("table1")) {
        const int row = args.integer("table1", 1); // 1..4 by the option's domain
        const auto& rows = experiment::table1();
        experiment = experiment::table1Experiment(rows[std::size_t(row - 1)]);
    } else if (!args.has("kp")) {
        throw InputError("--kp is required (or --table1 ROW)");
    }
    experiment.kp = args.number("kp", experiment.kp);
    if (args.has("steps")) {
        experiment.steps = parseStepsOption(args.text("steps"), "--steps");
    } else if (!args.has("table1")) {
        const auto row = experiment::table1Row(experiment.kp);
        if (!row)
            throw InputError("--steps is required for a k_p outside Table 1 (e.g. --steps "
                             "5:1.0,15:0.25)");
        experiment.steps = experiment::table1Steps(*row);
    }
    experiment.duration = args.number("duration", experiment::kDefaultDuration);
    experiment.delay = args.number("delay", experiment.delay);
    experiment.saturation = args.number("saturation", experiment.saturation);
    experiment.initialHeight = args.number("initial-height", 0.0);
    experiment.solver = parseSolver(args.text("solver", "euler"));
    if (args.has("no-rate-transition-delay"))
        experiment.rateTransitionDelay = false;
    double controllerKd = 0.0;
    experiment.plant = buildPlant(args, controllerKd);
    experiment.kd = controllerKd;

    const sim::HoverResult result = sim::simulateHover(experiment);

    if (args.has("csv")) {
        const std::string target = args.text("csv");
        if (target == "-") {
            writeCsv(out, result);
        } else {
            io::AtomicFile file(target);
            writeCsv(file.stream(), result);
            file.commit();
        }
        if (target == "-")
            return 0;
    }

    const experiment::SaturationCheck saturation =
        experiment::checkSaturation(experiment.kp, experiment.steps, experiment.saturation);
    std::vector<std::string> warnings = saturation.warnings;
    warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
    const std::vector<experiment::ResponseMetrics> metrics =
        experiment::simulationStepMetrics(result, experiment);
    const double loopDelay = double(sim::delaySteps(experiment)) * experiment.plantStep +
                             (experiment.rateTransitionDelay ? experiment.controllerPeriod : 0.0);

    if (args.has("json")) {
        nlohmann::json json;
        json["plant"] = sim::plantKindName(experiment.plant.kind);
        json["plant_description"] = experiment.plant.description;
        json["kp"] = experiment.kp;
        if (experiment.kd != 0.0)
            json["kd"] = experiment.kd;
        json["steps"] = experiment::stepsToJson(experiment.steps, experiment.controllerPeriod);
        json["duration"] = experiment.duration;
        json["controller_period"] = experiment.controllerPeriod;
        json["plant_step"] = experiment.plantStep;
        json["solver"] = sim::plantSolverName(experiment.solver);
        json["loop_delay"] = loopDelay;
        json["samples"] = result.time.size();
        json["final_height"] = result.height.back();
        json["max_abs_controller_output"] = result.maxAbsControllerOutput;
        json["saturated_samples"] = result.saturatedSamples;
        json["saturates"] = result.saturatedSamples > 0;
        nlohmann::json list = nlohmann::json::array();
        for (const auto& m : metrics)
            list.push_back(experiment::metricsToJson(m));
        json["metrics"] = list;
        // Against the theory (scheme 1 with the matched k_d/m and velocity gain), as the
        // Experiments panel shows a run without a flight.
        const experiment::TheoryComparison theory =
            experiment::compareWithTheory(result, experiment);
        nlohmann::json theoryMetrics = nlohmann::json::array();
        for (const auto& m : theory.theoryMetrics)
            theoryMetrics.push_back(experiment::metricsToJson(m));
        json["theory"] = {
            {"fit_percent", theory.fitPercent}, {"rmse", theory.rmse}, {"metrics", theoryMetrics}};
        json["warnings"] = warnings;
        writeJson(out, json);
        return 0;
    }

    out << "plant      " << experiment.plant.description << "\n"
        << "k_p        " << formatNumber(experiment.kp) << "\n";
    if (experiment.kd != 0.0)
        out << "k_d        " << formatNumber(experiment.kd) << "\n";
    out << "steps      " << experiment::formatSteps(experiment.steps) << " (s:m, cumulative)\n"
        << "timing     controller " << formatNumber(experiment.controllerPeriod) << " s, plant "
        << formatNumber(experiment.plantStep) << " s (" << sim::plantSolverName(experiment.solver)
        << "), loop delay " << formatNumber(loopDelay) << " s\n"
        << "samples    " << result.time.size() << " (t = 0 .. " << formatNumber(result.time.back())
        << " s)\n"
        << "final h    " << formatNumber(result.height.back(), 6) << " m\n"
        << "max |w|    " << formatNumber(result.maxAbsControllerOutput, 4)
        << " (controller output before saturation)\n";
    for (std::size_t i = 0; i < metrics.size(); ++i) {
        const auto& m = metrics[i];
        out << "step " << i + 1 << " at " << formatNumber(m.stepTime) << " s: overshoot "
            << formatNumber(m.overshootPercent, 3) << " %, rise " << formatNumber(m.riseTime, 3)
            << " s, settling " << formatNumber(m.settlingTime, 3) << " s, peak "
            << formatNumber(m.peak, 4) << " m, steady-state error "
            << formatNumber(m.steadyStateError, 3) << " m\n";
    }
    for (const std::string& warning : warnings)
        out << "warning: " << warning << "\n";
    return 0;
}

} // namespace

const Command simulateCommand = {
    "simulate",
    "kit hover simulation (height loop) for Table 1 or any gain, steps and plant",
    "--kp K [--steps T:A,...] [--plant kit|scheme1|scheme2|nonlinear] [--csv FILE|-] [--json]",
    {
        valueOption("plant", "KIND",
                    "kit (ssH, default), scheme1 (Fig. 2 inner loop), scheme2 (Fig. 3, PD "
                    "controller), nonlinear (12-state model + onboard speed loop)"),
        numberOption("kp", "K", "proportional gain k_p [(m/s)/m; N/m for scheme2]",
                     cli::domains::gain()),
        numberOption("kd", "D",
                     "inner-loop gain k_d [N s/m] (scheme1, nonlinear: k_d/m sets the loop "
                     "pole; scheme2: derivative gain); default 5.82 1/s x m",
                     cli::domains::gain("N s/m")),
        numberOption("m", "M", "mass m [kg] (default: model parameters, 0.42)",
                     cli::domains::mass()),
        numberOption("velocity-gain", "G",
                     "command scale g_v [m/s per unit] (scheme1 default 1, nonlinear 0.885)",
                     numberIn(1e-3, 1e3, "m/s")),
        valueOption("steps", "T:A,...",
                    "cumulative reference steps, time [s] : amplitude [m] (default: Table 1 "
                    "row of k_p), each within --duration"),
        numberOption("table1", "ROW", "Table 1 preset (k_p 0.5, 1.0, 2.4, 3.2)", wholeIn(1, 4)),
        numberOption("duration", "S", "simulated time [s] (default 30)",
                     positiveUpTo(kMaxDuration, "s")),
        numberOption("delay", "S", "transport delay [s] (default 0.26 = 4 Ts)",
                     cli::domains::delay()),
        numberOption("saturation", "L", "command limit |w| <= L (default 1; 0: none)",
                     numberIn(0.0, 1e3)),
        numberOption("initial-height", "H", "initial height and reference [m] (default 0)",
                     numberIn(-1e3, 1e3, "m")),
        valueOption("solver", "NAME", "plant integration: euler (kit's ode1, default), rk4, exact"),
        flagOption("no-rate-transition-delay",
                   "drop the kit's one-period rate-transition delay (loop delay 0.26 s)"),
        valueOption("csv", "FILE|-",
                    "write time [s], h_ref [m], h [m], w_cmd [normalized, controller output "
                    "after saturation] every 0.005 s from t = 0 ('-': stdout)"),
        flagOption("json", "print the summary (metrics, warnings) as JSON"),
    },
    &run};

} // namespace ardrone::cli
