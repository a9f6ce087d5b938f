// ardrone-screenshots DIR [WIDTHxHEIGHT]: one PNG per panel of the workbench window, in a
// session as a student has it during the lab: the course's four flights loaded and overlaid,
// Table 1 run, the inner loop identified, the four gains on the pole-zero map.
#include "app/gui/live_panel.h"
#include "app/gui/main_window.h"
#include "app/gui/preferences_dialog.h"
#include "app/gui/screenshots.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/plot/plot_widget.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>

#include <functional>
#include <iostream>

namespace {

/// The Live drone panel flies Table 1 row 1 on the built-in emulator for this long before the
/// screenshots [ms] (the experiment lasts 30 s, so it is still flying when they are taken).
constexpr int kLiveFlightMs = 9000;

void waitFor(int milliseconds)
{
    QElapsedTimer waited;
    waited.start();
    while (waited.elapsed() < milliseconds)
        QApplication::processEvents(QEventLoop::AllEvents, 20);
}

/// Connects the Live drone panel to the built-in emulator and starts Table 1 row 1.
void startLiveFlight(ardrone::app::MainWindow& window, const QString& recordings)
{
    auto* live = window.findChild<ardrone::app::LivePanel*>();
    auto* target = live ? live->findChild<QComboBox*>(QStringLiteral("liveTarget")) : nullptr;
    if (!target) {
        std::cerr << "ardrone-screenshots: no Live drone panel\n";
        return;
    }
    target->setCurrentIndex(1); // built-in emulator
    live->connectToDrone();
    waitFor(1500); // handshake to streaming
    live->findChild<QComboBox*>(QStringLiteral("livePreset"))->setCurrentIndex(0);
    live->findChild<QLineEdit*>(QStringLiteral("liveSteps"))->setText(QStringLiteral("1:1,5:0.5"));
    live->findChild<QLineEdit*>(QStringLiteral("liveRecordingFolder"))->setText(recordings);
    live->findChild<QPushButton*>(QStringLiteral("liveRun"))->click();
    waitFor(kLiveFlightMs);
}

/// Identifies in the background and waits for its end (the panel's signal, not a clock).
void runIdentification(ardrone::widgets::IdentificationPanel& identification)
{
    QEventLoop finished;
    QObject::connect(&identification, &ardrone::widgets::IdentificationPanel::runFinished,
                     &finished, &QEventLoop::quit);
    identification.run();
    if (identification.isRunning())
        finished.exec();
}

void prepareLabSession(ardrone::app::MainWindow& window)
{
    if (!window.experimentsPanel()->loadCourseFlights())
        std::cerr << "ardrone-screenshots: the course's flights (../shared/flight-data) are "
                     "absent; the panels are shown without flights\n";
    window.experimentsPanel()->runAll();

    ardrone::widgets::IdentificationPanel* identification = window.identificationPanel();
    identification->setStructure(QStringLiteral("inner-loop"));
    identification->setCrossValidation(true);
    runIdentification(*identification);

    ardrone::io::RootLocusWorkspace locus = window.rootLocusPanel()->workspaceState();
    locus.kp = 2.4;
    locus.poleZeroLoops = {"kit:0.5", "kit:1", "kit:2.4", "kit:3.2"};
    window.rootLocusPanel()->restoreWorkspaceState(locus);

    ardrone::io::HeightControlWorkspace height = window.heightControlPanel()->workspaceState();
    height.compareSchemes = true;
    window.heightControlPanel()->restoreWorkspaceState(height);
}

/// "Only k_p 2.4" on the Experiments plot (every other legend entry hidden, as legend clicks
/// do), exported as the export dialog writes it: PNG, SVG, PDF and CSV into `folder`.
void exportOnlyKp24(ardrone::app::MainWindow& window, const QString& folder)
{
    // The panel shown and drawn with every flight loaded by then (the Live drone panel's
    // recording too), so that every entry but k_p 2.4's is hidden.
    window.tabs()->setCurrentIndex(3);
    waitFor(1000);
    ardrone::widgets::PlotWidget* plot = window.experimentsPanel()->plot();
    QStringList hidden;
    for (const QString& entry : plot->legendEntries())
        if (!entry.contains(QStringLiteral("k_p 2.4")) && !entry.contains(QStringLiteral("2_4")))
            hidden << entry;
    plot->setHiddenEntries(hidden);
    waitFor(1000); // the panel draws the subset again (its window label on a flight shown)
    QDir().mkpath(folder);
    ardrone::widgets::ExportOptions options;
    options.width = 1000;
    options.height = 620;
    const QString base = QDir(folder).filePath(plot->exportName());
    for (const char* suffix : {".png", ".svg", ".pdf"}) {
        QString error;
        if (!plot->exportImage(base + QLatin1String(suffix), options, &error))
            std::cerr << "ardrone-screenshots: " << error.toStdString() << "\n";
        else
            std::cout << (base + QLatin1String(suffix)).toStdString() << "\n";
    }
    QString error;
    if (plot->exportCsv(base + QStringLiteral(".csv"), &error))
        std::cout << (base + QStringLiteral(".csv")).toStdString() << "\n";
}

/// The states issue 23 is about, one picture each in `folder` (light theme): the root locus at
/// k_p = 5.6431 (Pade 3) and with a typed 3.25, scheme 1 with the shared k_d, Height control's
/// scheme 2 after the switch, tf:2,1,delay's warnings, inner-loop:osc,mode2's seven parameters,
/// the Preferences.
void saveIssueStates(ardrone::app::MainWindow& window, const QString& folder)
{
    QDir().mkpath(folder);
    const auto grab = [&](int tab, const QString& name) {
        window.tabs()->setCurrentIndex(tab);
        waitFor(500);
        window.grab().save(QDir(folder).filePath(name));
        std::cout << QDir(folder).filePath(name).toStdString() << "\n";
    };
    ardrone::widgets::RootLocusPanel* locus = window.rootLocusPanel();
    ardrone::io::RootLocusWorkspace state = locus->workspaceState();
    state.loop = "kit";
    state.padeOrder = 3;
    locus->restoreWorkspaceState(state);
    locus->setKp(1.0);
    locus->setKp(5.6431);
    grab(2, QStringLiteral("rlocus-kit-pade3-kp5.6431.png"));
    auto* kp = locus->findChild<QDoubleSpinBox*>(QStringLiteral("kp"));
    kp->setFocus();
    kp->findChild<QLineEdit*>()->selectAll();
    for (const QChar c : QStringLiteral("3.25")) {
        QKeyEvent key(QEvent::KeyPress, 0, Qt::NoModifier, QString(c));
        QApplication::sendEvent(kp->findChild<QLineEdit*>(), &key);
    }
    QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
    QApplication::sendEvent(kp, &enter);
    grab(2, QStringLiteral("rlocus-kit-typed-3.25.png"));
    state.loop = "scheme1";
    state.kp = 1.5;
    locus->restoreWorkspaceState(state);
    grab(2, QStringLiteral("rlocus-scheme1-shared-kd.png"));
    auto* scheme = window.heightControlPanel()->schemeComboBox();
    window.tabs()->setCurrentIndex(1);
    scheme->setCurrentIndex(1); // as the user picking scheme 2
    grab(1, QStringLiteral("height-control-scheme2.png"));
    ardrone::widgets::IdentificationPanel* identification = window.identificationPanel();
    identification->setStructure(QStringLiteral("tf:2,1,delay"));
    identification->setCrossValidation(false);
    runIdentification(*identification);
    grab(4, QStringLiteral("identification-tf21delay.png"));
    identification->setStructure(QStringLiteral("inner-loop:osc,mode2"));
    identification->setCrossValidation(true);
    runIdentification(*identification);
    grab(4, QStringLiteral("identification-osc-mode2.png"));
    auto* preferences = new ardrone::app::PreferencesDialog(&window);
    preferences->show();
    waitFor(500);
    preferences->grab().save(QDir(folder).filePath(QStringLiteral("preferences.png")));
    preferences->close();
}

} // namespace

