// Experiments and Identification panels, driven offscreen: flight overlay, Table 1 comparison,
// saturation warnings, background identification with progress and cancel, screenshots.
// core/io before any Qt header: io::FlightRecord has a member named `signals`, Qt's macro.
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/sim/hover_simulation.h"

namespace {
/// The lab layout: 9 channels, the height in column 9 (attitude and speeds read 0).
void setLabSignals(ardrone::io::FlightRecord& record)
{
    const auto n = Eigen::Index(record.time.size());
    record.channels = Eigen::MatrixXd::Zero(n, Eigen::Index(ardrone::io::labSignalNames().size()));
    for (Eigen::Index i = 0; i < n; ++i)
        record.channels(i, ardrone::io::kLabHeightColumn) = record.height[std::size_t(i)];
    record.signalNames = ardrone::io::labSignalNames();
    record.signalUnits = ardrone::io::labSignalUnits();
    record.heightColumn = ardrone::io::kLabHeightColumn;
}
} // namespace

#include "testutils.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QApplication>
#include <QDir>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <qcustomplot.h>

#include <random>

using namespace ardrone;
using namespace ardrone::widgets;

namespace {

constexpr double kNoiseStd = 0.005; ///< m, synthetic sonar noise
constexpr unsigned kNoiseSeed = 20261212;
constexpr int kSubsample = 13;           ///< 0.065 s / 0.005 s
constexpr double kFlightDuration = 28.0; ///< s

/// A flight as the kit would record it: the kit simulation of a Table 1 row sampled at the
/// controller rate, seeded noise while airborne (the ground reads exactly 0).
QString writeSyntheticFlight(const QString& folder, const experiment::Table1Row& row, unsigned seed)
{
    sim::HoverExperiment experiment = experiment::table1Experiment(row, kFlightDuration);
    const sim::HoverResult result = sim::simulateHover(experiment);
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, kNoiseStd);
    io::FlightRecord record;
    for (std::size_t i = 0; i < result.time.size(); i += kSubsample) {
        record.time.push_back(double(i / kSubsample) * sim::kKitControllerPeriod);
        const double h = result.height[i];
        record.height.push_back(h > 0.0 ? std::max(1e-3, h + noise(random)) : 0.0);
    }
    setLabSignals(record);
    const QString path = QDir(folder).absoluteFilePath(QString::fromStdString(row.flightFile));
    io::writeFlightFile(path.toStdString(), record);
    return path;
}

int seriesWithPoints(const PlotWidget* plot, std::size_t points, const QString& nameContains)
{
    int found = -1;
    for (int i = 0; i < plot->seriesCount(); ++i)
        if (plot->series(i).x.size() == points && plot->series(i).name.contains(nameContains))
            found = i;
    return found;
}

/// Rows of the comparison table whose "Source" is `source`.
QList<int> rowsOf(const QTableWidget* table, const QString& source)
{
    QList<int> rows;
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 2) && table->item(r, 2)->text() == source)
            rows << r;
    return rows;
}

double cellNumber(const QTableWidget* table, int row, int column)
{
    bool ok = false;
    const double value = table->item(row, column)->text().toDouble(&ok);
    return ok ? value : NAN;
}

} // namespace

