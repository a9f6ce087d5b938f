#pragma once
/// \file The flight engine (core/flight) on its own thread, for the Live drone panel and the
/// `fly` command. The engine thread owns the UDP sockets, a steady clock and a precise timer
/// re-armed to the engine's next absolute deadline, so the 30 ms command stream, the k_p ticks
/// and the loss watchdog keep their period whatever the GUI thread does. The GUI only sends
/// requests (queued to the engine thread) and receives events (queued back) and snapshots.
#include "core/flight/flight_engine.h"
#include "core/protocol/drone_defaults.h"

#include <QHostAddress>
#include <QObject>
#include <QString>

#include <memory>

class QThread;

namespace ardrone::link {

class FlightWorker;

/// Where the drone is and where the workbench listens.
struct UdpLinkConfig {
    QHostAddress droneAddress = QHostAddress(QString::fromLatin1(protocol::kDefaultDroneAddress));
    quint16 navdataPort = protocol::kNavdataPort;      ///< drone's navdata port (UDP)
    quint16 atPort = protocol::kAtPort;                ///< drone's AT command port (UDP)
    QHostAddress localAddress = QHostAddress::AnyIPv4; ///< local binding, explicit
    quint16 localNavdataPort = 0; ///< 0: any free port (the drone answers the sender's port)
    flight::LinkConfig link;      ///< command period, loss timeout, retries
};

/// "streaming", ... as a QString.
QString linkStateText(flight::LinkState state);

class FlightSession : public QObject {
    Q_OBJECT
public:
    explicit FlightSession(UdpLinkConfig config, QObject* parent = nullptr);
    /// Lands (the command goes out before the thread stops) and stops the engine thread.
    ~FlightSession() override;

    /// Starts the engine thread and binds the sockets; false (with openError()) when a socket
    /// cannot be bound. Returns after the engine thread has opened the link.
    bool open();
    /// Lands, closes the link and stops the engine thread (returns when it has stopped).
    void close();
    bool isOpen() const { return m_thread != nullptr; }

    // Requests, queued to the engine thread; they reach the drone within one command period.
    void takeOff();
    void land();
    void emergency();
    /// An invalid plan comes back as experimentRejected(reason).
    void startExperiment(const flight::ExperimentPlan& plan);
    void abortExperiment(const QString& reason);

    /// A thread-safe copy of the engine's state now.
    flight::FlightSnapshot snapshot() const;
    const UdpLinkConfig& config() const { return m_config; }
    /// The local port navdata arrives on (after open()).
    quint16 boundNavdataPort() const { return m_boundNavdataPort; }
    /// The local port AT commands leave from (after open()).
    quint16 boundAtPort() const { return m_boundAtPort; }
    /// Why the last open() failed ("" after a successful one).
    const QString& openError() const { return m_openError; }
    /// "from local UDP port 40001 to 127.0.0.1:5556": where our AT commands go (after open()).
    QString commandPath() const;

signals:
    void sampleReceived(const ardrone::flight::NavdataSample& sample);
    void controlStep(const ardrone::flight::ControlRecord& record);
    void stateChanged(ardrone::flight::LinkState state);
    void message(const QString& text);
    /// The drone does not do what we asked, another program commands it, or the recording
    /// failed (FlightMessage::alert); `offerEmergency` when EMERGENCY STOP is the way out.
    void alert(const QString& text, bool offerEmergency);
    void experimentRejected(const QString& reason);
    void experimentFinished(const ardrone::flight::FlightOutcome& outcome);

private:
    void dispatch(const std::vector<flight::FlightEvent>& events);

    UdpLinkConfig m_config;
    QThread* m_thread = nullptr;
    FlightWorker* m_worker = nullptr; ///< lives in m_thread
    quint16 m_boundNavdataPort = 0;
    quint16 m_boundAtPort = 0;
    QString m_openError;
};

} // namespace ardrone::link

Q_DECLARE_METATYPE(ardrone::flight::NavdataSample)
Q_DECLARE_METATYPE(ardrone::flight::ControlRecord)
Q_DECLARE_METATYPE(ardrone::flight::LinkState)
Q_DECLARE_METATYPE(ardrone::flight::FlightOutcome)
Q_DECLARE_METATYPE(std::vector<ardrone::flight::FlightEvent>)
