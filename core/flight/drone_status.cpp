#include "core/flight/drone_status.h"

namespace ardrone::flight {

namespace {
std::string controlStateText(const NavdataSample& sample)
{
    if (sample.state.emergency())
        return "EMERGENCY (motors cut)";
    if (!sample.demo)
        return "bootstrap (no telemetry yet)";
    switch (sample.demo->controlState()) {
    case protocol::ControlState::Landed:
        return "landed";
    case protocol::ControlState::TakingOff:
        return "taking off";
    case protocol::ControlState::Flying:
        return "flying";
    case protocol::ControlState::Hovering:
        return "hovering";
    case protocol::ControlState::Landing:
        return "landing";
    default:
        return "state " + std::to_string(int(sample.demo->ctrlState));
    }
}
} // namespace

std::string droneStateText(const NavdataSample& sample)
{
    std::string text = controlStateText(sample);
    if (sample.state.comWatchdog())
        text += ", com watchdog: no commands arrive";
    if (sample.state.lowBattery())
        text += ", battery too low to fly";
    return text;
}

bool secondProgramCommanding(const std::optional<NavdataSample>& last)
{
    return last && last->senders && last->senders->commanding >= 2;
}

std::string linkStatusText(LinkState state, const std::optional<NavdataSample>& last)
{
    std::string text = linkStateName(state);
    if (state != LinkState::Closed && secondProgramCommanding(last))
        text += "; " + protocol::commandSendersText(*last->senders);
    return text;
}

bool linkNeedsAttention(LinkState state, const std::optional<NavdataSample>& last)
{
    if (state == LinkState::Lost || state == LinkState::Unheard)
        return true;
    if (state == LinkState::Closed || !last)
        return false;
    return secondProgramCommanding(last) || last->state.emergency();
}

} // namespace ardrone::flight
