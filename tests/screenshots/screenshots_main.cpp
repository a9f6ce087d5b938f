// ardrone-screenshots DIR [WIDTHxHEIGHT]: one PNG per panel of the workbench window, in a
// session as a student has it during the lab: the course's four flights loaded and overlaid,
// Table 1 run, the inner loop identified, the four gains on the pole-zero map.
#include "app/gui/live_panel.h"
#include "app/gui/main_window.h"
#include "app/gui/screenshots.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>

#include <functional>
#include <iostream>

namespace {

/// Longest wait for the background identification [ms].
constexpr int kIdentificationTimeoutMs = 60000;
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

void prepareLabSession(ardrone::app::MainWindow& window)
{
    if (!window.experimentsPanel()->loadCourseFlights())
        std::cerr << "ardrone-screenshots: the course's flights (../shared/flight-data) are "
                     "absent; the panels are shown without flights\n";
    window.experimentsPanel()->runAll();

    ardrone::widgets::IdentificationPanel* identification = window.identificationPanel();
    identification->setStructure(QStringLiteral("inner-loop"));
    identification->setCrossValidation(true);
    identification->run();
    QElapsedTimer waited;
    waited.start();
    while (identification->isRunning() && waited.elapsed() < kIdentificationTimeoutMs)
        QApplication::processEvents(QEventLoop::AllEvents, 50);

    ardrone::io::RootLocusWorkspace locus = window.rootLocusPanel()->workspaceState();
    locus.kp = 2.4;
    locus.poleZeroLoops = {"kit:0.5", "kit:1", "kit:2.4", "kit:3.2"};
    window.rootLocusPanel()->restoreWorkspaceState(locus);

    ardrone::io::HeightControlWorkspace height = window.heightControlPanel()->workspaceState();
    height.compareSchemes = true;
    window.heightControlPanel()->restoreWorkspaceState(height);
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
    QString error;
    const QStringList files =
        ardrone::app::saveScreenshots(window, QString::fromLocal8Bit(argv[1]), &error);
    if (files.isEmpty()) {
        std::cerr << "ardrone-screenshots: " << error.toStdString() << "\n";
        return 1;
    }
    for (const QString& file : files)
        std::cout << file.toStdString() << "\n";
    return 0;
}
