#include "core/emulator/drone_emulator.h"

#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ardrone::emulator {

using protocol::AtCommand;
using protocol::ControlState;
using protocol::DroneState;

namespace {
constexpr double kGroundLevel = 0.0;      ///< [m]
constexpr double kLandedThreshold = 0.01; ///< landing ends below this height [m]

/// A time this close to a step is on it [steps]: 1e-9 of a step, and 1e-12 of the time, for the
/// rounding of a time of hours (t0 + n * period) that grows with it.
double stepTolerance(double steps)
{
    return 1e-9 + 1e-12 * std::abs(steps);
}

void requireLevel(double level, const char* field)
{
    if (!(level >= 0.0 && level <= 100.0))
        throw InputError(std::string("emulator: ") + field + " " + std::to_string(level) +
                         " is outside 0..100 %");
}
} // namespace

const char* flightPhaseName(FlightPhase phase)
{
    switch (phase) {
    case FlightPhase::Landed:
        return "landed";
    case FlightPhase::TakingOff:
        return "taking off";
    case FlightPhase::Flying:
        return "flying";
    case FlightPhase::Landing:
        return "landing";
    case FlightPhase::Emergency:
        return "emergency";
    }
    return "unknown";
}

namespace {
double checkedStep(double step)
{
    if (!(step > 0.0) || !std::isfinite(step))
        throw InputError("emulator: plant step must be > 0 s");
    return step;
}
} // namespace

DroneEmulator::DroneEmulator(const EmulatorConfig& config)
    : m_config(config),
      m_plant(makeVerticalPlant(config.identifiedPlant, checkedStep(config.plantStep),
                                config.ownLatency)),
      m_altimeter(config.altimeter)
{
    if (!(config.takeoffHeight > 0.0))
        throw InputError("emulator: take-off height must be > 0 m");
    if (!(config.watchdogTimeout > 0.0))
        throw InputError("emulator: watchdogTimeout must be > 0 s");
    requireLevel(config.initialBattery, "initialBattery");
    requireLevel(config.lowBatteryLevel, "lowBatteryLevel");
    requireLevel(config.batteryLandingLevel, "batteryLandingLevel");
    if (!(config.batteryDrainFlying >= 0.0) || !(config.batteryDrainIdle >= 0.0))
        throw InputError("emulator: batteryDrainFlying and batteryDrainIdle must be >= 0 %/s");
    m_battery = config.initialBattery;
}

std::string DroneEmulator::configValue(const std::string& key) const
{
    for (const auto& [name, value] : m_configValues)
        if (name == key)
            return value;
    return {};
}

void DroneEmulator::reboot()
{
    m_phase = FlightPhase::Landed;
    setGround();
    m_gaz = 0.0;
    m_demoMode = false;
    m_commandAck = false;
    m_sequenceKnown = false;
    m_lastRefEmergency = false;
    m_watchdogFired = false;
    m_configValues.clear();
    m_senders.clear();
}

void DroneEmulator::receiveAtDatagram(std::string_view datagram, double now,
                                      const std::string& sender)
{
    advanceTo(now);
    ++m_counters.atDatagrams;
    const protocol::AtParseResult parsed = protocol::parseAtDatagram(datagram);
    m_counters.malformedCommands += parsed.malformed;
    // Every well-formed command counts for its sender, stale or not: a second program whose
    // commands the drone ignores is still commanding it.
    m_senders.note(sender, parsed.commands.size(), time());
    for (const AtCommand& command : parsed.commands) {
        // The drone ignores commands that are not newer; sequence 1 restarts the count.
        if (m_sequenceKnown && command.sequence != 1 && command.sequence <= m_lastAtSequence) {
            ++m_counters.staleSequence;
            continue;
        }
        m_sequenceKnown = true;
        m_lastAtSequence = command.sequence;
        ++m_counters.atCommands;
        m_lastCommandTime = time();
        m_watchdogFired = false;
        apply(command);
    }
}

