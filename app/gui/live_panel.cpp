#include "app/gui/live_panel.h"

#include "app/emulator/emulator_server.h"
#include "core/common/error.h"
#include "core/experiment/step_experiments.h"
#include "core/flight/flight_summary.h"
#include "core/protocol/drone_defaults.h"
#include "widgets/common/message_colors.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/plot/plot_widget.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QShortcut>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ardrone::app {

namespace {
constexpr double kPlotWindow = 60.0; ///< seconds of telemetry kept on the plots [s]
constexpr int kPlotRefreshMs = 100;  ///< plots redraw at 10 Hz, not per packet [ms]
constexpr int kControlsWidth = 360;  ///< the column of controls left of the plots [px]
constexpr double kDegreesPerRadian = 180.0 / M_PI;

enum Target { RealDrone, BuiltInEmulator, ExternalEmulator };

QDoubleSpinBox* spin(double min, double max, double value, double step, int decimals,
                     const QString& suffix, const QString& tip)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSingleStep(step);
    box->setValue(value);
    box->setSuffix(suffix);
    box->setToolTip(tip);
    return box;
}

widgets::Series namedSeries(const QString& name, Qt::PenStyle penStyle = Qt::SolidLine)
{
    widgets::Series series;
    series.name = name;
    series.penStyle = penStyle;
    return series;
}

QString controlStateText(const flight::NavdataSample& sample)
{
    if (sample.state.emergency())
        return QObject::tr("EMERGENCY (motors cut)");
    if (!sample.demo)
        return QObject::tr("bootstrap (no telemetry yet)");
    switch (sample.demo->controlState()) {
    case protocol::ControlState::Landed:
        return QObject::tr("landed");
    case protocol::ControlState::TakingOff:
        return QObject::tr("taking off");
    case protocol::ControlState::Flying:
        return QObject::tr("flying");
    case protocol::ControlState::Hovering:
        return QObject::tr("hovering");
    case protocol::ControlState::Landing:
        return QObject::tr("landing");
    default:
        return QObject::tr("state %1").arg(int(sample.demo->ctrlState));
    }
}
} // namespace

void LivePanel::Trace::clear()
{
    for (auto* v : {&time, &height, &reference, &phi, &theta, &psi, &vx, &vy, &vz})
        v->clear();
}

void LivePanel::Trace::trimBefore(double t)
{
    const auto first = std::lower_bound(time.begin(), time.end(), t) - time.begin();
    if (first == 0)
        return;
    for (auto* v : {&time, &height, &reference, &phi, &theta, &psi, &vx, &vy, &vz})
        v->erase(v->begin(), v->begin() + first);
}

