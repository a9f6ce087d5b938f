// ardrone-lab step: closed-loop step response of a height loop (handout 2.11, 3.1-3.3): the
// closed loop (num, den, poles, zeros) and the step characteristics.
#include "app/cli/cli_values.h"
#include "app/cli/commands.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/height/height_loops.h"
#include "core/height/loop_step.h"
#include "core/lti/step_info.h"
#include "core/lti/time_response.h"
#include "core/lti/transfer_function.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

namespace ardrone::cli {

namespace {

constexpr double kDefaultDt = height::kDefaultStepDt; ///< [s], the kit's plant step simDT
constexpr double kMaxSamples = 5e6;                   ///< duration/dt bound
constexpr double kMaxDuration = 1e4;                  ///< [s]

nlohmann::json complexList(const std::vector<lti::Complex>& values)
{
    nlohmann::json list = nlohmann::json::array();
    for (const lti::Complex& z : values)
        list.push_back({{"re", z.real()}, {"im", z.imag()}});
    return list;
}

nlohmann::json dampingJson(const std::vector<lti::Complex>& poles)
{
    nlohmann::json list = nlohmann::json::array();
    for (const lti::DampingInfo& d : lti::damping(poles))
        list.push_back(
            {{"re", d.pole.real()}, {"im", d.pole.imag()}, {"wn", d.wn}, {"zeta", d.zeta}});
    return list;
}

nlohmann::json infoJson(const lti::StepInfo& info, const lti::StepInfo& matlab)
{
    return {{"rise_time", info.riseTime},
            {"settling_time", info.settlingTime},
            {"settling_time_peak_error", matlab.settlingTime},
            {"overshoot_percent", info.overshootPercent},
            {"undershoot_percent", info.undershootPercent},
            {"peak", info.peak},
            {"peak_time", info.peakTime},
            {"steady_state", info.steadyState}};
}

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    if (!args.has("loop"))
        throw InputError("--loop is required (scheme1, scheme2 or kit)");
    if (!args.has("kp"))
        throw InputError("--kp is required");
    height::HeightLoopConfig config;
    config.loop = height::parseLoopKind(args.text("loop"));
    config.kp = args.number("kp", 1.0);
    config.mass = args.number("m", height::defaultMass());
    config.kd = args.number("kd", height::defaultInnerGain(config.mass));
    config.delay =
        args.number("delay", config.loop == height::LoopKind::Kit ? height::kKitDelay : 0.0);
    config.padeOrder = args.integer("pade", height::kDefaultPadeOrder);
    const bool kit = config.loop == height::LoopKind::Kit;
    args.requireContext("kd", !kit, "to scheme1 and scheme2 (the kit's inner loop is ssH)");
    args.requireContext("m", !kit, "to scheme1 and scheme2 (the kit's inner loop is ssH)");
    args.refuseTogether("pade", "exact-delay", "the exact delay is simulated, not approximated");
    args.requireContext("pade", config.delay > 0.0, "with a loop delay (--delay > 0, or the kit)");
    args.requireContext("samples", args.has("json"), "with --json (the text summary has none)");
    const double duration = args.number("duration", 0.0);
    const double dt = args.number("dt", kDefaultDt);
    if (duration > 0.0 && duration / dt > kMaxSamples)
        throw InputError("--duration / --dt must be <= " + formatNumber(kMaxSamples) +
                         " samples (got " + formatNumber(duration / dt) + ")");

    const bool exact = args.has("exact-delay");
    if (exact && !(config.delay > 0.0))
        throw InputError("--exact-delay needs a loop delay > 0 s (--delay)");

    // The panels' computation (core/height/loop_step.h): one number, one source.
    height::LoopStepOptions stepOptions;
    stepOptions.exactDelay = exact;
    stepOptions.duration = duration;
    stepOptions.dt = dt;
    const height::LoopStep step = height::loopStep(config, stepOptions);
    config = step.config; // the printed closed loop: the Pade(10) stand-in with the exact delay
    const lti::TransferFunction& open = step.open;
    const lti::TransferFunction& closed = step.closed;
    const lti::StepInfo& info = step.info;
    const lti::StepInfo& matlab = step.infoPeakError;
    const std::optional<lti::TimeResponse>& exactResponse = step.exactResponse;

