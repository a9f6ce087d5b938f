#pragma once
// Flights for the identification tests: simulated ones of the kit's loop with sonar-like
// noise, and the four real flights on the windows of Octave's reference fits.
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/ident/identification.h"
#include "testutils.h"

#include <nlohmann/json.hpp>
#include <random>

namespace identtest {

using namespace ardrone;

inline constexpr double kTs = 0.065;         ///< s, the controller and record sample time
inline constexpr double kNoise = 0.005;      ///< m, sonar-like measurement noise
inline constexpr double kSigmas = 3.0;       ///< recovery tolerance in reported standard deviations
inline constexpr double kWindowStart = 14.8; ///< s
inline constexpr double kWindowEnd = 30.0;   ///< s

/// s, start of every reference window (after the second step).
constexpr double kReferenceWindowStart = kWindowStart;

inline void addNoise(std::vector<double>& y, unsigned seed)
{
    std::mt19937 generator(seed);
    std::normal_distribution<double> noise(0.0, kNoise);
    for (double& v : y)
        v += noise(generator);
}

/// One simulated flight of the kit's loop around `plant`: at rest at 1 m, step2 at 15 s, noise.
inline ident::FlightData simulatedFlight(const ident::GreyBoxModel& model, double kp, double step2,
                                         double transportDelay, unsigned seed)
{
    sim::HoverExperiment e;
    e.kp = kp;
    e.initialHeight = 1.0;
    e.steps = {{15.0, step2}};
    e.duration = kWindowEnd;
    e.delay = transportDelay;
    e.solver = sim::PlantSolver::Exact;
    e.plant = ident::hoverPlant(model);
    const sim::HoverResult run = sim::simulateHover(e);
    io::FlightRecord record;
    record.sourcePath = "simulated k_p " + std::to_string(kp);
    const long ratio = std::lround(kTs / e.plantStep);
    for (std::size_t n = 0; n < run.time.size(); n += std::size_t(ratio)) {
        record.time.push_back(run.time[n]);
        record.height.push_back(run.height[n]);
    }
    addNoise(record.height, seed);
    return ident::prepareFlight(record, kp, {{5.0, 1.0}, {15.0, step2}}, kWindowStart, kWindowEnd);
}

/// Octave's output-error fits of the four real flights on their windows 14.8 s to window_end
/// (tests/fixtures/ident_reference.json, from tests/fixtures/octave/generate_ident_reference.m:
/// variable projection + fminsearch).
inline const nlohmann::json& octaveReference(std::size_t flight)
{
    static const nlohmann::json reference = testutils::readFixture("ident_reference.json");
    return reference.at("flights").at(flight);
}
/// Ours against Nelder-Mead's stopping point [percentage points] (measured: < 1e-6).
inline constexpr double kFitTolerance = 1e-4;

inline std::vector<ident::FlightData> realFlights()
{
    std::vector<ident::FlightData> flights;
    for (std::size_t i = 0; i < std::size(testutils::kRealFlightFiles); ++i) {
        const std::string path = testutils::realFlightPath(testutils::kRealFlightFiles[i]);
        const auto inferred = experiment::inferFromFileName(path);
        flights.push_back(ident::prepareFlight(io::readFlightFile(path), inferred->kp,
                                               inferred->steps, kReferenceWindowStart,
                                               octaveReference(i).at("window_end").get<double>()));
    }
    return flights;
}

/// The four real flights with their windows, to be fitted with `structure`.
inline ident::IdentificationRequest realFlightRequest(const std::string& structure)
{
    ident::IdentificationRequest request;
    request.flights = realFlights();
    request.structure = ident::parseStructure(structure);
    return request;
}

} // namespace identtest
