// `ardrone-lab data`: --info (text and JSON), --export-csv, --export-mat, other layouts, and
// the exit-code contract for bad files (exit 2, one line naming the file and the problem).
#include "app/cli/commands.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/recording_writer.h"
#include "testutils.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <matio.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace ardrone::cli;

namespace {

constexpr double kTs = 0.065; ///< s

struct Run {
    int code;
    std::string out;
    std::string err;
};

Run data(const std::vector<std::string>& arguments)
{
    std::ostringstream out, err;
    const int code = runCommand(dataCommand, arguments, out, err);
    return {code, out.str(), err.str()};
}

/// A lab-layout flight written through the recorder: ground until 5 s, 1 m, 1.5 m from 15 s,
/// descent at 0.8 m/s from 25 s, on the ground from about 27 s.
void writeLabFlight(const std::string& csv, const std::string& mat)
{
    ardrone::io::RecordingWriter writer(csv);
    for (int i = 0; i * kTs <= 30.0; ++i) {
        const double t = i * kTs;
        double h = t < 5.0 ? 0.0 : t < 15.0 ? 1.0 : t < 25.0 ? 1.5 : 1.5 - 0.8 * (t - 25.0);
        if (h < 0.25)
            h = 0.0;
        std::vector<double> row(9, 0.0);
        row[0] = 0.01 * std::sin(t);
        row[8] = h;
        writer.append(t, row);
    }
    writer.finalize(mat);
}

void expectBadFile(const Run& run, const std::string& file, const std::string& problem)
{
    QCOMPARE(run.code, 2);
    QVERIFY2(run.err.find(file) != std::string::npos, run.err.c_str());
    QVERIFY2(run.err.find(problem) != std::string::npos, run.err.c_str());
    QCOMPARE(std::count(run.err.begin(), run.err.end(), '\n'), 1L);
    QVERIFY(run.err.rfind("ardrone-lab data: ", 0) == 0);
}

std::string realFlight(const char* name)
{
    return testutils::realFlightPath(name);
}

} // namespace

