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
    if (command == m_command && m_disagreeSince)
        return; // the same request again: the first one's time runs
    m_command = command;
    m_alerted = false;
    m_disagreeSince.reset();
    if (!(last && follows(*last, command)))
        m_disagreeSince = now;
}

void CommandFollowUp::reset()
{
    m_command = DroneCommand::Land;
    m_alerted = false;
    m_disagreeSince.reset();
}

double CommandFollowUp::timeout() const
{
    return m_command == DroneCommand::Land ? m_config.landTimeout : m_config.takeOffTimeout;
}

bool CommandFollowUp::takeRetryDue(double now)
{
    if (!overdue() || now - m_lastRetry < timeout())
        return false;
    m_lastRetry = now;
    return true;
}

std::optional<FollowUpNote> CommandFollowUp::check(const std::optional<NavdataSample>& last,
                                                   double now, bool linkUp)
{
    if (!linkUp || !last)
        return std::nullopt;
    const std::string name = droneCommandName(m_command);
    if (follows(*last, m_command)) {
        const bool wasAlerted = m_alerted;
        m_disagreeSince.reset();
        m_alerted = false;
        if (!wasAlerted)
            return std::nullopt;
        return FollowUpNote{"the drone follows " + name + " now: it reports " +
                                droneStateText(*last),
                            false, false};
    }
    if (!m_disagreeSince) {
        // It followed and turned away without a new command of ours: another program, or the
        // drone itself (a critically low battery lands it).
        m_disagreeSince = last->receiveTime;
        return FollowUpNote{"the drone turned away from " + name + ": it reports " +
                                droneStateText(*last) + "; another program may be commanding it",
                            true, false};
    }
    if (m_alerted || now - *m_disagreeSince < timeout())
        return std::nullopt;
    m_alerted = true;
    m_lastRetry = -1e300; // the first retry is due with the alert
    const std::string wanted =
        m_command == DroneCommand::Land ? "landing or landed" : "taking off or flying";
    return FollowUpNote{"the drone does not follow " + name + ": " + formatNumber(timeout()) +
                            " s without " + wanted + ", it reports " + droneStateText(*last) +
                            "; " + name + " is repeated every command period",
                        true, true};
}

} // namespace ardrone::flight
