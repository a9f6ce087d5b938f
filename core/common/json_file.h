#pragma once
/// \file Reading a JSON document from a file with a message a user can act on.
#include "core/common/input_file.h"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>

namespace ardrone {

/// Where a parse error sits: 1-based line and column of byte offset `byte` (1-based, as
/// nlohmann::json::parse_error::byte counts) in `text`.
struct TextPosition {
    std::size_t line = 1, column = 1;
};
TextPosition textPosition(const std::string& text, std::size_t byte);

/// Deepest nesting of arrays and objects accepted (the lab's files use 4 levels).
constexpr int kMaxJsonDepth = 64;

/// Parses `text`; on a syntax error throws InputError "<label>: malformed JSON at line L, column C
/// (<what>)", e.g. "lab.json: malformed JSON at line 3, column 12 (not a workspace file)",
/// "<label>: the file is empty (<what>)" or "<label>: nested deeper than 64 levels (<what>)".
nlohmann::json parseJsonText(const std::string& text, const std::string& label,
                             const std::string& what);

/// Reads `path` with readInputFile (core/common/input_file.h: a regular file within `limit`,
/// messages starting with `openLabel`) and parses it as above.
nlohmann::json readJsonFile(const std::string& path, const std::string& openLabel,
                            const std::string& label, const std::string& what,
                            const InputFileLimit& limit);

/// The value of an integer JSON number if it lies in [low, high]; nullopt for anything else (a
/// fraction, a string, 18446744073709551615 beyond the range): range-checked, never cast.
std::optional<long long> jsonInteger(const nlohmann::json& value, long long low, long long high);

} // namespace ardrone
