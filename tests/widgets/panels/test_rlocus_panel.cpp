/// Root-locus panel: every workspace field round-trips, userEdited follows user edits only, the
/// pole-zero map overlays loops with the core's closed-loop poles and refuses bad entries.
#include "testutils.h"

#include "core/height/height_control.h"
#include "core/height/height_loops.h"
#include "core/height/pole_zero_map.h"
#include "core/lti/delayed_feedback.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include <cmath>
#include <complex>

using ardrone::widgets::RootLocusPanel;
namespace io = ardrone::io;
namespace rlocus = ardrone::rlocus;
namespace height = ardrone::height;

namespace {

/// The plotted series named `name` on a plot, or -1.
int seriesNamed(const ardrone::widgets::PlotWidget& plot, const QString& name)
{
    for (int i = 0; i < plot.seriesCount(); ++i)
        if (plot.series(i).name == name)
            return i;
    return -1;
}

/// Every expected point has a plotted point within tol, and the counts match.
bool samePoints(const ardrone::widgets::Series& series,
                const std::vector<std::complex<double>>& expected, double tol, QString* why)
{
    if (series.x.size() != expected.size()) {
        *why = QStringLiteral("%1 points plotted, %2 expected")
                   .arg(series.x.size())
                   .arg(expected.size());
        return false;
    }
    for (const auto& z : expected) {
        bool found = false;
        for (std::size_t i = 0; i < series.x.size() && !found; ++i)
            found = std::abs(std::complex<double>(series.x[i], series.y[i]) - z) <= tol;
        if (!found) {
            *why = QStringLiteral("no plotted point at %1 %2j").arg(z.real()).arg(z.imag());
            return false;
        }
    }
    return true;
}

/// Saves the panel when RLOCUS_SCREENSHOT_DIR is set (for looking at it, not a check).
void maybeScreenshot(QWidget& widget, const QString& name)
{
    const QByteArray dir = qgetenv("RLOCUS_SCREENSHOT_DIR");
    if (dir.isEmpty())
        return;
    QCoreApplication::processEvents();
    widget.grab().save(QDir(QString::fromLocal8Bit(dir)).filePath(name));
}

io::RootLocusWorkspace nonDefaultState()
{
    io::RootLocusWorkspace state;
    state.loop = "scheme2";
    state.kp = 2.718281828459045; // not a multiple of the spin box's step
    state.kd = 0.35;
    state.delay = 0.195;
    state.padeOrder = 5;
    state.exactOverlay = false;
    state.kMax = 25.0;
    state.overshootRequirement = true;
    state.maxOvershootPercent = 15.0;
    state.settlingRequirement = true;
    state.maxSettlingTime = 1.5;
    state.grid = false;
    state.poleZeroLoops = {"kit:3.2:3", "scheme1:1.5:0.3", "scheme2:4"};
    return state;
}

void compareStates(const io::RootLocusWorkspace& a, const io::RootLocusWorkspace& b)
{
    QCOMPARE(a.loop, b.loop);
    ARDRONE_COMPARE_NEAR(a.kp, b.kp, 0.0);
    ARDRONE_COMPARE_NEAR(a.kd, b.kd, 1e-12);
    ARDRONE_COMPARE_NEAR(a.delay, b.delay, 1e-12);
    QCOMPARE(a.padeOrder, b.padeOrder);
    QCOMPARE(a.exactOverlay, b.exactOverlay);
    ARDRONE_COMPARE_NEAR(a.kMax, b.kMax, 1e-12);
    QCOMPARE(a.overshootRequirement, b.overshootRequirement);
    ARDRONE_COMPARE_NEAR(a.maxOvershootPercent, b.maxOvershootPercent, 1e-12);
    QCOMPARE(a.settlingRequirement, b.settlingRequirement);
    ARDRONE_COMPARE_NEAR(a.maxSettlingTime, b.maxSettlingTime, 1e-12);
    QCOMPARE(a.grid, b.grid);
    QCOMPARE(a.poleZeroLoops, b.poleZeroLoops);
}

} // namespace

