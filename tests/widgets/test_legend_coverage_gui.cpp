// Legends never cover data (issue 14): every plot of every panel, set up as a student would
// (the course's four flights, Table 1, identifications with tf:2,1,delay and inner-loop, the
// root locus with the exact delay at k_p 4.489), at two window sizes, counts the data points
// under its legend: zero, with the legends as shown and with every legend switched on; the
// s-plane grid's labels cover none either, nor do the labels of the marks outside the view
// cover a pole or zero. And a click on a legend entry hides its curve, a second click shows it
// again.
#include "core/workspace/workspace_identification.h"
#include "testutils.h"
#include "widgets/legend_coverage.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/model/model_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QMenu>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest/QtTest>
#include <qcustomplot.h>

#include <algorithm>
#include <complex>
#include <vector>

using namespace ardrone;
using namespace ardrone::widgets;

namespace {

/// The window sizes of the findings (the panel fills the window's central area).
const QSize kWindowSizes[] = {QSize(1580, 980), QSize(1024, 640)};
constexpr int kIdentificationTimeoutMs = 900000;

QString screenshotDir()
{
    return qEnvironmentVariable("ARDRONE_SCREENSHOT_DIR");
}

/// Replots every visible plot of `panel` (twice: a legend that moves lays the plot out again).
void replotAll(QWidget* panel)
{
    QCoreApplication::processEvents();
    for (int pass = 0; pass < 2; ++pass)
        for (QCustomPlot* plot : panel->findChildren<QCustomPlot*>())
            if (plot->isVisibleTo(panel))
                plot->replot();
    QCoreApplication::processEvents();
}

/// Covered points over the visible plots of `panel`; `where` names them.
int coveredIn(QWidget* panel, const QString& label, QStringList* where)
{
    int total = 0;
    for (QCustomPlot* plot : panel->findChildren<QCustomPlot*>()) {
        if (!plot->isVisibleTo(panel))
            continue;
        QStringList names;
        const int covered = testutils::coveredByLegend(plot, &names) +
                            testutils::coveredByGridLabels(plot, &names) +
                            testutils::coveredByEdgeLabels(plot, &names);
        if (covered > 0) {
            auto* owner = qobject_cast<PlotWidget*>(plot->parentWidget());
            *where << QStringLiteral("%1 '%2' (%3x%4): %5")
                          .arg(label, owner ? owner->title() : QString())
                          .arg(plot->width())
                          .arg(plot->height())
                          .arg(names.join(QStringLiteral(", ")));
        }
        total += covered;
    }
    return total;
}

/// Covered points of `panel` at each window size, with its legends as shown and then with all
/// of them on (each legend is put back as it was).
int measure(QWidget* panel, const QString& name, QStringList* where)
{
    int total = 0;
    for (const QSize& size : kWindowSizes) {
        panel->resize(size);
        panel->show();
        if (!QTest::qWaitForWindowExposed(panel))
            return -1;
        replotAll(panel);
        const QString label =
            QStringLiteral("%1 %2x%3").arg(name).arg(size.width()).arg(size.height());
        const int shown = coveredIn(panel, label, where);
        const QString shots = screenshotDir();
        if (!shots.isEmpty())
            panel->grab().save(QDir(shots).filePath(
                QStringLiteral("%1-%2x%3.png").arg(name).arg(size.width()).arg(size.height())));
        QList<PlotWidget*> switched;
        for (PlotWidget* plot : panel->findChildren<PlotWidget*>())
            if (!plot->legendVisible()) {
                plot->setLegendVisible(true);
                switched << plot;
            }
        replotAll(panel);
        const int allOn =
            switched.isEmpty() ? shown : coveredIn(panel, label + " (all legends on)", where);
        for (PlotWidget* plot : switched)
            plot->setLegendVisible(false);
        qInfo("%s: %d data points under a legend as shown, %d with every legend on",
              qPrintable(label), shown, allOn);
        total += shown + allOn;
    }
    return total;
}

QStringList courseFlights()
{
    QStringList files;
    for (const char* file : testutils::kRealFlightFiles)
        files << QString::fromStdString(testutils::realFlightPath(file));
    return files;
}

/// Runs the identification of `structure` on the loaded flights; false with the status.
bool identify(IdentificationPanel& panel, const QString& structure)
{
    panel.setStructure(structure);
    QSignalSpy finished(&panel, &IdentificationPanel::runFinished);
    panel.run();
    return QTest::qWaitFor([&] { return !finished.isEmpty(); }, kIdentificationTimeoutMs) &&
           !panel.wasCancelled();
}

} // namespace

class TestLegendCoverageGui : public QObject {
    Q_OBJECT
private:
    int m_total = 0;
    QStringList m_where;

