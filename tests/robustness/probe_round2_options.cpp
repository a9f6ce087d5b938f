// Issue 26, items 5, 9 and 12: an option either acts or is refused (exit 2 naming it), numbers
// are plain decimal, an argument that belongs to no option is refused, the command line's work
// is bounded (--data, --candidates, steps), and reference steps outside the flight are refused
// by `identify` with the rule `compare` uses. Each case: exit 2, one line naming the option or
// the file, and nothing written where an output was named.
#include "core/flightdata/flight_file.h"
#include "probe.h"
#include "testutils.h"

#include <QTemporaryDir>

namespace {

constexpr double kTimeout = 20.0; ///< [s] wall-time kill of one probe

probe::Result runBounded(const QStringList& arguments)
{
    return probe::runWithin(kTimeout, arguments);
}

QString flight(const char* name)
{
    return QString::fromStdString(testutils::realFlightPath(name));
}

/// A copy of a course flight with its time axis scaled or cut (written by the workbench).
QString alteredFlight(const QTemporaryDir& dir, const QString& name, double timeScale,
                      double endTime)
{
    ardrone::io::FlightRecord record =
        ardrone::io::readFlightFile(testutils::realFlightPath("height_step_1_0_0_5.mat"));
    std::size_t kept = 0;
    while (kept < record.time.size() && record.time[kept] <= endTime)
        ++kept;
    record.time.resize(kept);
    record.height.resize(kept);
    record.channels.conservativeResize(Eigen::Index(kept), Eigen::NoChange);
    for (double& t : record.time)
        t *= timeScale;
    const QString path = dir.filePath(name);
    ardrone::io::writeFlightFile(path.toStdString(), record);
    return path;
}

} // namespace

