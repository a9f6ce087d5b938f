#pragma once
/// \file The drone's vertical dynamics as identified from flights, for an emulator that flies
/// like the course's drone: the file `ardrone-lab identify --structure inner-loop:osc[,OPTIONS]
/// --save-model FILE` writes (data/inner-loop-osc.json, data/inner-loop-osc-mode2.json: the four
/// course flights), read into a plant advanced exactly step by step.
///
///   gaz w [-1, 1] --(latency L)--> u = clamp(K w, +-v_max) --> V(s)/K --> h' --> 1/s --> h
///
/// with V(s) the structure's velocity loop (greybox_structures.h: one resonance, with a zero or
/// a limit, or two resonances). L is the loop's whole latency from the controller's sample to the
/// drone's response (the resonant structures carry no kit rate transition); an emulator that adds
/// latency of its own (its network, its tick) subtracts it. The file also says what the altimeter
/// shows: its noise, millimetre resolution and dead bands, and how often the navdata repeat (stale)
/// or freeze.
#include "core/ident/altimeter_dead_band.h"
#include "core/ident/greybox.h"
#include "core/sim/limited_plant.h"

#include <nlohmann/json_fwd.hpp>

#include <deque>
#include <string>

namespace ardrone::ident {

struct IdentifiedPlant {
    /// The structure (one without the kit's rate transition: inner-loop:osc and its options),
    /// its parameters and its delay, the latency L [s].
    GreyBoxModel model;
    double altimeterNoise = 0.0;         ///< white noise std [m]
    double altimeterResolution = 0.0;    ///< [m]
    double staleFraction = 0.0;          ///< share of samples repeating the previous navdata
    AltimeterDeadBand altimeterDeadBand; ///< heights never shown (none: files before it)
    double freezesPerSecond = 0.0;       ///< navdata freezes (>= 4 samples) per second of flight
    int longestFreezeSamples = 0;        ///< the longest one seen in the flights
    std::string source;                  ///< the file, for messages
};

/// Reads the --save-model file; InputError naming the file and the field (a structure with the
/// kit's rate transition, a missing parameter, a positive one that is not > 0, a value that is
/// not a number).
IdentifiedPlant readIdentifiedPlant(const std::string& path);
IdentifiedPlant identifiedPlantFromJson(const nlohmann::json& document, const std::string& source);

/// "K 0.725 m/s per unit command, wn 3.28 rad/s, zeta 0.544, latency 0 s": the parameters with
/// their units (`digits` significant digits).
std::string parameterSummary(const IdentifiedPlant& plant, int digits);

/// The identified plant with its latency, for a fixed step h (the emulator's tick): the
/// command given to advance() reaches the dynamics round(L / h) steps later (0 before any).
class IdentifiedDrone : public sim::SteppedPlant {
public:
    IdentifiedDrone(const IdentifiedPlant& plant, double step);
    void reset(double height) override;
    double height() const override;
    /// `step` must be the constructor's (InputError otherwise: the latency is on that grid).
    void advance(double command, double step) override;
    std::unique_ptr<sim::SteppedPlant> clone() const override;

private:
    sim::LimitedLinearSteppedPlant m_dynamics;
    double m_step;
    std::size_t m_delaySteps;
    std::deque<double> m_pending; ///< the commands not yet applied, oldest first
};

} // namespace ardrone::ident
