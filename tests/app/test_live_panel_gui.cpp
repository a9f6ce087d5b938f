// The Live drone panel flown against the built-in emulator, offscreen: connect, stream, fly a
// short height step with the panel's controls, get the recording, disconnect.
#include "app/gui/live_panel.h"
#include "app/link/drone_link.h"
#include "core/io/flight_file.h"
#include "testutils.h"
#include "widgets/plot/plot_widget.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace ardrone;

namespace {
/// The built-in emulator's entry in the Target box.
constexpr int kBuiltInEmulator = 1;
constexpr int kStreamingTimeoutMs = 5000;
/// The step below lasts 4 s of real time; take-off and landing add a few.
constexpr int kExperimentTimeoutMs = 30000;
constexpr double kStepHeight = 0.8; ///< [m]

template <typename T> T* child(QWidget& parent, const char* name)
{
    T* widget = parent.findChild<T*>(QString::fromLatin1(name));
    if (!widget)
        qFatal("the Live panel has no %s", name);
    return widget;
}
} // namespace

class TestLivePanelGui : public QObject {
    Q_OBJECT
private slots:
    void fliesAStepOnTheBuiltInEmulator()
    {
        app::LivePanel panel;
        panel.resize(1280, 800);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        auto* target = child<QComboBox>(panel, "liveTarget");
        auto* connectButton = child<QPushButton>(panel, "liveConnect");
        auto* run = child<QPushButton>(panel, "liveRun");
        auto* linkState = child<QLabel>(panel, "liveLinkState");
        QVERIFY(!run->isEnabled()); // nothing to fly yet

        target->setCurrentIndex(kBuiltInEmulator);
        QTest::mouseClick(connectButton, Qt::LeftButton);
        QVERIFY(panel.droneLink() != nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(linkState->text(),
                                  link::linkStateName(link::LinkState::Streaming),
                                  kStreamingTimeoutMs);
        QCOMPARE(connectButton->text(), QStringLiteral("Disconnect"));
        QVERIFY(run->isEnabled());
        // The status readouts: the battery as "NN %", the altitude in metres.
        QTRY_VERIFY_WITH_TIMEOUT(QRegularExpression(QStringLiteral("^\\d+ %( \\(low\\))?$"))
                                     .match(child<QLabel>(panel, "liveBattery")->text())
                                     .hasMatch(),
                                 kStreamingTimeoutMs);
        QVERIFY(child<QLabel>(panel, "liveAltitude")->text().endsWith(QStringLiteral(" m")));

        QTemporaryDir recordings;
        child<QLineEdit>(panel, "liveRecordingFolder")->setText(recordings.path());
        child<QDoubleSpinBox>(panel, "liveKp")->setValue(1.0);
        child<QLineEdit>(panel, "liveSteps")->setText(QStringLiteral("0.5:0.8"));
        child<QDoubleSpinBox>(panel, "liveDuration")->setValue(4.0);
        QSignalSpy finished(&panel, &app::LivePanel::recordingFinished);
        QTest::mouseClick(run, Qt::LeftButton);
        QVERIFY(!run->isEnabled()); // one experiment at a time
        QVERIFY(finished.wait(kExperimentTimeoutMs));
        QVERIFY(run->isEnabled());

        // The recording: the lab's MAT layout, the height at the step's level by the end.
        const QString matPath = finished.first().first().toString();
        QVERIFY2(matPath.startsWith(recordings.path()) && matPath.endsWith(QStringLiteral(".mat")),
                 qPrintable(matPath));
        const io::FlightRecord record = io::readFlightFile(matPath.toStdString());
        QVERIFY(record.time.size() > 40);                   // 4 s at 65 ms
        ARDRONE_COMPARE_NEAR(record.time.back(), 4.0, 0.2); // within three samples of the end
        ARDRONE_COMPARE_NEAR(record.height.back(), kStepHeight, 0.1);

        // The live height plot showed the flight.
        const auto* heightPlot = child<widgets::PlotWidget>(panel, "liveHeightPlot");
        const std::vector<double>& shown = heightPlot->series(0).y;
        QVERIFY(!shown.empty());
        ARDRONE_COMPARE_NEAR(*std::max_element(shown.begin(), shown.end()), kStepHeight, 0.15);

        QTest::mouseClick(connectButton, Qt::LeftButton);
        QVERIFY(panel.droneLink() == nullptr);
        QCOMPARE(linkState->text(), link::linkStateName(link::LinkState::Closed));
        QCOMPARE(connectButton->text(), QStringLiteral("Connect"));
        QVERIFY(!run->isEnabled());
    }

    void badAddressNamedAndNothingOpened()
    {
        app::LivePanel panel;
        child<QComboBox>(panel, "liveTarget")->setCurrentIndex(0);
        child<QLineEdit>(panel, "liveAddress")->setText(QStringLiteral("192.168.1.x"));
        panel.connectToDrone();
        QVERIFY(panel.droneLink() == nullptr);
        QVERIFY2(
            child<QLabel>(panel, "liveMessages")->text().contains(QStringLiteral("192.168.1.x")),
            qPrintable(child<QLabel>(panel, "liveMessages")->text()));
    }
};

QTEST_MAIN(TestLivePanelGui)
#include "test_live_panel_gui.moc"
