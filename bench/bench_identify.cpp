// Identification speed (issue 5): the four real flights identified, plus leave-one-flight-out
// cross-validation of the inner loop, must take under 1 s; the structure search with
// cross-validation (issue 24, every default candidate, side by side on the machine's cores)
// under 2.5 s.
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/ident/identification.h"
#include "core/ident/structure_search.h"

#include <benchmark/benchmark.h>
#include <filesystem>

using namespace ardrone;

namespace {

struct Flight {
    const char* file;
    double windowEnd; ///< s
};
const Flight kFlights[] = {{"height_step_0_5_1_0.mat", 30.0},
                           {"height_step_1_0_0_5.mat", 26.0},
                           {"height_step_2_4_0_25.mat", 26.0},
                           {"height_step_3_2_0_2.mat", 30.0}};
constexpr double kWindowStart = 14.8; ///< s

std::vector<ident::FlightData> loadFlights()
{
    std::vector<ident::FlightData> flights;
    for (const Flight& f : kFlights) {
        const std::string path = std::string(ARDRONE_FLIGHT_DATA_DIR) + "/" + f.file;
        const auto inferred = experiment::inferFromFileName(path);
        flights.push_back(ident::prepareFlight(io::readFlightFile(path), inferred->kp,
                                               inferred->steps, kWindowStart, f.windowEnd));
    }
    return flights;
}

void identifyAll(benchmark::State& state, const std::string& structure, bool crossValidate)
{
    if (!std::filesystem::exists(std::string(ARDRONE_FLIGHT_DATA_DIR) + "/" + kFlights[0].file)) {
        state.SkipWithError("the real flights are absent");
        return;
    }
    ident::IdentificationRequest request;
    request.flights = loadFlights();
    request.structure = ident::parseStructure(structure);
    request.crossValidate = crossValidate;
    for (auto _ : state) {
        const ident::IdentificationResult result = ident::identify(request);
        benchmark::DoNotOptimize(result.flights.front().fitPercent);
    }
}

/// `identify --structure-search --crossval` on the four flights: the default candidates ranked by
/// leave-one-flight-out, on `threads` threads (0: the machine's cores).
void structureSearch(benchmark::State& state, int threads)
{
    if (!std::filesystem::exists(std::string(ARDRONE_FLIGHT_DATA_DIR) + "/" + kFlights[0].file)) {
        state.SkipWithError("the real flights are absent");
        return;
    }
    ident::StructureSearchRequest request;
    request.flights = loadFlights();
    request.crossValidate = true;
    request.threads = threads;
    for (auto _ : state) {
        const ident::StructureSearchResult result = ident::searchStructures(request);
        benchmark::DoNotOptimize(result.proposed);
    }
}

} // namespace

BENCHMARK_CAPTURE(structureSearch, crossval_all_cores, 0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(structureSearch, crossval_one_thread, 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(identifyAll, osc_crossval, std::string("inner-loop:osc"), true)
    ->Unit(benchmark::kMillisecond);

/// The figure: four flights, one inner-loop model, and the four folds.
BENCHMARK_CAPTURE(identifyAll, inner_loop_crossval, std::string("inner-loop"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(identifyAll, scheme1_crossval, std::string("scheme1"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(identifyAll, tf_2_0, std::string("tf:2,0"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(identifyAll, tf_2_0_delay, std::string("tf:2,0,delay"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(identifyAll, tf_4_1_delay, std::string("tf:4,1,delay"), false)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
