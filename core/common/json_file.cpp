#include "core/common/json_file.h"

#include "core/common/error.h"

#include <nlohmann/json.hpp>

namespace ardrone {

TextPosition textPosition(const std::string& text, std::size_t byte)
{
    TextPosition position;
    const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++position.line;
            position.column = 1;
        } else {
            ++position.column;
        }
    }
    return position;
}

nlohmann::json parseJsonText(const std::string& text, const std::string& label,
                             const std::string& what)
{
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(label + ": the file is empty (" + what + ")");
    // The parser reports the depth of every value: refuse deep nesting before it is built
    // (printing or comparing such a document recurses once per level).
    const auto depthLimit = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > kMaxJsonDepth)
            throw InputError(label + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels (" + what + ")");
        return true;
    };
    try {
        return nlohmann::json::parse(text, depthLimit);
    } catch (const nlohmann::json::out_of_range&) { // "1e400": beyond a double
        throw InputError(label + ": a number is too large for a double (beyond 1.8e308) (" + what +
                         ")");
    } catch (const nlohmann::json::parse_error& error) {
        const TextPosition at = textPosition(text, error.byte);
        throw InputError(label + ": malformed JSON at line " + std::to_string(at.line) +
                         ", column " + std::to_string(at.column) + " (" + what + ")");
    }
}

nlohmann::json readJsonFile(const std::string& path, const std::string& openLabel,
                            const std::string& label, const std::string& what,
                            const InputFileLimit& limit)
{
    return parseJsonText(readInputFile(path, openLabel, limit), label, what);
}

std::optional<long long> jsonInteger(const nlohmann::json& value, long long low, long long high)
{
    if (value.is_number_unsigned()) {
        const auto x = value.get<std::uint64_t>();
        if (high < 0 || x > static_cast<std::uint64_t>(high) ||
            (low > 0 && x < static_cast<std::uint64_t>(low)))
            return std::nullopt;
        return static_cast<long long>(x);
    }
    if (!value.is_number_integer())
        return std::nullopt;
    const auto x = value.get<std::int64_t>();
    if (x < low || x > high)
        return std::nullopt;
    return static_cast<long long>(x);
}

} // namespace ardrone
