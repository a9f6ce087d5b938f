#pragma once
/// \file The link to an AR.Drone 2.0 as a function of time (no sockets, no clock): navdata
/// handshake (wake-up, bootstrap, CONFIG navdata_demo, ACK clear), the current REF and PCMD on
/// an absolute 30 ms grid, COMWDG when the drone reports its watchdog, loss detection, and the
/// quality figures. Time is always passed in, so a simulated clock drives it exactly.
/// A drone that reports bootstrap mode again (it rebooted) is asked for demo navdata again; a
/// lost link commands landing, so a drone that hears the workbench again lands.
/// The drone's com-watchdog bit while we have sent steadily (no gap of kSteadySendingGap) for
/// `unheardAfter`, counted from the later of the steady sending's and the navdata stream's
/// start, means our commands do not arrive: LinkState::Unheard. A gap of our own, a fresh
/// connection or navdata back after a loss explain the bit for that long (a round trip).
#include "core/flight/link_types.h"
#include "core/flight/tick_timing.h"
#include "core/protocol/at_commands.h"

#include <array>
#include <optional>
#include <vector>

namespace ardrone::flight {

struct LinkConfig {
    double commandPeriod = 0.030; ///< AT commands are repeated this often [s]
    double lossTimeout = 0.5;     ///< no navdata for this long: LinkState::Lost [s]
    double retryPeriod = 0.25;    ///< re-send the navdata wake-up after this long without any [s]
    double demoRetry = 1.0;       ///< still bootstrap this long after the request: ask again [s]
    /// The watchdog bit means "not arriving" once we sent steadily and navdata flowed this long
    /// (longer than a command's round trip, shorter than the drone's 2 s watchdog) [s].
    double unheardAfter = 1.0;
};

/// Two command datagrams further apart than this break steady sending: such a gap of ours may
/// itself have fired the drone's 2 s com watchdog [s].
constexpr double kSteadySendingGap = 1.0;

/// Validates a link configuration (InputError naming the field).
void validate(const LinkConfig& config);

class LinkSession {
public:
    LinkSession(LinkConfig config, DatagramSink& sink);

    void open(double now);
    void close();
    /// Decodes one navdata datagram received at `now`; the sample when it was accepted.
    std::optional<NavdataSample> receive(const std::uint8_t* data, std::size_t size, double now);
    /// A datagram reached the navdata port from another sender than the drone (not decoded).
    void noteForeignDatagram() { ++m_foreignDatagrams; }
    /// Runs the command cycle and the loss check if due; returns the next deadline [s].
    double runDue(double now);

    void takeOff();
    /// REF land and gaz 0; when `now` >= 0 the commands go out at once, not at the next cycle.
    void land(double now = -1.0);
    /// Cuts the motors: the REF emergency bit goes out now and in the next cycles (rising edge).
    void emergency(double now);
    /// The next command goes out with sequence 1, which resets the drone's count (another
    /// program's higher numbers make it ignore ours as stale).
    void restartSequence() { m_encoder.reset(); }
    /// Vertical-speed command (gaz) in [-1, 1], 0 holds the height; sent at once when `now` >= 0.
    void setVerticalSpeed(double gaz, double now = -1.0);

    LinkState state() const { return m_state; }
    /// True once after every state change (the engine reports it).
    bool takeStateChange();
    LinkStatistics statistics(double now) const;
    const std::optional<NavdataSample>& lastSample() const { return m_lastSample; }
    const LinkConfig& config() const { return m_config; }
    /// The 30 ms command cycle's timing (every datagram counts for the gap).
    const TickSchedule& commandSchedule() const { return m_commands; }
    bool takingOff() const { return m_refTakeOff; }
    /// We have sent every command period without a gap since at least `now - forAtLeast`.
    bool sendingSteadily(double now, double forAtLeast) const;

private:
    void sendCycle(double now);
    void sendAt(std::vector<std::string> commands, double now);
    void requestNavdata(double now);
    void checkLoss(double now);
    void setState(LinkState state);
    double packetRate(double now) const; ///< accepted packets per second [1/s]

    LinkConfig m_config;
    DatagramSink& m_sink;
    protocol::NavdataReceiver m_receiver;
    protocol::AtCommandEncoder m_encoder;
    TickSchedule m_commands;
    LinkState m_state = LinkState::Closed;
    bool m_stateChanged = false;
    double m_openedAt = 0.0;
    std::optional<NavdataSample> m_lastSample;
    std::array<double, 256> m_recentTimes{}; ///< receive times: one second of full navdata (200 Hz)
    std::size_t m_recentCount = 0;
    bool m_refTakeOff = false;
    int m_emergencyCycles = 0; ///< cycles left with the emergency bit set (rising edge)
    double m_gaz = 0.0;
    double m_lastDemoRequest = -1.0; ///< < 0: not sent since open()
    double m_configSentAt = -1.0;
    double m_latencyMs = 0.0;
    bool m_ackSeen = false;
    bool m_ackCleared = false;
    double m_lastWakeUp = -1.0;
    double m_lastDatagramAt = -1.0; ///< < 0: nothing sent since open()
    double m_sendingSince = 0.0;    ///< the first datagram after the last gap [s]
    double m_streamSince = 0.0;     ///< the first sample after open() or a loss [s]
    std::uint64_t m_commandsSent = 0;
    std::uint64_t m_datagrams = 0;
    std::uint64_t m_demoRequests = 0;
    std::uint64_t m_foreignDatagrams = 0;
};

} // namespace ardrone::flight