class ProbeRound2Options : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    // --- item 9: options that would not act, numbers that are not plain decimal
    void refused_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("part");
        const QString f = "flight.mat";
        const auto row = [](const char* name, const QStringList& arguments, const char* part) {
            QTest::newRow(name) << arguments << QString::fromUtf8(part);
        };
        // The examples.
        row("identify --structure with --structure-search",
            {"identify", "--data", f, "--structure", "tf:2,0", "--structure-search"},
            "--structure and --structure-search exclude each other");
        row("identify --crossval on a one-flight search",
            {"identify", "--data", f, "--structure-search", "--crossval"},
            "--crossval applies only with two or more --data flights");
        row("identify --candidates empty",
            {"identify", "--data", f, "--structure-search", "--candidates", ""},
            "--candidates: an empty entry in ''");
        // More of the class: every combination that was silently ignored.
        row("identify --candidates ;;",
            {"identify", "--data", f, "--structure-search", "--candidates", "tf:1,0;;tf:2,0"},
            "--candidates: an empty entry in 'tf:1,0;;tf:2,0'");
        row("identify --candidates without the search",
            {"identify", "--data", f, "--structure", "tf:2,0", "--candidates", "tf:1,0"},
            "--candidates applies only with --structure-search");
        row("identify --confidence without --equality",
            {"identify", "--data", f, "--structure", "inner-loop", "--confidence", "0.9"},
            "--confidence applies only with --equality");
        row("identify --equality with --crossval",
            {"identify", "--data", f, "--data", f, "--structure", "inner-loop", "--equality",
             "--crossval"},
            "--equality and --crossval exclude each other");
        row("identify --mass with a transfer function",
            {"identify", "--data", f, "--structure", "tf:2,0", "--mass", "0.5"},
            "--mass applies only to grey-box structures");
        row("identify --max-delay without a delay",
            {"identify", "--data", f, "--structure", "tf:2,0", "--max-delay", "1"},
            "--max-delay applies only to structures that estimate a delay");
        row("identify --window with :window=",
            {"identify", "--data", f + ":window=15:25", "--structure", "tf:2,0", "--window",
             "15:26"},
            "--window and :window= in --data flight.mat exclude each other");
        row("step --kd on the kit", {"step", "--loop", "kit", "--kp", "1", "--kd", "2"},
            "--kd applies only to scheme1 and scheme2");
        row("step --m on the kit", {"step", "--loop", "kit", "--kp", "1", "--m", "0.5"},
            "--m applies only to scheme1 and scheme2");
        row("step --pade with --exact-delay",
            {"step", "--loop", "kit", "--kp", "1", "--pade", "3", "--exact-delay"},
            "--pade and --exact-delay exclude each other");
        row("step --pade without a delay",
            {"step", "--loop", "scheme1", "--kp", "1", "--pade", "2"},
            "--pade applies only with a loop delay");
        row("step --samples without --json", {"step", "--loop", "kit", "--kp", "1", "--samples"},
            "--samples applies only with --json");
        row("rlocus --compare without exact", {"rlocus", "--loop", "kit", "--compare", "1,2"},
            "--compare applies only with --pade "
            "exact");
        row("rlocus --kp while k_p varies", {"rlocus", "--loop", "scheme1", "--kp", "2"},
            "--kp applies only with --gain kd");
        row("rlocus --kd on the kit", {"rlocus", "--loop", "kit", "--kd", "2"},
            "--kd applies only to scheme1 and scheme2 while k_p varies");
        row("rlocus --m on the kit", {"rlocus", "--loop", "kit", "--m", "0.5"},
            "--m applies only to scheme1 and scheme2");
        row("rlocus --pade without a delay", {"rlocus", "--loop", "scheme2", "--pade", "2"},
            "--pade applies only with a loop delay");
        row("simulate --json with --csv -", {"simulate", "--table1", "1", "--csv", "-", "--json"},
            "--json applies only without --csv -");
        row("data --json with an export", {"data", "--export-csv", f, "--out", "x.csv", "--json"},
            "--json applies only with "
            "--info");
        row("data --out with --info", {"data", "--info", f, "--out", "x.csv"},
            "--out applies only with --export-csv or --export-mat");
        row("data --v73 without --export-mat", {"data", "--export-csv", f, "--out", "x", "--v73"},
            "--v73 applies only with --export-mat");
        row("data --step-time for an export without a window",
            {"data", "--export-csv", f, "--out", "x.csv", "--step-time", "10"},
            "--step-time applies only with --info or --window");
        row("data --time with --sample-time",
            {"data", "--info", f, "--height", "h", "--time", "t", "--sample-time", "0.1"},
            "--time and --sample-time exclude each other");
        // Arguments that belong to no option.
        row("stray word", {"model", "json"}, "unexpected argument 'json'");
        row("single dash", {"model", "-json"}, "unexpected argument '-json'");
        row("double dash alone", {"step", "--loop", "kit", "--kp", "1", "--"},
            "unexpected argument '--'");
        // Numbers: plain decimal only.
        row("hexadecimal gain", {"step", "--loop", "kit", "--kp", "0x1"},
            "--kp must be a number from 1e-06 to 10000 (got '0x1')");
        row("hexadecimal float", {"step", "--loop", "kit", "--kp", "0x1p1"}, "(got '0x1p1')");
        row("blank before a number", {"step", "--loop", "kit", "--kp", " 1"}, "(got ' 1')");
        row("blank after a number", {"step", "--loop", "kit", "--kp", "1 "}, "(got '1 ')");
        row("infinity word", {"simulate", "--kp", "1", "--duration", "infinity"},
            "(got 'infinity')");
        row("decimal comma", {"step", "--loop", "kit", "--kp", "1,5"}, "(got '1,5')");
        row("whole number with a point", {"rlocus", "--loop", "kit", "--points", "400.0"},
            "--points must be 2..20000 (got '400.0')");
        row("whole number with blanks", {"rlocus", "--loop", "kit", "--points", " 400"},
            "(got ' 400')");
        row("underflow to zero", {"step", "--loop", "kit", "--kp", "1e-400"}, "(got '1e-400')");
        row("hexadecimal step time", {"simulate", "--kp", "1", "--steps", "0x5:1"},
            "'0x5:1' in --steps: '0x5' is not a plain decimal number");
        row("blank step amplitude", {"simulate", "--kp", "1", "--steps", "5:1, 15:inf"},
            "'15:inf' in --steps: 'inf' is not a plain decimal number");
        row("hexadecimal step time in fly",
            {"fly", "--kp", "1", "--steps", "0x5:1", "--record", "flight"},
            "'0x5:1' in --steps: '0x5' is not a plain decimal number");
        row("hexadecimal step in --data",
            {"identify", "--data", f + ":kp=1:steps=0x5:1", "--structure", "tf:2,0"},
            "'0x5:1' in --data flight.mat: steps: '0x5' is not a plain decimal number");
        row("hexadecimal window",
            {"compare", "--data", f, "--kp", "1", "--steps", "5:1", "--window", "0x10:20"},
            "is not a time in seconds");
        row("signal column in hexadecimal",
            {"data", "--export-csv", f, "--out", "x.csv", "--height", "x:0x2", "--time", "t"},
            "the column after ':' must be a whole number");
        // Item 12: bounded work, refused before any flight is read.
        row("more than 100 steps",
            {"simulate", "--kp", "1", "--steps",
             [] {
                 QString steps;
                 for (int i = 0; i <= 100; ++i)
                     steps += (i ? "," : "") + QString::number(i) + ":0.01";
                 return steps;
             }()},
            "--steps: 101 steps, above the limit of 100 reference steps");
        row("41 candidates",
            {"identify", "--data", f, "--structure-search", "--candidates",
             [] {
                 QStringList list;
                 for (int i = 0; i < 41; ++i)
                     list << "tf:1,0";
                 return list.join(';');
             }()},
            "--candidates: more than 40 entries, above the limit");
    }
    void refused()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, part);
        const QDir before(m_dir.path());
        probe::Options options;
        options.workingDirectory = m_dir.path().toStdString();
        options.timeoutSeconds = kTimeout;
        PROBE_EXPECT(probe::run(arguments, options), 2, part.toUtf8().constData());
        // Nothing written: no output file, no temporary.
        QCOMPARE(probe::folderContents(m_dir.path()), QStringList());
    }

    void sixtyFiveFlightsAreRefusedBeforeAnyIsRead()
    {
        QStringList arguments = {"identify", "--structure", "tf:2,0"};
        for (int i = 0; i < 65; ++i)
            arguments << "--data"
                      << "missing.mat";
        PROBE_EXPECT(runBounded(arguments), 2,
                     "--data given 65 times, above the limit of 64 flights");
    }
    void twentyThousandFlightsAreRefusedAtOnce()
    {
        // The case: 20,000 --data options ran past 60 s.
        QStringList arguments = {"identify", "--structure-search"};
        for (int i = 0; i < 20000; ++i)
            arguments << "--data"
                      << "f.mat";
        const auto start = std::chrono::steady_clock::now();
        PROBE_EXPECT(runBounded(arguments), 2, "--data given 20000 times");
        QVERIFY(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
    }
    void fiveThousandCandidatesAreRefusedAtOnce()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QStringList list;
        for (int i = 0; i < 5000; ++i)
            list << "tf:1,0";
        PROBE_EXPECT(runBounded({"identify", "--data", flight("height_step_1_0_0_5.mat"),
                                 "--structure-search", "--candidates", list.join(';')}),
                     2, "--candidates: more than 40 entries");
    }

    // --- item 5: reference steps outside the flight, one rule for identify and compare
    void stepAfterTheFlightIsRefusedByBoth()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString f = flight("height_step_1_0_0_5.mat");
        const char* part = "the reference step at 40 s is after the end of the flight (30.81 s)";
        PROBE_EXPECT(runBounded({"identify", "--data", f + ":steps=40:1", "--structure", "tf:2,0"}),
                     2, part);
        PROBE_EXPECT(runBounded({"identify", "--data", f + ":steps=40:1", "--structure-search"}), 2,
                     part);
        PROBE_EXPECT(runBounded({"compare", "--data", f, "--steps", "40:1"}), 2, part);
        PROBE_EXPECT(runBounded({"compare", "--data", f, "--steps", "5:1,40:1"}), 2, part);
    }
    void flightEndingBeforeTheSecondStepIsRefusedByBoth()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString cut = alteredFlight(m_dir, "height_step_1_0_0_5.mat", 1.0, 12.0);
        const char* part = "the reference step at 15 s is after the end of the flight (11.96 s)";
        PROBE_EXPECT(runBounded({"identify", "--data", cut, "--structure", "tf:2,0"}), 2, part);
        PROBE_EXPECT(runBounded({"compare", "--data", cut}), 2, part);
        QVERIFY(QFile::remove(cut));
    }
    void timeInMicrosecondsIsRefusedByBoth()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString micro = alteredFlight(m_dir, "height_step_1_0_0_5.mat", 1e6, 1e9);
        const char* part = "the median sample interval is 65000 s, above the 1 s of a flight "
                           "record (a time in milliseconds or microseconds?)";
        PROBE_EXPECT(runBounded({"identify", "--data", micro, "--structure", "tf:2,0"}), 2, part);
        PROBE_EXPECT(runBounded({"compare", "--data", micro}), 2, part);
        PROBE_EXPECT(runBounded({"data", "--info", micro}), 2, part);
        QVERIFY(QFile::remove(micro));
    }
    void stepBeforeTheFlightStartsIsRefused()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString late = alteredFlight(m_dir, "late.mat", 1.0, 1e9);
        // Shift the time axis: the record starts at 100 s.
        ardrone::io::FlightRecord record = ardrone::io::readFlightFile(late.toStdString());
        for (double& t : record.time)
            t += 100.0;
        ardrone::io::writeFlightFile(late.toStdString(), record);
        PROBE_EXPECT(runBounded({"identify", "--data", late + ":kp=1:steps=5:1,115:0.5",
                                 "--structure", "tf:2,0"}),
                     2, "the reference step at 5 s is before the flight's first sample (100 s)");
        PROBE_EXPECT(runBounded({"compare", "--data", late, "--kp", "1", "--steps", "5:1,115:0.5"}),
                     2, "the reference step at 5 s is before the flight's first sample (100 s)");
        QVERIFY(QFile::remove(late));
    }
    void stepsInsideTheFlightStillWork()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString f = flight("height_step_1_0_0_5.mat");
        PROBE_EXPECT(runBounded({"compare", "--data", f, "--steps", "5:1,30.81:0.5", "--json"}), 0,
                     "");
    }
};

QTEST_GUILESS_MAIN(ProbeRound2Options)
#include "probe_round2_options.moc"
