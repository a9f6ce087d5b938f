#include "core/experiment/step_experiments.h"

#include "widgets/common/gain_colors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ardrone::widgets {

namespace {

/// Gains closer than this (relative) are the same gain (a k_p typed as 2.40 or read as 2.4).
constexpr double kSameGainTolerance = 1e-9;
/// A gain is hashed at this resolution [(m/s)/m]: 2.4 and 2.4000000001 share a colour.
constexpr double kHashResolution = 1e-6;

/// 64-bit mix (SplitMix64's finaliser): nearby values land on unrelated slots.
std::uint64_t mixBits(std::uint64_t x)
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return x;
}

int table1GainCount()
{
    return static_cast<int>(experiment::table1().size());
}

/// One of the slots after the Table 1 gains' ones.
int fallbackSlot(std::uint64_t hash)
{
    static const int seriesCount = static_cast<int>(PlotTheme::light().series.size());
    const int others = std::max(1, seriesCount - table1GainCount());
    return table1GainCount() + static_cast<int>(mixBits(hash) % std::uint64_t(others));
}

} // namespace

int gainColorSlot(double kp)
{
    const auto& rows = experiment::table1();
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (std::abs(kp - rows[i].kp) <= kSameGainTolerance * std::max(1.0, std::abs(rows[i].kp)))
            return static_cast<int>(i);
    if (!std::isfinite(kp))
        return fallbackSlot(0);
    return fallbackSlot(static_cast<std::uint64_t>(std::llround(kp / kHashResolution)));
}

QColor gainColor(const PlotTheme& theme, double kp)
{
    return theme.seriesColor(gainColorSlot(kp));
}

int keyColorSlot(const QString& key)
{
    std::uint64_t hash = 1469598103934665603ULL; // FNV-1a over the UTF-16 units
    for (const QChar c : key) {
        hash ^= c.unicode();
        hash *= 1099511628211ULL;
    }
    return fallbackSlot(hash);
}

QColor flightGainColor(const PlotTheme& theme, bool gainKnown, double kp, const QString& path)
{
    return gainKnown ? gainColor(theme, kp) : theme.seriesColor(keyColorSlot(path));
}

} // namespace ardrone::widgets
