#include "core/ident/navdata_repeats.h"

#include "core/common/format.h"

#include <algorithm>
#include <cmath>

namespace ardrone::ident {

namespace {

const char* const kFreezeCode = "navdata-freeze";
const char* const kStaleCode = "stale-navdata";

/// The columns of `record` that come from the drone's navdata (the integrated positions left
/// out), the height column included.
std::vector<Eigen::Index> navdataColumns(const io::FlightRecord& record)
{
    std::vector<Eigen::Index> columns;
    for (Eigen::Index j = 0; j < record.channels.cols(); ++j) {
        const std::string name =
            std::size_t(j) < record.signalNames.size() ? record.signalNames[std::size_t(j)] : "";
        if (name != "x_e" && name != "y_e")
            columns.push_back(j);
    }
    return columns;
}

} // namespace

bool staleSamplesDetectable(const io::FlightRecord& record)
{
    if (record.channels.rows() != Eigen::Index(record.time.size()))
        return false;
    for (Eigen::Index j : navdataColumns(record))
        if (j != record.heightColumn)
            return true;
    return false;
}

std::vector<bool> staleSamples(const io::FlightRecord& record)
{
    std::vector<bool> stale(record.time.size(), false);
    if (!staleSamplesDetectable(record))
        return stale;
    const std::vector<Eigen::Index> columns = navdataColumns(record);
    for (std::size_t k = 1; k < stale.size(); ++k) {
        bool same = record.height[k] == record.height[k - 1];
        for (std::size_t c = 0; same && c < columns.size(); ++c)
            same = record.channels(Eigen::Index(k), columns[c]) ==
                   record.channels(Eigen::Index(k - 1), columns[c]);
        stale[k] = same;
    }
    return stale;
}

namespace {
/// Heights are millimetres held in doubles: 1.211 - 1.201 may fall a hair under 0.010.
constexpr double kHeightTolerance = 1e-9;

/// The shorter of two gaps, 0 meaning none.
int shorterGap(int a, int b)
{
    return a == 0 ? b : b == 0 ? a : std::min(a, b);
}
} // namespace

HeldHeights heldHeights(const std::vector<double>& height, const std::vector<bool>& stale)
{
    HeldHeights h;
    const std::size_t n = height.size();
    h.held.assign(n, false);
    const auto isStale = [&](std::size_t k) { return k < stale.size() && stale[k]; };
    const auto freshBetween = [&](std::size_t first, std::size_t last) {
        for (std::size_t k = first; k <= last; ++k)
            if (isStale(k))
                return false;
        return true;
    };
    const auto moved = [&](std::size_t before, std::size_t after) {
        return std::abs(height[after] - height[before]) >=
               kMovingHeightStep * double(after - before) - kHeightTolerance;
    };
    std::size_t lastStart = 0; // 0: no run yet (sample 0 never starts one)
    std::size_t k = 1;
    while (k + 1 < n) {
        if (height[k] != height[k - 1]) {
            if (freshBetween(k - 1, k + 1) && moved(k - 1, k + 1))
                ++h.movingSamples;
            ++k;
            continue;
        }
        std::size_t end = k; // the run k..end repeats h(k-1); end + 1 reads anew
        while (end + 1 < n && height[end + 1] == height[k])
            ++end;
        if (end + 1 >= n)
            break; // held to the record's end: no catch-up to tell it by
        if (freshBetween(k - 1, end + 1) && moved(k - 1, end + 1)) {
            const int length = int(end - k + 1);
            for (std::size_t i = k; i <= end; ++i)
                h.held[i] = true;
            h.heldSamples += length;
            h.movingSamples += length;
            ++h.runs;
            h.longestRun = std::max(h.longestRun, length);
            if (lastStart > 0)
                h.shortestGap = shorterGap(h.shortestGap, int(k - lastStart));
            lastStart = k;
        }
        k = end + 1;
    }
    return h;
}

HeldRunStatistics pooledHeldRuns(const std::vector<HeldHeights>& flights)
{
    int moving = 0, held = 0, runs = 0, longest = 1, gap = 0;
    for (const HeldHeights& f : flights) {
        moving += f.movingSamples;
        held += f.heldSamples;
        runs += f.runs;
        longest = std::max(longest, f.longestRun);
        gap = shorterGap(gap, f.shortestGap);
    }
    HeldRunStatistics s;
    s.share = moving > 0 ? double(held) / moving : 0.0;
    s.meanRun = runs > 0 ? double(held) / runs : 1.0;
    s.longestRun = longest;
    s.minGap = std::max(gap, 1);
    return s;
}

NavdataRepeats navdataRepeats(const std::vector<bool>& stale, const std::vector<double>& time,
                              bool detectable)
{
    NavdataRepeats r;
    r.detectable = detectable;
    r.samples = int(stale.size());
    int run = 0;
    for (std::size_t k = 0; k <= stale.size(); ++k) {
        if (k < stale.size() && stale[k]) {
            ++r.repeats;
            ++run;
            continue;
        }
        if (run >= kFreezeSamples) {
            ++r.freezes;
            r.frozen += run;
        }
        if (run > r.longestRun) {
            r.longestRun = run;
            r.longestStart = time[k - std::size_t(run)];
            const double interval = time.size() > 1 ? time[1] - time[0] : 0.0;
            r.longestDuration = run * interval;
        }
        run = 0;
    }
    return r;
}

std::vector<FitWarning> navdataWarnings(const NavdataRepeats& r, bool modelsHeldMeasurement)
{
    std::vector<FitWarning> warnings;
    const std::string handled =
        modelsHeldMeasurement
            ? "the fit simulates the controller's held measurement and leaves the repeated "
              "samples out of its cost"
            : "a transfer-function fit takes them as measurements; a grey-box structure "
              "simulates the controller's held measurement";
    if (r.longestDuration >= kFreezeWarningSeconds)
        warnings.push_back(
            {kFreezeCode, "the navdata froze for " + formatNumber(r.longestDuration, 3) + " s (" +
                              std::to_string(r.longestRun) + " samples repeated from " +
                              formatNumber(r.longestStart, 4) +
                              " s): the controller saw a constant height meanwhile; " + handled +
                              "; check the result with a window that leaves the freeze out"});
    const double fraction = r.samples > 0 ? double(r.repeats) / r.samples : 0.0;
    if (fraction > kStaleWarningFraction)
        warnings.push_back(
            {kStaleCode, std::to_string(r.repeats) + " of " + std::to_string(r.samples) +
                             " samples (" + formatNumber(100.0 * fraction, 3) +
                             " %) repeat the previous navdata exactly (stale: no new packet "
                             "reached the controller); " +
                             handled});
    return warnings;
}

bool isNavdataWarning(const FitWarning& warning)
{
    return warning.code == kFreezeCode || warning.code == kStaleCode;
}

} // namespace ardrone::ident
