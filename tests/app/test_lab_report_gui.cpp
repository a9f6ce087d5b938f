// File > Write lab report, driven offscreen: the request carries the session (the Model panel's
// parameters, the Height control gains, the Pade order, the identification structure); the
// report is written with those numbers; cancelling leaves nothing behind. QStandardPaths test mode:
// the user's settings stay untouched.
#include "app/gui/lab_report_dialog.h"
#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"
#include "core/common/error.h"
#include "core/common/progress.h"
#include "core/height/kit_loop.h"
#include "core/workspace/workspace.h"
#include "main_window_testing.h"
#include "testutils.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/model/model_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"

#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <nlohmann/json.hpp>

using namespace ardrone;

namespace {

constexpr double kSessionMass = 0.5; ///< [kg], away from the default 0.42
constexpr double kScheme2Kp = 3.0;   ///< [N/m]
constexpr double kSessionKd = 2.0;   ///< [N s/m]
constexpr int kSessionPade = 5;

/// A report into out/report without the identification (the cancel tests need no flights).
app::LabReportSettings quickReportIn(const QTemporaryDir& out)
{
    app::LabReportSettings settings;
    settings.outDir = QDir(out.path()).filePath(QStringLiteral("report"));
    settings.identification = false;
    return settings;
}

/// A window whose session is away from every default the report would otherwise use.
void setUpSession(app::MainWindow& window)
{
    testwindow::setUpSession(window,
                             {kSessionMass, "scheme2", kScheme2Kp, kSessionKd, kSessionPade});
}

} // namespace

class TestLabReportGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        app::WorkspaceController::setDialogsEnabled(false);
    }

    void requestCarriesTheSession()
    {
        app::MainWindow window;
        setUpSession(window);
        app::LabReportSettings settings;
        settings.outDir = QStringLiteral("/tmp/unused");
        settings.authors = QStringLiteral("Group 7");
        settings.identification = false;
        const report::ReportRequest request = app::labReportRequest(window, settings);
        QVERIFY(request.parameters.has_value());
        ARDRONE_COMPARE_NEAR(request.parameters->mass, kSessionMass, 1e-15);
        ARDRONE_COMPARE_NEAR(request.options.kp, kScheme2Kp, 1e-15);
        ARDRONE_COMPARE_NEAR(request.options.kd, kSessionKd, 1e-15);
        QCOMPARE(request.options.padeOrder, kSessionPade);
        QCOMPARE(request.options.authors, std::string("Group 7"));
        QVERIFY(!request.options.identification);
    }

    void dialogReturnsWhatItWasGiven()
    {
        app::LabReportSettings proposed;
        proposed.flightDataDir = QStringLiteral("/data/flights");
        proposed.outDir = QStringLiteral("/home/student/report");
        proposed.authors = QStringLiteral("Group 7: A. Student");
        proposed.coverPdf = QStringLiteral("/home/student/cover.pdf");
        proposed.identification = false;
        proposed.discussion = true;
        app::LabReportDialog dialog(proposed);
        const app::LabReportSettings shown = dialog.settings();
        QCOMPARE(shown.flightDataDir, proposed.flightDataDir);
        QCOMPARE(shown.outDir, proposed.outDir);
        QCOMPARE(shown.authors, proposed.authors);
        QCOMPARE(shown.coverPdf, proposed.coverPdf);
        QCOMPARE(shown.identification, proposed.identification);
        QCOMPARE(shown.discussion, proposed.discussion);
        const QString shots = qEnvironmentVariable("ARDRONE_SCREENSHOT_DIR");
        if (!shots.isEmpty()) {
            dialog.show();
            QVERIFY(
                dialog.grab().save(QDir(shots).filePath(QStringLiteral("lab-report-dialog.png"))));
        }
    }

    // The workbench's own discussion is for teaching staff: its check box says so, is off when
    // the dialog opens (also after a report with it), and reaches the request with the cover.
    void discussionIsOffAndForTeachingStaff()
    {
        QSettings().setValue(QStringLiteral("report/discussion"), true); // never read
        const app::LabReportSettings proposed = app::proposedLabReportSettings();
        QVERIFY(!proposed.discussion);
        app::LabReportDialog dialog(proposed);
        QCheckBox* discussion = nullptr;
        for (QCheckBox* box : dialog.findChildren<QCheckBox*>())
            if (box->text().contains(QStringLiteral("teaching staff")))
                discussion = box;
        QVERIFY(discussion);
        QVERIFY(!discussion->isChecked());
        QVERIFY(discussion->text().contains(QStringLiteral("discussion")));
        discussion->setChecked(true);
        QVERIFY(dialog.settings().discussion);

        app::MainWindow window;
        app::LabReportSettings settings;
        settings.outDir = QStringLiteral("/tmp/unused");
        settings.discussion = true;
        settings.coverPdf = QStringLiteral("/tmp/cover.pdf");
        const report::ReportRequest request = app::labReportRequest(window, settings);
        QVERIFY(request.options.discussion);
        QCOMPARE(request.coverPdf, std::string("/tmp/cover.pdf"));
    }

    void exactDelayFallsBackToTheDefaultPadeOrder()
    {
        io::Workspace session;
        session.rootLocus.padeOrder = 0;
        QCOMPARE(report::reportOptionsFromWorkspace(session).padeOrder, height::kDefaultPadeOrder);
        session.rootLocus.padeOrder = 7;
        QCOMPARE(report::reportOptionsFromWorkspace(session).padeOrder, 7);
        session.identification.structure = "tf:2,0,delay";
        QCOMPARE(report::reportOptionsFromWorkspace(session).identificationStructure,
                 std::string("tf:2,0,delay"));
    }

    // A session gain the report refuses is named by the panel's field, not by a command-line
    // option the user of the dialog never typed (the panel itself keeps k_p > 0: the request's
    // gain is set here).
    void refusedSessionGainNamesItsField()
    {
        app::MainWindow window;
        QTemporaryDir out;
        report::ReportRequest request = app::labReportRequest(window, quickReportIn(out));
        request.options.kp = 0.0;
        try {
            report::buildReport(request);
            QFAIL("k_p = 0 was accepted");
        } catch (const InputError& error) {
            QCOMPARE(std::string(error.what()),
                     std::string("k_p of the Height control panel must be a positive number "
                                 "(got 0)"));
        }
        QVERIFY(!QFile::exists(QDir(out.path()).filePath(QStringLiteral("report"))));
    }

    void reportIsWrittenWithTheSessionsModel()
    {
        app::MainWindow window;
        setUpSession(window);
        QTemporaryDir out;
        QTemporaryDir noFlights;
        app::LabReportSettings settings;
        settings.flightDataDir = noFlights.path();
        settings.outDir = out.path();
        settings.identification = false;
        int calls = 0;
        const report::ReportResult result = report::buildReport(
            app::labReportRequest(window, settings), [&calls](int, int) { return ++calls > 0; });
        QVERIFY(calls > 1);
        QVERIFY(result.pages > 1);
        QVERIFY(QFile(QString::fromStdString(result.pdfPath)).size() > 0);
        // The tables carry the session's numbers: m = 0.5 kg, scheme 2 at k_p = 3, k_d = 2.
        const auto tableText = [&out](const char* name) {
            QFile file(QDir(out.path()).filePath(QStringLiteral("tables/%1").arg(name)));
            return file.open(QIODevice::ReadOnly) ? file.readAll().toStdString() : std::string();
        };
        QVERIFY(tableText("parameters.csv").find("mass,m,0.5,kg") != std::string::npos);
        QVERIFY2(tableText("schemes_closed_loop.csv").find("(2 s + 3) / (0.5 s^2 + 2 s + 3)") !=
                     std::string::npos,
                 tableText("schemes_closed_loop.csv").c_str());
        // The commands under the tables compute with the session's numbers: its parameters are
        // written beside the report, the schemes' commands take its mass and gains.
        QFile parameters(QDir(out.path()).filePath(QStringLiteral("parameters.json")));
        QVERIFY(parameters.open(QIODevice::ReadOnly));
        const nlohmann::json written = nlohmann::json::parse(parameters.readAll().toStdString());
        ARDRONE_COMPARE_NEAR(written.at("mass").at("value").get<double>(), kSessionMass, 1e-15);
        QFile index(QDir(out.path()).filePath(QStringLiteral("report.json")));
        QVERIFY(index.open(QIODevice::ReadOnly));
        const std::string evidence =
            nlohmann::json::parse(index.readAll().toStdString()).at("evidence").dump();
        QVERIFY2(evidence.find("ardrone-lab model --params parameters.json --json") !=
                     std::string::npos,
                 evidence.c_str());
        QVERIFY2(evidence.find("ardrone-lab step --loop scheme2 --kp 3 --kd 2 --m 0.5 --json") !=
                     std::string::npos,
                 evidence.c_str());
    }

    // Cancelled while 3.3's identification runs on its worker threads: the jobs stop, nothing
    // is left behind.
    void cancelDuringTheIdentificationLeavesNothing()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        app::MainWindow window;
        QTemporaryDir out, cache;
        qputenv("ARDRONE_CACHE_DIR", cache.path().toLocal8Bit());
        app::LabReportSettings settings;
        settings.flightDataDir = QString::fromStdString(testutils::realFlightDirectory());
        settings.outDir = QDir(out.path()).filePath(QStringLiteral("report"));
        settings.identification = true;
        QVERIFY_THROWS_EXCEPTION(Cancelled,
                                 report::buildReport(app::labReportRequest(window, settings),
                                                     [](int done, int) { return done < 1; }));
        QVERIFY(!QFile::exists(QDir(settings.outDir).filePath(QStringLiteral("report.pdf"))));
        QCOMPARE(QDir(cache.path()).entryList(QDir::Files).size(), 0); // the search did not end
    }

    void cancelLeavesNothing()
    {
        app::MainWindow window;
        QTemporaryDir out;
        const app::LabReportSettings settings = quickReportIn(out);
        QVERIFY_THROWS_EXCEPTION(Cancelled,
                                 report::buildReport(app::labReportRequest(window, settings),
                                                     [](int done, int) { return done < 2; }));
        QVERIFY(!QFile::exists(QDir(settings.outDir).filePath(QStringLiteral("report.pdf"))));
    }

    void cancelWhilePrintingLeavesNothing()
    {
        app::MainWindow window;
        QTemporaryDir out;
        const app::LabReportSettings settings = quickReportIn(out);
        // A full run: the callback comes between figures and printed pages too, not only
        // at the ten sections.
        int calls = 0;
        const report::ReportResult full = report::buildReport(
            app::labReportRequest(window, settings), [&calls](int, int) { return ++calls > 0; });
        QVERIFY2(calls > 10 + full.figures, qPrintable(QString::number(calls)));
        QVERIFY(QDir(settings.outDir).removeRecursively());
        // Cancelled at the last page of the PDF: still nothing left behind.
        const int lastPage = calls - 1;
        int seen = 0;
        QVERIFY_THROWS_EXCEPTION(
            Cancelled,
            report::buildReport(app::labReportRequest(window, settings),
                                [&seen, lastPage](int, int) { return ++seen < lastPage; }));
        QCOMPARE(seen, lastPage);
        QVERIFY(!QFile::exists(QDir(settings.outDir).filePath(QStringLiteral("report.pdf"))));
        QVERIFY(!QFile::exists(QDir(settings.outDir).filePath(QStringLiteral("figures"))));
    }
};

QTEST_MAIN(TestLabReportGui)
#include "test_lab_report_gui.moc"