LivePanel::LivePanel(QWidget* parent) : QWidget(parent)
{
    auto* controls = new QVBoxLayout;
    controls->addWidget(buildConnectionBox());
    controls->addWidget(buildFlightBox());
    controls->addWidget(buildExperimentBox());
    m_messages = new QLabel(tr("Not connected. To fly the real drone, join its Wi-Fi network "
                               "(ardrone2_xxxx); it is at 192.168.1.1."));
    m_messages->setWordWrap(true);
    m_messages->setObjectName(QStringLiteral("liveMessages"));
    controls->addWidget(m_messages);
    controls->addStretch(1);
    auto* controlsWidget = new QWidget;
    controlsWidget->setLayout(controls);
    // Scrolls on a small screen (1280x720) instead of making the whole window taller.
    QScrollArea* controlsScroll = widgets::sidePanelScrollArea(controlsWidget);
    controlsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    controlsScroll->setFixedWidth(kControlsWidth +
                                  controlsScroll->verticalScrollBar()->sizeHint().width());

    m_heightPlot = new widgets::PlotWidget;
    m_heightPlot->setObjectName(QStringLiteral("liveHeightPlot"));
    m_heightPlot->setTitle(tr("Height"));
    m_heightPlot->setExportName(QStringLiteral("live-flight-height"));
    m_heightPlot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                                {tr("Height h"), QStringLiteral("m")});
    m_heightPlot->addSeries(namedSeries(tr("h (navdata)")));
    m_heightPlot->addSeries(namedSeries(tr("h_ref"), Qt::DashLine));
    m_attitudePlot = new widgets::PlotWidget;
    m_attitudePlot->setTitle(tr("Attitude"));
    m_attitudePlot->setExportName(QStringLiteral("live-flight-attitude"));
    m_attitudePlot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                                  {tr("Angle"), QStringLiteral("deg")});
    for (const QString& name : {tr("roll phi"), tr("pitch theta"), tr("yaw psi")})
        m_attitudePlot->addSeries(namedSeries(name));
    m_velocityPlot = new widgets::PlotWidget;
    m_velocityPlot->setTitle(tr("Velocities"));
    m_velocityPlot->setExportName(QStringLiteral("live-flight-velocities"));
    m_velocityPlot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                                  {tr("Velocity"), QStringLiteral("m/s")});
    for (const QString& name : {tr("vx"), tr("vy"), tr("vz")})
        m_velocityPlot->addSeries(namedSeries(name));

    auto* plots = new QVBoxLayout;
    m_timing = new QLabel(tr("Last flight timing: no flight yet."));
    m_timing->setObjectName(QStringLiteral("liveTiming"));
    m_timing->setWordWrap(true);
    m_timing->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_timing->setToolTip(tr("How late the flight engine ran the k_p ticks (Ts = 65 ms) and the "
                            "30 ms AT-command cycles against their absolute deadlines, and the "
                            "longest silence between two command datagrams"));
    // Above the plots: always in view, whatever the height of the controls column.
    plots->addWidget(m_timing);
    plots->addWidget(m_heightPlot, 2);
    plots->addWidget(m_attitudePlot, 1);
    plots->addWidget(m_velocityPlot, 1);

    auto* layout = new QHBoxLayout(this);
    layout->addWidget(controlsScroll);
    layout->addLayout(plots, 1);

    m_plotTimer = new QTimer(this);
    m_plotTimer->setInterval(kPlotRefreshMs);
    connect(m_plotTimer, &QTimer::timeout, this, [this] {
        refreshStatus();
        refreshPlots();
    });

    auto* emergencyShortcut = new QShortcut(QKeySequence(tr("Ctrl+Space")), this);
    emergencyShortcut->setContext(Qt::WindowShortcut);
    emergencyShortcut->setWhatsThis(tr("Emergency stop: cut the motors"));
    connect(emergencyShortcut, &QShortcut::activated, this, &LivePanel::emergencyStop);
    auto* abortShortcut = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    abortShortcut->setContext(Qt::WindowShortcut);
    abortShortcut->setWhatsThis(tr("Stop the experiment and land"));
    connect(abortShortcut, &QShortcut::activated, this, &LivePanel::abortExperiment);
    onStateChanged(flight::LinkState::Closed);
}

LivePanel::~LivePanel()
{
    // The session lands the drone as it closes; its signals no longer reach this panel.
    if (m_session)
        m_session->disconnect(this);
    m_session.reset();
    if (m_emulator)
        m_emulator->stop();
}

