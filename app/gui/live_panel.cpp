#include "app/gui/live_panel.h"

#include "app/emulator/emulator_server.h"
#include "core/common/error.h"
#include "core/experiment/step_experiments.h"
#include "core/flight/drone_status.h"
#include "core/flight/flight_summary.h"
#include "core/protocol/drone_defaults.h"
#include "widgets/common/message_colors.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/plot/aligned_plots.h"
#include "widgets/plot/plot_widget.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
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
constexpr double kPlotWindow = 60.0;        ///< seconds of telemetry kept on the plots [s]
constexpr int kPlotRefreshMs = 100;         ///< plots redraw at 10 Hz, not per packet [ms]
constexpr int kControlsWidth = 360;         ///< the column of controls left of the plots [px]
constexpr int kMessageLines = 8;            ///< the message box's height at most [lines]
constexpr int kMessageMinimumLines = 6;     ///< ... and at least [lines]
constexpr std::size_t kHistoryMessages = 3; ///< earlier messages kept below the newest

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

/// What the message line says before Connect, for each target.
QString idleMessage(int target)
{
    switch (target) {
    case BuiltInEmulator:
        return QObject::tr("Not connected. Connect starts the built-in emulator on free ports of "
                           "its own and flies it.");
    case ExternalEmulator:
        return QObject::tr("Not connected. Start `ardrone-lab emulate` in a terminal, give its "
                           "address and ports, then Connect.");
    default:
        return QObject::tr("Not connected. To fly the real drone, join its Wi-Fi network "
                           "(ardrone2_xxxx); it is at 192.168.1.1.");
    }
}

QString styleFor(bool alert, const QPalette& palette)
{
    return alert ? QStringLiteral("color: %1; font-weight: bold;")
                       .arg(widgets::errorTextColor(palette).name())
                 : QString();
}
} // namespace

