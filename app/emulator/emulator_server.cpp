#include "app/emulator/emulator_server.h"
#include "app/emulator/emulator_dynamics.h"
#include "app/link/real_time.h"
#include "app/link/udp_ports.h"
#include "core/common/error.h"

#include <QElapsedTimer>
#include <QNetworkDatagram>
#include <QThread>
#include <QTimer>
#include <QUdpSocket>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace ardrone::app {

namespace {
constexpr int kMaxTickMs = 5; ///< the drone advances (and the sockets are read) this often [ms]
/// The latency the server adds to the loop [s]: a navdata packet leaves up to 1 ms after its
/// production (the timer is armed in whole milliseconds, rounded up), 0.5 ms on average; AT
/// datagrams are read on arrival and loopback adds tens of microseconds.
constexpr double kServerOwnLatency = 0.0005;

/// The drone of `config` with the plant and altimeter of its `dynamics`; `error` set (and the
/// kit plant kept) when the model cannot be read.
emulator::EmulatorConfig droneOf(const EmulatorServerConfig& config, QString& error)
{
    emulator::EmulatorConfig drone = config.drone;
    drone.altimeter.seed = config.seed;
    drone.ownLatency = kServerOwnLatency;
    try {
        applyDynamics(config.dynamics, drone);
    } catch (const InputError& failure) {
        error = QString::fromStdString(failure.what());
        drone.identifiedPlant.reset();
    }
    return drone;
}
} // namespace

emulator::StationFaults stationFaults(const EmulatorServerConfig& config)
{
    emulator::StationFaults faults;
    faults.lossPercent = config.lossPercent;
    faults.corruptPercent = config.corruptPercent;
    faults.latency = config.latencyMs / 1000.0;
    faults.silentAfter = config.silentAfter;
    faults.rebootAfter = config.rebootAfter;
    faults.deafAfter = config.deafAfter;
    faults.navdataPeriod = config.navdataPeriodMs / 1000.0;
    faults.seed = config.seed;
    return faults;
}

/// The station and its clock, shared by the server (any thread) and its worker thread.
struct EmulatorShared {
    EmulatorShared(const emulator::StationFaults& faults, const emulator::EmulatorConfig& drone)
        : station(faults, drone)
    {
    }
    /// Station time [s]: wall time since the first start().
    double now() const { return double(clock.nsecsElapsed()) * 1e-9; }

    mutable std::mutex mutex; ///< guards station
    emulator::EmulatorStation station;
    QElapsedTimer clock; ///< started once, before the worker thread runs
};

/// Owns the sockets and the timer on the server's thread; every fault is the station's.
class EmulatorWorker : public QObject {
public:
    EmulatorWorker(const EmulatorServerConfig& config, std::shared_ptr<EmulatorShared> shared,
                   EmulatorServer* server)
        : m_config(config), m_shared(std::move(shared)), m_server(server)
    {
    }

    /// On the worker thread: creates and binds the sockets; "" on success, else the reason.
    QString open(quint16& navdataPort, quint16& atPort);
    /// On the worker thread: stops the timer and closes the sockets.
    void close();

private:
    void readNavdataPort();
    void readAtPort();
    /// Up to kMaxDatagramsPerRead datagrams of each port into the station.
    void takeNavdataPings();
    void takeAtDatagrams();
    /// The timer: both ports (whatever their notifications do), then service().
    void poll();
    /// Advances the station to now, sends what is due and re-arms the timer.
    void service();
    void transmit(const std::vector<std::uint8_t>& bytes);
    /// Emits the server's log signal on the server's thread.
    void report(const QString& line);

    EmulatorServerConfig m_config;
    std::shared_ptr<EmulatorShared> m_shared;
    EmulatorServer* m_server;
    QUdpSocket* m_navdataSocket = nullptr;
    QUdpSocket* m_atSocket = nullptr;
    QTimer* m_timer = nullptr;
    QHostAddress m_clientAddress;
    quint16 m_clientPort = 0;
    emulator::FlightPhase m_loggedPhase = emulator::FlightPhase::Landed;
    bool m_loggedDeaf = false;
};