QWidget* LivePanel::buildConnectionBox()
{
    auto* box = new QGroupBox(tr("Connection"));
    auto* form = new QFormLayout(box);
    m_target = new QComboBox;
    m_target->setObjectName(QStringLiteral("liveTarget"));
    m_target->addItems({tr("AR.Drone 2.0 over Wi-Fi"), tr("Built-in emulator"),
                        tr("Emulator (ardrone-lab emulate)")});
    m_target->setToolTip(tr("What to connect to. The built-in emulator flies the kit's vertical "
                            "model inside the workbench."));
    m_address = new QLineEdit(QString::fromLatin1(protocol::kDefaultDroneAddress));
    m_address->setObjectName(QStringLiteral("liveAddress"));
    m_address->setToolTip(tr("The drone's IP address (192.168.1.1 on its own Wi-Fi)"));
    m_navdataPort = new QSpinBox;
    m_navdataPort->setObjectName(QStringLiteral("liveNavdataPort"));
    m_navdataPort->setRange(1, 65535);
    m_navdataPort->setValue(protocol::kNavdataPort);
    m_navdataPort->setToolTip(tr("The drone's navdata UDP port"));
    m_atPort = new QSpinBox;
    m_atPort->setObjectName(QStringLiteral("liveAtPort"));
    m_atPort->setRange(1, 65535);
    m_atPort->setValue(protocol::kAtPort);
    m_atPort->setToolTip(tr("The drone's AT-command UDP port"));
    connect(m_target, &QComboBox::currentIndexChanged, this, [this](int index) {
        m_address->setText(index == RealDrone ? QString::fromLatin1(protocol::kDefaultDroneAddress)
                                              : QStringLiteral("127.0.0.1"));
        m_address->setEnabled(index != BuiltInEmulator);
        m_navdataPort->setEnabled(index != BuiltInEmulator);
        m_atPort->setEnabled(index != BuiltInEmulator);
    });
    m_connect = new QPushButton(tr("Connect"));
    m_connect->setObjectName(QStringLiteral("liveConnect"));
    m_connect->setToolTip(tr("Open the link to the target (navdata in, AT commands out); "
                             "pressed again, close it"));
    connect(m_connect, &QPushButton::clicked, this, [this] {
        if (m_session)
            disconnectFromDrone();
        else
            connectToDrone();
    });
    m_linkState = new QLabel;
    m_linkState->setObjectName(QStringLiteral("liveLinkState"));
    m_quality = new QLabel;
    m_quality->setToolTip(tr("Navdata packets per second, packets lost or rejected, and the "
                             "CONFIG-to-acknowledgement round trip"));
    form->addRow(tr("Target"), m_target);
    form->addRow(tr("Address"), m_address);
    form->addRow(tr("Navdata port"), m_navdataPort);
    form->addRow(tr("AT port"), m_atPort);
    form->addRow(m_connect);
    form->addRow(tr("Link"), m_linkState);
    form->addRow(tr("Quality"), m_quality);
    return box;
}

QWidget* LivePanel::buildFlightBox()
{
    auto* box = new QGroupBox(tr("Flight"));
    auto* form = new QFormLayout(box);
    m_flight = new QLabel(QStringLiteral("-"));
    m_battery = new QLabel(QStringLiteral("-"));
    m_altitude = new QLabel(QStringLiteral("-"));
    m_altitude->setObjectName(QStringLiteral("liveAltitude"));
    m_battery->setObjectName(QStringLiteral("liveBattery"));
    form->addRow(tr("State"), m_flight);
    form->addRow(tr("Battery"), m_battery);
    form->addRow(tr("Altitude"), m_altitude);
    auto* buttons = new QHBoxLayout;
    m_takeOff = new QPushButton(tr("Take off"));
    m_land = new QPushButton(tr("Land"));
    m_takeOff->setObjectName(QStringLiteral("liveTakeOff"));
    m_land->setObjectName(QStringLiteral("liveLand"));
    m_takeOff->setToolTip(tr("Take off and hover in place"));
    m_land->setToolTip(tr("Land gently where the drone is"));
    connect(m_takeOff, &QPushButton::clicked, this, [this] {
        if (m_session)
            m_session->takeOff();
    });
    connect(m_land, &QPushButton::clicked, this, [this] {
        if (m_session)
            m_session->land();
    });
    buttons->addWidget(m_takeOff);
    buttons->addWidget(m_land);
    form->addRow(buttons);
    m_emergency = new QPushButton(tr("EMERGENCY STOP  (Ctrl+Space)"));
    m_emergency->setStyleSheet(
        QStringLiteral(
            "QPushButton { background: %1; color: white; font-weight: bold; padding: 8px; }")
            .arg(widgets::emergencyButtonColor().name()));
    m_emergency->setToolTip(tr("Cuts the motors at once: the drone falls. Always available."));
    connect(m_emergency, &QPushButton::clicked, this, &LivePanel::emergencyStop);
    form->addRow(m_emergency);
    return box;
}

