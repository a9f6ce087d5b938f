// The Identification panel's results survive a workspace: inner-loop on the course's four flights,
// saved, reopened in a fresh window and shown at once (the runner never started), marked out of
// date when the structure, the ticked flights or a flight file change, unmarked after a new run;
// a new run is something to save but no undo step; the structure box speaks plain words; fit
// warnings are listed under the results.
// core/io before any Qt header: keep Qt's keyword macros away from the flight record.
#include "core/flightdata/flight_file.h"
#include "core/workspace/workspace_identification.h"

#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"
#include "core/workspace/workspace.h"
#include "main_window_testing.h"
#include "testutils.h"
#include "widgets/common/inline_message.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/identification/identification_runner.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>

#include <memory>

using namespace ardrone;
using app::MainWindow;
using app::WorkspaceController;

namespace {

using testwindow::newWindow;
using testwindow::openAndWait;

/// Longest wait for a background identification [ms] (a signal, not a sleep).
constexpr int kWaitMs = 600000;
/// Well under the 4 MB workspace limit for the four flights' results.
constexpr qint64 kMaxResultsFileBytes = 1024 * 1024;

/// Runs the panel's identification; false (with the status) when it did not finish with results.
bool identify(widgets::IdentificationPanel* panel, QString* status)
{
    QSignalSpy finished(panel, &widgets::IdentificationPanel::runFinished);
    panel->run();
    // Refused at once (no flight, a bad structure): no run to wait for.
    const bool ended = panel->isRunning() ? finished.wait(kWaitMs) : finished.count() > 0;
    *status = panel->statusText();
    return ended && status->startsWith(QStringLiteral("Done"));
}

/// Every cell of `table`, row by row.
QStringList cells(const QTableWidget* table)
{
    QStringList out;
    for (int row = 0; row < table->rowCount(); ++row)
        for (int column = 0; column < table->columnCount(); ++column)
            out << (table->item(row, column) ? table->item(row, column)->text() : QString());
    return out;
}

bool hasSeriesNamed(const widgets::PlotWidget* plot, const QString& prefix)
{
    for (int i = 0; i < plot->seriesCount(); ++i)
        if (plot->series(i).name.startsWith(prefix))
            return true;
    return false;
}

} // namespace

class TestIdentificationWorkspaceGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void cleanup();
    void structureBoxSpeaksPlainWords();
    void resultsSurviveReopeningAndSayWhenOutOfDate();
};

void TestIdentificationWorkspaceGui::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    WorkspaceController::setDialogsEnabled(false);
    QFile::remove(WorkspaceController::autosavePath());
}

void TestIdentificationWorkspaceGui::cleanup()
{
    widgets::FlightLibrary::instance().clear();
}

void TestIdentificationWorkspaceGui::structureBoxSpeaksPlainWords()
{
    widgets::IdentificationPanel panel;
    auto* box = panel.findChild<QComboBox*>(QStringLiteral("identificationStructure"));
    QVERIFY(box && box->isEditable());
    panel.setStructure(QStringLiteral("tf:2,0,delay"));
    QCOMPARE(box->currentText(),
             QStringLiteral("2 poles, no zero, delay — tfest(2,0) with ioDelay"));
    QCOMPARE(panel.structure(), QStringLiteral("tf:2,0,delay"));
    panel.setStructure(QStringLiteral("inner-loop"));
    QCOMPARE(box->currentText(), QStringLiteral("Inner loop (grey box): K/(s(τs+1)) e^(−s·delay)"));
    QCOMPARE(panel.workspaceState().structure, std::string("inner-loop"));
    // The same structure written otherwise finds its entry.
    panel.setStructure(QStringLiteral("inner-loop:limit,zero"));
    QCOMPARE(panel.structure(), QStringLiteral("inner-loop:zero,limit"));
    QVERIFY(box->currentText().startsWith(QStringLiteral("Inner loop with zero and speed limit")));
    // Typed text still works.
    QLineEdit* edit = box->lineEdit();
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    QTest::keyClicks(edit, QStringLiteral("tf:3,2"));
    QCOMPARE(panel.structure(), QStringLiteral("tf:3,2"));
    QVERIFY(panel.runButton()->isEnabled());
    QTest::keyClicks(edit, QStringLiteral(",x"));
    QVERIFY(!panel.runButton()->isEnabled());
    for (int i = 0; i < box->count(); ++i)
        QVERIFY2(box->itemText(i) != box->itemData(i).toString(), qPrintable(box->itemText(i)));
}