class TestRlocusPanel : public QObject {
    Q_OBJECT
private slots:
    void workspaceRoundTripsEveryField();
    void workspaceDefaultsAndExactDelay();
    void userEditedOnUserEditsOnly();
    void poleZeroMapOverlaysTwoLoops();
    void poleZeroMapFollowsTheGainLive();
    void badPoleZeroEntriesRefused();
    void poleZeroEntryTextRoundTrips();
    void pickedGainHasFourDigits();
};

void TestRlocusPanel::workspaceRoundTripsEveryField()
{
    RootLocusPanel panel;
    const io::RootLocusWorkspace state = nonDefaultState();
    panel.restoreWorkspaceState(state);
    compareStates(panel.workspaceState(), state);
    // The restore rebuilt the locus for the restored loop, k_d and k_max.
    const ardrone::height::LocusLoop expected =
        ardrone::height::scheme2LocusInKp(0.35, ardrone::height::defaultMass());
    QCOMPARE(panel.locus().den.coefficients().size(), expected.den.coefficients().size());
    for (std::size_t i = 0; i < expected.den.coefficients().size(); ++i)
        ARDRONE_COMPARE_NEAR(panel.locus().den.coefficients()[i], expected.den.coefficients()[i],
                             1e-12);
    ARDRONE_COMPARE_NEAR(panel.locus().kMax, 25.0, 0.0);
    QVERIFY(!panel.locusPlot()->gridVisible());
    QVERIFY(!panel.poleZeroPlot()->gridVisible());
    QVERIFY(panel.readoutText().contains(QStringLiteral("k_p = 2.718281828459045\n")));
    QCOMPARE(panel.poleZeroEntries().size(), 3);
    // A second panel restored from the first one's state says the same.
    RootLocusPanel other;
    other.restoreWorkspaceState(panel.workspaceState());
    compareStates(other.workspaceState(), state);
}