QWidget* LivePanel::buildExperimentBox()
{
    auto* box = new QGroupBox(tr("Height experiment (k_p at Ts = 0.065 s)"));
    auto* form = new QFormLayout(box);
    m_preset = new QComboBox;
    m_preset->setObjectName(QStringLiteral("livePreset"));
    for (const auto& row : experiment::table1())
        m_preset->addItem(tr("Table 1: k_p %1, +%2 m at 15 s").arg(row.kp).arg(row.secondStep));
    m_preset->addItem(tr("Custom"));
    m_preset->setToolTip(tr("A row of the handout's Table 1 (fills k_p and the steps), or "
                            "Custom to type your own"));
    m_kp = spin(0.05, 10.0, 0.5, 0.1, 2, QString(), tr("Proportional height gain k_p [(m/s)/m]"));
    m_kp->setObjectName(QStringLiteral("liveKp"));
    m_steps = new QLineEdit;
    m_steps->setObjectName(QStringLiteral("liveSteps"));
    m_steps->setToolTip(tr("Reference steps as time:height, e.g. 5:1.0,15:0.25. The first sets "
                           "the height [m], later ones add to it; before the first, the drone "
                           "holds where it started."));
    m_duration = spin(1.0, 300.0, 30.0, 1.0, 1, tr(" s"), tr("Experiment length [s]"));
    m_duration->setObjectName(QStringLiteral("liveDuration"));
    m_maxHeight = spin(0.5, 5.0, 2.5, 0.1, 2, tr(" m"), tr("Abort and land above this height [m]"));
    m_maxCommand = spin(0.05, 1.0, 1.0, 0.05, 2, QString(),
                        tr("Largest |vertical-speed command| sent [normalized, 1 = 0.7 m/s]"));
    m_recordingFolder =
        new QLineEdit(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                      QStringLiteral("/ardrone-lab"));
    m_recordingFolder->setObjectName(QStringLiteral("liveRecordingFolder"));
    m_recordingFolder->setToolTip(tr("Recordings go here: CSV while flying, MAT at the end"));
    connect(m_preset, &QComboBox::currentIndexChanged, this, &LivePanel::applyPreset);
    applyPreset(0);
    form->addRow(tr("Preset"), m_preset);
    form->addRow(tr("k_p"), m_kp);
    form->addRow(tr("Steps"), m_steps);
    form->addRow(tr("Duration"), m_duration);
    form->addRow(tr("Max height"), m_maxHeight);
    form->addRow(tr("Max |command|"), m_maxCommand);
    form->addRow(tr("Record to"), m_recordingFolder);
    auto* buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("Run experiment"));
    m_stop = new QPushButton(tr("Stop and land (Esc)"));
    m_run->setObjectName(QStringLiteral("liveRun"));
    m_stop->setObjectName(QStringLiteral("liveStop"));
    m_run->setToolTip(tr("Fly the steps with the proportional height controller k_p and "
                         "record the flight; it opens in Experiments when it ends"));
    m_stop->setToolTip(tr("Abort the experiment: stop the steps and land (Esc)"));
    connect(m_run, &QPushButton::clicked, this, &LivePanel::runExperiment);
    connect(m_stop, &QPushButton::clicked, this, &LivePanel::abortExperiment);
    buttons->addWidget(m_run);
    buttons->addWidget(m_stop);
    form->addRow(buttons);
    return box;
}

void LivePanel::applyPreset(int index)
{
    const auto& rows = experiment::table1();
    if (index < 0 || index >= int(rows.size()))
        return;
    m_kp->setValue(rows[std::size_t(index)].kp);
    m_steps->setText(QString::fromStdString(
        experiment::formatSteps(experiment::table1Steps(rows[std::size_t(index)]))));
}

void LivePanel::showMessage(const QString& text)
{
    m_messages->setText(text);
}