class TestExperimentPanels : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    QStringList m_synthetic; ///< one per Table 1 row

    static QString realFlightDir()
    {
        return QString::fromStdString(testutils::realFlightDirectory());
    }
    static bool haveRealFlights() { return testutils::realFlightsPresent(); }

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("ardrone-lab-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_experiment_panels"));
        flightfiles::clearRecentFiles();
        QVERIFY(m_dir.isValid());
        unsigned seed = kNoiseSeed;
        for (const experiment::Table1Row& row : experiment::table1())
            m_synthetic << writeSyntheticFlight(m_dir.path(), row, seed++);
    }

    void init() { FlightLibrary::instance().clear(); }

    void loadingAFlightOverlaysIt()
    {
        ExperimentsPanel panel;
        const std::size_t n = io::readFlightFile(m_synthetic[2].toStdString()).time.size();
        QVERIFY(n > 100);
        QCOMPARE(seriesWithPoints(panel.plot(), n, QStringLiteral("Flight")), -1);
        QVERIFY(panel.loadFlights({m_synthetic[2]}));
        // In the legend by its gain (the only flight of k_p 2.4).
        QTRY_VERIFY(seriesWithPoints(panel.plot(), n, QStringLiteral("Flight k_p 2.4")) >= 0);
        QCOMPARE(flightfiles::recentFiles().value(0), QFileInfo(m_synthetic[2]).absoluteFilePath());
        // A file that is not a flight is refused inline, the overlay stays.
        const QString junk = m_dir.filePath(QStringLiteral("junk.mat"));
        QFile file(junk);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("not a MAT file");
        file.close();
        QVERIFY(!panel.loadFlights({junk}));
        QCOMPARE(int(FlightLibrary::instance().flights().size()), 1);
    }

    void loadingTheCourseFlightsOverlaysThem()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ExperimentsPanel panel;
        QStringList files;
        for (const experiment::Table1Row& row : experiment::table1())
            files << realFlightDir() + '/' + QString::fromStdString(row.flightFile);
        QVERIFY(panel.loadFlights(files));
        panel.runAll();
        for (const experiment::Table1Row& row : experiment::table1()) {
            const QString path = realFlightDir() + '/' + QString::fromStdString(row.flightFile);
            const std::size_t n = io::readFlightFile(path.toStdString()).time.size();
            QVERIFY2(
                seriesWithPoints(panel.plot(), n, QStringLiteral("Flight k_p %1").arg(row.kp)) >= 0,
                qPrintable(path));
        }
        // Row 3 against its real flight: a fit between 0 and 100 %.
        for (int r = 0; r < 4; ++r)
            panel.setTable1Checked(r, r == 2);
        panel.runAll();
        const QList<int> sim = rowsOf(panel.comparisonTable(), QStringLiteral("Simulation"));
        QCOMPARE(sim.size(), 1);
        const double fit = cellNumber(panel.comparisonTable(), sim[0], 3);
        QVERIFY2(fit > 0.0 && fit < 100.0, qPrintable(QString::number(fit)));
        qInfo("Table 1 row 3, kit simulation vs real flight: fit %.1f %%", fit);
    }

    void table1Row3FillsTheComparison()
    {
        ExperimentsPanel panel;
        for (int r = 0; r < 4; ++r)
            panel.setTable1Checked(r, r == 2);
        panel.runAll();
        QCOMPARE(panel.runCount(), 1);
        // No flight: simulation and theory, the theory's fit against the simulation.
        const QList<int> theory = rowsOf(panel.comparisonTable(), QStringLiteral("Theory"));
        QCOMPARE(theory.size(), 1);
        const double theoryFit = cellNumber(panel.comparisonTable(), theory[0], 3);
        QVERIFY2(theoryFit >= 0.0 && theoryFit <= 100.0, qPrintable(QString::number(theoryFit)));

        // With the row's flight: simulation, experiment, theory, the fit against the flight.
        QVERIFY(panel.loadFlights({m_synthetic[2]}));
        panel.runAll();
        const QList<int> sim = rowsOf(panel.comparisonTable(), QStringLiteral("Simulation"));
        QCOMPARE(sim.size(), 1);
        QCOMPARE(rowsOf(panel.comparisonTable(), QStringLiteral("Experiment")).size(), 1);
        const double fit = cellNumber(panel.comparisonTable(), sim[0], 3);
        QVERIFY2(fit >= 0.0 && fit <= 100.0, qPrintable(QString::number(fit)));
        // The synthetic flight is the same simulation plus 5 mm noise: a near-perfect fit.
        QVERIFY2(fit > 90.0, qPrintable(QString::number(fit)));
        const double overshoot = cellNumber(panel.comparisonTable(), sim[0], 5);
        QVERIFY(std::isfinite(overshoot) && overshoot >= 0.0);
    }

    void saturatingCustomStepShowsTheWarning()
    {
        ExperimentsPanel panel;
        for (int r = 0; r < 4; ++r)
            panel.setTable1Checked(r, false);
        panel.addCustomExperiment(0.5, QStringLiteral("5:1,15:0.5"));
        panel.runAll();
        QVERIFY2(!panel.warningText().contains(QStringLiteral("the command saturates")),
                 qPrintable(panel.warningText()));
        // k_p 4 x 0.5 m = 2 > 1: one unit over the limit.
        panel.addCustomExperiment(4.0, QStringLiteral("5:0.2,15:0.5"));
        panel.runAll();
        const QString text = panel.warningText();
        QVERIFY2(text.contains(QStringLiteral("Custom 2")) &&
                     text.contains(QStringLiteral("the command saturates")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("= 2 &gt; 1")) ||
                     text.contains(QStringLiteral("= 2 > 1")),
                 qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("Custom 1:")), qPrintable(text));
        // A malformed step is reported inline and the other rows still run.
        panel.addCustomExperiment(1.0, QStringLiteral("5:x"));
        panel.runAll();
        QVERIFY2(panel.warningText().contains(QStringLiteral("not a number")),
                 qPrintable(panel.warningText()));
        QCOMPARE(panel.runCount(), 2);
    }

    void identificationRunsInTheBackgroundAndCancels()
    {
        QVERIFY(FlightLibrary::instance().load(m_synthetic).isEmpty());
        IdentificationPanel panel;
        panel.setStructure(QStringLiteral("inner-loop:zero,limit"));
        panel.setCrossValidation(true);
        QSignalSpy finished(&panel, &IdentificationPanel::runFinished);
        // A whole run: run() returns at once (the work is on another thread), the progress bar
        // ends full and the results arrive.
        panel.run();
        QVERIFY(panel.isRunning());
        QVERIFY(panel.cancelButton()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
        QVERIFY2(!panel.wasCancelled(), qPrintable(panel.statusText()));
        QCOMPARE(panel.progressBar()->value(), panel.progressBar()->maximum());
        const int rowsOfTheWholeRun = panel.parameterTable()->rowCount();
        QVERIFY(rowsOfTheWholeRun > 0);
        // Cancelled while it runs (the parallel fits take far longer than this call): the panel
        // says so and keeps the whole run's results, nothing of the cancelled one.
        panel.run();
        QVERIFY(panel.isRunning());
        panel.cancel();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 60000);
        QVERIFY(!panel.isRunning());
        QVERIFY(panel.wasCancelled());
        QVERIFY2(panel.statusText().contains(QStringLiteral("cancelled")),
                 qPrintable(panel.statusText()));
        QCOMPARE(panel.parameterTable()->rowCount(), rowsOfTheWholeRun);
    }

    void identificationFillsTheResults()
    {
        QVERIFY(FlightLibrary::instance().load({m_synthetic[1], m_synthetic[2]}).isEmpty());
        IdentificationPanel panel;
        panel.setStructure(QStringLiteral("tf:2,1,x"));
        QVERIFY(!panel.runButton()->isEnabled()); // inline error, no run
        panel.setStructure(QStringLiteral("tf:2,0"));
        QVERIFY(panel.runButton()->isEnabled());
        QSignalSpy finished(&panel, &IdentificationPanel::runFinished);
        panel.run();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
        QVERIFY2(!panel.wasCancelled(), qPrintable(panel.statusText()));
        QCOMPARE(panel.flightTable()->rowCount(), 2);
        // tf:2,0 per flight: b0, a1, a2 each with a standard deviation.
        QCOMPARE(panel.parameterTable()->rowCount(), 6);
        for (int r = 0; r < 2; ++r) {
            const double fit = cellNumber(panel.flightTable(), r, 3);
            QVERIFY2(fit > 80.0 && fit <= 100.0, qPrintable(QString::number(fit)));
        }
        QVERIFY(panel.parameterTable()->item(0, 3)->text().startsWith(QStringLiteral("±")));
        QCOMPARE(panel.progressBar()->value(), panel.progressBar()->maximum());
        QVERIFY(panel.autocorrelationPlot()->seriesCount() == 1);
        QCOMPARE(panel.autocorrelationPlot()->series(0).x.size(), std::size_t(26));
        QVERIFY(panel.poleZeroPlot()->seriesCount() > 2);
        // The model output is drawn over the flight.
        QVERIFY(panel.windowPlot()->seriesCount() >= 2);
    }

    void windowPickedByDragging()
    {
        QVERIFY(FlightLibrary::instance().load({m_synthetic[2]}).isEmpty());
        IdentificationPanel panel;
        panel.resize(1400, 900);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        PlotWidget* plot = panel.windowPlot();
        plot->replot();
        const QPointF from = plot->coordToPixel(16.0, 1.0);
        const QPointF to = plot->coordToPixel(24.0, 1.0);
        QWidget* target = plot->customPlot();
        QTest::mousePress(target, Qt::LeftButton, {}, from.toPoint());
        QTest::mouseMove(target, ((from + to) / 2).toPoint());
        QTest::mouseRelease(target, Qt::LeftButton, {}, to.toPoint());
        const auto flight = FlightLibrary::instance().flights().front();
        QVERIFY(flight->windowPicked);
        ARDRONE_COMPARE_NEAR(flight->windowStart, 16.0, 0.2);
        ARDRONE_COMPARE_NEAR(flight->windowEnd, 24.0, 0.2);
        // A window on the ground is refused: the previous one stays.
        QVERIFY(!panel.pickWindow(0.0, 3.0));
        ARDRONE_COMPARE_NEAR(FlightLibrary::instance().flights().front()->windowStart, 16.0, 0.2);
    }

    void screenshots()
    {
        const QTemporaryDir screenshotDir;
        QVERIFY(screenshotDir.isValid());
        QStringList files = m_synthetic;
        if (haveRealFlights()) {
            files.clear();
            for (const experiment::Table1Row& row : experiment::table1())
                files << realFlightDir() + '/' + QString::fromStdString(row.flightFile);
        }
        QVERIFY(FlightLibrary::instance().load(files).isEmpty());
        ExperimentsPanel experiments;
        experiments.addCustomExperiment(4.0, QStringLiteral("5:1,15:0.5"));
        experiments.resize(1600, 1000);
        experiments.show();
        QVERIFY(QTest::qWaitForWindowExposed(&experiments));
        experiments.runAll();
        QTest::qWait(100);
        QVERIFY(experiments.grab().save(screenshotDir.filePath(QStringLiteral("experiments.png"))));

        IdentificationPanel identification;
        identification.setStructure(QStringLiteral("inner-loop:limit"));
        identification.setCrossValidation(true);
        identification.resize(1600, 1000);
        identification.show();
        QVERIFY(QTest::qWaitForWindowExposed(&identification));
        QSignalSpy finished(&identification, &IdentificationPanel::runFinished);
        identification.run();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 400000);
        QVERIFY2(!identification.wasCancelled(), qPrintable(identification.statusText()));
        QTest::qWait(100);
        QVERIFY(identification.grab().save(
            screenshotDir.filePath(QStringLiteral("identification.png"))));
        qInfo("screenshots of %s flights", haveRealFlights() ? "real" : "synthetic");
    }
};

QTEST_MAIN(TestExperimentPanels)
#include "test_experiment_panels.moc"