void DroneEmulator::applyConfig(const std::string& key, const std::string& value)
{
    if (key.size() > kMaxConfigTextLength || value.size() > kMaxConfigTextLength) {
        ++m_counters.refusedConfig;
        return;
    }
    // A key the drone acts on takes effect even when a flood filled the table.
    if (key == protocol::configkey::kNavdataDemo)
        m_demoMode = (value == "TRUE");
    m_commandAck = true;
    auto found = std::find_if(m_configValues.begin(), m_configValues.end(),
                              [&](const auto& entry) { return entry.first == key; });
    if (found != m_configValues.end())
        found->second = value;
    else if (m_configValues.size() < kMaxConfigKeys)
        m_configValues.emplace_back(key, value);
    else
        ++m_counters.refusedConfig;
}

void DroneEmulator::apply(const AtCommand& command)
{
    try {
        if (command.name == "REF") {
            const auto bits = static_cast<std::uint32_t>(command.intArg(0));
            const bool emergencyBit = (bits & protocol::kRefEmergencyBit) != 0;
            const bool risingEdge = emergencyBit && !m_lastRefEmergency;
            m_lastRefEmergency = emergencyBit;
            if (emergencyBit) {
                if (!risingEdge)
                    return; // the drone toggles on the bit's rising edge only
                if (m_phase == FlightPhase::Emergency) {
                    m_phase = FlightPhase::Landed; // toggle: leave the emergency state
                    setGround();
                } else if (m_phase != FlightPhase::Landed) {
                    m_phase = FlightPhase::Emergency; // cut the motors
                }
            } else if (bits & protocol::kRefTakeOffBit) {
                if (m_phase == FlightPhase::Landed && m_battery > m_config.lowBatteryLevel) {
                    m_phase = FlightPhase::TakingOff;
                    m_altimeter.startFlight();
                }
            } else if (m_phase == FlightPhase::Flying || m_phase == FlightPhase::TakingOff) {
                m_phase = FlightPhase::Landing;
            }
        } else if (command.name == "PCMD" || command.name == "PCMD_MAG") {
            const bool progressive = (command.intArg(0) & protocol::kPcmdProgressive) != 0;
            m_gaz = progressive ? std::clamp(double(command.floatArg(3)), -1.0, 1.0) : 0.0;
        } else if (command.name == "CONFIG") {
            applyConfig(command.stringArg(0), command.stringArg(1));
        } else if (command.name == "CTRL") {
            if (command.intArg(0) == int(protocol::CtrlMode::AckClear))
                m_commandAck = false;
        }
        // FTRIM, COMWDG, CALIB: accepted; nothing to emulate beyond the watchdog reset.
    } catch (const InputError&) {
        ++m_counters.malformedCommands;
    }
}

double DroneEmulator::plantCommand() const
{
    switch (m_phase) {
    case FlightPhase::TakingOff:
        return std::clamp(m_config.takeoffGain * (m_config.takeoffHeight - m_height), -1.0, 1.0);
    case FlightPhase::Flying:
        return m_gaz; // 0 once the com watchdog fired: the drone hovers where it is
    case FlightPhase::Landing:
        return m_config.landingCommand;
    default:
        return 0.0;
    }
}

void DroneEmulator::setGround()
{
    m_plant->reset();
    m_height = kGroundLevel;
    m_climbRate = 0.0;
}

void DroneEmulator::fall(double h)
{
    // Motors cut: free fall, h'' = -g, until the ground.
    if (m_height <= kGroundLevel)
        return;
    m_climbRate -= m_config.gravity * h;
    m_height = std::max(kGroundLevel, m_height + m_climbRate * h);
    if (m_height <= kGroundLevel)
        setGround();
}

