#pragma once
/// \file Numbers as a person types them, one rule for every option and text field the program
/// reads: plain decimal ("12", "-0.5", "+3", ".25", "1e-6"), never hexadecimal ("0x10"),
/// "inf"/"nan", blanks around the digits or a locale's decimal comma.
#include <optional>
#include <string_view>

namespace ardrone {

/// True when `text` is [+-]digits[.digits][(e|E)[+-]digits] (or [+-].digits...); `whole`
/// allows the digits alone.
bool isPlainDecimal(std::string_view text, bool whole = false);

/// The finite double of a plain decimal text; nullopt for any other text and for a value
/// beyond double's range ("1e999", "1e-400": never rounded to infinity or zero).
std::optional<double> parseDecimal(std::string_view text);

/// The whole number of a plain decimal integer text ("42", "-7"); nullopt for any other text
/// ("4.0", "1e3") and beyond long long.
std::optional<long long> parseWholeDecimal(std::string_view text);

} // namespace ardrone
