// The lab report on the course's four flights, offscreen (issue 25: under 3 s on 2 cores): the
// whole build with an empty cache of the structure search (the first report of these flights)
// and with the cache an earlier report left (every later one: gains, authors, cover or the
// discussion changed), and the longest stretch between two progress callbacks, which is the
// longest time the workbench's window cannot repaint or take the Cancel click.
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

/// One report into a fresh folder; the counters of the last one.
void writeReports(benchmark::State& state, bool warmCache)
{
    if (!QDir(QStringLiteral(ARDRONE_FLIGHT_DATA_DIR)).exists()) {
        state.SkipWithError("the course's flights (../shared/flight-data) are not here");
        return;
    }
    QTemporaryDir cache;
    qputenv("ARDRONE_CACHE_DIR", cache.path().toLocal8Bit());
    report::ReportRequest request;
    request.flightDataDir = ARDRONE_FLIGHT_DATA_DIR;
    if (warmCache) { // an earlier report of the same flights
        QTemporaryDir earlier;
        request.outDir = earlier.path().toStdString();
        report::buildReport(request);
    }
    double longestGapMs = 0.0;
    int callbacks = 0, pages = 0, figures = 0;
    bool fromCache = false;
    for (auto _ : state) {
        QTemporaryDir out, emptyCache;
        if (!warmCache)
            qputenv("ARDRONE_CACHE_DIR", emptyCache.path().toLocal8Bit());
        request.outDir = out.path().toStdString();
        QElapsedTimer whole, sinceLast;
        whole.start();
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
        state.SetIterationTime(double(whole.nsecsElapsed()) * 1e-9); // not the folders' removal
        pages = result.pages;
        figures = result.figures;
        fromCache = result.structureSearchFromCache;
    }
    state.counters["longest_gap_ms"] = longestGapMs;
    state.counters["progress_calls"] = callbacks;
    state.counters["pages"] = pages;
    state.counters["figures"] = figures;
    state.counters["search_from_cache"] = fromCache ? 1 : 0;
}

void labReportFirstTime(benchmark::State& state)
{
    writeReports(state, false);
}
BENCHMARK(labReportFirstTime)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(1)
    ->Repetitions(5);

void labReportAgain(benchmark::State& state)
{
    writeReports(state, true);
}
BENCHMARK(labReportAgain)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(1)
    ->Repetitions(5);

} // namespace

int main(int argc, char** argv)
{
    return ardrone::bench::runOffscreenBenchmarks(argc, argv);
}
