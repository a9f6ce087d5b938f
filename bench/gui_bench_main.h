#pragma once
/// \file main() of the GUI benchmarks: an offscreen QApplication around Google Benchmark.
#include <QApplication>

#include <benchmark/benchmark.h>

namespace ardrone::bench {

inline int runOffscreenBenchmarks(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

} // namespace ardrone::bench
