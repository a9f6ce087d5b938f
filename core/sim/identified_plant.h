#pragma once
/// \file The drone's vertical dynamics as identified from flights, for an emulator that flies
/// like the course's drone: the file `ardrone-lab identify --structure inner-loop:osc
/// --save-model FILE` writes (data/inner-loop-osc.json: the four course flights), read into
/// a plant advanced exactly step by step.
///
///   gaz w [-1, 1] --(latency L)--> u = clamp(K w, +-v_max) --> V(s) = wn^2 [(s/z + 1)] /
///   (s^2 + 2 zeta wn s + wn^2) --> h' --> 1/s --> h
///
/// L is the loop's whole latency from the controller's sample to the drone's response (the
/// resonant structures carry no kit rate transition); an emulator that adds latency of its own
/// (its network, its tick) subtracts it. The file also says what the altimeter shows: its noise
/// and millimetre resolution, and how often the navdata repeat (stale) or freeze.
#include "core/sim/limited_plant.h"

#include <nlohmann/json_fwd.hpp>

#include <deque>
#include <limits>
#include <string>

namespace ardrone::sim {

struct IdentifiedPlant {
    std::string structure;         ///< "inner-loop:osc" (also with zero and limit)
    double gain = 0.0;             ///< K [m/s per unit command]
    double naturalFrequency = 0.0; ///< wn [rad/s]
    double dampingRatio = 0.0;     ///< zeta [-]
    double zeroInverse = 0.0;      ///< 1/z [s] (0: the structure has no zero)
    double velocityLimit = std::numeric_limits<double>::infinity(); ///< v_max [m/s]
    double latency = 0.0;                                           ///< L [s]
    double altimeterNoise = 0.0;                                    ///< white noise std [m]
    double altimeterResolution = 0.0;                               ///< [m]
    double staleFraction = 0.0;    ///< share of samples repeating the previous navdata
    double freezesPerSecond = 0.0; ///< navdata freezes (>= 4 samples) per second of flight
    int longestFreezeSamples = 0;  ///< the longest one seen in the flights
    std::string source;            ///< the file, for messages
};

/// Reads the --save-model file; InputError naming the file and the field (a structure without
/// a resonance, a missing or non-positive parameter, a value that is not a number).
IdentifiedPlant readIdentifiedPlant(const std::string& path);
IdentifiedPlant identifiedPlantFromJson(const nlohmann::json& document, const std::string& source);

/// The plant from the (latency-free) command to the height, exact per held step.
LimitedLinearPlant identifiedPlantDynamics(const IdentifiedPlant& plant);

/// The identified plant with its latency, for a fixed step h (the emulator's tick): the
/// command given to advance() reaches the dynamics round(L / h) steps later (0 before any).
class IdentifiedDrone : public SteppedPlant {
public:
    IdentifiedDrone(const IdentifiedPlant& plant, double step);
    void reset(double height) override;
    double height() const override;
    /// `step` must be the constructor's (InputError otherwise: the latency is on that grid).
    void advance(double command, double step) override;
    std::unique_ptr<SteppedPlant> clone() const override;

private:
    LimitedLinearSteppedPlant m_dynamics;
    double m_step;
    std::size_t m_delaySteps;
    std::deque<double> m_pending; ///< the commands not yet applied, oldest first
};

} // namespace ardrone::sim