void LivePanel::connectToDrone()
{
    disconnectFromDrone();
    link::UdpLinkConfig config;
    const int target = m_target->currentIndex();
    if (target == BuiltInEmulator) {
        EmulatorServerConfig emulatorConfig;
        emulatorConfig.navdataPort = 0;
        emulatorConfig.atPort = 0;
        m_emulator = std::make_unique<EmulatorServer>(emulatorConfig);
        if (!m_emulator->start()) {
            showMessage(
                tr("The built-in emulator did not start: %1").arg(m_emulator->errorString()));
            m_emulator.reset();
            return;
        }
        config.droneAddress = QHostAddress::LocalHost;
        config.localAddress = QHostAddress::LocalHost;
        config.navdataPort = m_emulator->navdataPort();
        config.atPort = m_emulator->atPort();
    } else {
        config.droneAddress = QHostAddress(m_address->text().trimmed());
        if (config.droneAddress.isNull()) {
            showMessage(tr("'%1' is not an IP address").arg(m_address->text()));
            return;
        }
        if (config.droneAddress.isLoopback())
            config.localAddress = QHostAddress::LocalHost;
        config.navdataPort = quint16(m_navdataPort->value());
        config.atPort = quint16(m_atPort->value());
    }
    m_session = std::make_unique<link::FlightSession>(config);
    connect(m_session.get(), &link::FlightSession::sampleReceived, this, &LivePanel::onSample);
    connect(m_session.get(), &link::FlightSession::controlStep, this,
            [this](const flight::ControlRecord& record) { m_reference = record.reference; });
    connect(m_session.get(), &link::FlightSession::stateChanged, this, &LivePanel::onStateChanged);
    connect(m_session.get(), &link::FlightSession::message, this, &LivePanel::showMessage);
    connect(m_session.get(), &link::FlightSession::experimentRejected, this,
            &LivePanel::onExperimentRejected);
    connect(m_session.get(), &link::FlightSession::experimentFinished, this,
            &LivePanel::onExperimentFinished);
    m_trace.clear();
    m_reference = std::numeric_limits<double>::quiet_NaN();
    if (!m_session->open()) {
        disconnectFromDrone(); // open() showed why in the messages
        return;
    }
    m_plotTimer->start();
    showMessage(tr("Connecting to %1 ...").arg(config.droneAddress.toString()));
}

void LivePanel::closeSession()
{
    if (!m_session)
        return;
    m_session->close();
    // close() aborted a running experiment: deliver its outcome (recording, timing) now.
    QCoreApplication::sendPostedEvents(m_session.get(), QEvent::MetaCall);
    m_session.reset();
    if (m_experimentActive)
        endExperiment();
}

void LivePanel::disconnectFromDrone()
{
    closeSession(); // lands (the command goes out before the engine thread stops)
    if (m_emulator) {
        m_emulator->stop();
        m_emulator.reset();
    }
    m_plotTimer->stop();
    onStateChanged(flight::LinkState::Closed);
}

void LivePanel::emergencyStop()
{
    if (m_session)
        m_session->emergency(); // the engine aborts a running experiment first
    showMessage(tr("EMERGENCY: motors cut."));
}

void LivePanel::abortExperiment()
{
    if (!m_session)
        return;
    if (m_experimentActive)
        m_session->abortExperiment(tr("stopped by the user"));
    else
        m_session->land();
}

flight::ExperimentPlan LivePanel::experimentPlan() const
{
    flight::ExperimentPlan plan;
    plan.controller.kp = m_kp->value();
    plan.controller.steps = experiment::parseSteps(m_steps->text().toStdString(), "steps");
    plan.controller.duration = m_duration->value();
    plan.controller.limits.maxHeight = m_maxHeight->value();
    plan.controller.limits.maxCommand = m_maxCommand->value();
    const QString folder = m_recordingFolder->text().trimmed();
    if (!folder.isEmpty()) {
        QDir().mkpath(folder);
        const QString stamp =
            QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
        plan.recordingBase =
            QDir(folder)
                .filePath(QStringLiteral("live_%1_kp%2").arg(stamp).arg(m_kp->value()))
                .toStdString();
    }
    return plan;
}

void LivePanel::runExperiment()
{
    if (!m_session || m_experimentActive)
        return;
    flight::ExperimentPlan plan;
    try {
        plan = experimentPlan();
    } catch (const std::exception& error) {
        showMessage(QString::fromStdString(error.what()));
        return;
    }
    m_experimentActive = true;
    m_run->setEnabled(false);
    m_session->startExperiment(plan); // a bad plan comes back as experimentRejected
}

void LivePanel::endExperiment()
{
    m_experimentActive = false;
    m_reference = std::numeric_limits<double>::quiet_NaN();
    m_run->setEnabled(m_shownLinkState == flight::LinkState::Streaming && m_session);
}

void LivePanel::onExperimentRejected(const QString& reason)
{
    endExperiment();
    showMessage(tr("Experiment not started: %1").arg(reason));
}