void TestRlocusPanel::workspaceDefaultsAndExactDelay()
{
    RootLocusPanel panel;
    io::RootLocusWorkspace state;             // kd 0 = default, kMax 0 = automatic
    state.padeOrder = 0;                      // exact delay
    state.delay = ardrone::height::kKitDelay; // (the contract's default is 0: no delay)
    state.kp = 1.5;
    panel.resize(1400, 850);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.restoreWorkspaceState(state);
    compareStates(panel.workspaceState(), state);
    maybeScreenshot(panel, QStringLiteral("rlocus-panel-exact-delay.png"));
    // Automatic k_max: from the core's rule for the loop drawn (Pade 10 stands in).
    const ardrone::height::LocusLoop loop = ardrone::height::kitLocus(state.delay, 10);
    ARDRONE_COMPARE_REL(panel.locus().kMax, rlocus::automaticGainLimit(loop.num, loop.den), 0.0,
                        1e-12);
    // The live poles are roots of the exact quasi-polynomial D(s) + k_p N(s) e^(-s tau).
    const ardrone::height::LocusLoop exact = ardrone::height::kitLocus(state.delay, 0);
    const ardrone::widgets::RootLocusPlot& pz = *panel.poleZeroPlot();
    int live = -1;
    for (int i = 0; i < pz.seriesCount(); ++i)
        if (pz.series(i).name.startsWith(QStringLiteral("now: kit, k_p = 1.5, exact delay")) &&
            !pz.series(i).name.endsWith(QStringLiteral("(zeros)")))
            live = i;
    QVERIFY(live >= 0);
    QVERIFY(pz.series(live).x.size() >= 2);
    for (std::size_t i = 0; i < pz.series(live).x.size(); ++i) {
        const std::complex<double> root(pz.series(live).x[i], pz.series(live).y[i]);
        const std::complex<double> residual =
            exact.den(root) + 1.5 * exact.num(root) * std::exp(-root * state.delay);
        const double size = std::abs(exact.den(root)) + 1.5 * std::abs(exact.num(root));
        ARDRONE_COMPARE_NEAR(std::abs(residual) / size, 0.0, 1e-9);
    }
    QVERIFY(!panel.findChild<QPushButton*>(QStringLiteral("poleZeroAdd"))->isEnabled());
    QVERIFY(!panel.addCurrentToPoleZeroMap());
    // The step is simulated with the exact delay: nothing moves before tau (a Pade stand-in
    // would dip first), and it is the core's delayed-feedback step on the same samples.
    const ardrone::widgets::PlotWidget& stepPlot = *panel.stepPlot();
    QCOMPARE(stepPlot.seriesCount(), 1);
    const ardrone::widgets::Series& shown = stepPlot.series(0);
    QVERIFY(shown.x.size() > 100);
    ardrone::height::HeightLoopConfig kit;
    kit.loop = ardrone::height::LoopKind::Kit;
    kit.kp = 1.5;
    kit.delay = state.delay;
    const ardrone::lti::TimeResponse expected = ardrone::lti::closedLoopStepWithDelay(
        ardrone::height::openLoop(kit), shown.x.back(), shown.x[1] - shown.x[0]);
    QCOMPARE(expected.output.size(), shown.y.size());
    for (std::size_t i = 0; i < shown.y.size(); ++i) {
        ARDRONE_COMPARE_NEAR(shown.y[i], expected.output[i], 1e-12);
        if (shown.x[i] <= state.delay)
            ARDRONE_COMPARE_NEAR(shown.y[i], 0.0, 0.0);
    }

    // k_d 0 on a scheme means m * 5.81998.
    state.loop = "scheme1";
    panel.restoreWorkspaceState(state);
    const double mass = ardrone::height::defaultMass();
    const ardrone::height::LocusLoop scheme =
        ardrone::height::scheme1LocusInKp(ardrone::height::defaultInnerGain(mass), mass);
    for (std::size_t i = 0; i < scheme.num.coefficients().size(); ++i)
        ARDRONE_COMPARE_NEAR(panel.locus().num.coefficients()[i], scheme.num.coefficients()[i],
                             1e-12);
    ARDRONE_COMPARE_NEAR(panel.workspaceState().kd, 0.0, 0.0);
}

void TestRlocusPanel::userEditedOnUserEditsOnly()
{
    RootLocusPanel panel;
    panel.resize(1400, 850);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy spy(&panel, &RootLocusPanel::userEdited);
    panel.restoreWorkspaceState(nonDefaultState());
    panel.setMass(0.5);
    QCOMPARE(spy.count(), 0);
    maybeScreenshot(panel, QStringLiteral("rlocus-panel-scheme2-requirements.png"));

    // Keyboard: the gain spin box, one step up.
    auto* kp = panel.findChild<QDoubleSpinBox*>(QStringLiteral("kp"));
    QVERIFY(kp);
    kp->setFocus();
    QTest::keyClick(kp, Qt::Key_Up);
    QCOMPARE(spy.count(), 1);
    // Keyboard: the slider.
    auto* slider = panel.findChild<QSlider*>(QStringLiteral("kpSlider"));
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_PageUp);
    QCOMPARE(spy.count(), 2);
    // Mouse: a check box.
    auto* grid = panel.findChild<QCheckBox*>(QStringLiteral("grid"));
    QTest::mouseClick(grid, Qt::LeftButton, Qt::NoModifier, QPoint(8, grid->height() / 2));
    QVERIFY(grid->isChecked());
    QCOMPARE(spy.count(), 3);
    // The pole-zero buttons and the entry line.
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("poleZeroAdd")), Qt::LeftButton);
    QCOMPARE(spy.count(), 4);
    auto* entry = panel.findChild<QLineEdit*>(QStringLiteral("poleZeroEntry"));
    QTest::keyClicks(entry, QStringLiteral("kit:2:4"));
    QTest::keyClick(entry, Qt::Key_Return);
    QCOMPARE(spy.count(), 5);
    QCOMPARE(panel.poleZeroEntries().size(), 5);
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("poleZeroClear")),
                      Qt::LeftButton);
    QCOMPARE(spy.count(), 6);
    QVERIFY(panel.poleZeroEntries().isEmpty());

    // Restoring again emits nothing.
    panel.restoreWorkspaceState(nonDefaultState());
    QCOMPARE(spy.count(), 6);
}