    nlohmann::json j;
    j["loop"] = height::loopName(config.loop);
    j["parameters"] = {{"kp", config.kp}};
    if (config.loop != height::LoopKind::Kit) {
        j["parameters"]["kd"] = config.kd;
        j["parameters"]["m"] = config.mass;
    }
    j["delay"] = config.delay;
    j["pade"] = config.delay <= 0.0 ? nlohmann::json(nullptr)
                : exact             ? nlohmann::json("exact")
                                    : nlohmann::json(config.padeOrder);
    if (exact)
        j["closed_loop_approximation"] =
            "closed_loop is the Pade(" + std::to_string(height::kExactDelayStandInOrder) +
            ") stand-in (the exact closed loop is not rational); info and response are "
            "simulated with the exact delay";
    j["open_loop"] = {{"num", open.num.coefficients()}, {"den", open.den.coefficients()}};
    j["closed_loop"] = {
        {"num", closed.num.coefficients()},     {"den", closed.den.coefficients()},
        {"poles", complexList(closed.poles())}, {"zeros", complexList(closed.zeros())},
        {"dc_gain", closed.dcGain()},           {"damping", dampingJson(closed.poles())}};
    if (exact) {
        // What the Root locus panel lists with the exact delay.
        j["dominant_roots"] = dampingJson(step.poles);
        j["dominant_roots_radius"] = step.exactRadius;
    }
    j["info"] = infoJson(info, matlab);
    j["settling_definition"] = "settling_time: 2 % of the final value (MATLAB >= R2021b); "
                               "settling_time_peak_error: 2 % of the peak error (MATLAB <= R2021a)";
    if (args.has("samples") && exactResponse) {
        j["response"] = {{"time", exactResponse->time}, {"output", exactResponse->output}};
    } else if (args.has("samples")) {
        const double window = duration > 0.0 ? duration : std::max(info.settlingTime * 1.5, 1.0);
        const lti::TimeResponse r =
            lti::step(closed, std::isfinite(window) ? window : height::kExactFallbackWindow, dt);
        j["response"] = {{"time", r.time}, {"output", r.output}};
    }

    if (args.has("json")) {
        writeJson(out, j);
        return 0;
    }
    if (exact)
        out << "closed loop with e^(-s tau) as Pade(" << height::kExactDelayStandInOrder
            << "); the step characteristics below are of the exact delay\n";
    out << "closed loop h/h_ref = (" << closed.num.toString() << ") / (" << closed.den.toString()
        << ")\n";
    for (const auto& p : j["closed_loop"]["damping"])
        out << "  pole " << formatNumber(p["re"]) << " + j " << formatNumber(p["im"]) << "  (wn "
            << formatNumber(p["wn"]) << " rad/s, zeta " << formatNumber(p["zeta"]) << ")\n";
    out << "rise time " << formatNumber(info.riseTime) << " s, settling time (2 %) "
        << formatNumber(info.settlingTime) << " s, overshoot "
        << formatNumber(info.overshootPercent) << " %, peak " << formatNumber(info.peak) << " at "
        << formatNumber(info.peakTime) << " s, steady state " << formatNumber(info.steadyState)
        << "\n";
    return 0;
}

} // namespace

const Command stepCommand = {
    "step",
    "closed-loop step response of a height loop (scheme1, scheme2, kit)",
    "--loop scheme1|scheme2|kit --kp K [options] [--json]",
    {
        valueOption("loop", "LOOP", "scheme1 (Fig. 2), scheme2 (Fig. 3) or kit (k_p ssH)"),
        numberOption("kp", "K", "proportional gain k_p (required)", domains::gain()),
        numberOption("kd", "D", "k_d [N s/m] of the schemes (default m * 5.81998, ssH's lag)",
                     domains::gain("N s/m")),
        numberOption("m", "M", "mass [kg] (default: the model's parameter file, 0.42)",
                     domains::mass()),
        numberOption("delay", "S", "loop delay [s] (default 0.26 for kit, 0 for the schemes)",
                     domains::delay()),
        numberOption("pade", "N", "the delay as Pade(N) (default 3)", domains::padeOrder()),
        flagOption("exact-delay", "simulate the step with the exact delay (closed loop: Pade(10))"),
        numberOption("duration", "S",
                     "simulated time [s] (default 0: from the slowest pole); duration/dt <= 5e6",
                     numberIn(0.0, kMaxDuration, "s")),
        numberOption("dt", "S", "time step [s] (default 0.005)", numberIn(1e-5, 1.0, "s")),
        flagOption("samples", "include the sampled response (time, output)"),
        flagOption("json", "print JSON"),
    },
    &run};

} // namespace ardrone::cli
