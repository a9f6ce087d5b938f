#pragma once
/// \file The emulator's network side: a fake AR.Drone on UDP (navdata and AT ports) around the
/// socket-free core/emulator/DroneEmulator, with injected faults for the link's tests.
#include "core/emulator/drone_emulator.h"
#include "core/protocol/drone_defaults.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QTimer>
#include <QUdpSocket>

#include <random>

namespace ardrone::app {

struct EmulatorServerConfig {
    QHostAddress bindAddress = QHostAddress::LocalHost;
    quint16 navdataPort = 5554;  ///< 0: any free port (tests)
    quint16 atPort = 5556;       ///< 0: any free port (tests)
    double lossPercent = 0.0;    ///< navdata packets dropped [%]
    double corruptPercent = 0.0; ///< navdata packets sent with a wrong checksum [%]
    int latencyMs = 0;           ///< every navdata packet leaves this much later [ms]
    double silentAfter = -1.0;   ///< stop sending navdata after this many seconds (< 0: never)
    int navdataPeriodMs = 65;    ///< demo navdata rate, about 15 Hz [ms]
    unsigned seed = 1;           ///< loss/corruption draws (fixed: reproducible runs)
    emulator::EmulatorConfig drone;
};

class EmulatorServer : public QObject {
    Q_OBJECT
public:
    explicit EmulatorServer(EmulatorServerConfig config, QObject* parent = nullptr);

    /// Binds both ports; false with errorString() set on failure.
    bool start();
    void stop();
    QString errorString() const { return m_error; }
    quint16 navdataPort() const { return m_navdataSocket.localPort(); }
    quint16 atPort() const { return m_atSocket.localPort(); }
    const emulator::DroneEmulator& drone() const { return m_drone; }
    /// Goes silent now (or speaks again): the fault test's "drone disappears".
    void setSilent(bool silent) { m_silent = silent; }
    /// Power-cycles the emulated drone (see DroneEmulator::reboot).
    void rebootDrone() { m_drone.reboot(); }
    std::uint64_t droppedPackets() const { return m_dropped; }
    std::uint64_t corruptedPackets() const { return m_corrupted; }

signals:
    void log(const QString& line);

private:
    double elapsed() const { return double(m_clock.nsecsElapsed()) * 1e-9; }
    void readNavdataPort();
    void readAtPort();
    void tick();
    void sendNavdata();
    void transmit(const QByteArray& packet);

    EmulatorServerConfig m_config;
    emulator::DroneEmulator m_drone;
    QUdpSocket m_navdataSocket;
    QUdpSocket m_atSocket;
    QTimer m_stepTimer;
    QTimer m_navdataTimer;
    QElapsedTimer m_clock;
    QHostAddress m_clientAddress;
    quint16 m_clientPort = 0;
    std::mt19937 m_random;
    std::uniform_real_distribution<double> m_uniform{0.0, 100.0};
    bool m_silent = false;
    std::uint64_t m_dropped = 0;
    std::uint64_t m_corrupted = 0;
    emulator::FlightPhase m_loggedPhase = emulator::FlightPhase::Landed;
    QString m_error;
};

} // namespace ardrone::app
