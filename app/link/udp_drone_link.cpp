#include "app/link/udp_drone_link.h"

#include "core/protocol/at_commands.h"

#include <QNetworkDatagram>

#include <algorithm>

namespace ardrone::link {

namespace {
/// Cycles (of 30 ms) the emergency bit stays set: the drone reacts to its rising edge.
constexpr int kEmergencyCycles = 3;
/// Wait before repeating the navdata_demo request to a drone still in bootstrap mode [s]: the
/// drone answers within a few packets (65 ms apart), so a second of bootstrap means it lost the
/// setting (reboot) or the CONFIG datagram.
constexpr double kDemoRequestRetrySeconds = 1.0;
const QByteArray kNavdataPing(reinterpret_cast<const char*>(protocol::kNavdataWakeUp),
                              sizeof protocol::kNavdataWakeUp);
} // namespace

UdpDroneLink::UdpDroneLink(UdpLinkConfig config, QObject* parent)
    : DroneLink(parent), m_config(std::move(config))
{
    m_commandTimer.setInterval(m_config.commandPeriodMs);
    m_commandTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_commandTimer, &QTimer::timeout, this, &UdpDroneLink::sendCycle);
    connect(&m_navdataSocket, &QUdpSocket::readyRead, this, &UdpDroneLink::readNavdata);
}

void UdpDroneLink::open()
{
    close();
    if (!m_navdataSocket.bind(m_config.localAddress, m_config.localNavdataPort)) {
        emit message(tr("Cannot bind the navdata socket to %1:%2: %3")
                         .arg(m_config.localAddress.toString())
                         .arg(m_config.localNavdataPort)
                         .arg(m_navdataSocket.errorString()));
        return;
    }
    m_atSocket.bind(m_config.localAddress, 0);
    startClock();
    m_encoder.reset();
    m_refMode = RefMode::Land;
    m_emergencyCycles = 0;
    m_gaz = 0.0;
    m_lastDemoRequest = -1.0;
    m_ackCleared = false;
    setState(LinkState::Connecting);
    requestNavdata();
    m_commandTimer.start();
}

void UdpDroneLink::close()
{
    m_commandTimer.stop();
    stopWatchingLoss();
    m_navdataSocket.close();
    m_atSocket.close();
    setState(LinkState::Closed);
}

void UdpDroneLink::takeOff()
{
    m_refMode = RefMode::TakeOff;
}

void UdpDroneLink::land()
{
    m_refMode = RefMode::Land;
    m_gaz = 0.0;
}

void UdpDroneLink::emergency()
{
    m_refMode = RefMode::Land;
    m_gaz = 0.0;
    m_emergencyCycles = kEmergencyCycles;
    sendCycle(); // at once, not at the next tick
}

void UdpDroneLink::setVerticalSpeed(double gaz)
{
    m_gaz = std::clamp(gaz, -1.0, 1.0);
}

void UdpDroneLink::requestNavdata()
{
    m_lastRequest = now();
    m_navdataSocket.writeDatagram(kNavdataPing, m_config.droneAddress, m_config.navdataPort);
}

void UdpDroneLink::readNavdata()
{
    while (m_navdataSocket.hasPendingDatagrams()) {
        const QNetworkDatagram datagram = m_navdataSocket.receiveDatagram();
        receiveDatagram(datagram.data());
    }
}

void UdpDroneLink::sendAt(const std::vector<std::string>& commands)
{
    for (const std::string& datagram : protocol::packDatagrams(commands))
        m_atSocket.writeDatagram(datagram.data(), qint64(datagram.size()), m_config.droneAddress,
                                 m_config.atPort);
    noteCommandsSent(commands.size());
}

void UdpDroneLink::sendCycle()
{
    std::vector<std::string> commands;
    const auto& sample = lastSample();
    if (sample) {
        const bool demoDue =
            m_lastDemoRequest < 0.0 ||
            (sample->state.bootstrap() && now() - m_lastDemoRequest > kDemoRequestRetrySeconds);
        if (demoDue) {
            commands.push_back(m_encoder.config(protocol::configkey::kNavdataDemo, "TRUE"));
            m_lastDemoRequest = now();
            m_ackCleared = false; // the new CONFIG is acknowledged again
            noteConfigSent();
        } else if (sample->state.commandAck() && !m_ackCleared) {
            commands.push_back(m_encoder.ctrl(protocol::CtrlMode::AckClear));
            m_ackCleared = true;
        }
        if (sample->state.comWatchdog())
            commands.push_back(m_encoder.comwdg());
    }
    if (m_emergencyCycles > 0) {
        --m_emergencyCycles;
        commands.push_back(m_encoder.ref(protocol::RefAction::EmergencyToggle));
    } else {
        commands.push_back(m_encoder.ref(m_refMode == RefMode::TakeOff
                                             ? protocol::RefAction::TakeOff
                                             : protocol::RefAction::Land));
    }
    commands.push_back(m_gaz == 0.0 ? m_encoder.hover()
                                    : m_encoder.pcmd(true, 0.0f, 0.0f, float(m_gaz), 0.0f));
    sendAt(commands);
    const double sinceLast = sample ? now() - sample->receiveTime : now();
    if (sinceLast * 1000.0 > m_config.retryPeriodMs &&
        (now() - m_lastRequest) * 1000.0 > m_config.retryPeriodMs)
        requestNavdata();
}

} // namespace ardrone::link
