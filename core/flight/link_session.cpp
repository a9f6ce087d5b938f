#include "core/flight/link_session.h"

#include "core/common/error.h"
#include "core/protocol/drone_defaults.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::flight {

namespace {
/// Cycles the emergency bit stays set: the drone reacts to its rising edge.
constexpr int kEmergencyCycles = 3;
constexpr double kRateWindow = 1.0; ///< packet-rate window [s]
} // namespace

const char* linkStateName(LinkState state)
{
    switch (state) {
    case LinkState::Closed:
        return "closed";
    case LinkState::Connecting:
        return "connecting";
    case LinkState::Bootstrap:
        return "bootstrap";
    case LinkState::Streaming:
        return "streaming";
    case LinkState::Lost:
        return "link lost";
    case LinkState::Unheard:
        return "commands not arriving";
    }
    return "unknown";
}

void validate(const LinkConfig& config)
{
    const auto positive = [](double value, const char* what) {
        if (!std::isfinite(value) || value <= 0.0)
            throw InputError(std::string("link: ") + what + " must be > 0 s");
    };
    positive(config.commandPeriod, "command period");
    positive(config.lossTimeout, "loss timeout");
    positive(config.retryPeriod, "navdata retry period");
    positive(config.demoRetry, "demo-mode retry period");
    positive(config.unheardAfter, "unheard-after time");
    if (config.commandPeriod > 0.25)
        throw InputError("link: command period must be <= 0.25 s (the drone's com watchdog)");
}

LinkSession::LinkSession(LinkConfig config, DatagramSink& sink) : m_config(config), m_sink(sink)
{
    validate(m_config);
}

void LinkSession::open(double now)
{
    m_receiver.reset();
    m_encoder.reset();
    m_lastSample.reset();
    m_recentCount = 0;
    m_refTakeOff = false;
    m_emergencyCycles = 0;
    m_gaz = 0.0;
    m_lastDemoRequest = -1.0;
    m_configSentAt = -1.0;
    m_ackSeen = false;
    m_ackCleared = false;
    m_commandsSent = 0;
    m_datagrams = 0;
    m_demoRequests = 0;
    m_foreignDatagrams = 0;
    m_lastDatagramAt = -1.0;
    m_openedAt = now;
    setState(LinkState::Connecting);
    requestNavdata(now);
    m_commands.start(now, m_config.commandPeriod);
}

void LinkSession::close()
{
    m_commands.stop();
    setState(LinkState::Closed);
}

bool LinkSession::takeStateChange()
{
    const bool changed = m_stateChanged;
    m_stateChanged = false;
    return changed;
}

void LinkSession::setState(LinkState state)
{
    if (state == m_state)
        return;
    m_state = state;
    m_stateChanged = true;
    if (state == LinkState::Lost) {
        // Whatever the drone hears next from us is "land": a drone that comes back lands.
        m_refTakeOff = false;
        m_gaz = 0.0;
    }
}

std::optional<NavdataSample> LinkSession::receive(const std::uint8_t* data, std::size_t size,
                                                  double now)
{
    if (m_state == LinkState::Closed)
        return std::nullopt;
    const protocol::NavdataPacket packet = m_receiver.receive(data, size);
    if (!packet.ok())
        return std::nullopt;
    NavdataSample sample;
    sample.receiveTime = now;
    sample.sequence = packet.sequence;
    sample.state = packet.state;
    sample.demo = packet.demo;
    if (!m_ackSeen && m_configSentAt >= 0.0 && packet.state.commandAck()) {
        m_ackSeen = true;
        m_latencyMs = (now - m_configSentAt) * 1000.0;
    }
    sample.senders = packet.senders;
    m_recentTimes[m_recentCount % m_recentTimes.size()] = now;
    ++m_recentCount;
    if (!m_lastSample || m_state == LinkState::Lost)
        m_streamSince = now;
    m_lastSample = sample;
    const bool unheard = sample.state.comWatchdog() &&
                         sendingSteadily(now, m_config.unheardAfter) &&
                         now - m_streamSince >= m_config.unheardAfter;
    setState(unheard       ? LinkState::Unheard
             : sample.demo ? LinkState::Streaming
                           : LinkState::Bootstrap);
    return sample;
}

bool LinkSession::sendingSteadily(double now, double forAtLeast) const
{
    return m_lastDatagramAt >= 0.0 && now - m_lastDatagramAt <= kSteadySendingGap &&
           now - m_sendingSince >= forAtLeast;
}

double LinkSession::runDue(double now)
{
    if (m_state == LinkState::Closed)
        return now + m_config.commandPeriod;
    checkLoss(now);
    long cycle = 0;
    if (m_commands.takeDue(now, cycle))
        sendCycle(now);
    return m_commands.nextDeadline();
}

void LinkSession::checkLoss(double now)
{
    if (m_state == LinkState::Lost)
        return;
    const double reference = m_lastSample ? m_lastSample->receiveTime : m_openedAt;
    if (now - reference > m_config.lossTimeout)
        setState(LinkState::Lost);
}

void LinkSession::takeOff()
{
    m_refTakeOff = true;
}

void LinkSession::land(double now)
{
    m_refTakeOff = false;
    m_gaz = 0.0;
    if (now < 0.0 || m_state == LinkState::Closed)
        return;
    sendCycle(now);
    m_commands.noteUnscheduledRun(now);
}

