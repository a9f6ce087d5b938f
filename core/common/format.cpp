#include "core/common/format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ardrone {

namespace {

/// More decimals than a double holds are noise.
constexpr int kMaxDecimals = 17;

/// "NaN", "Inf", "-Inf" for a value that is not finite, else empty.
std::string nonFiniteText(double value)
{
    if (std::isnan(value))
        return "NaN";
    if (std::isinf(value))
        return value > 0 ? "Inf" : "-Inf";
    return {};
}

} // namespace

std::string formatNumber(double value, int significantDigits)
{
    if (!std::isfinite(value))
        return nonFiniteText(value);
    if (value == 0.0)
        return "0";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, value);
    return buffer;
}

double roundToSignificant(double value, int significantDigits)
{
    if (value == 0.0 || !std::isfinite(value))
        return value;
    return roundToDecimals(value,
                           significantDigits - 1 - int(std::floor(std::log10(std::abs(value)))));
}

double roundToDecimals(double value, int decimals)
{
    if (!std::isfinite(value))
        return value;
    const double scale = std::pow(10.0, decimals);
    return std::round(value * scale) / scale;
}

std::string formatFixed(double value, int decimals)
{
    if (!std::isfinite(value))
        return nonFiniteText(value);
    // Below half a unit of the last digit the value prints as zero: no "-0.0".
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals))
        value = 0.0;
    decimals = std::clamp(decimals, 0, kMaxDecimals);
    char buffer[400]; // %f of the largest double has 309 digits before the point
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string formatPercent(double percent)
{
    return formatFixed(percent, kPercentDecimals);
}

} // namespace ardrone
