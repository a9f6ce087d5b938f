// Exports a student hands in (issue 14): default file names from the panel's content, no window
// hints in exported titles, one dialog for figures and CSV with a remembered background, numbers
// as a person writes them, narrow plots and tables that elide with the full text in a tooltip,
// report tables that break file names at underscores.
#include "app/report/report_table.h"
#include "core/common/format.h"
#include "testutils.h"
#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QScopeGuard>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>

#include <cmath>

using namespace ardrone;
using namespace ardrone::widgets;

namespace {

QString readText(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

void addLine(PlotWidget& plot)
{
    Series line;
    line.name = QStringLiteral("k_p = 1");
    line.x = {0.0, 0.5, 1.0};
    line.y = {0.0, 1.0, 2.0};
    plot.addSeries(line);
}

} // namespace

class TestPlotExports : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); } // QSettings aside
    void exportedTitleHasNoWindowHint();
    void experimentsExportNameFollowsTheTicks();
    void fileNameFromPartsIsSafe();
    void csvExportUsesTheExportDialog();
    void backgroundChoiceIsRemembered();
    void tinyOvershootFormatsAsZero();
    void narrowPlotFoldsToolsAndElidesTitle();
    void elidedCellShowsFullTextInToolTip();
    void fileNamesKeepTheirEndWordsTheirStart();
    void axisLabelsShortenToTheirAxis();
    void reportTableKeepsFileNamesWhole();
    void hiddenCurvesLeaveTheFigure();
    void exportOverAnExistingFileAsks();
};

void TestPlotExports::exportedTitleHasNoWindowHint()
{
    IdentificationPanel panel;
    panel.resize(1400, 900);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    PlotWidget* plot = panel.windowPlot();
    QCOMPARE(plot->title(), QStringLiteral("Flight and identification window"));
    QVERIFY(plot->shownTitle().contains(QStringLiteral("(drag to pick)")));
    QCOMPARE(plot->exportName(), QStringLiteral("identification-flight-window"));

    addLine(*plot);
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("window.svg"));
    QString error;
    QVERIFY2(plot->exportImage(path, ExportOptions{}, &error), qPrintable(error));
    const QString svg = readText(path);
    QVERIFY(svg.contains(QStringLiteral("Flight and identification window")));
    QVERIFY(!svg.contains(QStringLiteral("drag to pick")));
    // Back on screen with its hint.
    QVERIFY(plot->shownTitle().contains(QStringLiteral("(drag to pick)")));
}

void TestPlotExports::experimentsExportNameFollowsTheTicks()
{
    ExperimentsPanel panel;
    QCOMPARE(panel.plot()->exportName(), QStringLiteral("experiments-table1-kp0.5-1-2.4-3.2"));
    for (int row : {0, 1, 3})
        panel.setTable1Checked(row, false);
    panel.runAll();
    QCOMPARE(panel.plot()->exportName(), QStringLiteral("experiments-table1-kp2.4"));
    panel.addCustomExperiment(1.5, QStringLiteral("5:1"));
    panel.setPlant(QStringLiteral("scheme1"));
    panel.runAll();
    QCOMPARE(panel.plot()->exportName(),
             QStringLiteral("experiments-table1-kp2.4-custom-kp1.5-scheme1"));
}

void TestPlotExports::fileNameFromPartsIsSafe()
{
    QCOMPARE(ExportDialog::fileNameFromParts({QStringLiteral("Root locus"), QStringLiteral("kit"),
                                              QString(), QStringLiteral("pade3"),
                                              QStringLiteral("kp1")}),
             QStringLiteral("root-locus-kit-pade3-kp1"));
    QCOMPARE(ExportDialog::fileNameFromParts({QStringLiteral("identification-flight-window"),
                                              QStringLiteral("height_step_0_5_1_0")}),
             QStringLiteral("identification-flight-window-height_step_0_5_1_0"));
    QCOMPARE(ExportDialog::fileNameFromParts({QStringLiteral("a/b: c")}), QStringLiteral("a-b-c"));
    QCOMPARE(ExportDialog::fileNameFromParts({}), QStringLiteral("figure"));
    PlotWidget plot;
    plot.setTitle(QStringLiteral("Residual autocorrelation (99 % band)"));
    QCOMPARE(plot.exportName(), QStringLiteral("residual-autocorrelation-99-band"));
    plot.setExportName(QStringLiteral("residual-autocorrelation-kp0.5"));
    QCOMPARE(plot.exportName(), QStringLiteral("residual-autocorrelation-kp0.5"));
}

