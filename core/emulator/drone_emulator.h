#pragma once
/// \file A fake AR.Drone 2.0, without sockets: it takes AT datagrams, flies a vertical model
/// (the kit's ssH or one identified from flights) and produces navdata packets. The UDP server in
/// app/emulator/ wraps it; tests drive it directly with a simulated clock.
///
/// Vertical dynamics: a VerticalPlant (core/emulator/vertical_plant.h: the kit's ssH, or the
/// identified plant of `identifiedPlant`, from the PCMD gaz command) in fixed plant steps; the
/// navdata show its height through the Altimeter (noise, resolution, stale packets, freeze),
/// whose draws restart at every take-off (Altimeter::startFlight: the n-th take-off since
/// construction draws the same sequence however long the drone stood on the ground). The
/// drone sits on the ground (h = 0) while landed, climbs to `takeoffHeight` on take-off, descends
/// on land and falls freely when the motors are cut (emergency).
///
/// Com watchdog (as on the real drone): after `watchdogTimeout` without any AT command the
/// state bit 30 is set and the drone hovers where it is (gaz taken as 0); it does not land by
/// itself. Any new command (AT*COMWDG included) clears the bit; the drone then obeys the
/// commands again (a new PCMD is needed to move again).
///
/// Senders: AT commands are counted by sender (CommandSenders); every demo packet carries the
/// emulator-only command-senders option, so a client sees a second program commanding.
///
/// Battery: drains at `batteryDrainFlying` with the motors on, `batteryDrainIdle` otherwise;
/// below `lowBatteryLevel` the low-battery bit is set and take-off is refused; at
/// `batteryLandingLevel` the drone lands by itself (the real drone does so when critically low).
#include "core/emulator/altimeter.h"
#include "core/emulator/command_senders.h"
#include "core/emulator/vertical_plant.h"
#include "core/protocol/at_commands.h"
#include "core/protocol/navdata.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ardrone::emulator {

struct EmulatorConfig {
    double plantStep = 0.005;          ///< integration step [s]
    double takeoffHeight = 0.3;        ///< where take-off ends [m]
    double takeoffGain = 2.0;          ///< onboard climb law gaz = gain (target - h) [1/m]
    double takeoffTolerance = 0.02;    ///< take-off ends within this of the target [m]
    double landingCommand = -0.5;      ///< gaz while landing [normalized]
    double watchdogTimeout = 2.0;      ///< no AT command for this long: bit 30, hover [s]
    double initialBattery = 100.0;     ///< [%]
    double batteryDrainFlying = 0.1;   ///< [%/s] with the motors on
    double batteryDrainIdle = 0.01;    ///< [%/s] on the ground
    double lowBatteryLevel = 20.0;     ///< below this: low-battery bit, no take-off [%]
    double batteryLandingLevel = 10.0; ///< at or below this the drone lands by itself [%]
    double gravity = 9.81;             ///< free fall after an emergency cut [m/s^2]
    std::optional<ident::IdentifiedPlant> identifiedPlant; ///< unset: the kit's ssH
    /// Latency the emulator's surroundings add to the loop (its tick, its network) [s]: the
    /// identified plant's own latency is shortened by it.
    double ownLatency = 0.0;
    AltimeterConfig altimeter; ///< the kit plant's default: exact heights (to the millimetre)
};

/// The emulator's flight phase (mapped to navdata's ControlState).
enum class FlightPhase { Landed, TakingOff, Flying, Landing, Emergency };

/// "landed", "taking off", "flying", "landing", "emergency".
const char* flightPhaseName(FlightPhase phase);

/// The emulator's own state stays bounded whatever a client sends: at most this many CONFIG
/// keys (the real drone has about 150) of at most this many characters, key and value;
/// anything beyond is ignored and counted in refusedConfig.
constexpr std::size_t kMaxConfigKeys = 256;
constexpr std::size_t kMaxConfigTextLength = 256;

