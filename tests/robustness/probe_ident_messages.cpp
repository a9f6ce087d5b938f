// Issue 26, items 13-14 for `identify`: a structure search in which every candidate fails is a
// failed computation (exit 4), not a result; a flight whose height does not vary is named in
// the message; heights that no drone flies at (a file scaled by 1e300) are refused naming the
// file, not "no stable start model fits the data". Each asserts the exit code, the one line on
// stderr and that nothing is written beside the flights.
#include "probe.h"
#include "probe_inputs_util.h"

#include <QTemporaryDir>

#include <cmath>
#include <sstream>

namespace {

constexpr double kTimeout = 30.0; ///< [s] wall-time kill of one probe
constexpr double kTs = 0.065;     ///< [s] the flights' sample time

/// A CSV flight of 30 s at Ts whose height is `height(t)`.
std::string csvFlight(const QTemporaryDir& dir, const QString& name, double (*height)(double))
{
    std::ostringstream text;
    text.precision(17);
    text << "time [s],h [m]\n";
    for (int k = 0; k * kTs <= 30.0 + 1e-9; ++k)
        text << k * kTs << "," << height(k * kTs) << "\n";
    return probe_inputs::writeText(dir, name, text.str());
}

double constantHeight(double)
{
    return 1.0;
}

/// A step response of a damped loop, in hover at 1 m, +0.25 m from 15 s.
double stepHeight(double t)
{
    return t < 15.0 ? 1.0 : 1.0 + 0.25 * (1.0 - std::exp(-(t - 15.0)) * std::cos(2.0 * (t - 15.0)));
}

double hugeHeight(double t)
{
    return stepHeight(t) * 1e300;
}

probe::Result identify(const QStringList& arguments)
{
    probe::Options options;
    options.timeoutSeconds = kTimeout;
    return probe::run(QStringList{"identify"} + arguments, options);
}

QString spec(const std::string& path)
{
    return QString::fromStdString(path) + ":kp=1:steps=5:1,15:0.25";
}

} // namespace

class ProbeIdentMessages : public QObject {
    Q_OBJECT
private slots:
    void everyCandidateFailingExitsFour()
    {
        QTemporaryDir dir;
        const std::string flat = csvFlight(dir, "flat.csv", constantHeight);
        const probe::Result r = identify({"--data", spec(flat), "--structure-search",
                                          "--candidates", "tf:2,0;tf:1,0,delay;inner-loop"});
        PROBE_EXPECT(r, 4, "every one of the 3 candidate structures failed");
        QVERIFY2(r.err.find("flat.csv") != std::string::npos, r.err.c_str());
        // The table still says why each failed.
        QVERIFY2(r.out.find("failed:") != std::string::npos, r.out.c_str());
        QCOMPARE(probe::folderContents(dir.path()), QStringList{"flat.csv"});
    }
    void constantHeightNamesTheFlight()
    {
        QTemporaryDir dir;
        const std::string flat = csvFlight(dir, "flat.csv", constantHeight);
        for (const char* structure : {"tf:2,0", "tf:2,0,delay", "inner-loop:osc"}) {
            const probe::Result r = identify({"--data", spec(flat), "--structure", structure});
            PROBE_EXPECT(r, 2, "flat.csv");
            QVERIFY2(r.err.find("constant") != std::string::npos, r.err.c_str());
        }
        QCOMPARE(probe::folderContents(dir.path()), QStringList{"flat.csv"});
    }
    void heightsNoDroneFliesAtNameTheFile()
    {
        QTemporaryDir dir;
        const std::string huge = csvFlight(dir, "scaled.csv", hugeHeight);
        for (const char* structure : {"tf:2,0", "inner-loop"}) {
            const probe::Result r = identify({"--data", spec(huge), "--structure", structure});
            PROBE_EXPECT(r, 2, "scaled.csv");
            QVERIFY2(r.err.find("height") != std::string::npos &&
                         r.err.find("no stable start model") == std::string::npos,
                     r.err.c_str());
        }
        const probe::Result search =
            identify({"--data", spec(huge), "--structure-search", "--candidates", "tf:2,0"});
        PROBE_EXPECT(search, 2, "scaled.csv");
        QCOMPARE(probe::folderContents(dir.path()), QStringList{"scaled.csv"});
    }
    void aSoundFlightStillFits()
    {
        QTemporaryDir dir;
        const std::string good = csvFlight(dir, "good.csv", stepHeight);
        PROBE_EXPECT(identify({"--data", spec(good), "--structure", "tf:2,0", "--json"}), 0, "");
    }
};

QTEST_GUILESS_MAIN(ProbeIdentMessages)
#include "probe_ident_messages.moc"