void DroneEmulator::step(double h)
{
    const bool motorsOn = m_phase == FlightPhase::TakingOff || m_phase == FlightPhase::Flying ||
                          m_phase == FlightPhase::Landing;
    m_battery = std::max(
        0.0, m_battery - h * (motorsOn ? m_config.batteryDrainFlying : m_config.batteryDrainIdle));
    if (!m_watchdogFired && time() - m_lastCommandTime >= m_config.watchdogTimeout) {
        m_watchdogFired = true; // bit 30; the drone hovers (see plantCommand)
        m_gaz = 0.0;
    }
    if ((m_phase == FlightPhase::Flying || m_phase == FlightPhase::TakingOff) &&
        m_battery <= m_config.batteryLandingLevel)
        m_phase = FlightPhase::Landing; // critically low battery: the drone lands by itself
    if (m_phase == FlightPhase::Emergency) {
        fall(h);
        return;
    }
    if (!motorsOn)
        return;
    m_plant->advance(plantCommand(), h);
    m_height = m_plant->height();
    m_climbRate = m_plant->climbRate();
    if (m_height < kGroundLevel) {
        setGround();
        if (m_phase == FlightPhase::Landing)
            m_phase = FlightPhase::Landed;
    }
    if (m_phase == FlightPhase::TakingOff &&
        std::abs(m_height - m_config.takeoffHeight) < m_config.takeoffTolerance)
        m_phase = FlightPhase::Flying;
    if (m_phase == FlightPhase::Landing && m_height < kLandedThreshold) {
        m_phase = FlightPhase::Landed;
        setGround();
    }
}

double DroneEmulator::nextStepAtOrAfter(double instant) const
{
    const double steps = instant / m_config.plantStep;
    return std::max(double(m_steps), std::ceil(steps - stepTolerance(steps))) * m_config.plantStep;
}

void DroneEmulator::advanceTo(double now)
{
    // The time is a whole number of steps (not a running sum), compared in steps with a
    // tolerance that grows with the time: a time on the step grid, such as a navdata period
    // (EmulatorStation), is reached exactly, however long the run.
    const double steps = now / m_config.plantStep;
    while (double(m_steps + 1) <= steps + stepTolerance(steps)) {
        step(m_config.plantStep);
        ++m_steps;
    }
}

DroneState DroneEmulator::droneState() const
{
    const bool flying = m_phase == FlightPhase::TakingOff || m_phase == FlightPhase::Flying ||
                        m_phase == FlightPhase::Landing;
    return DroneState()
        .with(DroneState::Flying, flying)
        .with(DroneState::AltitudeControl, flying)
        .with(DroneState::CommandAck, m_commandAck)
        .with(DroneState::NavdataDemo, m_demoMode)
        .with(DroneState::Bootstrap, !m_demoMode)
        .with(DroneState::LowBattery, m_battery < m_config.lowBatteryLevel)
        .with(DroneState::ComWatchdog, m_watchdogFired)
        .with(DroneState::Emergency, m_phase == FlightPhase::Emergency);
}

std::vector<std::uint8_t> DroneEmulator::nextNavdataPacket()
{
    ++m_counters.navdataPackets;
    protocol::NavdataFrame frame;
    frame.state = droneState();
    frame.sequence = ++m_navdataSequence;
    if (m_demoMode) {
        protocol::NavdataDemo values;
        ControlState control = ControlState::Landed;
        switch (m_phase) {
        case FlightPhase::Landed:
            control = ControlState::Landed;
            break;
        case FlightPhase::TakingOff:
            control = ControlState::TakingOff;
            break;
        case FlightPhase::Flying:
            control = m_gaz == 0.0 ? ControlState::Hovering : ControlState::Flying;
            break;
        case FlightPhase::Landing:
            control = ControlState::Landing;
            break;
        case FlightPhase::Emergency:
            control = ControlState::Default;
            break;
        }
        values.ctrlState = static_cast<std::uint16_t>(control);
        values.batteryPercent = static_cast<std::uint32_t>(std::lround(m_battery));
        const bool airborne = m_phase != FlightPhase::Landed && m_height > kGroundLevel;
        const AltimeterReading shown = m_altimeter.read(time(), m_height, m_climbRate, airborne);
        values.altitudeMm = static_cast<std::int32_t>(std::lround(shown.height * 1000.0));
        values.vzMmPerS = static_cast<float>(shown.climbRate * 1000.0);
        frame.demo = values;
        frame.senders = m_senders.navdataOption(time());
    }
    return protocol::encodeNavdata(frame);
}

} // namespace ardrone::emulator
