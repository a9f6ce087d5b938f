// Issue 13, hangs, runaway work and exit 1 for bad input: every numeric option has a declared
// domain that CliArgs checks before any work (exit 2, one line naming the option and its
// domain); the limits that bound work and memory are stated in --help; the iterative
// algorithms have caps. Each probe runs with a wall-time kill (a hang fails, never a timing).
#include "probe.h"

namespace {

constexpr double kTimeout = 10.0;               ///< [s] wall-time kill of one probe
constexpr long kRefusalMemoryKb = 500L * 1024L; ///< a refused allocation stays below 500 MB

probe::Result runBounded(const QStringList& arguments)
{
    probe::Options options;
    options.timeoutSeconds = kTimeout;
    return probe::run(arguments, options);
}

/// Refused with exit 2, one line naming `part`, below the memory bound.
#define EXPECT_REFUSED(arguments, part)                                                            \
    do {                                                                                           \
        const probe::Result refused_ = runBounded(arguments);                                      \
        PROBE_EXPECT(refused_, 2, part);                                                           \
        QVERIFY2(refused_.peakRssKb < kRefusalMemoryKb,                                            \
                 qPrintable(QStringLiteral("peak %1 KiB").arg(refused_.peakRssKb)));               \
    } while (false)

} // namespace

class ProbeNumericDomains : public QObject {
    Q_OBJECT
private slots:
    // --- hangs and runaway work: the examples
    void infiniteKitGainIsRefused()
    {
        EXPECT_REFUSED(QStringList({"step", "--loop", "kit", "--kp", "1e304"}),
                       "--kp must be a number from 1e-06 to 10000");
    }
    void hugeInnerGainIsRefused()
    {
        EXPECT_REFUSED(QStringList({"step", "--loop", "scheme1", "--kp", "1", "--kd", "1e308"}),
                       "--kd must be");
    }
    void exactDelayLocusWithHugeDelayIsRefused()
    {
        EXPECT_REFUSED(
            QStringList({"rlocus", "--loop", "kit", "--pade", "exact", "--delay", "1e15"}),
            "--delay must be a number from 0 to 10 s");
    }
    void tenMillionLocusPointsAreRefused()
    {
        EXPECT_REFUSED(QStringList({"rlocus", "--loop", "kit", "--points", "10000000"}),
                       "--points must be 2..20000");
    }
    void hugeMaxDelayIsRefused()
    {
        EXPECT_REFUSED(QStringList({"identify", "--data", "none.mat", "--structure", "inner-loop",
                                    "--max-delay", "1e6"}),
                       "--max-delay must be a number > 0 and <= 5 s");
    }
    // --- hangs and runaway work: more
    void hugeKMaxIsRefused()
    {
        EXPECT_REFUSED(QStringList({"rlocus", "--loop", "scheme1", "--kmax", "1e300"}),
                       "--kmax must be");
    }
    void notANumberKMaxIsRefused()
    {
        EXPECT_REFUSED(QStringList({"rlocus", "--loop", "kit", "--kmax", "nan"}), "--kmax must be");
    }
    void infiniteStepDurationIsRefused()
    {
        EXPECT_REFUSED(QStringList({"step", "--loop", "kit", "--kp", "1", "--duration", "inf"}),
                       "--duration must be a number from 0 to 10000 s");
    }
    void tinyStepIsRefused()
    {
        EXPECT_REFUSED(QStringList({"step", "--loop", "kit", "--kp", "1", "--dt", "1e-300"}),
                       "--dt must be");
    }
    void tinyGainIsRefused()
    {
        EXPECT_REFUSED(QStringList({"step", "--loop", "scheme2", "--kp", "1e-300"}),
                       "--kp must be");
    }
    void negativeSimulationDurationIsRefused()
    {
        EXPECT_REFUSED(
            QStringList({"simulate", "--kp", "1", "--steps", "5:1", "--duration", "-1e300"}),
            "--duration must be a number > 0 and <= 7200 s");
    }
    void endlessEmulatorIsRefused()
    {
        EXPECT_REFUSED(QStringList({"emulate", "--duration", "1e300"}), "--duration must be");
    }
    void hugeFlightTimeoutIsRefused()
    {
        EXPECT_REFUSED(QStringList({"fly", "--kp", "1", "--steps", "1:0.5", "--record", "x",
                                    "--connect-timeout", "1e9"}),
                       "--connect-timeout must be");
    }
    void tinyDelayExactLocusIsBounded()
    {
        // A valid but extreme delay: the imaginary-axis scan is capped (exit 0 or 4, never a hang).
        const probe::Result result =
            runBounded({"rlocus", "--loop", "kit", "--pade", "exact", "--delay", "1e-6", "--json"});
        QVERIFY2(!result.timedOut, "killed at the wall-time limit (a hang)");
        QVERIFY2(result.exitCode == 0 || result.exitCode == 4, result.err.c_str());
        if (result.exitCode == 4)
            PROBE_EXPECT(result, 4, "delay");
    }
    void extremeValidSchemeLocusIsBounded()
    {
        // k_d and m at the ends of their domains: the default k_max is 10 x breakaway (~2.5e11).
        const probe::Result result =
            runBounded({"rlocus", "--loop", "scheme2", "--kd", "10000", "--m", "0.001", "--json"});
        QVERIFY2(!result.timedOut, "killed at the wall-time limit (a hang)");
        QVERIFY2(result.exitCode == 0 || result.exitCode == 4, result.err.c_str());
        if (result.exitCode == 4)
            PROBE_EXPECT(result, 4, "k_max");
    }
    void helpStatesTheDomains()
    {
        const probe::Result result = runBounded({"rlocus", "--help"});
        PROBE_EXPECT(result, 0, "");
        QVERIFY(result.out.find("[2..20000]") != std::string::npos);
        QVERIFY(result.out.find("[a number from 0 to 10 s]") != std::string::npos);
    }

