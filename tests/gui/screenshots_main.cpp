// ardrone-screenshots DIR [WIDTHxHEIGHT]: one PNG per panel of the workbench window, in a
// session as a student has it during the lab: the course's four flights loaded and overlaid,
// Table 1 run, the inner loop identified, the four gains on the pole-zero map.
#include "app/gui/main_window.h"
#include "app/gui/screenshots.h"
#include "widgets/panels/experiments_panel.h"
#include "widgets/panels/height_control_panel.h"
#include "widgets/panels/identification_panel.h"
#include "widgets/panels/root_locus_panel.h"

#include <QApplication>
#include <QElapsedTimer>

#include <iostream>

namespace {

/// Longest wait for the background identification [ms].
constexpr int kIdentificationTimeoutMs = 60000;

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