LivePanel::LivePanel(QWidget* parent) : QWidget(parent)
{
    auto* controls = new QVBoxLayout;
    controls->addWidget(buildConnectionBox());
    controls->addWidget(buildFlightBox());
    controls->addWidget(buildExperimentBox());
    controls->addStretch(1);
    auto* controlsWidget = new QWidget;
    controlsWidget->setLayout(controls);
    // The settings scroll on a small screen (1024x640) instead of making the window taller;
    // the flight commands and the message line below them are pinned, always in view.
    QScrollArea* controlsScroll = widgets::sidePanelScrollArea(controlsWidget);
    controlsScroll->setObjectName(QStringLiteral("liveSettingsScroll"));
    controlsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* column = new QVBoxLayout;
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(controlsScroll, 1);
    column->addWidget(buildCommandBar());
    auto* columnWidget = new QWidget;
    columnWidget->setLayout(column);
    columnWidget->setFixedWidth(kControlsWidth +
                                controlsScroll->verticalScrollBar()->sizeHint().width());

    // The plot `name` ("live<name>Plot", exported as "live-flight-<name>") of `series`.
    const auto makePlot = [](const QString& name, const QString& title,
                             const std::vector<widgets::Series>& series) {
        auto* plot = new widgets::PlotWidget;
        plot->setObjectName(QStringLiteral("live%1Plot").arg(name));
        plot->setTitle(title);
        plot->setExportName(QStringLiteral("live-flight-%1").arg(name.toLower()));
        for (const widgets::Series& s : series)
            plot->addSeries(s);
        return plot;
    };
    m_heightPlot =
        makePlot(QStringLiteral("Height"), tr("Height"),
                 {namedSeries(tr("h (navdata)")), namedSeries(tr("h_ref"), Qt::DashLine)});
    m_attitudePlot =
        makePlot(QStringLiteral("Attitude"), tr("Attitude"),
                 {namedSeries(tr("roll φ")), namedSeries(tr("pitch θ")), namedSeries(tr("yaw ψ"))});
    m_velocityPlot =
        makePlot(QStringLiteral("Velocities"), tr("Velocities"),
                 {namedSeries(tr("vx")), namedSeries(tr("vy")), namedSeries(tr("vz"))});
    labelAxes(tr("Time t"));
    // One time axis for the three.
    m_alignedPlots =
        new widgets::AlignedPlots({m_heightPlot, m_attitudePlot, m_velocityPlot}, this);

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
    layout->addWidget(columnWidget);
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
    showMessage(idleMessage(m_target->currentIndex()), false, true);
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
    m_target->setToolTip(
        tr("What to connect to. The built-in emulator flies, inside the workbench, "
           "the vertical dynamics identified from the course's four flights "
           "(inner-loop:osc,mode2, data/inner-loop-osc-mode2.json) with the drone's "
           "altimeter noise, stale navdata and dead bands (heights it never shows)."));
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
        if (index == RealDrone || m_portsOfBuiltIn) {
            // The drone's ports, not those the built-in emulator happened to get.
            m_navdataPort->setValue(protocol::kNavdataPort);
            m_atPort->setValue(protocol::kAtPort);
            m_portsOfBuiltIn = false;
        }
        if (!m_session && m_messageIsTransient)
            showMessage(idleMessage(index), false, true);
    });
    m_connect = new QPushButton(tr("Connect"));
    m_connect->setObjectName(QStringLiteral("liveConnect"));
    m_connect->setToolTip(tr("Open the link to the target (navdata in, AT commands out); "
                             "pressed again, close it"));
    connect(m_connect, &QPushButton::clicked, this, [this] {
        if (!m_session) {
            connectToDrone();
            return;
        }
        disconnectFromDrone();
        showMessage(tr("Disconnected; Land went out before the link closed."), false, true);
    });
    m_linkState = new QLabel;
    m_linkState->setObjectName(QStringLiteral("liveLinkState"));
    m_linkState->setWordWrap(true); // "streaming; two programs are commanding this drone: .."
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
    auto* box = new QGroupBox(tr("Flight (as the drone reports it)"));
    auto* form = new QFormLayout(box);
    m_flight = new QLabel(QStringLiteral("-"));
    m_flight->setObjectName(QStringLiteral("liveFlightState"));
    m_flight->setWordWrap(true);
    m_flight->setToolTip(tr("The drone's own state from its navdata (landed, taking off, flying, "
                            "hovering, landing, emergency, com watchdog), never what was asked"));
    m_battery = new QLabel(QStringLiteral("-"));
    m_altitude = new QLabel(QStringLiteral("-"));
    m_altitude->setObjectName(QStringLiteral("liveAltitude"));
    m_battery->setObjectName(QStringLiteral("liveBattery"));
    form->addRow(tr("State"), m_flight);
    form->addRow(tr("Battery"), m_battery);
    form->addRow(tr("Altitude"), m_altitude);
    return box;
}

