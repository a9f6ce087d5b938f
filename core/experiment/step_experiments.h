#pragma once
/// \file Step experiments of handout 3.1: Table 1 presets, user step lists and gains, and the
/// saturation check behind "steps of decreasing magnitude as the gain increases".
#include "core/sim/hover_simulation.h"

#include <optional>
#include <string>
#include <vector>

namespace ardrone::experiment {

constexpr double kFirstStepTime = 5.0;    ///< s, Table 1
constexpr double kSecondStepTime = 15.0;  ///< s, Table 1 (cumulative step)
constexpr double kDefaultDuration = 30.0; ///< s
constexpr double kMaxStepTime = 1e5;      ///< [s], a step time in a TIME:AMPLITUDE list
constexpr double kMaxStepAmplitude = 100; ///< [m], |amplitude| in a TIME:AMPLITUDE list

/// One row of Table 1 (handout 3.1).
struct Table1Row {
    double kp = 0.0;         ///< proportional gain [(m/s)/m]
    double firstStep = 0.0;  ///< m, at kFirstStepTime
    double secondStep = 0.0; ///< m, cumulative, at kSecondStepTime
    std::string flightFile;  ///< the matching real flight (flight-data/README.md)
};

/// k_p 0.5, 1.0, 2.4, 3.2 with 1 m at 5 s and +1.0, +0.5, +0.25, +0.2 m at 15 s.
const std::vector<Table1Row>& table1();
/// The row with this gain (within 1e-9), if any.
std::optional<Table1Row> table1Row(double kp);

/// {{5, first}, {15, second}}.
std::vector<sim::HoverStep> table1Steps(const Table1Row& row);

/// The kit's simulation for a Table 1 row (kit plant, duration 30 s unless given).
sim::HoverExperiment table1Experiment(const Table1Row& row, double duration = kDefaultDuration);

/// "5:1.0,15:0.25" -> {{5, 1.0}, {15, 0.25}} (time [s] : cumulative amplitude [m]). Throws
/// InputError naming the bad token ("'15:x' in --steps: amplitude 'x' is not a number").
/// Times must be >= 0 and strictly increasing.
std::vector<sim::HoverStep> parseSteps(const std::string& text,
                                       const std::string& what = "--steps");
/// The inverse of parseSteps ("5:1,15:0.25").
std::string formatSteps(const std::vector<sim::HoverStep>& steps);

/// Gain and steps read from a flight file's name "height_step_<kp>_<step2>.mat" with '_' as the
/// decimal point: height_step_2_4_0_25.mat -> k_p 2.4, steps 5:1, 15:0.25. A suffix after a '-'
/// is allowed (height_step_0_5_1_0-live-20261223-213627.mat, a live recording).
struct InferredExperiment {
    double kp = 0.0;
    std::vector<sim::HoverStep> steps;
};
std::optional<InferredExperiment> inferFromFileName(const std::string& path);
/// The handout's name, without extension, of a flight with the Table 1 steps (1 m at 5 s, a
/// second step at 15 s): (2.4, 5:1,15:0.25) -> "height_step_2_4_0_25" (inferFromFileName reads
/// it back); empty for other steps, which the name cannot say.
std::optional<std::string> handoutFileStem(double kp, const std::vector<sim::HoverStep>& steps);

/// Would a step saturate the command? At a step from rest the error jumps by the step, so the
/// controller asks for k_p |step| (more if the previous step has not settled).
struct StepDemand {
    sim::HoverStep step;
    double demand = 0.0; ///< k_p |amplitude| [normalized command]
    double excess = 0.0; ///< demand - limit (> 0: saturates)
};
struct SaturationCheck {
    double limit = sim::kKitCommandSaturation;
    std::vector<StepDemand> steps;
    bool saturates = false;            ///< some step's demand exceeds the limit
    std::vector<std::string> warnings; ///< one per saturating step, with by how much
};
SaturationCheck checkSaturation(double kp, const std::vector<sim::HoverStep>& steps,
                                double limit = sim::kKitCommandSaturation);

/// Largest step [m] that keeps k_p |step| <= limit.
double largestUnsaturatedStep(double kp, double limit = sim::kKitCommandSaturation);

} // namespace ardrone::experiment
