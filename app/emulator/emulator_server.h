#pragma once
/// \file The emulator's network side: a fake AR.Drone on UDP (navdata and AT ports), a thin shell
/// around core/emulator/EmulatorStation (which owns the drone and every injected fault). The
/// sockets and the station's clock run on a thread of their own, so a busy GUI thread does not
/// freeze the emulated drone; the public API is called from the thread that owns the server.
/// Both ports are bound exclusively (a port in use is an error naming it); the sockets are read
/// in bounded batches from their notifications and from the service timer, so no flood of any
/// content leaves them unread. AT commands are counted by sender ("address:port"); when a second
/// program commands the drone the log says "two programs are commanding this drone: ..." and
/// the navdata carries it (the emulator-only command-senders option).
#include "core/emulator/emulator_station.h"
#include "core/protocol/drone_defaults.h"

#include <QHostAddress>
#include <QObject>

#include <memory>
#include <string>

class QThread;

namespace ardrone::app {

struct EmulatorServerConfig {
    QHostAddress bindAddress = QHostAddress::LocalHost;
    quint16 navdataPort = 5554;  ///< 0: any free port (tests)
    quint16 atPort = 5556;       ///< 0: any free port (tests)
    double lossPercent = 0.0;    ///< navdata packets dropped [%]
    double corruptPercent = 0.0; ///< navdata packets sent with a wrong checksum [%]
    int latencyMs = 0;           ///< every navdata packet leaves this much later [ms]
    double silentAfter = -1.0;   ///< stop sending navdata after this many seconds (< 0: never)
    double rebootAfter = -1.0;   ///< the drone power-cycles after this many seconds (< 0: never)
    double deafAfter = -1.0;     ///< ignore every AT command after this many seconds (< 0: never)
    int navdataPeriodMs = 65;    ///< demo navdata rate, about 15 Hz [ms]
    unsigned seed = 1; ///< loss, corruption and altimeter draws (fixed: reproducible runs)
    /// What the drone flies (app/emulator/emulator_dynamics.h): "" the default identified
    /// model data/inner-loop-osc-mode2.json, "kit" the kit's ssH, or an identified model's file.
    std::string dynamics;
    emulator::EmulatorConfig drone; ///< its plant and altimeter noise are set from `dynamics`
};

/// The station's faults of a server configuration.
emulator::StationFaults stationFaults(const EmulatorServerConfig& config);

struct EmulatorShared;
class EmulatorWorker;

class EmulatorServer : public QObject {
    Q_OBJECT
public:
    /// Throws InputError for faults the station refuses; a model that cannot be read (see
    /// `dynamics`) makes start() fail, naming the file and field.
    explicit EmulatorServer(EmulatorServerConfig config, QObject* parent = nullptr);
    ~EmulatorServer() override;

    /// Binds both ports on the server's thread and starts it; false with errorString() set on
    /// failure.
    bool start();
    void stop();
    QString errorString() const { return m_error; }
    quint16 navdataPort() const { return m_navdataPort; }
    quint16 atPort() const { return m_atPort; }
    /// A copy of the emulated drone as it is now (taken under the station's lock).
    emulator::DroneEmulator droneSnapshot() const;
    /// Goes silent now (or speaks again): the fault test's "drone disappears".
    void setSilent(bool silent);
    /// Power-cycles the emulated drone (see DroneEmulator::reboot).
    void rebootDrone();
    std::uint64_t droppedPackets() const;
    std::uint64_t corruptedPackets() const;
    /// AT datagrams ignored because of deafAfter.
    std::uint64_t ignoredDatagrams() const;

signals:
    void log(const QString& line);

private:
    EmulatorServerConfig m_config;
    std::shared_ptr<EmulatorShared> m_shared;
    std::unique_ptr<QThread> m_thread;
    EmulatorWorker* m_worker = nullptr; ///< lives on m_thread, deleted when it finishes
    quint16 m_navdataPort = 0;
    quint16 m_atPort = 0;
    QString m_error;
    QString m_dynamicsError; ///< the model of `dynamics` could not be read
};

} // namespace ardrone::app
