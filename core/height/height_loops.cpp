#include "core/height/height_loops.h"

#include "core/common/error.h"
#include "core/lti/delayed_feedback.h"
#include "core/lti/pade.h"

namespace ardrone::height {

LoopKind parseLoopKind(const std::string& text)
{
    if (text == "scheme1")
        return LoopKind::Scheme1;
    if (text == "scheme2")
        return LoopKind::Scheme2;
    if (text == "kit")
        return LoopKind::Kit;
    throw InputError("unknown loop '" + text + "' (scheme1, scheme2 or kit)");
}

std::string loopName(LoopKind loop)
{
    switch (loop) {
    case LoopKind::Scheme1:
        return "scheme1";
    case LoopKind::Scheme2:
        return "scheme2";
    case LoopKind::Kit:
        return "kit";
    }
    return "kit";
}

lti::TransferFunction openLoop(const HeightLoopConfig& config)
{
    lti::TransferFunction l;
    switch (config.loop) {
    case LoopKind::Scheme1:
        l = scheme1OpenLoop(config.kp, config.kd, config.mass);
        break;
    case LoopKind::Scheme2:
        l = scheme2OpenLoop(config.kp, config.kd, config.mass);
        break;
    case LoopKind::Kit:
        l = kitOpenLoop(config.kp, 0.0, 0);
        break;
    }
    if (!(std::isfinite(config.delay) && config.delay >= 0.0))
        throw InputError("delay must be a finite number >= 0 s");
    l.delay = config.delay;
    return l;
}

lti::TransferFunction closedLoop(const HeightLoopConfig& config)
{
    lti::TransferFunction l = openLoop(config);
    if (l.delay > 0.0) {
        if (config.padeOrder == 0)
            throw InputError("a closed loop with the exact delay is not rational: choose a Pade "
                             "order 1..10");
        l = lti::withPadeDelay(l, config.padeOrder);
    }
    return lti::feedback(l);
}

lti::TimeResponse closedLoopStep(const HeightLoopConfig& config, double duration, double dt)
{
    if (config.padeOrder == 0 && config.delay > 0.0)
        return lti::closedLoopStepWithDelay(openLoop(config), duration, dt);
    return lti::step(closedLoop(config), duration, dt);
}

} // namespace ardrone::height
