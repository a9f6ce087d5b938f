// The UDP drone link against the emulator on loopback: handshake, flight commands, faults
// (loss, corrupt checksums, silence), and the live experiment's abort and recording.
#include "app/emulator/emulator_server.h"
#include "app/link/live_experiment.h"
#include "app/link/replay_drone_link.h"
#include "app/link/udp_drone_link.h"
#include "core/io/flight_file.h"
#include "testutils.h"

#include <QTemporaryDir>

#include <memory>

using namespace ardrone;

namespace {

struct Loopback {
    std::unique_ptr<app::EmulatorServer> emulator;
    std::unique_ptr<link::UdpDroneLink> link;
};

/// An emulator on free loopback ports and a link to it.
Loopback startLoopback(app::EmulatorServerConfig config = {})
{
    Loopback loopback;
    config.bindAddress = QHostAddress::LocalHost;
    config.navdataPort = 0;
    config.atPort = 0;
    loopback.emulator = std::make_unique<app::EmulatorServer>(config);
    if (!loopback.emulator->start())
        qFatal("emulator did not start: %s", qPrintable(loopback.emulator->errorString()));
    link::UdpLinkConfig linkConfig;
    linkConfig.droneAddress = QHostAddress::LocalHost;
    linkConfig.localAddress = QHostAddress::LocalHost;
    linkConfig.navdataPort = loopback.emulator->navdataPort();
    linkConfig.atPort = loopback.emulator->atPort();
    loopback.link = std::make_unique<link::UdpDroneLink>(linkConfig);
    loopback.link->open();
    return loopback;
}

bool flying(const link::DroneLink& droneLink)
{
    const auto& sample = droneLink.lastSample();
    return sample && sample->state.flying() && sample->demo &&
           (sample->demo->controlState() == protocol::ControlState::Hovering ||
            sample->demo->controlState() == protocol::ControlState::Flying);
}

} // namespace

class TestLink : public QObject {
    Q_OBJECT
private slots:
    void handshakeReachesDemoStreaming()
    {
        auto loopback = startLoopback();
        QVERIFY(QTest::qWaitFor(
            [&] { return loopback.link->state() == link::LinkState::Streaming; }, 2000));
        QVERIFY(QTest::qWaitFor([&] { return !loopback.link->lastSample()->state.commandAck(); },
                                1000)); // the ACK was cleared with AT*CTRL=5,0
        QTest::qWait(500);
        const auto stats = loopback.link->statistics();
        QVERIFY2(stats.packetRate > 7.0 &&
                     stats.packetRate < 20.0, // 15 Hz, slower on a loaded machine
                 qPrintable(QString::number(stats.packetRate)));
        QCOMPARE(stats.rejected, std::uint64_t(0));
        QVERIFY(stats.latencyMs > 0.0 && stats.latencyMs < 200.0);
        QVERIFY(loopback.link->lastSample()->sequence > 5);
        QCOMPARE(loopback.emulator->droneSnapshot().configValue("general:navdata_demo"),
                 std::string("TRUE"));
    }

    void rebootedDroneIsAskedForDemoNavdataAgain()
    {
        auto loopback = startLoopback();
        QVERIFY(QTest::qWaitFor(
            [&] { return loopback.link->state() == link::LinkState::Streaming; }, 2000));
        loopback.emulator->rebootDrone();
        QCOMPARE(loopback.emulator->droneSnapshot().configValue("general:navdata_demo"),
                 std::string());
        QVERIFY(QTest::qWaitFor(
            [&] { return loopback.link->state() == link::LinkState::Bootstrap; }, 1000));
        // Retried after 1 s of bootstrap navdata; streaming demo packets again.
        QVERIFY(QTest::qWaitFor(
            [&] { return loopback.link->state() == link::LinkState::Streaming; }, 4000));
        QCOMPARE(loopback.emulator->droneSnapshot().configValue("general:navdata_demo"),
                 std::string("TRUE"));
        QVERIFY(QTest::qWaitFor([&] { return !loopback.link->lastSample()->state.commandAck(); },
                                1000)); // the new ACK was cleared too
    }

    void takesOffAndLands()
    {
        auto loopback = startLoopback();
        QVERIFY(QTest::qWaitFor(
            [&] { return loopback.link->state() == link::LinkState::Streaming; }, 2000));
        loopback.link->takeOff();
        QVERIFY(QTest::qWaitFor([&] { return flying(*loopback.link); }, 6000));
        ARDRONE_COMPARE_NEAR(loopback.link->lastSample()->demo->altitudeM(), 0.3, 0.03);
        loopback.link->setVerticalSpeed(0.5);
        QTest::qWait(500);
        QVERIFY(loopback.link->lastSample()->demo->altitudeM() > 0.4);
        loopback.link->land();
        QVERIFY(
            QTest::qWaitFor([&] { return !loopback.link->lastSample()->state.flying(); }, 6000));
        ARDRONE_COMPARE_NEAR(loopback.link->lastSample()->demo->altitudeM(), 0.0, 0.0);
    }