QWidget* LivePanel::buildCommandBar()
{
    auto* bar = new QWidget;
    bar->setObjectName(QStringLiteral("liveCommandBar"));
    auto* grid = new QGridLayout(bar);
    grid->setContentsMargins(0, 4, 0, 0);
    m_takeOff = new QPushButton(tr("Take off"));
    m_land = new QPushButton(tr("Land"));
    m_takeOff->setObjectName(QStringLiteral("liveTakeOff"));
    m_land->setObjectName(QStringLiteral("liveLand"));
    m_takeOff->setToolTip(tr("Take off and hover in place"));
    m_land->setToolTip(tr("Land gently where the drone is"));
    connect(m_takeOff, &QPushButton::clicked, this, [this] {
        if (!m_session)
            return;
        m_session->takeOff();
        showMessage(tr("Take off sent, repeated every 30 ms; the Flight box shows what the drone "
                       "does."));
    });
    connect(m_land, &QPushButton::clicked, this, [this] {
        if (!m_session)
            return;
        m_session->land();
        showMessage(tr("Land sent, repeated every 30 ms; the Flight box shows what the drone "
                       "does."));
    });
    m_run = new QPushButton(tr("Run experiment"));
    m_stop = new QPushButton(tr("Stop and land (Esc)"));
    m_run->setObjectName(QStringLiteral("liveRun"));
    m_stop->setObjectName(QStringLiteral("liveStop"));
    m_run->setToolTip(tr("Fly the steps with the proportional height controller k_p and "
                         "record the flight; it opens in Experiments when it ends"));
    m_stop->setToolTip(tr("Abort the experiment: stop the steps and land (Esc)"));
    connect(m_run, &QPushButton::clicked, this, &LivePanel::runExperiment);
    connect(m_stop, &QPushButton::clicked, this, &LivePanel::abortExperiment);
    m_emergency = new QPushButton(tr("EMERGENCY STOP  (Ctrl+Space)"));
    m_emergency->setObjectName(QStringLiteral("liveEmergency"));
    m_emergency->setStyleSheet(
        QStringLiteral(
            "QPushButton { background: %1; color: white; font-weight: bold; padding: 8px; }")
            .arg(widgets::emergencyButtonColor().name()));
    m_emergency->setToolTip(tr("Cuts the motors at once: the drone falls. Always available."));
    connect(m_emergency, &QPushButton::clicked, this, &LivePanel::emergencyStop);
    grid->addWidget(m_takeOff, 0, 0);
    grid->addWidget(m_land, 0, 1);
    grid->addWidget(m_run, 1, 0);
    grid->addWidget(m_stop, 1, 1);
    grid->addWidget(m_emergency, 2, 0, 1, 2);
    m_messages = new QLabel;
    m_messages->setWordWrap(true);
    m_messages->setObjectName(QStringLiteral("liveMessages"));
    m_messages->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_messages->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    // Below the buttons, in a box of its own: a long message scrolls there and never pushes a
    // button out of the window.
    auto* messageScroll = new QScrollArea;
    messageScroll->setObjectName(QStringLiteral("liveMessagesScroll"));
    m_historyLabel = new QLabel;
    m_historyLabel->setObjectName(QStringLiteral("liveMessageHistory"));
    m_historyLabel->setWordWrap(true);
    m_historyLabel->setTextFormat(Qt::RichText);
    m_historyLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_historyLabel->setVisible(false);
    auto* messageBox = new QWidget;
    auto* messageLayout = new QVBoxLayout(messageBox);
    messageLayout->setContentsMargins(0, 0, 0, 0);
    messageLayout->addWidget(m_messages);
    messageLayout->addWidget(m_historyLabel);
    messageLayout->addStretch(1);
    messageScroll->setWidget(messageBox);
    messageScroll->setWidgetResizable(true);
    messageScroll->setFrameShape(QFrame::NoFrame);
    messageScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    messageScroll->setMaximumHeight(kMessageLines * fontMetrics().lineSpacing() + 8);
    messageScroll->setMinimumHeight(kMessageMinimumLines * fontMetrics().lineSpacing() + 8);
    grid->addWidget(messageScroll, 3, 0, 1, 2);
    return bar;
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

void LivePanel::showMessage(const QString& text, bool alert, bool transient)
{
    // The message it replaces moves to the history below (a hint that is replaced does not).
    if (!m_messageIsTransient && !m_messages->text().isEmpty()) {
        m_history.insert(m_history.begin(), {m_messages->text(), m_messageIsAlert});
        if (m_history.size() > kHistoryMessages)
            m_history.pop_back();
    }
    m_messages->setText(text);
    m_messageIsAlert = alert;
    m_messageIsTransient = transient;
    styleMessages();
}

void LivePanel::styleMessages()
{
    m_messages->setStyleSheet(styleFor(m_messageIsAlert, palette()));
    QString html;
    for (const auto& [text, alert] : m_history)
        html += QStringLiteral("<p style=\"color: %1; margin: 0 0 4px 0;\">%2</p>")
                    .arg((alert ? widgets::errorTextColor(palette())
                                : palette().color(QPalette::WindowText))
                             .name(),
                         text.toHtmlEscaped());
    m_historyLabel->setText(html.isEmpty() ? QString() : tr("<b>Earlier:</b>") + html);
    m_historyLabel->setVisible(!html.isEmpty());
}

void LivePanel::showAlert(const QString& text, bool offerEmergency)
{
    showMessage(offerEmergency
                    ? tr("%1. If it must come down now: EMERGENCY STOP (Ctrl+Space) cuts the "
                         "motors and the drone falls.")
                          .arg(text)
                    : text + QLatin1Char('.'),
                true);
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
                tr("The built-in emulator did not start: %1.").arg(m_emulator->errorString()),
                true);
            m_emulator.reset();
            return;
        }
        config.droneAddress = QHostAddress::LocalHost;
        config.localAddress = QHostAddress::LocalHost;
        config.navdataPort = m_emulator->navdataPort();
        config.atPort = m_emulator->atPort();
        // Its own free ports, shown where the drone's would be.
        m_navdataPort->setValue(config.navdataPort);
        m_atPort->setValue(config.atPort);
        m_portsOfBuiltIn = true;
    } else {
        config.droneAddress = QHostAddress(m_address->text().trimmed());
        if (config.droneAddress.isNull()) {
            showMessage(tr("'%1' is not an IP address").arg(m_address->text()), true);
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
            [this](const flight::ControlRecord& record) {
                if (m_originPending) {
                    m_originPending = false;
                    setTimeOrigin(record.engineTime - record.time, true);
                }
                m_reference = record.reference;
            });
    connect(m_session.get(), &link::FlightSession::stateChanged, this, &LivePanel::onStateChanged);
    // The engine's "aborted: ..." is said again, with what to do, when the outcome arrives.
    // Each message comes with the state it speaks of: the Flight box is refreshed with it.
    connect(m_session.get(), &link::FlightSession::message, this, [this](const QString& text) {
        refreshStatus();
        showMessage(text, false, text.startsWith(QStringLiteral("aborted: ")));
    });
    connect(m_session.get(), &link::FlightSession::alert, this,
            [this](const QString& text, bool offerEmergency) {
                refreshStatus();
                showAlert(text, offerEmergency);
            });
    connect(m_session.get(), &link::FlightSession::experimentRejected, this,
            &LivePanel::onExperimentRejected);
    connect(m_session.get(), &link::FlightSession::experimentFinished, this,
            &LivePanel::onExperimentFinished);
    m_trace.clear();
    m_alignedPlots->reset(); // the new flight's labels decide again
    m_reference = std::numeric_limits<double>::quiet_NaN();
    setTimeOrigin(0.0, false);
    m_originPending = false;
    if (!m_session->open()) {
        const QString error = m_session->openError();
        disconnectFromDrone();
        showMessage(error, true);
        return;
    }
    m_plotTimer->start();
    m_connectingText =
        tr("Connecting to %1:%2 ...").arg(config.droneAddress.toString()).arg(config.navdataPort);
    m_history.clear();
    showMessage(m_connectingText, false, true);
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
    // What the drone last reported is no longer known.
    for (QLabel* label : {m_flight, m_battery, m_altitude})
        label->setText(QStringLiteral("-"));
    m_quality->clear();
    m_flight->setStyleSheet(QString());
    if (m_messageIsTransient)
        showMessage(idleMessage(m_target->currentIndex()), false, true);
}