void TestRlocusPanel::poleZeroMapOverlaysTwoLoops()
{
    RootLocusPanel panel;
    panel.resize(1400, 850);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    maybeScreenshot(panel, QStringLiteral("rlocus-panel-kit-default.png"));
    // The kit loop at k_p = 3.2 with Pade(3), then scheme 1 at k_p = 1.5 (the current loop).
    QString error;
    QVERIFY2(panel.addPoleZeroEntry(QStringLiteral("kit:3.2:3"), &error), qPrintable(error));
    panel.setLoop(QStringLiteral("scheme1"));
    panel.setKp(1.5);
    QVERIFY(panel.addCurrentToPoleZeroMap());
    QCOMPARE(panel.poleZeroEntries(), QStringList({"kit:3.2:3", "scheme1:1.5"}));
    maybeScreenshot(panel, QStringLiteral("rlocus-panel-two-loops.png"));

    const QStringList labels = {QStringLiteral("kit, k_p = 3.2, Pade 3"),
                                QStringLiteral("scheme1, k_p = 1.5")};
    const ardrone::widgets::RootLocusPlot& plot = *panel.poleZeroPlot();
    for (int i = 0; i < 2; ++i) {
        const height::PoleZeroMap core = height::closedLoopPoleZero(panel.poleZeroEntryConfig(i));
        QVERIFY(!core.poles.empty());
        const int poles = seriesNamed(plot, labels[i]);
        QVERIFY2(poles >= 0, qPrintable(labels[i]));
        QVERIFY(plot.series(poles).inLegend);
        QString why;
        QVERIFY2(samePoints(plot.series(poles), core.poles, 1e-9, &why), qPrintable(why));
        const int zeros = seriesNamed(plot, labels[i] + QStringLiteral(" (zeros)"));
        if (core.zeros.empty()) {
            QCOMPARE(zeros, -1);
        } else {
            QVERIFY(zeros >= 0);
            QVERIFY2(samePoints(plot.series(zeros), core.zeros, 1e-9, &why), qPrintable(why));
        }
    }
    // Distinct colours for the two loops.
    QVERIFY(plot.series(seriesNamed(plot, labels[0])).color !=
            plot.series(seriesNamed(plot, labels[1])).color);
    // The kit loop with Pade(3): 2 plant + 3 Pade poles; scheme 1: m s^2 + k_d s + k_p k_d.
    QCOMPARE(plot.series(seriesNamed(plot, labels[0])).x.size(), std::size_t(5));
    QCOMPARE(plot.series(seriesNamed(plot, labels[1])).x.size(), std::size_t(2));
    // Removing the first leaves the second.
    panel.removePoleZeroEntry(0);
    QCOMPARE(seriesNamed(plot, labels[0]), -1);
    QVERIFY(seriesNamed(plot, labels[1]) >= 0);
}

void TestRlocusPanel::poleZeroMapFollowsTheGainLive()
{
    RootLocusPanel panel;
    panel.setKp(2.0);
    const ardrone::widgets::RootLocusPlot& plot = *panel.poleZeroPlot();
    const QString label = QStringLiteral("now: kit, k_p = 2, Pade 3");
    int index = seriesNamed(plot, label);
    QVERIFY2(index >= 0, "no live series for the current loop");
    ardrone::height::HeightLoopConfig config;
    config.loop = ardrone::height::LoopKind::Kit;
    config.kp = 2.0;
    config.delay = ardrone::height::kKitDelay;
    config.padeOrder = 3;
    QString why;
    QVERIFY2(samePoints(plot.series(index), height::closedLoopPoleZero(config).poles, 1e-9, &why),
             qPrintable(why));
    panel.setKp(3.0);
    config.kp = 3.0;
    index = seriesNamed(plot, QStringLiteral("now: kit, k_p = 3, Pade 3"));
    QVERIFY(index >= 0);
    QVERIFY2(samePoints(plot.series(index), height::closedLoopPoleZero(config).poles, 1e-9, &why),
             qPrintable(why));
}