    void countsDroppedPackets()
    {
        app::EmulatorServerConfig config;
        config.lossPercent = 20.0;
        auto loopback = startLoopback(config);
        QTest::qWait(3000);
        const auto stats = loopback.link->statistics();
        const double dropped = double(loopback.emulator->droppedPackets());
        // Every packet the emulator dropped shows up as a sequence gap (the first ones before
        // the link heard anything excepted).
        QVERIFY2(
            std::abs(double(stats.missed) - dropped) <= 2.0,
            qPrintable(QStringLiteral("missed %1, dropped %2").arg(stats.missed).arg(dropped)));
        QVERIFY2(stats.lossPercent > 10.0 && stats.lossPercent < 30.0,
                 qPrintable(QString::number(stats.lossPercent)));
        QCOMPARE(loopback.link->state(), link::LinkState::Streaming);
    }

    void rejectsCorruptChecksums()
    {
        app::EmulatorServerConfig config;
        config.corruptPercent = 30.0;
        auto loopback = startLoopback(config);
        QTest::qWait(2000);
        const auto stats = loopback.link->statistics();
        const auto badChecksum =
            stats.rejectedBy[std::size_t(protocol::NavdataReject::BadChecksum)];
        QVERIFY(badChecksum > 0);
        QCOMPARE(badChecksum, loopback.emulator->corruptedPackets());
    }

    void replayPlaysARecordedFlightAsNavdata()
    {
        io::FlightRecord record;
        record.sourcePath = "synthetic";
        for (int i = 0; i < 20; ++i) {
            record.time.push_back(0.065 * i);
            record.height.push_back(0.05 * i);
        }
        record.channels = Eigen::MatrixXd::Zero(20, 9);
        record.channels.col(8) = Eigen::Map<const Eigen::VectorXd>(record.height.data(), 20);
        link::ReplayDroneLink replay(record, 10.0); // 1.3 s of flight in 0.13 s
        std::vector<double> heights;
        connect(&replay, &link::DroneLink::sampleReceived, this,
                [&](const link::NavdataSample& sample) {
                    heights.push_back(sample.demo->altitudeM());
                });
        replay.open();
        QVERIFY(QTest::qWaitFor([&] { return replay.finished(); }, 2000));
        QCOMPARE(heights.size(), std::size_t(20));
        ARDRONE_COMPARE_NEAR(heights.back(), 0.95, 1e-9);
        QVERIFY(QTest::qWaitFor([&] { return replay.state() == link::LinkState::Lost; }, 1000));
    }

    void silenceIsALostLinkWithinASecondAndTheExperimentLands()
    {
        auto loopback = startLoopback();
        QVERIFY(QTest::qWaitFor(
            [&] { return loopback.link->state() == link::LinkState::Streaming; }, 2000));
        QTemporaryDir dir;
        link::LiveExperimentPlan plan;
        plan.controller.kp = 1.0;
        plan.controller.steps = {{1.0, 0.6}};
        plan.controller.duration = 20.0;
        plan.recordingBase = dir.filePath(QStringLiteral("flight")).toStdString();
        link::LiveExperiment experiment(loopback.link.get(), plan);
        bool finished = false, aborted = false;
        QString reason;
        connect(&experiment, &link::LiveExperiment::finished, this,
                [&](bool wasAborted, QString why) {
                    finished = true;
                    aborted = wasAborted;
                    reason = why;
                });
        try {
            experiment.start();
        } catch (const std::exception& error) {
            QFAIL(error.what());
        }
        QVERIFY(QTest::qWaitFor(
            [&] { return experiment.phase() == link::LiveExperimentPhase::Running; }, 6000));
        QTest::qWait(2500);
        const long samplesBeforeFault = experiment.samples();
        QElapsedTimer sinceSilence;
        sinceSilence.start();
        loopback.emulator->setSilent(true);
        QVERIFY(QTest::qWaitFor([&] { return finished; }, 2000));
        QVERIFY2(sinceSilence.elapsed() < 1000,
                 qPrintable(QString::number(sinceSilence.elapsed())));
        QVERIFY(aborted);
        QVERIFY2(!reason.isEmpty(), "no abort reason");
        QVERIFY(
            QTest::qWaitFor([&] { return loopback.link->state() == link::LinkState::Lost; }, 1000));
        QVERIFY2(sinceSilence.elapsed() < 1100,
                 qPrintable(QString::number(sinceSilence.elapsed())));
        // The link keeps commanding a landing; the emulator (still hearing AT) lands.
        QVERIFY(QTest::qWaitFor(
            [&] { return !loopback.emulator->droneSnapshot().droneState().flying(); }, 6000));
        // The recording is readable up to the fault.
        io::FlightRecord record;
        try {
            record = io::readFlightFile(plan.recordingBase + ".mat");
        } catch (const std::exception& error) {
            QFAIL(error.what());
        }
        QVERIFY(long(record.time.size()) >= samplesBeforeFault);
        ARDRONE_COMPARE_NEAR(record.time[1] - record.time[0], 0.065, 1e-9);
        QVERIFY(record.height.back() > 0.5);
    }
};

QTEST_MAIN(TestLink)
#include "test_link.moc"
