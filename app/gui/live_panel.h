#pragma once
/// \file The Live drone panel: connect to an AR.Drone 2.0 over Wi-Fi (or to the emulator),
/// watch its telemetry, take off / land / emergency stop, and fly the handout's height
/// experiment with the workbench's P controller, recorded in the lab's MAT layout.
/// The flight itself (commands, controller, watchdog, recording, timing) runs in app/link's
/// FlightSession on its own thread: the panel only sends requests and shows its events and
/// snapshots, so a busy window never holds the drone's commands. It sits in app/gui, not in
/// widgets/panels, because it drives app/link and the built-in EmulatorServer (widgets/ may not
/// include app/).
#include "app/gui/live_trace.h"
#include "app/link/flight_session.h"

#include <QWidget>

#include <limits>
#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTimer;

namespace ardrone::widgets {
class PlotWidget;
class AlignedPlots;
} // namespace ardrone::widgets

namespace ardrone::app {

class EmulatorServer;

class LivePanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePanel(QWidget* parent = nullptr);
    ~LivePanel() override;

    /// The current flight session (null when disconnected).
    link::FlightSession* flightSession() const { return m_session.get(); }
    /// The plan Run experiment flies, from the experiment box (InputError on bad steps); a
    /// Table 1 experiment's recording is named as the course's flights ("height_step_..-live-").
    flight::ExperimentPlan experimentPlan() const;

signals:
    /// A recording was finalized (MAT file path): open it in Experiments / Identification.
    void recordingFinished(const QString& matPath);

public slots:
    void connectToDrone();
    void disconnectFromDrone();
    void emergencyStop();
    /// Esc: abort the running experiment and land.
    void abortExperiment();

protected:
    void changeEvent(QEvent* event) override;

private:
    QWidget* buildConnectionBox();
    QWidget* buildFlightBox();
    QWidget* buildExperimentBox();
    /// Take off, Land, Run, Stop and land, EMERGENCY STOP and the message line: pinned below
    /// the scrolled settings, in view at any window size down to 1024x640.
    QWidget* buildCommandBar();
    void runExperiment();
    void onSample(const flight::NavdataSample& sample);
    void onStateChanged(flight::LinkState state);
    void onExperimentFinished(const flight::FlightOutcome& outcome);
    void onExperimentRejected(const QString& reason);
    void endExperiment();
    /// Closes the session; its queued events (a final outcome) are shown before it goes.
    void closeSession();
    /// The link-state label: bold in the theme's error red while the link is lost, commands do
    /// not arrive or a second program commands the drone (flight::linkNeedsAttention).
    void styleLinkState();
    void refreshStatus();
    void refreshPlots();
    void applyPreset(int index);
    /// The message line; `alert` in the theme's error red. The message it replaces moves to
    /// the history below it, unless that one was `transient` (a hint, "Connecting ...").
    void showMessage(const QString& text, bool alert = false, bool transient = false);
    void styleMessages();
    /// An engine alert (FlightMessage::alert); with EMERGENCY STOP offered when asked.
    void showAlert(const QString& text, bool offerEmergency);

    std::unique_ptr<link::FlightSession> m_session;
    std::unique_ptr<EmulatorServer> m_emulator;
    bool m_experimentActive = false; ///< requested and not yet finished or rejected

    QComboBox* m_target = nullptr;
    QLineEdit* m_address = nullptr;
    QSpinBox* m_navdataPort = nullptr;
    QSpinBox* m_atPort = nullptr;
    bool m_portsOfBuiltIn = false; ///< the port boxes show the built-in emulator's ports
    QPushButton* m_connect = nullptr;
    QLabel* m_linkState = nullptr;
    flight::LinkState m_shownLinkState = flight::LinkState::Closed;
    QLabel* m_quality = nullptr;
    QLabel* m_flight = nullptr;
    QLabel* m_battery = nullptr;
    QLabel* m_altitude = nullptr;
    QPushButton* m_takeOff = nullptr;
    QPushButton* m_land = nullptr;
    QPushButton* m_emergency = nullptr;
    QComboBox* m_preset = nullptr;
    QDoubleSpinBox* m_kp = nullptr;
    QLineEdit* m_steps = nullptr;
    QDoubleSpinBox* m_duration = nullptr;
    QDoubleSpinBox* m_maxHeight = nullptr;
    QDoubleSpinBox* m_maxCommand = nullptr;
    QLineEdit* m_recordingFolder = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_stop = nullptr;
    QLabel* m_timing = nullptr; ///< the last flight's controller and command timing
    QLabel* m_messages = nullptr;
    bool m_messageIsAlert = false;
    bool m_messageIsTransient = true;
    QLabel* m_historyLabel = nullptr;                ///< the earlier messages, newest first
    std::vector<std::pair<QString, bool>> m_history; ///< (text, alert)
    QString m_connectingText; ///< replaced by "Streaming ..." when navdata flows
    widgets::PlotWidget* m_heightPlot = nullptr;
    widgets::PlotWidget* m_attitudePlot = nullptr;
    widgets::PlotWidget* m_velocityPlot = nullptr;
    widgets::AlignedPlots* m_alignedPlots = nullptr;

    LiveTrace m_trace;
    double m_reference = std::numeric_limits<double>::quiet_NaN(); ///< the running experiment's
                                                                   ///< h_ref, NaN when none [m]
    /// The engine time the plots' t = 0 is at: Connect, then each experiment's first tick (its
    /// steps then sit at their own times, 5 s and 15 s, as in the recording) [s].
    double m_timeOrigin = 0.0;
    bool m_originPending = false; ///< the next controller tick starts an experiment's clock
    /// Moves the plots' t = 0 to `origin` (the samples so far with it) and names it.
    void setTimeOrigin(double origin, bool experiment);
    /// The three plots' axis labels, the time axis named `time`.
    void labelAxes(const QString& time);
    QTimer* m_plotTimer = nullptr;
};

} // namespace ardrone::app