void TestRlocusPanel::badPoleZeroEntriesRefused()
{
    RootLocusPanel panel;
    const QStringList bad = {QStringLiteral("kit:abc"),
                             QStringLiteral("rocket:1"),
                             QStringLiteral("kit:1:11"),
                             QStringLiteral("scheme1:-1"),
                             QStringLiteral("kit:1:3:0.2:9"),
                             QStringLiteral("kit:"),
                             QStringLiteral("kit:1e999"),
                             QStringLiteral("kit: 2"),
                             QStringLiteral("scheme2:1:0"),
                             QStringLiteral("kit:2:3:-0.1"),
                             QStringLiteral("kit")};
    for (const QString& entry : bad) {
        QString error;
        QVERIFY2(!panel.addPoleZeroEntry(entry, &error), qPrintable(entry));
        QVERIFY2(error.contains(QStringLiteral("'%1'").arg(entry)), qPrintable(error));
        QCOMPARE(panel.poleZeroMessage(), error);
    }
    QVERIFY(panel.poleZeroEntries().isEmpty());
    // A workspace with a bad entry: the good ones are restored, the bad one named.
    io::RootLocusWorkspace state;
    state.poleZeroLoops = {"kit:2", "kit:x", "scheme1:1"};
    QSignalSpy spy(&panel, &RootLocusPanel::userEdited);
    panel.restoreWorkspaceState(state);
    QCOMPARE(spy.count(), 0);
    QCOMPARE(panel.poleZeroEntries(), QStringList({"kit:2", "scheme1:1"}));
    QVERIFY2(panel.poleZeroMessage().contains(QStringLiteral("'kit:x'")),
             qPrintable(panel.poleZeroMessage()));
}

void TestRlocusPanel::poleZeroEntryTextRoundTrips()
{
    for (const std::string text :
         {"kit:3.2", "kit:3.2:5", "kit:0.1:3:0.195", "kit:2:1:0", "scheme1:1.5", "scheme2:4:0.3"}) {
        const height::PoleZeroEntry entry = height::parsePoleZeroEntry(text);
        QCOMPARE(height::formatPoleZeroEntry(entry), text);
    }
    // Defaults spelt out parse to the short form.
    QCOMPARE(height::formatPoleZeroEntry(height::parsePoleZeroEntry("kit:3.2:3:0.26")),
             std::string("kit:3.2"));
    QCOMPARE(height::poleZeroLabel(height::parsePoleZeroEntry("kit:3.2:3")),
             std::string("kit, k_p = 3.2, Pade 3"));
    QCOMPARE(height::poleZeroLabel(height::parsePoleZeroEntry("kit:3.2:3:0")),
             std::string("kit, k_p = 3.2, no delay"));
}

// A gain picked on the locus is the pick's gain to 4 significant digits, shown so everywhere
// (it was 4.4110275689223055 in the field and 4.41102756892231 in the pole-zero legend).
void TestRlocusPanel::pickedGainHasFourDigits()
{
    RootLocusPanel panel;
    panel.setLoop(QStringLiteral("scheme1"));
    // Scheme 1 with the default k_d/m = 5.82 1/s: s^2 + 5.82 s + 5.82 k_p = 0, so the pole
    // -2.91 + 4.15j sits at k_p = (2.91^2 + 4.15^2) / 5.82 = 4.41419.
    emit panel.locusPlot()->pointPicked({-2.91, 4.15}, true);
    const double kp = panel.kp();
    ARDRONE_COMPARE_NEAR(kp, 4.41419, 0.005);
    ARDRONE_COMPARE_NEAR(kp * 1000.0, std::round(kp * 1000.0), 1e-6);
}

QTEST_MAIN(TestRlocusPanel)
#include "test_rlocus_panel.moc"