void TestPlotExports::csvExportUsesTheExportDialog()
{
    PlotWidget plot;
    plot.setTitle(QStringLiteral("Step"));
    plot.setExportName(QStringLiteral("step-kp1"));
    addLine(plot);
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("data.csv"));
    bool sawDialog = false;
    bool sizeDisabled = false;
    QString sizeToolTip, suggested;
    QTimer::singleShot(0, this, [&] {
        auto* dialog = qobject_cast<ExportDialog*>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        sawDialog = dialog->csvChosen();
        auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("exportPath"));
        suggested = QFileInfo(name->text()).fileName();
        const auto spins = dialog->findChildren<QSpinBox*>();
        sizeDisabled = !spins.isEmpty() && !spins.front()->isEnabled();
        sizeToolTip = spins.isEmpty() ? QString() : spins.front()->toolTip();
        name->setText(path);
        dialog->accept();
    });
    plot.exportCsvAction()->trigger();
    QVERIFY(sawDialog);
    QCOMPARE(suggested, QStringLiteral("step-kp1.csv"));
    QVERIFY(sizeDisabled);
    QVERIFY(sizeToolTip.contains(QStringLiteral("CSV")));
    QCOMPARE(readText(path), plot.csvText());
}

void TestPlotExports::hiddenCurvesLeaveTheFigure()
{
    // "Only k_p 2.4": two curves and a shaded window each; k_p 0.5 hidden.
    PlotWidget plot;
    plot.resize(800, 500);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    for (const auto& [name, end] :
         {std::pair{QStringLiteral("k_p 0.5"), 42.0}, std::pair{QStringLiteral("k_p 2.4"), 30.0}}) {
        Series curve;
        curve.name = name;
        curve.x = {0.0, end};
        curve.y = {0.0, 1.0};
        plot.addSeries(curve);
        Series theory = curve; // out of the legend, hidden with its entry
        theory.name = name + QStringLiteral(" theory");
        theory.inLegend = false;
        theory.legendEntry = name;
        plot.addSeries(theory);
        plot.setOverlayOwner(name);
        plot.addRegion({end - 5.0, end, end, end - 5.0}, {-1.0, -1.0, 2.0, 2.0}, Qt::gray);
        plot.setOverlayOwner(QString());
    }
    plot.resetView();
    QSignalSpy changed(&plot, &PlotWidget::hiddenEntriesChanged);
    plot.setLegendEntryShown(QStringLiteral("k_p 0.5"), false);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(plot.hiddenEntries(), QStringList{QStringLiteral("k_p 0.5")});
    QApplication::processEvents();
    // The automatic view frames what is shown: 30 s, not the hidden curve's 42 s.
    QVERIFY2(testutils::near(plot.customPlot()->xAxis->range().upper, 30.0, 1e-9),
             qPrintable(QString::number(plot.customPlot()->xAxis->range().upper)));
    // The legend: the shown entry, then the line that brings the hidden one back (window only).
    QCOMPARE(plot.customPlot()->legend->itemCount(), 2);
    // The data and the pictures: only k_p 2.4.
    QVERIFY(!plot.csvText().contains(QStringLiteral("k_p 0.5")));
    QVERIFY(plot.csvText().contains(QStringLiteral("k_p 2.4")));
    const QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("only.svg"));
    QVERIFY(plot.exportImage(svg));
    const QString drawn = readText(svg);
    QVERIFY(!drawn.contains(QStringLiteral("k_p 0.5")));
    QVERIFY(!drawn.contains(QStringLiteral("hidden")));
    QVERIFY(drawn.contains(QStringLiteral("k_p 2.4")));
    // Back to the window: the legend line is there again; shown again, the view is 42 s.
    QCOMPARE(plot.customPlot()->legend->itemCount(), 2);
    plot.setHiddenEntries({});
    QCOMPARE(plot.customPlot()->legend->itemCount(), 2);
    QVERIFY(testutils::near(plot.customPlot()->xAxis->range().upper, 42.0, 1e-9));
    // A redrawn series keeps its entry hidden.
    plot.setHiddenEntries({QStringLiteral("k_p 2.4")});
    plot.clearSeries();
    addLine(plot);
    Series again;
    again.name = QStringLiteral("k_p 2.4");
    again.x = {0.0, 1.0};
    again.y = {0.0, 1.0};
    const int index = plot.addSeries(again);
    QVERIFY(!plot.seriesVisible(index));
}

