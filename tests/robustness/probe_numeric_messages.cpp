// Issue 13, silently wrong step times and messages that blame the wrong thing: a step time is
// bounded and must lie within the simulated time (refused, never moved to t = 0 or dropped);
// an extreme option is refused naming that option and its domain, not a later computation; an
// estimate stopped at a bound of its search range is a result with a warning.
#include "probe.h"
#include "testutils.h"

namespace {

constexpr double kTimeout = 10.0;         ///< [s] wall-time kill of one probe
constexpr double kIdentifyTimeout = 60.0; ///< [s] a real identification

probe::Result runBounded(const QStringList& arguments, double timeout = kTimeout)
{
    return probe::runWithin(timeout, arguments);
}

QString flight(const char* name)
{
    return QString::fromStdString(testutils::realFlightPath(name));
}

} // namespace

class ProbeNumericMessages : public QObject {
    Q_OBJECT
private slots:
    // --- silently wrong answers: step times (the examples)
    void farStepTimeIsRefusedNotAppliedAtZero()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--steps", "1e20:1"}), 2,
                     "'1e20:1' in --steps: time must be 0..100000 s");
    }
    void stepAfterTheDurationIsRefusedNotDropped()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--steps", "5:1,40:0.5"}), 2,
                     "step 2 at 40 s is after the end of the simulated time (duration 30 s)");
    }
    // --- step times: more
    void stepJustAfterAShortDurationIsRefused()
    {
        PROBE_EXPECT(runBounded({"simulate", "--table1", "1", "--duration", "10"}), 2,
                     "step 2 at 15 s is after the end");
    }
    void stepAtTheEndIsKept()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--steps", "5:1,30:0.5", "--json"}), 0,
                     "");
    }
    void hugeAmplitudeIsRefused()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--steps", "5:1e300"}), 2,
                     "'5:1e300' in --steps: amplitude must be -100..100 m");
    }
    void negativeStepTimeIsRefused()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--steps", "-1:1"}), 2,
                     "'-1:1' in --steps: time must be 0..100000 s");
    }
    void notANumberAmplitudeIsRefused()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--steps", "5:nan"}), 2,
                     "'5:nan' in --steps: 'nan' is not a plain decimal number");
    }
    void farFlightStepIsRefused()
    {
        PROBE_EXPECT(runBounded({"fly", "--kp", "1", "--steps", "1e20:0.5", "--record", "x"}), 2,
                     "in --steps: time must be 0..100000 s");
    }
    void farComparisonStepIsRefused()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        PROBE_EXPECT(runBounded({"compare", "--data", flight("height_step_1_0_0_5.mat"), "--steps",
                                 "5:1,1e9:1"}),
                     2, "in --steps: time must be");
    }

    // --- messages naming the input (the examples)
    void hugeDelayNamesTheDelay()
    {
        PROBE_EXPECT(runBounded({"step", "--loop", "kit", "--kp", "1", "--delay", "1e308"}), 2,
                     "--delay must be a number from 0 to 10 s (got '1e308')");
    }
    void tinyMassNamesTheMass()
    {
        PROBE_EXPECT(runBounded({"rlocus", "--loop", "scheme1", "--m", "1e-300"}), 2,
                     "--m must be a number from 0.001 to 1000 kg (got '1e-300')");
    }
    void hugeInitialHeightNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--initial-height", "1e308"}), 2,
                     "--initial-height must be a number from -1000 to 1000 m");
    }
    void estimateAtABoundIsAResultWithAWarning()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const probe::Result result =
            runBounded({"identify", "--data", flight("height_step_0_5_1_0.mat"), "--structure",
                        "inner-loop", "--json"},
                       kIdentifyTimeout);
        PROBE_EXPECT(result, 0, "");
        QVERIFY2(result.out.find("bound of its search range") != std::string::npos,
                 result.out.substr(result.out.size() > 600 ? result.out.size() - 600 : 0).c_str());
    }
    // --- messages: more
    void hugeMassNamesTheMass()
    {
        PROBE_EXPECT(runBounded({"step", "--loop", "scheme1", "--kp", "1", "--m", "1e300"}), 2,
                     "--m must be a number from 0.001 to 1000 kg");
    }
    void tinyVelocityGainNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"simulate", "--kp", "1", "--plant", "scheme1", "--velocity-gain",
                                 "1e-300"}),
                     2, "--velocity-gain must be");
    }
    void flightGainInDataSpecNamesTheFile()
    {
        PROBE_EXPECT(runBounded({"identify", "--data", "x.mat:kp=1e308", "--structure", "scheme1"}),
                     2, "--data x.mat: kp must be a number from 1e-06 to 10000 (got '1e308')");
    }
    void settlingBandOfOneNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"compare", "--data", "none.mat", "--settling", "1"}), 2,
                     "--settling must be a number > 0 and < 1");
    }
    void notANumberReportGainNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"report", "--data", ".", "--out", "unused", "--kp", "nan"}), 2,
                     "--kp must be a number from 1e-06 to 10000 (got 'nan')");
    }
    void hugePositionItemNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"model", "--p0", "1,2,1e300"}), 2,
                     "--p0 must be a number from -10000 to 10000 m (got '1e300')");
    }
    void hugeYawNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"model", "--psi0", "1e300"}), 2, "--psi0 must be");
    }
    void zeroSampleTimeNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"data", "--info", "none.mat", "--sample-time", "0"}), 2,
                     "--sample-time must be a number from 1e-06 to 1 s");
    }
    void percentBeyondHundredNamesTheOption()
    {
        PROBE_EXPECT(runBounded({"emulate", "--loss", "1e9"}), 2,
                     "--loss must be a number from 0 to 100 %");
    }
};

QTEST_GUILESS_MAIN(ProbeNumericMessages)
#include "probe_numeric_messages.moc"
