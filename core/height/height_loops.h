#pragma once
/// \file The three height loops by name, for the command line and the panels:
/// "scheme1" (Fig. 2), "scheme2" (Fig. 3) and "kit" (k_p ssH, devkit.md), each optionally with a
/// loop delay tau as Pade(order) or exact.
#include "core/height/height_control.h"
#include "core/height/kit_loop.h"
#include "core/lti/time_response.h"

#include <string>

namespace ardrone::height {

enum class LoopKind { Scheme1, Scheme2, Kit };

/// "scheme1", "scheme2", "kit"; InputError "unknown loop '...'" otherwise.
LoopKind parseLoopKind(const std::string& text);
std::string loopName(LoopKind loop);

struct HeightLoopConfig {
    LoopKind loop = LoopKind::Kit;
    double kp = 1.0;                   ///< [1/s] (scheme 1, kit) or [N/m] (scheme 2)
    double kd = 0.0;                   ///< [N s/m], schemes only
    double mass = 0.0;                 ///< m [kg], schemes only
    double delay = 0.0;                ///< tau [s] in the loop
    int padeOrder = kDefaultPadeOrder; ///< 1..10, or 0 = exact
};

/// The open loop L(s) at the configured gains, the delay kept exact in TransferFunction::delay.
lti::TransferFunction openLoop(const HeightLoopConfig& config);
/// h/h_ref = L P / (1 + L P) with P = Pade(order) of the delay (InputError for padeOrder 0 with
/// a delay: not rational).
lti::TransferFunction closedLoop(const HeightLoopConfig& config);

/// The unit step of h/h_ref on t = 0, dt, ..., <= duration: of closedLoop(config), or, for
/// padeOrder 0 with a delay, simulated with the exact delay (lti::closedLoopStepWithDelay, whose
/// step h <= dt divides the delay).
lti::TimeResponse closedLoopStep(const HeightLoopConfig& config, double duration, double dt);

/// Where the exact delay needs a rational stand-in (poles, zeros, a printed closed loop): the
/// highest Pade order, whose crossing gain on the kit loop is within 1e-10 of the exact one.
constexpr int kExactDelayStandInOrder = 10;

} // namespace ardrone::height