QString EmulatorWorker::open(quint16& navdataPort, quint16& atPort)
{
    // Best effort: without the right the fake drone runs at normal priority (as it always did).
    link::requestRealTimeScheduling(link::kEmulatorRealTimePriority);
    m_navdataSocket = new QUdpSocket(this);
    m_atSocket = new QUdpSocket(this);
    QString error = link::bindExclusively(*m_navdataSocket, m_config.bindAddress,
                                          m_config.navdataPort, EmulatorServer::tr("navdata"));
    if (error.isEmpty())
        error = link::bindExclusively(*m_atSocket, m_config.bindAddress, m_config.atPort,
                                      EmulatorServer::tr("AT"));
    if (!error.isEmpty()) {
        close();
        return error;
    }
    navdataPort = m_navdataSocket->localPort();
    atPort = m_atSocket->localPort();
    connect(m_navdataSocket, &QUdpSocket::readyRead, this, &EmulatorWorker::readNavdataPort);
    connect(m_atSocket, &QUdpSocket::readyRead, this, &EmulatorWorker::readAtPort);
    m_timer = new QTimer(this);
    m_timer->setTimerType(Qt::PreciseTimer);
    m_timer->setSingleShot(true);
    connect(m_timer, &QTimer::timeout, this, &EmulatorWorker::poll);
    service();
    return {};
}

void EmulatorWorker::close()
{
    if (m_timer)
        m_timer->stop();
    if (m_navdataSocket)
        m_navdataSocket->close();
    if (m_atSocket)
        m_atSocket->close();
}

void EmulatorWorker::readNavdataPort()
{
    takeNavdataPings();
    service(); // the first packet is due at the drone's next plant step
}

void EmulatorWorker::readAtPort()
{
    takeAtDatagrams();
    service();
}

void EmulatorWorker::poll()
{
    takeNavdataPings();
    takeAtDatagrams();
    service();
}

void EmulatorWorker::takeNavdataPings()
{
    link::readDatagrams(*m_navdataSocket, [this](const QNetworkDatagram& datagram) {
        {
            const std::lock_guard<std::mutex> lock(m_shared->mutex);
            m_shared->station.navdataPing(m_shared->now());
        }
        if (!link::sameEndpoint(datagram.senderAddress(), quint16(datagram.senderPort()),
                                m_clientAddress, m_clientPort))
            report(EmulatorServer::tr("navdata requested by %1").arg(link::senderText(datagram)));
        m_clientAddress = datagram.senderAddress();
        m_clientPort = quint16(datagram.senderPort());
    });
}

void EmulatorWorker::takeAtDatagrams()
{
    std::string conflict;
    link::readDatagrams(*m_atSocket, [this, &conflict](const QNetworkDatagram& datagram) {
        const QByteArray bytes = datagram.data();
        const std::lock_guard<std::mutex> lock(m_shared->mutex);
        m_shared->station.atDatagram(std::string_view(bytes.constData(), std::size_t(bytes.size())),
                                     m_shared->now(), link::senderText(datagram).toStdString());
        const std::string report = m_shared->station.drone().takeSendersReport();
        if (!report.empty())
            conflict = report;
    });
    if (!conflict.empty())
        report(QString::fromStdString(conflict));
}