void LivePanel::onExperimentFinished(const flight::FlightOutcome& outcome)
{
    endExperiment();
    QStringList lines{
        tr("Last flight timing (%1 controller samples):").arg(outcome.controllerSamples)};
    for (const std::string& line : flight::timingLines(outcome.timing))
        lines << QStringLiteral("- ") + QString::fromStdString(line);
    m_timing->setText(lines.join(QLatin1Char('\n')));
    showMessage(
        outcome.aborted
            ? tr("Experiment aborted: %1. Landing.").arg(QString::fromStdString(outcome.reason))
            : tr("Experiment finished. Landing."));
    if (!outcome.recordedFile.empty())
        emit recordingFinished(QString::fromStdString(outcome.recordedFile));
}

void LivePanel::onSample(const flight::NavdataSample& sample)
{
    m_trace.time.push_back(sample.receiveTime);
    const protocol::NavdataDemo demo = sample.demo.value_or(protocol::NavdataDemo{});
    m_trace.height.push_back(demo.altitudeM());
    m_trace.phi.push_back(demo.phiRad() * kDegreesPerRadian);
    m_trace.theta.push_back(demo.thetaRad() * kDegreesPerRadian);
    m_trace.psi.push_back(demo.psiRad() * kDegreesPerRadian);
    m_trace.vx.push_back(demo.vxMps());
    m_trace.vy.push_back(demo.vyMps());
    m_trace.vz.push_back(demo.vzMps());
    m_trace.reference.push_back(m_reference);
}

void LivePanel::onStateChanged(flight::LinkState state)
{
    const bool open = state != flight::LinkState::Closed;
    m_linkState->setText(link::linkStateText(state));
    m_shownLinkState = state;
    styleLinkState();
    m_connect->setText(open ? tr("Disconnect") : tr("Connect"));
    m_takeOff->setEnabled(open);
    m_land->setEnabled(open);
    m_run->setEnabled(state == flight::LinkState::Streaming && !m_experimentActive);
    if (state == flight::LinkState::Lost && m_session)
        showMessage(tr("Link lost: no navdata for %1 ms. A running experiment was aborted.")
                        .arg(std::lround(m_session->config().link.lossTimeout * 1000.0)));
}

void LivePanel::styleLinkState()
{
    m_linkState->setStyleSheet(m_shownLinkState == flight::LinkState::Lost
                                   ? QStringLiteral("color: %1; font-weight: bold;")
                                         .arg(widgets::errorTextColor(palette()).name())
                                   : QString());
}

void LivePanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        styleLinkState(); // the "link lost" red follows the theme
}

void LivePanel::refreshStatus()
{
    if (!m_session)
        return;
    const flight::FlightSnapshot snapshot = m_session->snapshot();
    const flight::LinkStatistics& stats = snapshot.statistics;
    m_quality->setText(tr("%1 packets/s, %2 % lost, %3 ms")
                           .arg(stats.packetRate, 0, 'f', 1)
                           .arg(stats.lossPercent, 0, 'f', 1)
                           .arg(stats.latencyMs, 0, 'f', 1));
    const auto& sample = snapshot.lastSample;
    if (!sample)
        return;
    m_flight->setText(controlStateText(*sample));
    if (sample->demo) {
        m_battery->setText(tr("%1 %").arg(sample->demo->batteryPercent) +
                           (sample->state.lowBattery() ? tr(" (low)") : QString()));
        m_altitude->setText(tr("%1 m").arg(sample->demo->altitudeM(), 0, 'f', 3));
    }
}

void LivePanel::refreshPlots()
{
    if (m_trace.time.empty())
        return;
    m_trace.trimBefore(m_trace.time.back() - kPlotWindow);
    m_heightPlot->setSeriesData(0, m_trace.time, m_trace.height);
    m_heightPlot->setSeriesData(1, m_trace.time, m_trace.reference);
    m_attitudePlot->setSeriesData(0, m_trace.time, m_trace.phi);
    m_attitudePlot->setSeriesData(1, m_trace.time, m_trace.theta);
    m_attitudePlot->setSeriesData(2, m_trace.time, m_trace.psi);
    m_velocityPlot->setSeriesData(0, m_trace.time, m_trace.vx);
    m_velocityPlot->setSeriesData(1, m_trace.time, m_trace.vy);
    m_velocityPlot->setSeriesData(2, m_trace.time, m_trace.vz);
    for (auto* plot : {m_heightPlot, m_attitudePlot, m_velocityPlot}) {
        plot->resetView();
        plot->replot();
    }
}

} // namespace ardrone::app
