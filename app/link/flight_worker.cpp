#include "app/link/flight_worker.h"
#include "app/link/udp_ports.h"

#include <QNetworkDatagram>

#include <cmath>

namespace ardrone::link {

FlightWorker::FlightWorker(UdpLinkConfig config) : m_config(std::move(config))
{
    m_clock.start();
}

FlightWorker::~FlightWorker() = default;

QString FlightWorker::open()
{
    // Created here, on the engine thread, so their notifiers fire on it.
    m_navdataSocket = std::make_unique<QUdpSocket>();
    m_atSocket = std::make_unique<QUdpSocket>();
    m_deadlineTimer = std::make_unique<QTimer>();
    m_deadlineTimer->setSingleShot(true);
    m_deadlineTimer->setTimerType(Qt::PreciseTimer);
    connect(m_deadlineTimer.get(), &QTimer::timeout, this, &FlightWorker::runDue);
    QString error = bindExclusively(*m_navdataSocket, m_config.localAddress,
                                    m_config.localNavdataPort, tr("the link's navdata"));
    if (error.isEmpty())
        error = bindExclusively(*m_atSocket, m_config.localAddress, 0, tr("the link's AT command"));
    if (!error.isEmpty())
        return tr("The link did not open: %1.").arg(error);
    connect(m_navdataSocket.get(), &QUdpSocket::readyRead, this, &FlightWorker::readNavdata);
    m_engine = std::make_unique<flight::FlightEngine>(m_config.link, *this);
    m_engine->open(now());
    afterEngineCall();
    return {};
}

void FlightWorker::close()
{
    if (m_engine)
        apply([](flight::FlightEngine& engine, double t) { engine.close(t); });
    if (m_deadlineTimer)
        m_deadlineTimer->stop();
    if (m_navdataSocket)
        m_navdataSocket->close();
    if (m_atSocket)
        m_atSocket->close();
}

flight::FlightSnapshot FlightWorker::snapshot() const
{
    std::lock_guard<std::mutex> lock(m_snapshotMutex);
    return m_snapshot;
}

void FlightWorker::publishSnapshot(double now)
{
    // try_lock: a reader holding the copy never delays the engine; the next call publishes.
    std::unique_lock<std::mutex> lock(m_snapshotMutex, std::try_to_lock);
    if (lock.owns_lock())
        m_snapshot = m_engine->snapshot(now);
}

void FlightWorker::sendNavdataRequest(const std::uint8_t* data, std::size_t size)
{
    m_navdataSocket->writeDatagram(reinterpret_cast<const char*>(data), qint64(size),
                                   m_config.droneAddress, m_config.navdataPort);
}

void FlightWorker::sendAtDatagram(const std::string& datagram)
{
    m_atSocket->writeDatagram(datagram.data(), qint64(datagram.size()), m_config.droneAddress,
                              m_config.atPort);
}

void FlightWorker::readNavdata()
{
    takeNavdata();
    afterEngineCall();
}

int FlightWorker::takeNavdata()
{
    // Navdata counts only from the drone's navdata port: another program (a second emulator,
    // a stray sender) can neither feed the engine nor hold its thread with a flood.
    return readDatagrams(*m_navdataSocket, [this](const QNetworkDatagram& datagram) {
        if (!sameEndpoint(datagram.senderAddress(), quint16(datagram.senderPort()),
                          m_config.droneAddress, m_config.navdataPort)) {
            m_engine->noteForeignDatagram();
            return;
        }
        const QByteArray bytes = datagram.data();
        m_engine->receiveNavdata(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                 std::size_t(bytes.size()), now());
    });
}

void FlightWorker::runDue()
{
    afterEngineCall(); // the commands due first, then what waits in the socket
    // Also from the timer: a read notification stalled by a flood cannot starve the engine.
    if (takeNavdata() > 0)
        afterEngineCall();
}

void FlightWorker::afterEngineCall()
{
    const double t = now();
    m_nextDeadline = m_engine->runDue(t);
    std::vector<flight::FlightEvent> events = m_engine->takeEvents();
    publishSnapshot(t);
    const double wait = m_nextDeadline - now();
    // Whole milliseconds, rounded up: a timer never fires before the deadline it serves.
    m_deadlineTimer->start(std::max(0, int(std::ceil(wait * 1000.0))));
    if (!events.empty())
        emit eventsReady(events);
}

} // namespace ardrone::link
