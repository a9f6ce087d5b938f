// The one-click lab report (issue 6) on the course's four flights, offscreen: the whole build
// (target < 10 s) and the longest stretch between two progress callbacks, which is the longest
// time the workbench's window cannot repaint or take the Cancel click while the report runs.
#include "app/report/report_builder.h"
#include "bench/gui_bench_main.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <algorithm>

namespace {

using namespace ardrone;

void labReportOnTheCourseFlights(benchmark::State& state)
{
    if (!QDir(QStringLiteral(ARDRONE_FLIGHT_DATA_DIR)).exists()) {
        state.SkipWithError("the course's flights (../shared/flight-data) are not here");
        return;
    }
    double longestGapMs = 0.0;
    int callbacks = 0;
    int pages = 0;
    int figures = 0;
    for (auto _ : state) {
        QTemporaryDir out;
        report::ReportRequest request;
        request.flightDataDir = ARDRONE_FLIGHT_DATA_DIR;
        request.outDir = out.path().toStdString();
        QElapsedTimer sinceLast;
        sinceLast.start();
        callbacks = 0;
        const report::ReportResult result =
            report::buildReport(request, [&](int /*done*/, int /*total*/) {
                longestGapMs = std::max(longestGapMs, sinceLast.nsecsElapsed() * 1e-6);
                sinceLast.restart();
                ++callbacks;
                return true;
            });
        longestGapMs = std::max(longestGapMs, sinceLast.nsecsElapsed() * 1e-6);
        pages = result.pages;
        figures = result.figures;
    }
    state.counters["longest_gap_ms"] = longestGapMs;
    state.counters["progress_calls"] = callbacks;
    state.counters["pages"] = pages;
    state.counters["figures"] = figures;
}
BENCHMARK(labReportOnTheCourseFlights)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3);

} // namespace

int main(int argc, char** argv)
{
    return ardrone::bench::runOffscreenBenchmarks(argc, argv);
}
