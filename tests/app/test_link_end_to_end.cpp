// Issue 7 end to end on loopback: emulator, link, take-off, Table 1 row 3 with the workbench's
// P controller, landing, then identification of the recording: the identified inner loop must
// match the emulator's model (the kit's ssH) in gain and lag within 10 % and in delay within
// one controller sample.
#include "app/emulator/emulator_server.h"
#include "app/link/live_experiment.h"
#include "app/link/udp_drone_link.h"
#include "core/experiment/step_experiments.h"
#include "core/ident/greybox.h"
#include "core/io/flight_file.h"
#include "testutils.h"

#include <QTemporaryDir>

using namespace ardrone;

namespace {
constexpr int kLatencyMs = 130; ///< navdata latency the emulator injects [ms]
/// ssH as K (s/z + 1) / (s (tau s + 1)): K = 5.152912 / 5.81998, tau = 1 / 5.81998 [devkit.md].
constexpr double kEmulatorGain = 5.152912 / 5.81998045; ///< m/s per unit command
constexpr double kEmulatorLag = 1.0 / 5.81998045;       ///< s
/// Expected transport delay d of the kit structure (which adds Ts itself): the latency, plus the
/// mean age of the latest navdata (half its 65 ms period) and the mean wait for the next 30 ms
/// AT cycle, minus the rate transition's Ts, minus the lead of ssH's zero (1/z = 0.0296 s).
constexpr double kExpectedDelay = kLatencyMs / 1000.0 + 0.0325 + 0.015 - 0.065 - 0.0296;
} // namespace

class TestLinkEndToEnd : public QObject {
    Q_OBJECT
private slots:
    void flyTable1Row3AndIdentifyTheEmulator()
    {
        app::EmulatorServerConfig emulatorConfig;
        emulatorConfig.navdataPort = 0;
        emulatorConfig.atPort = 0;
        emulatorConfig.latencyMs = kLatencyMs;
        app::EmulatorServer emulator(emulatorConfig);
        QVERIFY2(emulator.start(), qPrintable(emulator.errorString()));
        link::UdpLinkConfig linkConfig;
        linkConfig.droneAddress = QHostAddress::LocalHost;
        linkConfig.localAddress = QHostAddress::LocalHost;
        linkConfig.navdataPort = emulator.navdataPort();
        linkConfig.atPort = emulator.atPort();
        link::UdpDroneLink droneLink(linkConfig);
        droneLink.open();
        QVERIFY(
            QTest::qWaitFor([&] { return droneLink.state() == link::LinkState::Streaming; }, 3000));

        const experiment::Table1Row row = experiment::table1()[2]; // k_p 2.4, +0.25 m at 15 s
        QTemporaryDir dir;
        link::LiveExperimentPlan plan;
        plan.controller.kp = row.kp;
        plan.controller.steps = experiment::table1Steps(row);
        plan.controller.duration = 30.0;
        plan.recordingBase = dir.filePath(QStringLiteral("row3")).toStdString();
        link::LiveExperiment run(&droneLink, plan);
        bool finished = false, aborted = true;
        connect(&run, &link::LiveExperiment::finished, this, [&](bool wasAborted, const QString&) {
            finished = true;
            aborted = wasAborted;
        });
        run.start(); // takes off first
        QVERIFY(QTest::qWaitFor([&] { return finished; }, 60000));
        QVERIFY2(!aborted, qPrintable(run.abortReason()));
        QVERIFY(
            QTest::qWaitFor([&] { return !emulator.droneSnapshot().droneState().flying(); }, 8000));

        const io::FlightRecord record = io::readFlightFile(run.recordedFile().toStdString());
        ident::GreyBoxRequest request;
        request.structure = ident::GreyBoxStructure::InnerLoop;
        request.flights = {ident::prepareFlight(record, row.kp, plan.controller.steps, 14.8, 29.9)};
        const ident::GreyBoxResult fit = ident::fitGreyBox(request);
        qInfo("identified K = %.4f, tau = %.4f s, d = %.4f s (expected %.4f, %.4f, %.4f); fit %.2f "
              "%%",
              fit.model.gain, fit.model.lag, fit.model.delay, kEmulatorGain, kEmulatorLag,
              kExpectedDelay, fit.flights.front().fitPercent);
        ARDRONE_COMPARE_REL(fit.model.gain, kEmulatorGain, 0.0, 0.10);
        ARDRONE_COMPARE_REL(fit.model.lag, kEmulatorLag, 0.0, 0.10);
        ARDRONE_COMPARE_NEAR(fit.model.delay, kExpectedDelay, sim::kKitControllerPeriod);
    }
};

QTEST_MAIN(TestLinkEndToEnd)
#include "test_link_end_to_end.moc"