void EmulatorWorker::service()
{
    std::vector<emulator::OutgoingPacket> due;
    double wait = 0.0;
    emulator::FlightPhase phase = m_loggedPhase;
    double time = 0.0, height = 0.0, battery = 0.0;
    bool deaf = false;
    {
        const std::lock_guard<std::mutex> lock(m_shared->mutex);
        const double now = m_shared->now();
        due = m_shared->station.runDue(now);
        wait = m_shared->station.nextDeadline() - now;
        const emulator::DroneEmulator& drone = m_shared->station.drone();
        phase = drone.phase();
        time = drone.time();
        height = drone.height();
        battery = drone.battery();
        deaf = m_shared->station.deafAt(now);
    }
    for (const emulator::OutgoingPacket& packet : due)
        transmit(packet.bytes);
    if (phase != m_loggedPhase) {
        m_loggedPhase = phase;
        report(EmulatorServer::tr("t = %1 s: %2, height %3 m, battery %4 %")
                   .arg(time, 0, 'f', 2)
                   .arg(QString::fromLatin1(emulator::flightPhaseName(phase)))
                   .arg(height, 0, 'f', 3)
                   .arg(battery, 0, 'f', 1));
    }
    if (deaf && !m_loggedDeaf) {
        m_loggedDeaf = true;
        report(EmulatorServer::tr("t = %1 s: deaf: every AT command is ignored from now on "
                                  "(--deaf-after)")
                   .arg(time, 0, 'f', 2));
    }
    // Wake at the next deadline (rounded up: never early), at the latest after kMaxTickMs.
    const double waitMs = std::ceil(std::max(0.0, wait) * 1000.0);
    m_timer->start(int(std::clamp(waitMs, 0.0, double(kMaxTickMs))));
}

void EmulatorWorker::transmit(const std::vector<std::uint8_t>& bytes)
{
    if (m_clientPort == 0)
        return;
    m_navdataSocket->writeDatagram(reinterpret_cast<const char*>(bytes.data()),
                                   qint64(bytes.size()), m_clientAddress, m_clientPort);
}

void EmulatorWorker::report(const QString& line)
{
    EmulatorServer* server = m_server;
    QMetaObject::invokeMethod(
        server, [server, line] { emit server->log(line); }, Qt::QueuedConnection);
}

EmulatorServer::EmulatorServer(EmulatorServerConfig config, QObject* parent)
    : QObject(parent), m_config(std::move(config))
{
    m_config.drone = droneOf(m_config, m_dynamicsError);
    m_shared = std::make_shared<EmulatorShared>(stationFaults(m_config), m_config.drone);
}

EmulatorServer::~EmulatorServer()
{
    stop();
}

bool EmulatorServer::start()
{
    if (m_thread)
        return true;
    if (!m_dynamicsError.isEmpty()) {
        m_error = m_dynamicsError;
        return false;
    }
    if (!m_shared->clock.isValid())
        m_shared->clock.start();
    m_thread = std::make_unique<QThread>();
    m_thread->setObjectName(QStringLiteral("emulator"));
    m_worker = new EmulatorWorker(m_config, m_shared, this);
    m_worker->moveToThread(m_thread.get());
    connect(m_thread.get(), &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread->start();
    QString error;
    EmulatorWorker* worker = m_worker;
    QMetaObject::invokeMethod(
        worker, [&] { error = worker->open(m_navdataPort, m_atPort); },
        Qt::BlockingQueuedConnection);
    if (!error.isEmpty()) {
        m_error = error;
        stop();
        return false;
    }
    emit log(tr("emulated AR.Drone on %1: navdata %2/udp, AT %3/udp")
                 .arg(m_config.bindAddress.toString())
                 .arg(m_navdataPort)
                 .arg(m_atPort));
    emit log(QString::fromStdString(dynamicsDescription(m_config.drone)));
    return true;
}

void EmulatorServer::stop()
{
    if (!m_thread)
        return;
    EmulatorWorker* worker = m_worker;
    QMetaObject::invokeMethod(
        worker, [worker] { worker->close(); }, Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait(); // the worker is deleted on the thread's way out (finished -> deleteLater)
    m_thread.reset();
    m_worker = nullptr;
    m_navdataPort = 0;
    m_atPort = 0;
}

emulator::DroneEmulator EmulatorServer::droneSnapshot() const
{
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    return m_shared->station.drone();
}

void EmulatorServer::setSilent(bool silent)
{
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    m_shared->station.setSilent(silent);
}

void EmulatorServer::rebootDrone()
{
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    m_shared->station.drone().reboot();
}

std::uint64_t EmulatorServer::droppedPackets() const
{
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    return m_shared->station.droppedPackets();
}

std::uint64_t EmulatorServer::corruptedPackets() const
{
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    return m_shared->station.corruptedPackets();
}

std::uint64_t EmulatorServer::ignoredDatagrams() const
{
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    return m_shared->station.ignoredDatagrams();
}

} // namespace ardrone::app
