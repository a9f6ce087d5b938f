// File > Export script…, offscreen: the request carries the session (the Model panel's
// parameters, the Height control gains, the Root locus Pade order, the Identification structure
// and its flights) and the script written from it states and uses those numbers.
#include "app/gui/main_window.h"
#include "app/gui/script_export.h"
#include "app/gui/workspace_controller.h"
#include "core/common/progress.h"
#include "main_window_testing.h"
#include "testutils.h"
#include "widgets/panels/shared/flight_files.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QMenuBar>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace ardrone;

namespace {

constexpr double kSessionMass = 0.5; ///< [kg], away from the default 0.42
constexpr double kSessionKp = 2.5;   ///< [(m/s)/m]
constexpr double kSessionKd = 2.0;   ///< [N s/m]
constexpr int kSessionPade = 4;

void setUpSession(app::MainWindow& window)
{
    testwindow::setUpSession(window,
                             {kSessionMass, "scheme1", kSessionKp, kSessionKd, kSessionPade});
}

QString readText(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

} // namespace

class TestScriptExportGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        app::WorkspaceController::setDialogsEnabled(false);
    }

    void fileMenuOffersTheExport()
    {
        app::MainWindow window;
        QStringList titles;
        for (QAction* menu : window.menuBar()->actions())
            if (menu->menu() && menu->text() == QStringLiteral("&File"))
                for (QAction* action : menu->menu()->actions())
                    titles << action->text();
        QVERIFY2(titles.contains(QStringLiteral("Export &script…")), qPrintable(titles.join(", ")));
    }

    void scriptCarriesTheSession()
    {
        app::MainWindow window;
        setUpSession(window);
        QTemporaryDir out;
        QVERIFY(out.isValid());
        const script::ScriptRequest request = app::exportScriptRequest(window, out.path());
        QVERIFY(request.report.parameters.has_value());
        ARDRONE_COMPARE_NEAR(request.report.parameters->mass, kSessionMass, 1e-15);
        ARDRONE_COMPARE_NEAR(request.report.options.kp, kSessionKp, 1e-15);
        ARDRONE_COMPARE_NEAR(request.report.options.kd, kSessionKd, 1e-15);
        QCOMPARE(request.report.options.padeOrder, kSessionPade);
        // No flight loaded: the course's flights with their detected windows, as the report.
        QVERIFY(!request.identificationFlights.has_value());
        QCOMPARE(QString::fromStdString(request.report.flightDataDir),
                 widgets::flightfiles::courseFlightDirectory());

        const script::ScriptResult result = script::writeLabScript(request);
        QVERIFY(result.checks > 0);
        const QString text = readText(QDir(out.path()).filePath("ardrone_lab.m"));
        for (const char* line :
             {"Settings (this session): k_p = 2.5 (m/s)/m, k_d = 2 N s/m, Pade order 4",
              "m = 0.5; % mass [kg]", "kp = 2.5; % outer gain", "kd = 2; % inner gain",
              "[num_P, den_P] = ardrone_lab_pade(0.26, 4);"})
            QVERIFY2(text.contains(line), line);
    }

    void cancellingWritesNothing()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS(); // the identification of the course's flights polls it
        app::MainWindow window;
        QTemporaryDir out;
        QVERIFY(out.isValid());
        script::ScriptRequest request = app::exportScriptRequest(window, out.path());
        int polls = 0;
        request.progress = [&polls](int, int) { return ++polls < 3; };
        QVERIFY_THROWS_EXCEPTION(Cancelled, script::writeLabScript(request));
        QCOMPARE(polls, 3);
        QVERIFY(QDir(out.path()).isEmpty());
    }
};

QTEST_MAIN(TestScriptExportGui)
#include "test_script_export_gui.moc"