    void check(int covered)
    {
        QVERIFY2(covered >= 0, "the panel's window was never exposed");
        m_total += covered;
        QVERIFY2(covered == 0, qPrintable(m_where.join(QLatin1Char('\n'))));
    }

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("ardrone-lab-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_legend_coverage_gui"));
        flightfiles::clearRecentFiles();
    }

    void init()
    {
        FlightLibrary::instance().clear();
        m_where.clear();
    }

    void experimentsWithTable1AndTheFlights()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ExperimentsPanel panel;
        QVERIFY(panel.loadFlights(courseFlights()));
        for (int r = 0; r < 4; ++r)
            panel.setTable1Checked(r, true);
        panel.runAll();
        check(measure(&panel, QStringLiteral("experiments"), &m_where));
    }

    void identificationTf21DelayAndInnerLoop()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QVERIFY(FlightLibrary::instance().load(courseFlights()).isEmpty());
        IdentificationPanel panel;
        QVERIFY2(identify(panel, QStringLiteral("tf:2,1,delay")), qPrintable(panel.statusText()));
        check(measure(&panel, QStringLiteral("identification-tf21delay"), &m_where));
        m_where.clear();
        QVERIFY2(identify(panel, QStringLiteral("inner-loop")), qPrintable(panel.statusText()));
        check(measure(&panel, QStringLiteral("identification-innerloop"), &m_where));
    }

    // 3.3 compares the identified poles with the locus: the pole map's view holds each flight's
    // slowest identified poles (inner-loop:osc's light pairs at |Im| ~ |s| were cut at 0.7 |s|).
    void identificationPoleMapShowsTheSlowestPoles()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QVERIFY(FlightLibrary::instance().load(courseFlights()).isEmpty());
        IdentificationPanel panel;
        QVERIFY2(identify(panel, QStringLiteral("inner-loop:osc")), qPrintable(panel.statusText()));
        auto* map = panel.findChild<RootLocusPlot*>(QStringLiteral("identificationPoleZeroPlot"));
        QVERIFY(map);
        for (const QSize& size : kWindowSizes) {
            panel.resize(size);
            panel.show();
            QVERIFY(QTest::qWaitForWindowExposed(&panel));
            replotAll(&panel);
            const QCPRange re = map->customPlot()->xAxis->range();
            const QCPRange im = map->customPlot()->yAxis->range();
            for (const auto& flight : panel.results()->result.flights) {
                std::vector<std::complex<double>> poles = flight.closedLoop.poles;
                std::sort(poles.begin(), poles.end(),
                          [](const auto& a, const auto& b) { return std::abs(a) < std::abs(b); });
                for (std::size_t k = 0; k < std::min<std::size_t>(2, poles.size()); ++k)
                    QVERIFY2(re.contains(poles[k].real()) && im.contains(poles[k].imag()),
                             qPrintable(QStringLiteral("k_p %1: %2%3%4j outside %5..%6, +-%7")
                                            .arg(flight.kp)
                                            .arg(poles[k].real())
                                            .arg(poles[k].imag() < 0 ? "" : "+")
                                            .arg(poles[k].imag())
                                            .arg(re.lower)
                                            .arg(re.upper)
                                            .arg(im.upper)));
            }
        }
    }

    void rootLocusExactDelay()
    {
        RootLocusPanel panel;
        panel.setLoop(QStringLiteral("kit"));
        panel.setPadeOrder(0);
        panel.setKp(4.489);
        check(measure(&panel, QStringLiteral("rlocus-exact"), &m_where));
        // A Pade order with loops overlaid on the pole-zero map.
        m_where.clear();
        panel.setPadeOrder(3);
        QVERIFY(panel.addCurrentToPoleZeroMap());
        QVERIFY(panel.addPoleZeroEntry(QStringLiteral("kit:3.2:3")));
        QVERIFY(panel.addPoleZeroEntry(QStringLiteral("scheme1:2")));
        check(measure(&panel, QStringLiteral("rlocus-pade3"), &m_where));
    }

    void heightControlAndModel()
    {
        HeightControlPanel height;
        check(measure(&height, QStringLiteral("height"), &m_where));
        m_where.clear();
        ModelPanel model;
        check(measure(&model, QStringLiteral("model"), &m_where));
    }

    void legendClickHidesAndShowsItsCurve()
    {
        PlotWidget plot;
        Series rising;
        rising.name = QStringLiteral("rising");
        rising.x = {0.0, 1.0, 2.0};
        rising.y = {0.0, 1.0, 2.0};
        plot.addSeries(rising);
        Series falling = rising;
        falling.name = QStringLiteral("falling");
        falling.y = {2.0, 1.0, 0.0};
        plot.addSeries(falling);
        plot.resize(640, 420);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.customPlot()->replot();
        QCPLegend* legend = plot.customPlot()->legend;
        QCOMPARE(legend->itemCount(), 2);
        const QPoint entry = legend->item(1)->rect().center();
        QCPAbstractPlottable* curve = plot.customPlot()->plottable(1);
        QVERIFY(curve->visible());
        QSignalSpy clicks(&plot, &PlotWidget::clicked);
        QTest::mouseClick(plot.customPlot(), Qt::LeftButton, {}, entry);
        QVERIFY(!curve->visible());
        QVERIFY(plot.customPlot()->plottable(0)->visible());
        QCOMPARE(clicks.count(), 0); // not a click on the plot
        // The hidden curve has left the legend; its last line says so and brings it back.
        plot.customPlot()->replot();
        QCOMPARE(legend->itemCount(), 2);
        QCOMPARE(plot.hiddenEntries(), QStringList{QStringLiteral("falling")});
        // The line opens a menu of the hidden curves: "Show falling" (answered once it is
        // open).
        QString offered;
        QTimer::singleShot(0, &plot, [&offered] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu)
                return;
            QAction* show = menu->actions().value(0);
            offered = show ? show->text() : QString();
            if (show)
                show->trigger();
            menu->close();
        });
        QTest::mouseClick(plot.customPlot(), Qt::LeftButton, {}, legend->item(1)->rect().center());
        QCOMPARE(offered, QStringLiteral("Show falling"));
        QVERIFY(curve->visible());
        QVERIFY(plot.hiddenEntries().isEmpty());
    }

    void cleanupTestCase() { qInfo("data points under a legend, all panels: %d", m_total); }
};

QTEST_MAIN(TestLegendCoverageGui)
#include "test_legend_coverage_gui.moc"
