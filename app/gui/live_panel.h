#pragma once
/// \file The Live drone panel: connect to an AR.Drone 2.0 over Wi-Fi (or to the emulator),
/// watch its telemetry, take off / land / emergency stop, and fly the handout's height
/// experiment with the workbench's P controller, recorded in the lab's MAT layout.
/// It sits in app/gui, not with the other panels in widgets/panels, because it owns and drives
/// app/link's DroneLink (Qt Network) and the built-in EmulatorServer, and widgets/ may not
/// include app/. It moves when the link does (the real-time flight engine will rework it).
#include "app/link/drone_link.h"

#include <QWidget>

#include <deque>
#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace ardrone::widgets {
class PlotWidget;
}

namespace ardrone::app {

class EmulatorServer;

class LivePanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePanel(QWidget* parent = nullptr);
    ~LivePanel() override;

    /// The current link (null when disconnected).
    link::DroneLink* droneLink() const { return m_link.get(); }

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
    void runExperiment();
    void onSample(const link::NavdataSample& sample);
    void onStateChanged(link::LinkState state);
    /// The link-state label: bold in the theme's error red while the link is lost.
    void styleLinkState();
    void refreshStatus();
    void refreshPlots();
    void applyPreset(int index);
    void showMessage(const QString& text);

    std::unique_ptr<link::DroneLink> m_link;
    std::unique_ptr<EmulatorServer> m_emulator;
    QObject* m_experiment = nullptr;

    QComboBox* m_target = nullptr;
    QLineEdit* m_address = nullptr;
    QSpinBox* m_navdataPort = nullptr;
    QSpinBox* m_atPort = nullptr;
    QPushButton* m_connect = nullptr;
    QLabel* m_linkState = nullptr;
    link::LinkState m_shownLinkState = link::LinkState::Closed;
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
    QLabel* m_messages = nullptr;
    widgets::PlotWidget* m_heightPlot = nullptr;
    widgets::PlotWidget* m_attitudePlot = nullptr;
    widgets::PlotWidget* m_velocityPlot = nullptr;

    struct Trace {
        std::vector<double> time, height, reference, phi, theta, psi, vx, vy, vz;
        void clear();
        void trimBefore(double t);
    } m_trace;
    std::vector<double> m_refTime, m_refValue;
    QTimer* m_plotTimer = nullptr;
};

} // namespace ardrone::app