void TestPlotExports::exportOverAnExistingFileAsks()
{
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("figure.png"));
    QFile existing(path);
    QVERIFY(existing.open(QIODevice::WriteOnly));
    existing.write("first export");
    existing.close();
    QStringList asked;
    bool answer = false;
    ExportDialog::setReplaceQuestion([&](QWidget*, const QString& file) {
        asked << file;
        return answer;
    });
    const auto restore = qScopeGuard(
        [] { ExportDialog::setReplaceQuestion([](QWidget*, const QString&) { return true; }); });
    ExportDialog dialog(QStringLiteral("figure"), QSize(640, 400));
    dialog.findChild<QLineEdit*>(QStringLiteral("exportPath"))->setText(path);
    dialog.accept();
    QCOMPARE(asked, QStringList{path});
    QCOMPARE(dialog.result(), int(QDialog::Rejected)); // "No": back to the dialog
    answer = true;
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QCOMPARE(asked.size(), 2);
    // A new file is not asked about.
    dialog.findChild<QLineEdit*>(QStringLiteral("exportPath"))
        ->setText(dir.filePath(QStringLiteral("new.png")));
    dialog.accept();
    QCOMPARE(asked.size(), 2);
}

void TestPlotExports::backgroundChoiceIsRemembered()
{
    const QTemporaryDir dir;
    for (const bool light : {false, true}) {
        ExportDialog dialog(QStringLiteral("figure"), QSize(640, 400));
        auto* background = dialog.findChild<QComboBox*>(QStringLiteral("exportBackground"));
        QVERIFY(background);
        background->setCurrentIndex(background->findData(light));
        dialog.findChild<QLineEdit*>(QStringLiteral("exportPath"))
            ->setText(dir.filePath(QStringLiteral("figure.png")));
        dialog.accept();
        const ExportDialog next(QStringLiteral("other"), QSize(640, 400));
        QCOMPARE(next.options().lightTheme, light);
        // The folder of the last export is proposed again.
        QCOMPARE(QFileInfo(next.filePath()).absolutePath(),
                 QFileInfo(dir.path()).absoluteFilePath());
    }
}

void TestPlotExports::tinyOvershootFormatsAsZero()
{
    QCOMPARE(formatPercent(1.747e-06), std::string("0.0"));
    QCOMPARE(formatPercent(0.000188), std::string("0.0"));
    QCOMPARE(formatPercent(-1e-9), std::string("0.0"));
    QCOMPARE(formatPercent(16.2873), std::string("16.3"));
    QCOMPARE(formatFixed(0.25, 2), std::string("0.25"));
    QCOMPARE(formatFixed(NAN, 1), std::string("NaN"));
    QCOMPARE(percentText(1.747e-06), QStringLiteral("0.0"));
    QCOMPARE(percentText(NAN), QStringLiteral("—"));
}