int main(int argc, char** argv)
{
    QApplication application(argc, argv);
    if (argc < 2) {
        std::cerr << "usage: ardrone-screenshots DIR [WIDTHxHEIGHT]\n";
        return 2;
    }
    QApplication::setApplicationName(QStringLiteral("ardrone-lab"));
    QApplication::setApplicationDisplayName(QStringLiteral("AR.Drone Lab Workbench"));
    ardrone::app::MainWindow window;
    if (argc >= 3) {
        const QStringList size = QString::fromLocal8Bit(argv[2]).split('x');
        if (size.size() == 2)
            window.resize(size[0].toInt(), size[1].toInt());
    }
    prepareLabSession(window);
    // ARDRONE_DEBUG_SIZES=1: which widgets keep the window from shrinking (minimum sizes over
    // 250x300 px, on stderr), to find what stops a 1024x640 window.
    if (qEnvironmentVariableIsSet("ARDRONE_DEBUG_SIZES")) {
        std::function<void(QWidget*, int)> dump = [&](QWidget* w, int depth) {
            const QSize m = w->minimumSizeHint().expandedTo(w->minimumSize());
            if (m.width() > 250 || m.height() > 300)
                std::cerr << std::string(depth * 2, ' ') << w->metaObject()->className() << " "
                          << w->objectName().toStdString() << " " << m.width() << "x" << m.height()
                          << "\n";
            if (depth < 9)
                for (QObject* c : w->children())
                    if (auto* cw = qobject_cast<QWidget*>(c))
                        dump(cw, depth + 1);
        };
        dump(&window, 0);
    }
    const QTemporaryDir recordings;
    startLiveFlight(window, recordings.path());
    // ARDRONE_ONLY_KP24_DIR=DIR: after the screenshots, the "only k_p 2.4" figure exported.
    const QString onlyKp24 = qEnvironmentVariable("ARDRONE_ONLY_KP24_DIR");
    QString error;
    const QStringList files =
        ardrone::app::saveScreenshots(window, QString::fromLocal8Bit(argv[1]), &error);
    if (files.isEmpty()) {
        std::cerr << "ardrone-screenshots: " << error.toStdString() << "\n";
        return 1;
    }
    for (const QString& file : files)
        std::cout << file.toStdString() << "\n";
    const QString states = qEnvironmentVariable("ARDRONE_ISSUE_STATES_DIR");
    if (!states.isEmpty())
        saveIssueStates(window, states);
    if (!onlyKp24.isEmpty()) {
        exportOnlyKp24(window, onlyKp24);
        // The panel with the subset shown, as the student sees it before exporting.
        window.tabs()->setCurrentIndex(3);
        QApplication::processEvents();
        window.grab().save(QDir(onlyKp24).filePath(QStringLiteral("experiments-window.png")));
    }
    return 0;
}
