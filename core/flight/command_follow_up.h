#pragma once
/// \file Does the drone follow us? After Land its own navdata must report landing or landed
/// within `landTimeout`, after Take off taking off or flying within `takeOffTimeout`; otherwise
/// the engine says so (an alert: the command keeps being repeated every command period) and
/// says again when the drone follows after all. While it does not follow, the engine restarts
/// its AT sequence at 1 every timeout (retryDue): a drone whose count another program raised
/// ignores our commands as stale until then, and the SDK's sequence 1 resets that count. Judged
/// from the drone's reported state only, never from what was asked. Qt-free and clock-free like the
/// engine.
#include "core/flight/link_types.h"

#include <optional>
#include <string>

namespace ardrone::flight {

struct FollowUpConfig {
    double landTimeout = 2.0;    ///< [s]
    double takeOffTimeout = 6.0; ///< [s]
};

enum class DroneCommand { Land, TakeOff };

/// "Land", "Take off".
const char* droneCommandName(DroneCommand command);

/// The drone's state shows it follows `command` (Land: landing, landed, motors cut; Take off:
/// taking off, flying, hovering).
bool follows(const NavdataSample& sample, DroneCommand command);

struct FollowUpNote {
    std::string text;
    bool alert = false; ///< the drone did not follow in time
};

class CommandFollowUp {
public:
    explicit CommandFollowUp(FollowUpConfig config = {}) : m_config(config) {}

    /// `command` went out at `now`. A drone that already reports it (`last`) is not watched.
    void commanded(DroneCommand command, const std::optional<NavdataSample>& last, double now);
    /// Stops watching (emergency, link closed).
    void clear() { m_waiting = false; }
    /// Judges the drone's latest sample at `now`: an alert once when the time is up, a note once
    /// when it follows after an alert. `linkUp` false (no navdata): no judgement.
    std::optional<FollowUpNote> check(const std::optional<NavdataSample>& last, double now,
                                      bool linkUp);
    bool waiting() const { return m_waiting; }
    /// The time is up and the drone has not followed yet.
    bool overdue() const { return m_waiting && m_alerted; }
    /// True once per timeout while overdue (from the alert on): time to restart the sequence.
    bool takeRetryDue(double now);
    const FollowUpConfig& config() const { return m_config; }

private:
    double timeout() const;

    FollowUpConfig m_config;
    DroneCommand m_command = DroneCommand::Land;
    double m_since = 0.0;
    bool m_waiting = false;
    bool m_alerted = false;
    double m_lastRetry = 0.0;
};

} // namespace ardrone::flight
