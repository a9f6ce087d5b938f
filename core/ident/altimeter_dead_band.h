#pragma once
/// \file The altimeter's dead bands: heights the course's drone never shows. Folded modulo
/// 256 mm, the 673 distinct fresh heights of its four flights (take-off to touch-down) leave one
/// arc empty: no flight ever shows 256 n to 256 n + 15 mm (1024-1039, 1280-1295 mm, ...). While
/// the drone's height is in such a band the navdata repeat the last height shown (the other
/// channels fresh), then catch up: 30 of the flights' 33 held-height runs (navdata_repeats.h)
/// straddle a band. The band is 6.25 % of its period; over the 5501 periods from 50 to 600 mm
/// the widest empty arc is 0.93 % of the period (median; ln(673) / 673 = 0.97 % at random).
///
/// Found by folding: for each period p on a 0.1 mm grid the shown heights are taken modulo p and
/// the widest empty arc between neighbours a and b found; a + resolution ... b - resolution are
/// never shown, a share (b - a - resolution) / p of the period, and the period with the largest
/// share wins. The band is [a + resolution / 2, b - resolution / 2) + n p. Counted again in
/// Octave: tests/fixtures/octave/generate_flight_facts.m.
#include <optional>
#include <string>
#include <vector>

namespace ardrone::ident {

struct AltimeterDeadBand {
    double period = 0.0; ///< [m] (0: no band)
    double start = 0.0;  ///< [m] in [0, period): the bands are [start + n period, + width)
    double width = 0.0;  ///< [m]
    bool present() const { return period > 0.0 && width > 0.0; }
};

/// What is wrong with a band of period > 0: its start outside [0, period) or its width not in
/// (0, period), named "start" or "width", with the rule (`periodName` naming the period in it).
struct DeadBandFault {
    std::string part;
    std::string rule;
    double value = 0.0;
};
std::optional<DeadBandFault> deadBandFault(const AltimeterDeadBand& band,
                                           const std::string& periodName);

/// Whether the altimeter cannot show `height` [m] (false without a band).
bool inDeadBand(double height, const AltimeterDeadBand& band);
/// Whether a band overlaps the open interval between `a` and `b` [m], in either order (a == b
/// inside a band counts).
bool deadBandBetween(double a, double b, const AltimeterDeadBand& band);

/// The period grid searched [m], and how far the winner's never-shown share must stand above the
/// median empty arc over the grid for a band to count as found (the course's flights: 6.7 times;
/// the synthetic flight without a band of the test: 1.4).
constexpr double kDeadBandShortestPeriod = 0.050;
constexpr double kDeadBandLongestPeriod = 0.600;
constexpr double kDeadBandPeriodStep = 0.0001;
constexpr double kDeadBandContrast = 4.0;

struct DeadBandSearch {
    AltimeterDeadBand band;      ///< none when the contrast is not reached
    double emptyShare = 0.0;     ///< the winner's widest never-shown stretch / its period
    double medianArcShare = 0.0; ///< the widest empty arc / the period, median over the grid:
                                 ///< what the heights' spread leaves (~ln N / N for N at random)
    double bestPeriod = 0.0;     ///< [m] the winner, found or not
    int shownHeights = 0;        ///< distinct fresh heights folded
    int heldRuns = 0;            ///< held-height runs in the flights
    int heldRunsAtBand = 0;      ///< of them, runs whose catch-up straddles a band
};

/// `heights` [m] and `stale` (per sample, staleSamples; empty: none) per flight, airborne
/// samples only; `resolution` the altimeter's step [m] (> 0). A height counts as shown when it
/// is > 0, differs from the sample before and the sample is not stale; held runs are
/// heldHeights's.
/// InputError for a resolution that is not > 0.
DeadBandSearch findAltimeterDeadBand(const std::vector<std::vector<double>>& heights,
                                     const std::vector<std::vector<bool>>& stale,
                                     double resolution);

} // namespace ardrone::ident
