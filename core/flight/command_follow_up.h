#pragma once
/// \file Does the drone follow us? The link always repeats one standing command, Land (the
/// default, and after Land, an abort, an emergency) or Take off. Whenever the drone's own
/// navdata disagrees with it (Land: anything but landing, landed or motors cut; Take off:
/// anything but taking off, flying or hovering) for longer than the command's time (Land 2 s,
/// Take off 6 s), counted from the command or from the moment the drone's state turned away
/// from it (another program took it off), the engine raises an alert offering EMERGENCY; a
/// drone that turns away by itself is said at once; and it says again when the drone follows. While
/// it does not follow, the engine restarts its AT sequence at 1 every timeout (takeRetryDue): a
/// drone whose count another program raised ignores our commands as stale until then, and the SDK's
/// sequence 1 resets that count. Judged from the drone's reported state only, never from what was
/// asked. Qt-free and clock-free like the engine.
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
    bool alert = false;          ///< the drone does not follow
    bool offerEmergency = false; ///< ... for the command's whole time: EMERGENCY is the way out
};

class CommandFollowUp {
public:
    explicit CommandFollowUp(FollowUpConfig config = {}) : m_config(config) {}

    /// `command` is the standing command from `now` on; `last` is the drone's latest sample.
    /// The same command again keeps the time already running.
    void commanded(DroneCommand command, const std::optional<NavdataSample>& last, double now);
    /// Land is the standing command and nothing is pending (emergency, link closed or opened).
    void reset();
    /// Judges the drone's latest sample at `now`: an alert once when it has not followed for
    /// the command's time, a note once when it follows after an alert. `linkUp` false (no
    /// navdata, or our commands do not arrive, which is reported on its own): no judgement.
    std::optional<FollowUpNote> check(const std::optional<NavdataSample>& last, double now,
                                      bool linkUp);
    DroneCommand command() const { return m_command; }
    /// The drone disagrees with the standing command (its time runs or is up).
    bool waiting() const { return m_disagreeSince.has_value(); }
    /// The time is up and the drone has not followed yet.
    bool overdue() const { return waiting() && m_alerted; }
    /// True once per timeout while overdue (from the alert on): time to restart the sequence.
    bool takeRetryDue(double now);
    const FollowUpConfig& config() const { return m_config; }

private:
    double timeout() const;

    FollowUpConfig m_config;
    DroneCommand m_command = DroneCommand::Land;
    std::optional<double> m_disagreeSince; ///< [s]
    bool m_alerted = false;
    double m_lastRetry = 0.0;
};

} // namespace ardrone::flight
