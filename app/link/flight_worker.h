#pragma once
/// \file The engine thread's side of FlightSession: the sockets, the steady clock and the
/// deadline timer around a core FlightEngine. Every member runs on the engine thread; only
/// snapshot() is called from other threads, and it reads a copy the engine thread publishes
/// after each call (the GUI never holds a lock the engine waits for).
#include "app/link/flight_session.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QUdpSocket>

#include <mutex>

namespace ardrone::link {

class FlightWorker : public QObject, public flight::DatagramSink {
    Q_OBJECT
public:
    explicit FlightWorker(UdpLinkConfig config);
    ~FlightWorker() override;

    /// Binds the sockets and opens the link; an empty string on success, else the reason.
    QString open();
    void close();
    /// Runs `request(engine, now)` on the engine, then reschedules and publishes the events.
    template <typename Request> void apply(Request request)
    {
        request(*m_engine, now());
        afterEngineCall();
    }
    flight::FlightSnapshot snapshot() const;
    quint16 boundNavdataPort() const { return m_navdataSocket->localPort(); }
    quint16 boundAtPort() const { return m_atSocket->localPort(); }

signals:
    void eventsReady(const std::vector<ardrone::flight::FlightEvent>& events);

private:
    double now() const { return double(m_clock.nsecsElapsed()) * 1e-9; }
    void sendNavdataRequest(const std::uint8_t* data, std::size_t size) override;
    void sendAtDatagram(const std::string& datagram) override;
    void readNavdata();
    /// Up to kMaxDatagramsPerRead navdata datagrams into the engine; how many were read.
    int takeNavdata();
    void runDue();
    void afterEngineCall();
    void publishSnapshot(double now);

    UdpLinkConfig m_config;
    QElapsedTimer m_clock;
    std::unique_ptr<QUdpSocket> m_navdataSocket;
    std::unique_ptr<QUdpSocket> m_atSocket;
    std::unique_ptr<QTimer> m_deadlineTimer;
    std::unique_ptr<flight::FlightEngine> m_engine;
    mutable std::mutex m_snapshotMutex; ///< guards m_snapshot only
    flight::FlightSnapshot m_snapshot;
    double m_nextDeadline = 0.0;
};

} // namespace ardrone::link