void TestPlotExports::narrowPlotFoldsToolsAndElidesTitle()
{
    // Twice the usual font: the buttons no longer fit the plot's least width.
    const QFont usual = QApplication::font();
    QFont large = usual;
    large.setPointSizeF(2.0 * QFontInfo(usual).pointSizeF());
    QApplication::setFont(large);
    const auto restore = qScopeGuard([&usual] { QApplication::setFont(usual); });
    PlotWidget plot;
    const QString title = QStringLiteral("Height steps: simulation, theory, reference and flights");
    plot.setTitle(title, QStringLiteral("drag to pick"));
    addLine(plot);
    plot.resize(280, 320);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QTRY_VERIFY(plot.toolsFolded());
    QVERIFY(plot.toolsMenuButton()->isVisible());
    const QList<QAction*> tools = plot.toolsMenuButton()->menu()->actions();
    QVERIFY(tools.contains(plot.exportImageAction()) && tools.contains(plot.exportCsvAction()));
    // No clipped "»": the bar's own overflow button stays hidden, every button shown fits.
    const auto* overflow =
        plot.toolBar()->findChild<QToolButton*>(QStringLiteral("qt_toolbar_ext_button"));
    QVERIFY(!overflow || !overflow->isVisible());
    for (QToolButton* button : plot.toolBar()->findChildren<QToolButton*>())
        if (button->isVisible())
            QVERIFY(plot.toolBar()->rect().contains(button->geometry()));
    QVERIFY(plot.shownTitle().endsWith(QStringLiteral("…")));
    QVERIFY(!plot.shownTitle().contains('\n'));
    QCOMPARE(plot.titleToolTip(), title + QStringLiteral(" (drag to pick)"));

    plot.resize(1600, 320);
    QTRY_VERIFY(!plot.toolsFolded());
    QCOMPARE(plot.shownTitle(), title + QStringLiteral(" (drag to pick)"));
    QVERIFY(plot.titleToolTip().isEmpty());
}

void TestPlotExports::elidedCellShowsFullTextInToolTip()
{
    QTableWidget table(2, 1);
    elideCellsWithToolTips(&table);
    const QString name = QStringLiteral("height_step_2_4_0_25.mat");
    table.setItem(0, 0, new QTableWidgetItem(name));
    auto* own = new QTableWidgetItem(name);
    own->setToolTip(QStringLiteral("its own"));
    table.setItem(1, 0, own);
    table.setColumnWidth(0, 40);
    table.resize(300, 200);
    table.show();
    QVERIFY(QTest::qWaitForWindowExposed(&table));
    QCOMPARE(cellToolTip(&table, table.model()->index(0, 0)), name);
    QCOMPARE(cellToolTip(&table, table.model()->index(1, 0)), QStringLiteral("its own"));
    table.setColumnWidth(0, 280);
    QVERIFY(cellToolTip(&table, table.model()->index(0, 0)).isEmpty());
}

void TestPlotExports::fileNamesKeepTheirEndWordsTheirStart()
{
    // The course's four flights differ only after "height_step_": cut at the start, the end
    // ("…_2_4_0_25.mat") tells them apart.
    QCOMPARE(elideModeFor(QStringLiteral("height_step_2_4_0_25.mat")), Qt::ElideLeft);
    QCOMPARE(elideModeFor(QStringLiteral("flight-2026-12-24.csv")), Qt::ElideLeft);
    QCOMPARE(elideModeFor(QStringLiteral("inner-loop:osc,mode2")), Qt::ElideMiddle);
    QCOMPARE(elideModeFor(QStringLiteral("0.80035")), Qt::ElideMiddle);
    QCOMPARE(elideModeFor(QStringLiteral("m/s per unit command")), Qt::ElideRight);
    QCOMPARE(elideModeFor(QStringLiteral("my flight 12-24.mat")), Qt::ElideLeft);
}

