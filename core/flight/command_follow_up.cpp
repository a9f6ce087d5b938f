#include "core/flight/command_follow_up.h"

#include "core/common/format.h"
#include "core/flight/drone_status.h"

namespace ardrone::flight {

using protocol::ControlState;

const char* droneCommandName(DroneCommand command)
{
    return command == DroneCommand::Land ? "Land" : "Take off";
}

bool follows(const NavdataSample& sample, DroneCommand command)
{
    const auto control =
        sample.demo ? std::optional<ControlState>(sample.demo->controlState()) : std::nullopt;
    if (command == DroneCommand::Land)
        return sample.state.emergency() || !sample.state.flying() ||
               control == ControlState::Landing || control == ControlState::Landed;
    return sample.state.flying() || control == ControlState::TakingOff ||
           control == ControlState::Flying || control == ControlState::Hovering;
}

void CommandFollowUp::commanded(DroneCommand command, const std::optional<NavdataSample>& last,
                                double now)
{
    if (m_waiting && m_command == command)
        return; // the same request again: the first one's time runs
    m_command = command;
    m_since = now;
    m_alerted = false;
    m_waiting = !(last && follows(*last, command));
}

bool CommandFollowUp::takeRetryDue(double now)
{
    if (!overdue() || now - m_lastRetry < timeout())
        return false;
    m_lastRetry = now;
    return true;
}

double CommandFollowUp::timeout() const
{
    return m_command == DroneCommand::Land ? m_config.landTimeout : m_config.takeOffTimeout;
}

std::optional<FollowUpNote> CommandFollowUp::check(const std::optional<NavdataSample>& last,
                                                   double now, bool linkUp)
{
    if (!m_waiting || !linkUp || !last)
        return std::nullopt;
    const std::string name = droneCommandName(m_command);
    if (last->receiveTime >= m_since && follows(*last, m_command)) {
        m_waiting = false;
        if (!m_alerted)
            return std::nullopt;
        return FollowUpNote{
            "the drone follows " + name + " now: it reports " + droneStateText(*last), false};
    }
    if (m_alerted || now - m_since < timeout())
        return std::nullopt;
    m_alerted = true;
    m_lastRetry = -1e300; // the first retry is due with the alert
    return FollowUpNote{"the drone did not follow " + name + ": " + formatNumber(timeout()) +
                            " s later it still reports " + droneStateText(*last) + "; " + name +
                            " is repeated every command period",
                        true};
}

} // namespace ardrone::flight