class TestCliData : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::string path(const char* name) const
    {
        return QDir(m_dir.path()).filePath(name).toStdString();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        writeLabFlight(path("flight.csv"), path("flight.mat"));
    }
    void infoJson()
    {
        const Run run = data({"--info", path("flight.mat"), "--json"});
        QCOMPARE(run.code, 0);
        QVERIFY(run.err.empty());
        const auto json = nlohmann::json::parse(run.out);
        QCOMPARE(json["format"].get<std::string>(), std::string("MAT v5"));
        QCOMPARE(json["variables"].size(), std::size_t(1));
        QCOMPARE(json["variables"][0]["name"].get<std::string>(), std::string("states"));
        QCOMPARE(json["variables"][0]["class"].get<std::string>(), std::string("struct"));
        const auto& fields = json["variables"][0]["fields"];
        QCOMPARE(fields[0]["name"].get<std::string>(), std::string("states.time"));
        QCOMPARE(fields[1]["fields"][0]["size_text"].get<std::string>(), std::string("462x9"));
        const auto& recognized = json["recognized"];
        QCOMPARE(recognized["samples"].get<int>(), 462);
        ARDRONE_COMPARE_NEAR(recognized["sample_time"].get<double>(), kTs, 1e-12);
        QVERIFY(recognized["uniform"].get<bool>());
        ARDRONE_COMPARE_NEAR(recognized["duration"].get<double>(), 461 * kTs, 1e-9);
        ARDRONE_COMPARE_NEAR(recognized["height_max"].get<double>(), 1.5, 1e-12);
        QCOMPARE(recognized["height_column"].get<int>(), 9);
        const auto& window = json["window"];
        ARDRONE_COMPARE_NEAR(window["takeoff"].get<double>(), 5.005, 1e-9);
        ARDRONE_COMPARE_NEAR(window["landing_start"].get<double>(), 25.0, kTs);
        ARDRONE_COMPARE_NEAR(window["identification_start"].get<double>(), 14.8, 1e-12);
        QVERIFY(window["landed"].get<bool>());
        QVERIFY(!json.contains("problem"));
    }
    void infoText()
    {
        const Run run = data({"--info", path("flight.mat")});
        QCOMPARE(run.code, 0);
        for (const char* expected :
             {"states.signals.values", "double 462x9", "Simulink Structure With Time",
              "sample time 0.065 s (uniform)", "landing starts", "identification  14.8 s"})
            QVERIFY2(run.out.find(expected) != std::string::npos, expected);
    }
    void infoOfRealFlight()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const Run run = data({"--info", realFlight("height_step_1_0_0_5.mat"), "--json"});
        QCOMPARE(run.code, 0);
        const auto json = nlohmann::json::parse(run.out);
        QCOMPARE(json["recognized"]["samples"].get<int>(), 475);
        ARDRONE_COMPARE_NEAR(json["window"]["landing_start"].get<double>(), 26.8, 0.5);
        QCOMPARE(json["variables"][0]["fields"][2]["name"].get<std::string>(),
                 std::string("states.blockName"));
    }
    void exportCsvToStdoutAndFile()
    {
        const Run run = data({"--export-csv", path("flight.mat"), "--out", "-"});
        QCOMPARE(run.code, 0);
        QCOMPARE(run.out.substr(0, run.out.find('\n')),
                 std::string("time [s],phi [rad],theta [rad],psi [rad],u [m/s],v [m/s],w [m/s],"
                             "x_e [m],y_e [m],h [m]"));
        QCOMPARE(std::count(run.out.begin(), run.out.end(), '\n'), 463L);
        const Run toFile = data({"--export-csv", path("flight.mat"), "--out", path("out.csv")});
        QCOMPARE(toFile.code, 0);
        const auto back = ardrone::io::readFlightCsv(path("out.csv"));
        const auto original = ardrone::io::readFlightFile(path("flight.mat"));
        QVERIFY(back.time == original.time);
        QVERIFY(back.height == original.height);
    }
    void exportMatFromCsv()
    {
        const Run run = data({"--export-mat", path("flight.csv"), "--out", path("again.mat")});
        QCOMPARE(run.code, 0);
        QCOMPARE(ardrone::io::readFlightFile(path("again.mat")).time.size(), std::size_t(462));
        const Run v73 =
            data({"--export-mat", path("flight.csv"), "--out", path("again73.mat"), "--v73"});
        QCOMPARE(v73.code, 0);
        const Run info = data({"--info", path("again73.mat"), "--json"});
        QCOMPARE(nlohmann::json::parse(info.out)["format"].get<std::string>(),
                 std::string("MAT v7.3 (HDF5)"));
    }
    void otherLayoutNeedsSelection()
    {
        mat_t* mat = Mat_CreateVer(path("plain.mat").c_str(), nullptr, MAT_FT_MAT5);
        std::vector<double> t(40), h(40);
        for (int i = 0; i < 40; ++i) {
            t[std::size_t(i)] = 0.01 * i;
            h[std::size_t(i)] = i < 10 ? 0.0 : 1.0;
        }
        std::size_t dims[2] = {40, 1};
        for (const auto& [name, values] : {std::pair{"t", &t}, std::pair{"z", &h}}) {
            matvar_t* var =
                Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, values->data(), 0);
            Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE);
            Mat_VarFree(var);
        }
        Mat_Close(mat);
        // Without a selection: exit 2, but the listing still shows what to pick.
        const Run plain = data({"--info", path("plain.mat"), "--json"});
        expectBadFile(plain, "plain.mat", "no Simulink 'Structure With Time'");
        const auto json = nlohmann::json::parse(plain.out);
        QCOMPARE(json["variables"].size(), std::size_t(2));
        QCOMPARE(json["variables"][1]["name"].get<std::string>(), std::string("z"));
        QVERIFY(json["recognized"].is_null());
        // With one.
        const Run picked =
            data({"--info", path("plain.mat"), "--json", "--time", "t", "--height", "z"});
        QCOMPARE(picked.code, 0);
        const auto pickedJson = nlohmann::json::parse(picked.out);
        QCOMPARE(pickedJson["recognized"]["samples"].get<int>(), 40);
        ARDRONE_COMPARE_NEAR(pickedJson["window"]["takeoff"].get<double>(), 0.1, 1e-12);
        const Run rated = data({"--export-csv", path("plain.mat"), "--out", "-", "--height", "z",
                                "--sample-time", "0.5"});
        QCOMPARE(rated.code, 0);
        QVERIFY(rated.out.find("\n19.5,1\n") != std::string::npos);
        expectBadFile(data({"--info", path("plain.mat"), "--time", "t", "--height", "nope"}),
                      "plain.mat", "no variable 'nope'");
    }
    void badFilesExitTwoWithOneLine()
    {
        expectBadFile(data({"--info", path("missing.mat")}), "missing.mat", "does not exist");
        {
            std::ofstream out(path("notes.mat"));
            out << "these are notes, not a MAT file\n";
        }
        expectBadFile(data({"--info", path("notes.mat"), "--json"}), "notes.mat", "not a MAT file");
        expectBadFile(data({"--export-csv", path("notes.mat"), "--out", "-"}), "notes.mat",
                      "not a MAT file");
        QFile whole(QString::fromStdString(path("flight.mat")));
        QVERIFY(whole.open(QIODevice::ReadOnly));
        const QByteArray bytes = whole.readAll();
        QFile cut(QString::fromStdString(path("cut.mat")));
        QVERIFY(cut.open(QIODevice::WriteOnly));
        cut.write(bytes.left(bytes.size() / 2));
        cut.close();
        expectBadFile(data({"--info", path("cut.mat")}), "cut.mat", "truncated");
        {
            std::ofstream out(path("nan.csv"));
            out << "time [s],h [m]\n0,0\n0.065,nan\n";
        }
        expectBadFile(data({"--info", path("nan.csv")}), "nan.csv", "height sample 2");
    }
    void badOptions()
    {
        QCOMPARE(data({}).code, 2);
        QCOMPARE(data({"--info", path("flight.mat"), "--export-csv", path("flight.mat")}).code, 2);
        const Run noOut = data({"--export-csv", path("flight.mat")});
        QCOMPARE(noOut.code, 2);
        QVERIFY(noOut.err.find("--out") != std::string::npos);
        const Run window = data({"--info", path("flight.mat"), "--window", "20:10"});
        QCOMPARE(window.code, 2);
        QVERIFY(window.err.find("start must come before the end") != std::string::npos);
        const Run late = data({"--info", path("flight.mat"), "--window", "16:29", "--json"});
        QCOMPARE(late.code, 2);
        QVERIFY(late.err.find("after the landing descent starts") != std::string::npos);
        const Run good = data({"--info", path("flight.mat"), "--window", "16:24", "--json"});
        QCOMPARE(good.code, 0);
        ARDRONE_COMPARE_NEAR(
            nlohmann::json::parse(good.out)["window"]["identification_end"].get<double>(), 24.0,
            0.0);
    }
};

QTEST_APPLESS_MAIN(TestCliData)
#include "test_cli_data.moc"
