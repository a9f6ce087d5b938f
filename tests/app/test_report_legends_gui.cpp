// Legends never cover data in the lab report (issue 14): every figure the report writes, laid
// out at its export size, counts the data points under its legend: zero.
#include "app/report/report_builder.h"
#include "app/report/report_figures.h"
#include "testutils.h"
#include "widgets/legend_coverage.h"
#include "widgets/plot/plot_widget.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

using namespace ardrone;

class TestReportLegendsGui : public QObject {
    Q_OBJECT
private slots:
    void everyFigureKeepsItsDataVisible()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QTemporaryDir out;
        QVERIFY(out.isValid());
        int figures = 0;
        int total = 0;
        QStringList where;
        report::FigureRenderer::setInspector(
            [&](const std::string& name, widgets::PlotWidget& plot) {
                ++figures;
                QStringList names;
                const int covered = testutils::coveredByLegend(plot.customPlot(), &names);
                if (covered > 0)
                    where << QStringLiteral("%1: %2").arg(QString::fromStdString(name),
                                                          names.join(QStringLiteral(", ")));
                total += covered;
            });
        report::ReportRequest request;
        request.flightDataDir = testutils::realFlightDirectory();
        request.outDir = out.path().toStdString();
        request.options.identificationStructure = "tf:2,1,delay";
        const report::ReportResult result = report::buildReport(request);
        report::FigureRenderer::setInspector({});
        QCOMPARE(figures, result.figures);
        const QString shots = qEnvironmentVariable("ARDRONE_SCREENSHOT_DIR");
        if (!shots.isEmpty())
            for (const QString& png : QDir(QDir(out.path()).filePath(QStringLiteral("figures")))
                                          .entryList({QStringLiteral("*.png")}))
                QFile::copy(QDir(out.path()).filePath(QStringLiteral("figures/") + png),
                            QDir(shots).filePath(QStringLiteral("report-") + png));
        qInfo("%d report figures, %d data points under a legend", figures, total);
        QVERIFY2(total == 0, qPrintable(where.join(QLatin1Char('\n'))));
    }
};

QTEST_MAIN(TestReportLegendsGui)
#include "test_report_legends_gui.moc"
