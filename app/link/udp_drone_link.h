#pragma once
#include "app/link/drone_link.h"
#include "core/protocol/at_commands.h"
#include "core/protocol/drone_defaults.h"

#include <QHostAddress>
#include <QUdpSocket>

namespace ardrone::link {

/// Where the drone is and where the workbench listens.
struct UdpLinkConfig {
    QHostAddress droneAddress = QHostAddress(QString::fromLatin1(protocol::kDefaultDroneAddress));
    quint16 navdataPort = 5554;                        ///< drone's navdata port (UDP)
    quint16 atPort = 5556;                             ///< drone's AT command port (UDP)
    QHostAddress localAddress = QHostAddress::AnyIPv4; ///< local binding, explicit
    quint16 localNavdataPort = 0; ///< 0: any free port (the drone answers the sender's port)
    int commandPeriodMs = protocol::kCommandPeriodMs; ///< AT commands are repeated this often [ms]
    int retryPeriodMs = 250; ///< re-request navdata after this long without packets [ms]
};

/// The real link: navdata handshake (ping, bootstrap, CONFIG navdata_demo, ACK clear), the
/// current REF and PCMD every 30 ms, COMWDG when the drone reports its watchdog. A drone that
/// reports bootstrap mode again (it rebooted) is asked for demo navdata again.
class UdpDroneLink : public DroneLink {
    Q_OBJECT
public:
    explicit UdpDroneLink(UdpLinkConfig config = {}, QObject* parent = nullptr);

    void open() override;
    void close() override;
    void takeOff() override;
    void land() override;
    void emergency() override;
    void setVerticalSpeed(double gaz) override;

    const UdpLinkConfig& config() const { return m_config; }
    /// The local port navdata arrives on (after open()).
    quint16 boundNavdataPort() const { return m_navdataSocket.localPort(); }

private:
    void readNavdata();
    void sendCycle();
    void requestNavdata();
    void sendAt(const std::vector<std::string>& commands);

    enum class RefMode { Land, TakeOff };

    UdpLinkConfig m_config;
    QUdpSocket m_navdataSocket;
    QUdpSocket m_atSocket;
    QTimer m_commandTimer;
    protocol::AtCommandEncoder m_encoder;
    RefMode m_refMode = RefMode::Land;
    int m_emergencyCycles = 0; ///< cycles left with the emergency bit set (rising edge)
    double m_gaz = 0.0;
    double m_lastDemoRequest = -1.0; ///< [s] on the link clock; < 0 = not sent since open()
    bool m_ackCleared = false;
    double m_lastRequest = -1.0;
};

} // namespace ardrone::link
