#pragma once
/// \file What the emulated drone's navdata say of its height, as the course's flights show the
/// real one's ultrasound altimeter (core/ident/identified_plant.h reads the figures):
///
///   shown_k = round((h(t_k) + n_k) / resolution) resolution,   n_k ~ N(0, noise^2),
///
/// except that a shown height in a dead band (core/ident/altimeter_dead_band.h: the course's
/// drone never shows 256 n to 256 n + 15 mm) repeats the previous packet's height, the climb rate
/// fresh; that with probability `staleFraction` a packet repeats the previous packet's height
/// and climb rate (stale navdata); and that during the freeze [freezeAt, freezeAt + freezeFor)
/// every packet repeats the last one before it (the k_p 1.0 flight's 3.4 s freeze). All draws
/// come from one generator seeded with `seed`, restarted at every take-off from (seed, the
/// take-off's number): a flight's draws do not depend on the packets sent while it stood on
/// the ground (their number depends on the client's timing over real sockets). The freeze is
/// set in emulator time, not from the take-off.
#include "core/ident/altimeter_dead_band.h"
#include "core/ident/identified_plant.h"

#include <cstdint>
#include <random>

namespace ardrone::emulator {

struct AltimeterConfig {
    double noise = 0.0;         ///< white noise std [m] (0: none)
    double resolution = 0.0;    ///< the shown height's step [m] (0: none beyond navdata's mm)
    double staleFraction = 0.0; ///< share of packets repeating the previous one [0, 1)
    ident::AltimeterDeadBand deadBand; ///< heights never shown (none: every height shown)
    double freezeAt = -1.0;            ///< emulator time the freeze starts [s] (< 0: never)
    double freezeFor = 0.0;            ///< its length [s]
    std::uint32_t seed = 1;
};

/// The altimeter an identified plant file describes (noise, resolution, stale fraction, dead
/// band).
AltimeterConfig altimeterOf(const ident::IdentifiedPlant& plant, std::uint32_t seed);

/// InputError naming the field for a negative or non-finite value, a stale fraction outside
/// [0, 1), a dead band (period > 0) whose start is outside [0, period) or whose width is not in
/// (0, period) (ident::deadBandFault), or a freeze of negative length.
void validate(const AltimeterConfig& config);

/// One navdata reading of the height and climb rate.
struct AltimeterReading {
    double height = 0.0;    ///< [m]
    double climbRate = 0.0; ///< [m/s]
};

class Altimeter {
public:
    explicit Altimeter(const AltimeterConfig& config = {});

    /// The reading of the packet produced at `time` [s] for the drone's true height and climb
    /// rate; `airborne` false: the drone stands on the ground and reads exactly 0 (no noise).
    AltimeterReading read(double time, double height, double climbRate, bool airborne);
    /// The draws of the next take-off from now on: the generator seeded with (seed, the
    /// take-off's number since construction, 0 the first) and the last reading the ground's
    /// (0 m), nothing carried over from the packets before.
    void startFlight();
    /// Whether the packet at `time` falls in the freeze.
    bool frozenAt(double time) const;
    /// Packets that repeated the previous one (stale draws and freeze).
    std::uint64_t repeatedPackets() const { return m_repeated; }
    /// Packets that repeated the previous height alone (a dead band), and the runs of them.
    std::uint64_t heldHeights() const { return m_heldHeights; }
    std::uint64_t heldRuns() const { return m_heldRuns; }

private:
    AltimeterConfig m_config;
    std::mt19937 m_random;
    std::normal_distribution<double> m_noise{0.0, 1.0};
    std::uniform_real_distribution<double> m_uniform{0.0, 1.0};
    AltimeterReading m_last;
    bool m_haveLast = false;
    bool m_holding = false; ///< the last packet held the height
    std::uint64_t m_repeated = 0;
    std::uint64_t m_heldHeights = 0;
    std::uint64_t m_heldRuns = 0;
    std::uint64_t m_flights = 0; ///< take-offs so started
};

} // namespace ardrone::emulator
