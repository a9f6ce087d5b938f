#pragma once
// The flight engine and the emulated drone joined by an in-process network, in simulated time:
// a discrete-event loop jumps from one deadline (engine, station, datagram in flight) to the
// next, so loss, latency, silence, stalls and reboots are exact and repeatable. Another program
// can command the drone too (a phone running FreeFlight), from a sender of its own.
#include "core/emulator/emulator_station.h"
#include "core/flight/flight_engine.h"

#include <QTest>

#include <algorithm>
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace ardrone::testing {

/// The engine's AT datagrams reach the drone from this sender.
inline const std::string kEngineSender = "192.168.1.2:40000";

class SimulatedFlight : public flight::DatagramSink {
public:
    explicit SimulatedFlight(emulator::StationFaults faults = {},
                             emulator::EmulatorConfig drone = {}, flight::LinkConfig link = {})
        : m_station(faults, drone), m_engine(link, *this)
    {
    }

    flight::FlightEngine& engine() { return m_engine; }
    emulator::EmulatorStation& station() { return m_station; }
    double now() const { return m_now; }
    /// Every event the engine posted so far.
    const std::vector<flight::FlightEvent>& events() const { return m_events; }
    /// Every AT datagram the drone received, with its arrival time.
    const std::vector<std::pair<double, std::string>>& atLog() const { return m_atLog; }

    /// AT datagrams reach the drone this much later [s].
    void setAtLatency(double seconds) { m_atLatency = seconds; }
    /// Both directions drop everything while down (the Wi-Fi is gone).
    void setNetworkDown(bool down) { m_networkDown = down; }
    /// The engine's thread is held up until `until` [s]: no receive, no runDue; navdata waits
    /// in the socket and is read when it runs again.
    void stallEngineUntil(double until) { m_stalledUntil = until; }
    /// Another program sends `datagram()` from `sender` every `period` [s] from `start` until
    /// `stop` [s]: it reaches the drone without latency.
    void addOtherProgram(std::string sender, double start, double stop, double period,
                         std::function<std::string()> datagram)
    {
        m_other = OtherProgram{std::move(sender), start, stop, period, std::move(datagram)};
    }

    void open()
    {
        m_engine.open(m_now);
        collect();
    }

    /// Runs the loop up to `until` [s].
    void runUntil(double until)
    {
        runWhile([] { return true; }, until);
    }

    /// Runs until `done()` holds or the time reaches `until`; returns done().
    bool runUntil(const std::function<bool()>& done, double until)
    {
        runWhile([&] { return !done(); }, until);
        return done();
    }

    /// Delivers what is due now (datagrams sent at this instant) without advancing time.
    void deliverNow() { step(); }

    /// Calls `request(engine, now)` now (a user's click reaching the engine thread).
    template <typename Request> void request(Request request)
    {
        request(m_engine, m_now);
        collect();
    }

    // DatagramSink
    void sendNavdataRequest(const std::uint8_t*, std::size_t) override
    {
        if (!m_networkDown)
            m_station.navdataPing(m_now);
    }
    void sendAtDatagram(const std::string& datagram) override
    {
        if (!m_networkDown)
            m_atInFlight.push_back({m_now + m_atLatency, datagram});
    }

private:
    template <typename Continue> void runWhile(Continue keepGoing, double until)
    {
        while (keepGoing() && m_now < until) {
            double next = std::min({until, m_station.nextDeadline(), engineDeadline()});
            if (!m_atInFlight.empty())
                next = std::min(next, m_atInFlight.front().first);
            if (m_other.next() < m_other.stop)
                next = std::min(next, m_other.next());
            m_now = std::max(m_now, next);
            step();
        }
    }

    double engineDeadline() const { return std::max(m_engineNext, m_stalledUntil); }

    void step()
    {
        while (m_other.next() < m_other.stop && m_other.next() <= m_now) {
            m_station.atDatagram(m_other.datagram(), m_now, m_other.sender);
            ++m_other.sent;
        }
        while (!m_atInFlight.empty() && m_atInFlight.front().first <= m_now) {
            m_station.atDatagram(m_atInFlight.front().second, m_now, kEngineSender);
            m_atLog.emplace_back(m_now, m_atInFlight.front().second);
            m_atInFlight.pop_front();
        }
        for (emulator::OutgoingPacket& packet : m_station.runDue(m_now))
            if (!m_networkDown)
                m_socket.push_back(std::move(packet.bytes));
        if (m_now < m_stalledUntil)
            return;
        while (!m_socket.empty()) {
            m_engine.receiveNavdata(m_socket.front().data(), m_socket.front().size(), m_now);
            m_socket.pop_front();
        }
        m_engineNext = m_engine.runDue(m_now);
        collect();
    }

    void collect()
    {
        for (flight::FlightEvent& event : m_engine.takeEvents())
            m_events.push_back(std::move(event));
    }

    struct OtherProgram {
        std::string sender;
        double start = 0.0;
        double stop = -1.0; ///< < start: none
        double period = 1.0;
        std::function<std::string()> datagram;
        long sent = 0;
        /// Absolute times: start + n period.
        double next() const { return start + double(sent) * period; }
    };

    emulator::EmulatorStation m_station;
    flight::FlightEngine m_engine;
    OtherProgram m_other;
    double m_now = 0.0;
    double m_engineNext = 0.0;
    double m_stalledUntil = 0.0;
    double m_atLatency = 0.0;
    bool m_networkDown = false;
    std::deque<std::pair<double, std::string>> m_atInFlight;
    std::deque<std::vector<std::uint8_t>> m_socket; ///< navdata received, not yet read
    std::vector<flight::FlightEvent> m_events;
    std::vector<std::pair<double, std::string>> m_atLog;
};

/// An experiment plan: k_p, the steps, the duration [s], the recording base ("": none).
inline flight::ExperimentPlan experimentPlan(double kp, std::vector<sim::HoverStep> steps,
                                             double duration, const std::string& base = {})
{
    flight::ExperimentPlan plan;
    plan.controller.kp = kp;
    plan.controller.steps = std::move(steps);
    plan.controller.duration = duration;
    plan.recordingBase = base;
    return plan;
}

/// Starts `plan` now and runs until the experiment runs (at most 10 s).
inline void startExperiment(SimulatedFlight& flight, const flight::ExperimentPlan& plan)
{
    flight.request(
        [&](flight::FlightEngine& engine, double t) { engine.startExperiment(plan, t); });
    QVERIFY(
        flight.runUntil([&] { return flight.engine().phase() == flight::ExperimentPhase::Running; },
                        flight.now() + 10.0));
}

/// The outcome among the events, if the experiment ended.
inline const flight::FlightOutcome* outcomeOf(const SimulatedFlight& flight)
{
    for (const flight::FlightEvent& event : flight.events())
        if (const auto* outcome = std::get_if<flight::FlightOutcome>(&event))
            return outcome;
    return nullptr;
}

} // namespace ardrone::testing