void LivePanel::emergencyStop()
{
    if (!m_session) {
        showMessage(tr("EMERGENCY STOP: not connected, nothing was sent."), true);
        return;
    }
    m_session->emergency(); // the engine aborts a running experiment first
    showMessage(tr("EMERGENCY STOP sent: motor cut-off. The Flight box shows whether the drone "
                   "reports it."),
                true);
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
        // A Table 1 experiment is named as the course's flights, so Experiments and
        // Identification know its gain and steps.
        const auto handout = experiment::handoutFileStem(plan.controller.kp, plan.controller.steps);
        const QString name =
            handout ? QString::fromStdString(*handout) + QStringLiteral("-live-") + stamp
                    : QStringLiteral("live_%1_kp%2").arg(stamp).arg(m_kp->value());
        plan.recordingBase = QDir(folder).filePath(name).toStdString();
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
    m_originPending = true;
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
    m_originPending = false;
    endExperiment();
    showMessage(tr("Experiment not started: %1").arg(reason), true);
}

void LivePanel::onExperimentFinished(const flight::FlightOutcome& outcome)
{
    endExperiment();
    QStringList lines{
        tr("Last flight timing (%1 controller samples):").arg(outcome.controllerSamples)};
    for (const std::string& line : flight::timingLines(outcome.timing))
        lines << QStringLiteral("- ") + QString::fromStdString(line);
    m_timing->setText(lines.join(QLatin1Char('\n')));
    QString text = outcome.aborted ? tr("Experiment aborted: %1; land commanded.")
                                         .arg(QString::fromStdString(outcome.reason))
                                   : tr("Experiment finished; land commanded.");
    if (outcome.reason == flight::kCommandsUnheardReason)
        text += QLatin1Char(' ') +
                tr("Land cannot reach it either: close the other program (FreeFlight on a phone, "
                   "another workbench) or land the drone by hand.");
    else
        text += QLatin1Char(' ') + tr("The Flight box shows what the drone does.");
    if (!outcome.recordedFile.empty()) {
        // The folder too: the student hands the file in or opens it again later.
        const QFileInfo recorded(QString::fromStdString(outcome.recordedFile));
        text += QLatin1Char(' ') +
                tr("Recording: %1 in %2 (opens in Experiments).")
                    .arg(recorded.fileName(), QDir::toNativeSeparators(recorded.absolutePath()));
    }
    for (const std::string& error : outcome.recordingErrors)
        text += QLatin1Char(' ') + tr("Recording: %1.").arg(QString::fromStdString(error));
    showMessage(text, outcome.aborted || !outcome.recordingErrors.empty());
    refreshPlots(); // the whole flight at once, not at the plot timer's next tick
    if (!outcome.recordedFile.empty())
        emit recordingFinished(QString::fromStdString(outcome.recordedFile));
}

