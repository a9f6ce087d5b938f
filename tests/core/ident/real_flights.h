#pragma once
// The four real flights on the windows of Octave's reference fits, shared by the identification
// tests.
#include "core/experiment/step_experiments.h"
#include "core/ident/identification.h"
#include "core/io/flight_file.h"
#include "testutils.h"

#include <nlohmann/json.hpp>

namespace realflights {

using namespace ardrone;

/// s, start of every reference window (after the second step).
constexpr double kReferenceWindowStart = 14.8;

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

} // namespace realflights
