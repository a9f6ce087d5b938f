#include "core/common/decimal.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace ardrone {

namespace {

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

/// Advances `at` over digits; returns how many.
std::size_t skipDigits(std::string_view text, std::size_t& at)
{
    const std::size_t begin = at;
    while (at < text.size() && isDigit(text[at]))
        ++at;
    return at - begin;
}

std::string_view withoutPlus(std::string_view text)
{
    return !text.empty() && text.front() == '+' ? text.substr(1) : text;
}

} // namespace

bool isPlainDecimal(std::string_view text, bool whole)
{
    std::size_t at = 0;
    if (at < text.size() && (text[at] == '+' || text[at] == '-'))
        ++at;
    std::size_t digits = skipDigits(text, at);
    if (whole)
        return digits > 0 && at == text.size();
    if (at < text.size() && text[at] == '.') {
        ++at;
        digits += skipDigits(text, at);
    }
    if (digits == 0)
        return false;
    if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
        ++at;
        if (at < text.size() && (text[at] == '+' || text[at] == '-'))
            ++at;
        if (skipDigits(text, at) == 0)
            return false;
    }
    return at == text.size();
}

std::optional<double> parseDecimal(std::string_view text)
{
    if (!isPlainDecimal(text))
        return std::nullopt;
    const std::string_view digits = withoutPlus(text);
    double value = 0.0;
    // from_chars: the C locale whatever the program's; out of range is an error, not a clamp.
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<long long> parseWholeDecimal(std::string_view text)
{
    if (!isPlainDecimal(text, true))
        return std::nullopt;
    const std::string_view digits = withoutPlus(text);
    long long value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size())
        return std::nullopt;
    return value;
}

} // namespace ardrone