void TestPlotExports::axisLabelsShortenToTheirAxis()
{
    const QFontMetrics metrics(QApplication::font());
    const AxisLabel label{QStringLiteral("Imaginary axis"), QStringLiteral("rad/s")};
    const int full = metrics.horizontalAdvance(label.text());
    QCOMPARE(fittedAxisLabel(label, metrics, full), label.text());
    const QString shorter = fittedAxisLabel(label, metrics, full - 10);
    QVERIFY2(shorter.endsWith(QStringLiteral("… [rad/s]")) && shorter.startsWith('I') &&
                 metrics.horizontalAdvance(shorter) <= full - 10,
             qPrintable(shorter));
    QCOMPARE(fittedAxisLabel(label, metrics, metrics.horizontalAdvance(QStringLiteral("[rad/s]"))),
             QStringLiteral("[rad/s]"));
    // Without a unit, never empty (an empty label gives up its margin).
    QCOMPARE(fittedAxisLabel({QStringLiteral("Lag"), QString()}, metrics, 2), QStringLiteral("…"));
    // A short plot: the y label, centred on its axis, stays below the title (the whole one
    // ran into it); tall, whole.
    PlotWidget plot;
    plot.setTitle(QStringLiteral("Closed-loop poles"));
    plot.setAxisLabels({QStringLiteral("Real axis"), QStringLiteral("1/s")}, label);
    plot.resize(320, 130);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.customPlot()->replot();
    QCPAxis* y = plot.customPlot()->yAxis;
    const QRect axes = plot.customPlot()->axisRect()->rect();
    const auto* title =
        qobject_cast<QCPTextElement*>(plot.customPlot()->plotLayout()->element(0, 0));
    QVERIFY(title);
    const int labelTop =
        axes.center().y() - QFontMetrics(y->labelFont()).horizontalAdvance(y->label()) / 2;
    QVERIFY2(labelTop > title->rect().bottom() && y->label() != label.text(),
             qPrintable(QStringLiteral("%1 from y = %2, the title down to %3")
                            .arg(y->label())
                            .arg(labelTop)
                            .arg(title->rect().bottom())));
    const int wholeTop =
        axes.center().y() - QFontMetrics(y->labelFont()).horizontalAdvance(label.text()) / 2;
    QVERIFY2(wholeTop <= title->rect().bottom(), "the whole label would have fitted");
    // Exported at 1000x620 from the short plot: the whole label in the figure, the short one
    // back in the window.
    const QString shortLabel = y->label();
    QTemporaryDir dir;
    ExportOptions options;
    options.width = 1000;
    options.height = 620;
    QString error;
    QVERIFY2(plot.exportImage(dir.filePath(QStringLiteral("poles.svg")), options, &error),
             qPrintable(error));
    QFile svg(dir.filePath(QStringLiteral("poles.svg")));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QByteArray figure = svg.readAll();
    QVERIFY2(figure.contains("Imaginary axis [rad/s]"), "the exported figure's y label is cut");
    plot.customPlot()->replot();
    QCOMPARE(y->label(), shortLabel);
    plot.resize(320, 500);
    QTRY_COMPARE(y->label(), label.text());
}

void TestPlotExports::reportTableKeepsFileNamesWhole()
{
    report::ReportTable table;
    table.headers = {"Flight", "k_p"};
    table.rows = {{"height_step_2_4_0_25.mat", "2.4"}};
    const std::string html = report::tableHtml(table);
    // Whole: a break at an underscore was the defect ("height_step_0_/5_1_0.mat", issue 25).
    QVERIFY(html.find("height_step_2_4_0_25.mat") != std::string::npos);
    QVERIFY(html.find("&#8203;") == std::string::npos);
    QVERIFY(report::tableCsv(table).find("height_step_2_4_0_25.mat") != std::string::npos);
}

QTEST_MAIN(TestPlotExports)
#include "test_plot_exports.moc"
