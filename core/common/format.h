#pragma once
#include <string>

namespace ardrone {

/// A number in at most `significantDigits` significant digits, without trailing zeros
/// ("0.5", "1.375e-11", "-3"); NaN and infinities as "NaN", "Inf", "-Inf".
std::string formatNumber(double value, int significantDigits = 6);

/// A measured value as a person writes it: exactly `decimals` digits after the point ("12.30",
/// "0.0"). A value that rounds to zero at that precision is "0.0" (never "1.747e-06" or
/// "-0.0"); NaN and infinities as formatNumber.
std::string formatFixed(double value, int decimals);

/// `value` rounded to `significantDigits` significant digits, the number formatNumber writes
/// (a gain picked with the mouse: 4.4110275689223055 -> 4.411 at 4 digits); 0, NaN and
/// infinities unchanged.
double roundToSignificant(double value, int significantDigits);

/// `value` rounded to `decimals` digits after the point, the number formatFixed writes (a sample
/// time 37.434999999999995 -> 37.435 at 3 decimals); NaN and infinities unchanged.
double roundToDecimals(double value, int decimals);

/// Digits after the point of a percentage (overshoot, fit): "16.3 %".
constexpr int kPercentDecimals = 1;

/// A percentage with kPercentDecimals decimals: 16.2873 -> "16.3", 1.747e-06 -> "0.0". Every
/// overshoot and fit shown (panels, tables, the report) is written by this function.
std::string formatPercent(double percent);

} // namespace ardrone