void LinkSession::emergency(double now)
{
    land();
    m_emergencyCycles = kEmergencyCycles;
    sendCycle(now); // at once, not at the next tick
    m_commands.noteUnscheduledRun(now);
}

void LinkSession::setVerticalSpeed(double gaz, double now)
{
    m_gaz = std::isfinite(gaz) ? std::clamp(gaz, -1.0, 1.0) : 0.0;
    if (now < 0.0 || m_state == LinkState::Closed)
        return;
    sendAt(
        {m_gaz == 0.0 ? m_encoder.hover() : m_encoder.pcmd(true, 0.0f, 0.0f, float(m_gaz), 0.0f)},
        now);
    m_commands.noteUnscheduledRun(now);
}

void LinkSession::requestNavdata(double now)
{
    m_lastWakeUp = now;
    m_sink.sendNavdataRequest(protocol::kNavdataWakeUp, sizeof protocol::kNavdataWakeUp);
}

void LinkSession::sendAt(std::vector<std::string> commands, double now)
{
    if (m_lastDatagramAt < 0.0 || now - m_lastDatagramAt > kSteadySendingGap)
        m_sendingSince = now;
    m_lastDatagramAt = now;
    for (const std::string& datagram : protocol::packDatagrams(commands)) {
        m_sink.sendAtDatagram(datagram);
        ++m_datagrams;
    }
    m_commandsSent += commands.size();
}

void LinkSession::sendCycle(double now)
{
    std::vector<std::string> commands;
    if (m_lastSample) {
        const bool demoDue =
            m_lastDemoRequest < 0.0 ||
            (m_lastSample->state.bootstrap() && now - m_lastDemoRequest > m_config.demoRetry);
        if (demoDue) {
            commands.push_back(m_encoder.config(protocol::configkey::kNavdataDemo, "TRUE"));
            m_lastDemoRequest = now;
            m_ackCleared = false; // the new CONFIG is acknowledged again
            ++m_demoRequests;
            if (m_configSentAt < 0.0)
                m_configSentAt = now;
        } else if (m_lastSample->state.commandAck() && !m_ackCleared) {
            commands.push_back(m_encoder.ctrl(protocol::CtrlMode::AckClear));
            m_ackCleared = true;
        }
        if (m_lastSample->state.comWatchdog())
            commands.push_back(m_encoder.comwdg());
    }
    if (m_emergencyCycles > 0) {
        --m_emergencyCycles;
        commands.push_back(m_encoder.ref(protocol::RefAction::EmergencyToggle));
    } else {
        commands.push_back(
            m_encoder.ref(m_refTakeOff ? protocol::RefAction::TakeOff : protocol::RefAction::Land));
    }
    commands.push_back(m_gaz == 0.0 ? m_encoder.hover()
                                    : m_encoder.pcmd(true, 0.0f, 0.0f, float(m_gaz), 0.0f));
    sendAt(std::move(commands), now);
    const double silence = now - (m_lastSample ? m_lastSample->receiveTime : m_openedAt);
    if (silence > m_config.retryPeriod && now - m_lastWakeUp > m_config.retryPeriod)
        requestNavdata(now);
}

double LinkSession::packetRate(double now) const
{
    // While packets keep coming, (n - 1) / (newest - oldest) over the last second: a 65 ms
    // stream reads 15.4/s (a count alone reads 15 or 16). Once none has come for two of their
    // intervals, the count n / 1 s, which falls to 0 as the silence goes on.
    const std::size_t stored = std::min(m_recentCount, m_recentTimes.size());
    int inWindow = 0;
    double oldest = std::numeric_limits<double>::infinity();
    double newest = -oldest;
    for (std::size_t i = 0; i < stored; ++i)
        if (now - m_recentTimes[i] <= kRateWindow) {
            ++inWindow;
            oldest = std::min(oldest, m_recentTimes[i]);
            newest = std::max(newest, m_recentTimes[i]);
        }
    // Three packets at least: two of a start-up burst 1 ms apart would read 1000/s.
    if (inWindow >= 3 && newest > oldest) {
        const double interval = (newest - oldest) / double(inWindow - 1);
        if (now - newest <= 2.0 * interval)
            return 1.0 / interval;
    }
    return inWindow / kRateWindow;
}

LinkStatistics LinkSession::statistics(double now) const
{
    LinkStatistics stats;
    stats.accepted = m_receiver.accepted();
    stats.missed = m_receiver.missedPackets();
    stats.rejected = m_receiver.rejectedTotal();
    for (std::size_t i = 0; i < protocol::kNavdataRejectCount; ++i)
        stats.rejectedBy[i] = m_receiver.rejected(protocol::NavdataReject(i));
    stats.packetRate = packetRate(now);
    const double all = double(stats.accepted + stats.missed + stats.rejected);
    stats.lossPercent = all > 0.0 ? 100.0 * double(stats.missed + stats.rejected) / all : 0.0;
    stats.latencyMs = m_latencyMs;
    stats.commandsSent = m_commandsSent;
    stats.commandDatagrams = m_datagrams;
    stats.demoRequests = m_demoRequests;
    stats.foreignDatagrams = m_foreignDatagrams;
    return stats;
}

} // namespace ardrone::flight