void TestIdentificationWorkspaceGui::resultsSurviveReopeningAndSayWhenOutOfDate()
{
    ARDRONE_REQUIRE_REAL_FLIGHTS();
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // The flights beside the workspace, so that one can go missing.
    QStringList flights;
    for (const char* name : testutils::kRealFlightFiles) {
        const QString copy = dir.filePath(QString::fromLatin1(name));
        QVERIFY(QFile::copy(QString::fromStdString(testutils::realFlightPath(name)), copy));
        flights << QFileInfo(copy).absoluteFilePath();
    }
    const QString file = dir.filePath(QStringLiteral("lab") + io::kWorkspaceSuffix);
    QStringList parameters, fits;
    std::shared_ptr<const io::IdentificationResultsWorkspace> computed;
    {
        auto window = newWindow();
        widgets::IdentificationPanel* panel = window->identificationPanel();
        QVERIFY(window->experimentsPanel()->loadFlights(flights));
        panel->setStructure(QStringLiteral("inner-loop"));
        WorkspaceController* controller = window->workspace();
        controller->flushPendingEdit();
        const int undoSteps = controller->undoStack()->count();
        QString error;
        QVERIFY2(controller->saveToFile(file, &error), qPrintable(error));
        QVERIFY(!controller->isModified());

        QString status;
        QVERIFY2(identify(panel, &status), qPrintable(status));
        computed = panel->results();
        QVERIFY(computed);
        QCOMPARE(computed->result.flights.size(), std::size_t(4));
        QCOMPARE(panel->outOfDateText(), QString());
        // New results: something to save, but no undo step.
        controller->flushPendingEdit();
        QCOMPARE(controller->undoStack()->count(), undoSteps);
        QVERIFY(controller->isModified());

        // Unticking a flight after the run marks the results; ticking it again unmarks them.
        panel->setFlightChecked(flights[1], false);
        QVERIFY2(panel->outOfDateText().contains(QStringLiteral("is not ticked")),
                 qPrintable(panel->outOfDateText()));
        panel->setFlightChecked(flights[1], true);
        QCOMPARE(panel->outOfDateText(), QString());

        parameters = cells(panel->parameterTable());
        fits = cells(panel->flightTable());
        QVERIFY(!parameters.isEmpty());
        QVERIFY2(controller->saveToFile(file, &error), qPrintable(error));
        QVERIFY(!controller->isModified());
    }
    const qint64 bytes = QFileInfo(file).size();
    qInfo("workspace with inner-loop results on the four flights: %lld bytes", bytes);
    QVERIFY2(bytes < kMaxResultsFileBytes, qPrintable(QString::number(bytes)));

    widgets::FlightLibrary::instance().clear();
    auto fresh = newWindow();
    widgets::IdentificationPanel* panel = fresh->identificationPanel();
    QString message;
    QVERIFY2(openAndWait(fresh->workspace(), file, &message), qPrintable(message));
    QVERIFY2(message.isEmpty(), qPrintable(message));
    // Shown at once, without identifying.
    const auto* runner = panel->findChild<widgets::IdentificationRunner*>();
    QVERIFY(runner && !runner->finishedRun() && !runner->isRunning());
    QCOMPARE(panel->progressBar()->value(), 0);
    QVERIFY(!fresh->workspace()->isModified());
    QCOMPARE(cells(panel->parameterTable()), parameters);
    QCOMPARE(cells(panel->flightTable()), fits);
    const auto restored = panel->results();
    QVERIFY(restored);
    QCOMPARE(restored->result.flights.size(), computed->result.flights.size());
    for (std::size_t i = 0; i < computed->result.flights.size(); ++i)
        ARDRONE_COMPARE_NEAR(restored->result.flights[i].fitPercent,
                             computed->result.flights[i].fitPercent, 0.0);
    for (std::size_t i = 0; i < computed->result.greyBox->params.size(); ++i)
        ARDRONE_COMPARE_NEAR(restored->result.greyBox->params[i].value,
                             computed->result.greyBox->params[i].value, 0.0);
    QVERIFY(io::sameIdentificationResults(restored, computed));
    QCOMPARE(panel->outOfDateText(), QString());
    QVERIFY(panel->autocorrelationPlot()->seriesCount() > 0);
    QVERIFY(panel->poleZeroPlot()->seriesCount() > 0);
    QVERIFY(hasSeriesNamed(panel->windowPlot(), QStringLiteral("Model (fit")));

    // Another structure: the results stay, marked out of date.
    const int rows = panel->parameterTable()->rowCount();
    panel->setStructure(QStringLiteral("tf:2,0"));
    const QString banner = panel->outOfDateText();
    QVERIFY2(banner.startsWith(QStringLiteral("Out of date: computed with “Inner loop")),
             qPrintable(banner));
    QVERIFY2(banner.contains(QStringLiteral("the structure (now tf:2,0)")), qPrintable(banner));
    QVERIFY2(banner.contains(QStringLiteral("Press Identify")), qPrintable(banner));
    QCOMPARE(panel->parameterTable()->rowCount(), rows);
    // Undo takes the structure back, and with it the marker; the results stay.
    fresh->workspace()->flushPendingEdit();
    fresh->workspace()->undoStack()->undo();
    QCOMPARE(panel->structure(), QStringLiteral("inner-loop"));
    QCOMPARE(panel->outOfDateText(), QString());
    QVERIFY(panel->results() == restored);

    // Hand-made warnings are listed under the results, each with its marker.
    auto warned = std::make_shared<io::IdentificationResultsWorkspace>(*restored);
    warned->result.warnings = {{"at-bound", "delay at its bound"}};
    for (ident::FlightIdentification& f : warned->result.flights)
        f.warnings.clear();
    warned->result.flights[0].warnings = {{"far-zero", "zero far beyond the bandwidth"}};
    panel->restoreResults(warned);
    const QString first =
        QFileInfo(QString::fromStdString(restored->result.flights[0].name)).fileName();
    QCOMPARE(panel->warningsText(),
             QStringLiteral("delay at its bound\n%1: zero far beyond the bandwidth").arg(first));
    const auto* warnings =
        panel->findChild<widgets::MessageLabel*>(QStringLiteral("identificationWarnings"));
    QVERIFY(warnings && warnings->isVisibleTo(panel));
    for (const widgets::MessageLabel::Line& line : warnings->lines())
        QVERIFY(line.kind == widgets::MessageKind::Warning); // drawn after the ⚠ marker
    // Residual notes: one plain line naming the flights, after the warnings.
    auto noted = std::make_shared<io::IdentificationResultsWorkspace>(*warned);
    noted->result.flights[1].warnings = {{"coloured-residuals", "not white", ident::kNoteSeverity}};
    panel->restoreResults(noted);
    QCOMPARE(int(warnings->lines().size()), 3);
    QVERIFY(warnings->lines().back().kind == widgets::MessageKind::Plain);
    QVERIFY(warnings->lines().back().text.contains(
        QFileInfo(QString::fromStdString(restored->result.flights[1].name)).fileName()));
    // Empty when none.
    auto quiet = std::make_shared<io::IdentificationResultsWorkspace>(*warned);
    quiet->result.warnings.clear();
    quiet->result.flights[0].warnings.clear();
    panel->restoreResults(quiet);
    QCOMPARE(panel->warningsText(), QString());
    QVERIFY(!warnings->isVisibleTo(panel));
    panel->restoreResults(restored);

    // A flight file gone: reopened, the results are shown and say so.
    QVERIFY(QFile::remove(flights[2]));
    widgets::FlightLibrary::instance().clear();
    auto third = newWindow();
    QVERIFY(openAndWait(third->workspace(), file, &message));
    QVERIFY2(message.contains(QFileInfo(flights[2]).fileName()), qPrintable(message));
    widgets::IdentificationPanel* reopened = third->identificationPanel();
    QCOMPARE(cells(reopened->parameterTable()), parameters);
    const QString missing = reopened->outOfDateText();
    QVERIFY2(missing.contains(QFileInfo(flights[2]).fileName() + QStringLiteral(" is not loaded")),
             qPrintable(missing));
    // A new identification on what is there: current again.
    QString status;
    reopened->setStructure(QStringLiteral("tf:2,0"));
    QVERIFY2(identify(reopened, &status), qPrintable(status));
    QCOMPARE(reopened->outOfDateText(), QString());
    QCOMPARE(reopened->results()->result.flights.size(), std::size_t(3));
    QVERIFY(third->workspace()->isModified());
}

QTEST_MAIN(TestIdentificationWorkspaceGui)
#include "test_identification_workspace_gui.moc"
