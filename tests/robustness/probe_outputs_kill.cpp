// Issue 13, half-written or stale output under kill -9: `report` and a MAT read are killed at
// random moments (std::mt19937, fixed seed, 20 trials each); the next run leaves the out
// folder with exactly one complete report and no temporary file anywhere (the out folder and
// the child's TMPDIR).
#include "probe_outputs.h"

#include "core/flightdata/flight_file.h"

#include <QTemporaryDir>

#include <random>

namespace {

constexpr int kTrials = 20;
constexpr unsigned kSeed = 13;

/// Top-level entries of `folder` that a finished run must not leave: staging folders,
/// temporaries, the lock, MAT copies.
int leftovers(const QString& folder)
{
    int count = 0;
    for (const QString& entry : probe::folderContents(folder)) {
        const bool topLevel = entry.count('/') == (entry.endsWith('/') ? 1 : 0);
        if (topLevel && (entry.contains(".report-staging-") || entry.contains(".tmp-") ||
                         entry.contains(".report.lock") || entry.contains("ardrone-mat-")))
            ++count;
    }
    return count;
}

/// A lab-layout flight of `samples` noisy samples (noise: its copy cannot be compressed away).
void writeLargeFlight(const std::string& path, int samples)
{
    ardrone::io::FlightRecord record;
    std::mt19937 noise(kSeed);
    std::uniform_real_distribution<double> value(0.9, 1.1);
    record.channels.resize(samples, 9);
    for (int i = 0; i < samples; ++i) {
        record.time.push_back(i * 0.005);
        for (int j = 0; j < 9; ++j)
            record.channels(i, j) = value(noise);
        record.height.push_back(record.channels(i, 8));
    }
    record.heightColumn = 8;
    ardrone::io::MatWriteOptions options;
    options.compress = false;
    ardrone::io::writeFlightFile(path, record, options);
}

/// Runs `complete` once (exit 0) and returns kTrials kill moments spread uniformly over its
/// wall time, from the fixed seed.
template <typename Run> std::vector<double> killMoments(const Run& complete, double& span)
{
    const auto started = std::chrono::steady_clock::now();
    const probe::Result result = complete();
    span = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (result.exitCode != 0)
        qFatal("probe: the complete run failed: %s", result.err.c_str());
    std::mt19937 random(kSeed);
    std::uniform_real_distribution<double> moment(0.0, span);
    std::vector<double> moments(kTrials);
    for (double& at : moments)
        at = moment(random);
    return moments;
}

probe::Options killedAt(probe::Options options, double seconds)
{
    options.timeoutSeconds = seconds;
    return options;
}

} // namespace

class ProbeOutputsKill : public QObject {
    Q_OBJECT
private slots:
    void reportKilledAtRandomMoments()
    {
        QTemporaryDir root;
        const QString data = root.filePath("data"), out = root.filePath("out"),
                      tmp = root.filePath("tmp");
        QDir().mkpath(data);
        QDir().mkpath(tmp);
        QDir().mkpath(root.filePath("runtime"));
        QFile::setPermissions(root.filePath("runtime"),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        probe::Options options;
        // Qt's runtime folder (the default is in TMPDIR) is not a temporary of the run.
        options.environment = {"TMPDIR=" + tmp.toStdString(),
                               "XDG_RUNTIME_DIR=" + root.filePath("runtime").toStdString()};
        double span = 0.0;
        const std::vector<double> moments =
            killMoments([&] { return probe::runReport(data, out, options); }, span);
        int killed = 0, leftBehind = 0;
        for (int trial = 0; trial < kTrials; ++trial) {
            const probe::Result result =
                probe::runReport(data, out, killedAt(options, moments[std::size_t(trial)]));
            killed += result.timedOut ? 1 : 0;
            leftBehind += leftovers(out) + leftovers(tmp);
            // Every tenth kill is followed by a complete run (a report run takes seconds; the
            // killed runs in between each start by cleaning up after the one before).
            if (trial % 10 != 9)
                continue;
            PROBE_EXPECT(probe::runReport(data, out, options), 0, "");
            QCOMPARE(probe::folderContents(out), probe::completeReportContents(out));
            QCOMPARE(probe::folderContents(tmp), QStringList{});
        }
        qInfo("report: %d trials over %.2f s, %d killed, %d leftovers found after the kills, 0 "
              "after the next runs",
              kTrials, span, killed, leftBehind);
    }

    void matReadKilledAtRandomMoments()
    {
        QTemporaryDir root;
        const QString tmp = root.filePath("tmp"), mat = root.filePath("large.mat");
        QDir().mkpath(tmp);
        writeLargeFlight(mat.toStdString(), 300000);
        probe::Options options;
        options.environment = {"TMPDIR=" + tmp.toStdString()};
        double span = 0.0;
        const std::vector<double> moments = killMoments(
            [&] {
                return probe::run({"data", "--info", mat}, options);
            },
            span);
        int killed = 0, leftBehind = 0;
        for (int trial = 0; trial < kTrials; ++trial) {
            const probe::Options killAt = killedAt(options, moments[std::size_t(trial)]);
            killed += probe::run({"data", "--info", mat}, killAt).timedOut ? 1 : 0;
            leftBehind += leftovers(tmp);
            // The next run (a small file: quick) removes the killed run's copy.
            PROBE_EXPECT(
                probe::run({"data", "--info", ARDRONE_FLIGHT_DATA_DIR "/height_step_0_5_1_0.mat"},
                           options),
                0, "");
            QCOMPARE(probe::folderContents(tmp), QStringList{});
        }
        QCOMPARE(probe::folderContents(root.path()), (QStringList{"large.mat", "tmp/"}));
        qInfo("MAT read: %d trials over %.2f s, %d killed, %d leftovers found after the kills, 0 "
              "after the next runs",
              kTrials, span, killed, leftBehind);
    }
};

QTEST_GUILESS_MAIN(ProbeOutputsKill)
#include "probe_outputs_kill.moc"