/// Counters of what the emulator received.
struct EmulatorCounters {
    std::uint64_t refusedConfig = 0; ///< CONFIG commands beyond kMaxConfigKeys or too long
    std::uint64_t atDatagrams = 0;
    std::uint64_t atCommands = 0;
    std::uint64_t malformedCommands = 0;
    std::uint64_t staleSequence = 0; ///< commands whose sequence was not newer (ignored)
    std::uint64_t navdataPackets = 0;
};

class DroneEmulator {
public:
    explicit DroneEmulator(const EmulatorConfig& config = {});

    /// A client pinged the navdata port: the stream starts in bootstrap mode.
    void navdataRequested() { m_streaming = true; }
    bool streaming() const { return m_streaming; }
    /// navdata_demo is TRUE: the packets carry the demo option.
    bool demoMode() const { return m_demoMode; }
    /// Power cycle (battery swap, crash): landed, configuration forgotten, back in bootstrap
    /// mode, any AT sequence number accepted again; the clock and the stream keep running.
    void reboot();

    /// Handles one AT datagram that arrived at `now` [s] from `sender` ("address:port"; advances
    /// to `now` first).
    void receiveAtDatagram(std::string_view datagram, double now,
                           const std::string& sender = kDefaultSender);
    /// The sender of datagrams given without one.
    static inline const std::string kDefaultSender = "client";

    /// Integrates up to `now` [s] in plant steps (time never goes back).
    void advanceTo(double now);
    /// The first plant step at or after `instant` (and not before time()) [s].
    double nextStepAtOrAfter(double instant) const;

    /// The next navdata packet: header and state only in bootstrap mode, with the demo option
    /// once `general:navdata_demo` was set; always with the checksum option.
    std::vector<std::uint8_t> nextNavdataPacket();

    double time() const { return double(m_steps) * m_config.plantStep; } ///< [s]
    double height() const { return m_height; }                           ///< [m]
    double verticalSpeed() const { return m_climbRate; }                 ///< dh/dt [m/s]
    double battery() const { return m_battery; }                         ///< [%]
    double lastGaz() const { return m_gaz; } ///< last progressive gaz [-1, 1]
    bool comWatchdogFired() const { return m_watchdogFired; }
    FlightPhase phase() const { return m_phase; }
    protocol::DroneState droneState() const;
    const EmulatorCounters& counters() const { return m_counters; }
    const Altimeter& altimeter() const { return m_altimeter; }
    const CommandSenders& senders() const { return m_senders; }
    /// Once per episode, the log line of a second program commanding (CommandSenders).
    std::string takeSendersReport() { return m_senders.takeConflictReport(); }
    /// Value of a CONFIG key the client set ("" if never set).
    std::string configValue(const std::string& key) const;
    /// Number of CONFIG keys held (<= kMaxConfigKeys).
    std::size_t configKeyCount() const { return m_configValues.size(); }

private:
    void apply(const protocol::AtCommand& command);
    void applyConfig(const std::string& key, const std::string& value);
    void step(double h);
    void fall(double h);
    double plantCommand() const;
    void setGround();

    EmulatorConfig m_config;
    VerticalPlantHolder m_plant;
    Altimeter m_altimeter;
    CommandSenders m_senders;

    FlightPhase m_phase = FlightPhase::Landed;
    long long m_steps = 0; ///< plant steps taken since construction: the time is a whole number
    double m_height = 0.0;
    double m_climbRate = 0.0;
    double m_battery = 100.0;
    double m_gaz = 0.0;
    double m_lastCommandTime = 0.0;
    bool m_watchdogFired = false;
    bool m_streaming = false;
    bool m_demoMode = false;
    bool m_commandAck = false;
    bool m_sequenceKnown = false;
    bool m_lastRefEmergency = false;
    std::uint32_t m_lastAtSequence = 0;
    std::uint32_t m_navdataSequence = 0;
    std::vector<std::pair<std::string, std::string>> m_configValues;
    EmulatorCounters m_counters;
};

} // namespace ardrone::emulator
