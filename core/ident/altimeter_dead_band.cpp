#include "core/ident/altimeter_dead_band.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/ident/navdata_repeats.h"

#include <algorithm>
#include <cmath>

namespace ardrone::ident {

namespace {
/// `value` modulo `period`, in [0, period).
double folded(double value, double period)
{
    const double r = std::fmod(value, period);
    return r < 0.0 ? r + period : r;
}

struct EmptyArc {
    double from = 0.0; ///< phase of the shown height before the arc
    double length = 0.0;
};

/// The widest arc without a height of `values` folded modulo `period` (of equal ones the first
/// between neighbours, the arc across 0 last).
EmptyArc widestEmptyArc(const std::vector<double>& values, double period,
                        std::vector<double>& phases)
{
    phases.resize(values.size());
    std::transform(values.begin(), values.end(), phases.begin(),
                   [period](double v) { return folded(v, period); });
    std::sort(phases.begin(), phases.end());
    EmptyArc widest{0.0, -1.0};
    for (std::size_t i = 1; i < phases.size(); ++i)
        if (phases[i] - phases[i - 1] > widest.length)
            widest = {phases[i - 1], phases[i] - phases[i - 1]};
    if (phases.front() + period - phases.back() > widest.length)
        widest = {phases.back(), phases.front() + period - phases.back()};
    return widest;
}
} // namespace

std::optional<DeadBandFault> deadBandFault(const AltimeterDeadBand& band,
                                           const std::string& periodName)
{
    if (!(band.start >= 0.0 && band.start < band.period))
        return DeadBandFault{"start", "in [0, " + periodName + ")", band.start};
    if (!(band.width > 0.0 && band.width < band.period))
        return DeadBandFault{"width", "> 0 and under " + periodName, band.width};
    return std::nullopt;
}

bool inDeadBand(double height, const AltimeterDeadBand& band)
{
    return band.present() && folded(height - band.start, band.period) < band.width;
}

bool deadBandBetween(double a, double b, const AltimeterDeadBand& band)
{
    if (!band.present())
        return false;
    const double low = std::min(a, b), high = std::max(a, b);
    // The first band ending above `low`, then whether it starts below `high`.
    const double n = std::floor((low - band.start - band.width) / band.period) + 1.0;
    return band.start + n * band.period < high;
}

DeadBandSearch findAltimeterDeadBand(const std::vector<std::vector<double>>& heights,
                                     const std::vector<std::vector<bool>>& stale, double resolution)
{
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw InputError("dead band search: the altimeter's resolution must be > 0 m (got " +
                         formatNumber(resolution) + ")");
    DeadBandSearch search;
    std::vector<double> shown;
    std::vector<std::pair<double, double>> heldCatchUps; // h(k-1), h(end+1) of each run
    for (std::size_t f = 0; f < heights.size(); ++f) {
        const std::vector<double>& h = heights[f];
        const std::vector<bool> noStale;
        const std::vector<bool>& s = f < stale.size() ? stale[f] : noStale;
        for (std::size_t k = 1; k < h.size(); ++k)
            if (h[k] != h[k - 1] && !(k < s.size() && s[k]) && h[k] > 0.0)
                shown.push_back(h[k]);
        const HeldHeights held = heldHeights(h, s);
        for (std::size_t k = 1; k < h.size(); ++k)
            if (held.held[k] && !held.held[k - 1]) {
                std::size_t end = k;
                while (end + 1 < h.size() && held.held[end + 1])
                    ++end;
                heldCatchUps.emplace_back(h[k - 1], h[end + 1]);
            }
    }
    std::sort(shown.begin(), shown.end());
    shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
    search.shownHeights = int(shown.size());
    search.heldRuns = int(heldCatchUps.size());
    if (shown.size() < 2)
        return search;

    const int periods =
        int(std::lround((kDeadBandLongestPeriod - kDeadBandShortestPeriod) / kDeadBandPeriodStep)) +
        1;
    std::vector<double> arcShares(std::size_t(periods), 0.0);
    std::vector<double> phases;
    EmptyArc best;
    for (int i = 0; i < periods; ++i) {
        const double period = kDeadBandShortestPeriod + i * kDeadBandPeriodStep;
        const EmptyArc arc = widestEmptyArc(shown, period, phases);
        arcShares[std::size_t(i)] = arc.length / period;
        // The never-shown values' width (the arc less one step) as a share of the period: an
        // arc of one step, every residue shown, is no band.
        const double share = std::max(arc.length - resolution, 0.0) / period;
        if (share > search.emptyShare) {
            search.emptyShare = share;
            search.bestPeriod = period;
            best = arc;
        }
    }
    std::nth_element(arcShares.begin(), arcShares.begin() + periods / 2, arcShares.end());
    search.medianArcShare = arcShares[std::size_t(periods / 2)];
    const double width = best.length - resolution;
    if (!(search.emptyShare >= kDeadBandContrast * search.medianArcShare) || !(width > 0.0))
        return search;
    // To the micrometre: the fold's rounding left out (0.2555, not 0.2554999999999999).
    const auto micrometres = [](double metres) { return std::round(metres * 1e6) / 1e6; };
    search.band.period = micrometres(search.bestPeriod);
    search.band.start = micrometres(folded(best.from + resolution / 2.0, search.bestPeriod));
    if (search.band.start >= search.band.period) // rounded up to the period: the band starts at 0
        search.band.start = 0.0;
    search.band.width = micrometres(width);
    for (const auto& [before, after] : heldCatchUps)
        if (deadBandBetween(before, after, search.band))
            ++search.heldRunsAtBand;
    return search;
}

} // namespace ardrone::ident