void LivePanel::setTimeOrigin(double origin, bool experiment)
{
    m_trace.shiftTime(m_timeOrigin - origin);
    m_timeOrigin = origin;
    labelAxes(experiment ? tr("Time since the experiment's start") : tr("Time t"));
}

void LivePanel::labelAxes(const QString& time)
{
    m_heightPlot->setAxisLabels({time, QStringLiteral("s")}, {tr("Height h"), QStringLiteral("m")});
    m_attitudePlot->setAxisLabels({time, QStringLiteral("s")},
                                  {tr("Angle"), QStringLiteral("deg")});
    m_velocityPlot->setAxisLabels({time, QStringLiteral("s")},
                                  {tr("Velocity"), QStringLiteral("m/s")});
}

void LivePanel::onSample(const flight::NavdataSample& sample)
{
    m_trace.append(sample.receiveTime - m_timeOrigin, sample.demo.value_or(protocol::NavdataDemo{}),
                   m_reference);
}

void LivePanel::onStateChanged(flight::LinkState state)
{
    const bool open = state != flight::LinkState::Closed;
    m_shownLinkState = state;
    m_linkState->setText(QString::fromStdString(flight::linkStatusText(
        state, m_session ? m_session->snapshot().lastSample : std::nullopt)));
    styleLinkState();
    m_connect->setText(open ? tr("Disconnect") : tr("Connect"));
    m_takeOff->setEnabled(open);
    m_land->setEnabled(open);
    m_run->setEnabled(state == flight::LinkState::Streaming && !m_experimentActive);
    if (!m_session)
        return;
    const QString where = QStringLiteral("%1:%2")
                              .arg(m_session->config().droneAddress.toString())
                              .arg(m_session->config().navdataPort);
    if (state == flight::LinkState::Lost)
        showMessage(
            tr("Link lost: no navdata from %1 for %2 ms.%3 Land is commanded until it answers.")
                .arg(where)
                .arg(std::lround(m_session->config().link.lossTimeout * 1000.0))
                .arg(m_experimentActive ? tr(" The experiment was aborted.") : QString()),
            true);
    else if (state == flight::LinkState::Unheard && !m_experimentActive)
        showMessage(tr("The drone is not receiving our commands (its com watchdog is set while we "
                       "send %1); another program may be connected to it. Close it (FreeFlight "
                       "on a phone, another workbench) before flying.")
                        .arg(m_session->commandPath()),
                    true);
    else if (state == flight::LinkState::Streaming && m_messages->text() == m_connectingText)
        showMessage(tr("Streaming navdata from %1.").arg(where), false, true);
}

void LivePanel::styleLinkState()
{
    const bool attention =
        m_session && flight::linkNeedsAttention(m_shownLinkState, m_session->snapshot().lastSample);
    m_linkState->setStyleSheet(styleFor(attention, palette()));
}

void LivePanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange) {
        styleLinkState(); // the error red follows the theme
        styleMessages();
    }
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
    m_linkState->setText(QString::fromStdString(flight::linkStatusText(m_shownLinkState, sample)));
    styleLinkState();
    if (!sample)
        return;
    m_flight->setText(QString::fromStdString(flight::droneStateText(*sample)));
    m_flight->setStyleSheet(
        styleFor(sample->state.emergency() || sample->state.comWatchdog(), palette()));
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
