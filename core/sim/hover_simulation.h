#pragma once
/// \file The height loop of the kit's hover simulation ("ARDroneHoverSim", handout 3.1) with an
/// exchangeable plant.
///
/// Structure (read from the kit's generated code, see docs in hover_simulation.cpp):
///
///   controller task, every Ts = 0.065 s (sample k, t_k = k Ts):
///       e_k   = h_ref(t_k) - h(t_k)            (h read at the controller's own instant)
///       c_k   = k_p e_k + k_d (e_k - e_{k-1}) / Ts     (k_d = 0: the kit's P controller)
///   rate transition 0.065 s -> 0.005 s (Simulink, multitasking, deterministic transfer): the
///       plant rate sees c_{k-1} during [t_k, t_{k+1}) (a unit delay of the slow rate);
///   saturation  u = min(max(c, -1), 1);
///   transport delay 0.26 s on u (Variable Transport Delay, discrete input: no interpolation):
///       plant input at t_n is u(t_n - 0.26);
///   plant, fixed step h = 0.005 s, t_n = n h: Simulink ode1 (the kit model's solver)
///       x_{n+1} = x_n + h (A x_n + B u_in,n),  y_n = C x_n.
///
/// A change of c at t_k therefore reaches the plant at t_k + Ts + 0.26 s = t_k + 0.325 s
/// (65 plant steps): the total loop delay. Steps of the reference land on the first controller
/// sample at or after their time (integer sample index, no floating-point drift).
#include "core/lti/state_space.h"

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace ardrone::sim {

/// The kit's fixed timing (ARDroneHoverSim, setupHoverSim.m).
constexpr double kKitControllerPeriod = 0.065;     ///< FMS.Ts [s]
constexpr double kKitPlantStep = 0.005;            ///< simDT, fixed solver step [s]
constexpr double kKitTransportDelay = 4.0 * 0.065; ///< timeDelay = 4 Ts [s]
constexpr double kKitCommandSaturation = 1.0;      ///< |command| limit [normalized]
/// Total delay from a controller output to the plant input [s]: rate transition + transport.
constexpr double kKitLoopDelay = kKitControllerPeriod + kKitTransportDelay;

/// One reference step: from `time` [s] on, the reference is `amplitude` [m] higher (cumulative).
struct HoverStep {
    double time = 0.0;      ///< s
    double amplitude = 0.0; ///< m
};

/// Continuous SISO plant x' = A x + B u, y = C x (strictly proper: no direct feedthrough).
/// u: the delayed, saturated command (normalized vertical-speed reference for the kit, force
/// for scheme 2), y: height [m].
struct LinearPlant {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::RowVectorXd c;
};

/// A plant advanced step by step with its input held over each step (the nonlinear model).
class SteppedPlant {
public:
    virtual ~SteppedPlant() = default;
    /// Back to rest at `height` [m] (hover equilibrium).
    virtual void reset(double height) = 0;
    /// Current height [m].
    virtual double height() const = 0;
    /// Advances by `step` [s] with `command` held.
    virtual void advance(double command, double step) = 0;
    /// A fresh copy (each simulation run owns its plant state).
    virtual std::unique_ptr<SteppedPlant> clone() const = 0;
};

enum class PlantKind {
    Kit,       ///< the kit's identified model ssH (devkit.md)
    Scheme1,   ///< handout Fig. 2 inner loop: h'' = g_v (k_d/m) w - (k_d/m) h'
    Scheme2,   ///< handout Fig. 3 plant 1/(m s^2) behind a PD controller
    Nonlinear, ///< 12-state model with an onboard vertical-speed loop
    Custom     ///< any LinearPlant or SteppedPlant
};

/// "kit", "scheme1", "scheme2", "nonlinear", "custom".
std::string plantKindName(PlantKind kind);

struct HoverPlant {
    PlantKind kind = PlantKind::Custom;
    std::string description;                     ///< one line for summaries
    LinearPlant linear;                          ///< used unless `stepped` is set
    std::shared_ptr<const SteppedPlant> stepped; ///< prototype, cloned per run
};

/// How a LinearPlant is advanced over one plant step h with its input held constant.
enum class PlantSolver {
    KitEuler, ///< Simulink ode1, the kit's solver: x += h (A x + B u)
    Rk4,      ///< classical Runge-Kutta with the input held over the step (Simulink ode4)
    Exact     ///< zero-order hold, exact: x = e^{Ah} x + (int_0^h e^{As} ds) B u
};

/// "euler", "rk4", "exact".
std::string plantSolverName(PlantSolver solver);

/// The kit's ssH: vertical speed command [-1, 1] -> height [m] (devkit.md numbers).
///   H(s) = (0.152649 s + 5.152912) / (s^2 + 5.819980 s + 1.375e-11)
HoverPlant kitPlant();

/// Scheme 1's inner loop (handout Fig. 2) as the plant of the outer P controller:
///   h'' = (k_d/m) (g_v w - h'),  states [h'; h].
/// `velocityGain` g_v [m/s per unit command] scales the command (1 in the handout, where w is
/// already a speed; 0.885 to match ssH, see matchedScheme1()). kd [N s/m], mass [kg].
HoverPlant scheme1Plant(double kd, double mass, double velocityGain = 1.0);

/// Scheme 2's plant (handout Fig. 3): h'' = u / m, states [h'; h]; the PD part (k_p + k_d s)
/// runs in the controller (HoverExperiment::kd). mass [kg].
HoverPlant scheme2Plant(double mass);

/// Any linear plant (checked: sizes, finite numbers).
HoverPlant linearPlant(LinearPlant plant, std::string description = "custom linear plant");

/// A continuous, strictly proper lti::StateSpace as a LinearPlant (its input delay is not part
/// of the plant: add it to HoverExperiment::delay). InputError if discrete or D != 0.
LinearPlant linearPlantFromStateSpace(const lti::StateSpace& ss);

/// Scheme 1 fitted to ssH: k_d/m = -A(0,0) of ssH (its lag pole, 5.81998 1/s) and the velocity
/// gain g_v = lim_{s->0} s H(s) = C(1) A(1,0) B(0) / (-A(0,0)) = 5.152912 / 5.81998 = 0.88538
/// (m/s per unit command). H_1(s) = g_v a / (s (s + a)) then has ssH's pole and DC velocity gain
/// and lacks only its far zero (-33.76 rad/s).
struct MatchedScheme1 {
    double kdOverMass = 0.0;   ///< a = k_d/m [1/s]
    double velocityGain = 0.0; ///< g_v [m/s per unit command]
};
MatchedScheme1 matchedScheme1();

/// The state of `plant` at rest with output `height` [m]: along the eigenvector of A's eigenvalue
/// of smallest magnitude (the integrator), scaled so that C x0 = height. InputError when the
/// plant has no integrator whose output is the height (and height != 0).
Eigen::VectorXd restState(const LinearPlant& plant, double height);

/// One simulation of the height loop; defaults are the kit's.
struct HoverExperiment {
    double kp = 1.0;              ///< proportional gain [(m/s) per m, or N/m for scheme 2]
    double kd = 0.0;              ///< derivative gain of the controller (scheme 2) [.. s]
    std::vector<HoverStep> steps; ///< cumulative reference steps
    double duration = 30.0;       ///< s, output covers t = 0 .. duration
    double controllerPeriod = kKitControllerPeriod; ///< Ts [s]
    double plantStep = kKitPlantStep;               ///< h [s], Ts / h must be an integer
    double delay = kKitTransportDelay;              ///< transport delay [s] (rounded up to h)
    /// |command| limit; <= 0 or infinite: no saturation.
    double saturation = kKitCommandSaturation;
    /// The kit's slow-to-fast rate transition delays by one controller period; false: none.
    bool rateTransitionDelay = true;
    double initialHeight = 0.0; ///< m; the reference starts here too
    HoverPlant plant = kitPlant();
    PlantSolver solver = PlantSolver::KitEuler;
};

/// Sampled at every plant step t_n = n h, n = 0 .. round(duration / h).
struct HoverResult {
    std::vector<double> time;            ///< s
    std::vector<double> heightReference; ///< m, as the controller sees it (held)
    std::vector<double> height;          ///< m, plant output y(t_n)
    /// Controller output after saturation, held from its sample t_k [normalized]: what enters the
    /// rate transition; the plant receives it kKitLoopDelay later.
    std::vector<double> command;
    double maxAbsControllerOutput = 0.0; ///< max |c_k| before saturation
    int saturatedSamples = 0;            ///< controller samples with |c_k| > saturation
    std::vector<std::string> warnings;
};

/// Effective transport delay in plant steps: ceil(delay / h) (Simulink's discrete-input delay
/// takes the last stored sample at or before t - delay).
int delaySteps(const HoverExperiment& experiment);
/// First controller sample index k with k Ts >= time (1e-9 Ts tolerance).
long stepSampleIndex(double time, double controllerPeriod);

/// Runs the same experiment repeatedly without allocating (after the first run): the plant's
/// one-step matrices are computed once. For fitting plant parameters, build a new simulator (or
/// call setLinearPlant) per candidate plant.
class HoverSimulator {
public:
    /// Validates (InputError naming the field) and prepares.
    explicit HoverSimulator(HoverExperiment experiment);
    ~HoverSimulator();
    HoverSimulator(HoverSimulator&&) noexcept;
    HoverSimulator& operator=(HoverSimulator&&) noexcept;

    /// Replaces the linear plant (same structure otherwise); InputError on bad sizes.
    void setLinearPlant(const LinearPlant& plant);
    const HoverExperiment& experiment() const { return m_experiment; }
    /// Number of output samples.
    long sampleCount() const;

    /// Simulates into `result` (its vectors are resized, reusing their storage).
    void run(HoverResult& result);

private:
    struct Impl;
    HoverExperiment m_experiment;
    std::unique_ptr<Impl> m_impl;
};

/// Validates, runs once.
HoverResult simulateHover(const HoverExperiment& experiment);

/// One-step matrices of x' = A x + B u under a held input over h for `solver`:
/// x_{n+1} = Phi x_n + Gamma u_n.
void stepMatrices(const LinearPlant& plant, double h, PlantSolver solver, Eigen::MatrixXd& phi,
                  Eigen::VectorXd& gamma);

} // namespace ardrone::sim