    // --- exit 1 for bad input (allocations): the examples
    void hundredMillionLocusPointsAreRefused()
    {
        EXPECT_REFUSED(QStringList({"rlocus", "--loop", "kit", "--points", "100000000"}),
                       "--points must be 2..20000");
    }
    void hugeSimulationDelayIsRefused()
    {
        EXPECT_REFUSED(QStringList({"simulate", "--kp", "1", "--steps", "5:1", "--delay", "1e7"}),
                       "--delay must be a number from 0 to 10 s");
    }
    void maximalMaxDelayIsRefused()
    {
        EXPECT_REFUSED(QStringList({"identify", "--data", "none.mat", "--structure", "inner-loop",
                                    "--max-delay", "1e308"}),
                       "--max-delay must be");
    }
    // --- exit 1 for bad input (allocations): more
    void stepSampleCountIsBounded()
    {
        EXPECT_REFUSED(QStringList({"step", "--loop", "kit", "--kp", "1", "--duration", "10000",
                                    "--dt", "1e-5"}),
                       "--duration / --dt must be <= 5e+06 samples");
    }
    void billionSecondSimulationIsRefused()
    {
        EXPECT_REFUSED(
            QStringList({"simulate", "--kp", "1", "--steps", "5:1", "--duration", "1e9"}),
            "--duration must be");
    }
    // The example: 4.7 GB of JSON before; refused at once with the limit now.
    void halfAMillionSecondSimulationIsRefused()
    {
        EXPECT_REFUSED(QStringList({"simulate", "--kp", "1", "--steps", "5:1", "--duration",
                                    "499999", "--json"}),
                       "--duration must be a number > 0 and <= 7200 s");
    }
    void pointsBeyondLongLongAreRefused()
    {
        EXPECT_REFUSED(QStringList({"rlocus", "--loop", "kit", "--points", "99999999999999999999"}),
                       "--points must be 2..20000");
    }
    void hugeSeedIsRefused()
    {
        EXPECT_REFUSED(QStringList({"emulate", "--seed", "1e30"}), "--seed must be 0..1000000000");
    }
    void hugePadeInComparisonListIsRefused()
    {
        EXPECT_REFUSED(
            QStringList({"rlocus", "--loop", "kit", "--pade", "exact", "--compare", "1,2,1000000"}),
            "--compare must be 1..10");
    }
    void hugePadeOrderIsRefused()
    {
        EXPECT_REFUSED(QStringList({"step", "--loop", "kit", "--kp", "1", "--pade", "1000000"}),
                       "--pade must be 1..10");
    }
    void hugeLatencyIsRefused()
    {
        EXPECT_REFUSED(QStringList({"emulate", "--latency", "1e12"}),
                       "--latency must be a number from 0 to 10000 ms");
    }
};

QTEST_GUILESS_MAIN(ProbeNumericDomains)
#include "probe_numeric_domains.moc"
