#pragma once
/// \file Reading a JSON document from a file with a message a user can act on.
#include <nlohmann/json_fwd.hpp>

#include <string>

namespace ardrone {

/// Where a parse error sits: 1-based line and column of byte offset `byte` (1-based, as
/// nlohmann::json::parse_error::byte counts) in `text`.
struct TextPosition {
    std::size_t line = 1, column = 1;
};
TextPosition textPosition(const std::string& text, std::size_t byte);

/// Parses `text`; on a syntax error throws InputError "<label>: malformed JSON at line L, column C
/// (<what>)", e.g. "lab.json: malformed JSON at line 3, column 12 (not a workspace file)", or
/// "<label>: the file is empty (<what>)".
nlohmann::json parseJsonText(const std::string& text, const std::string& label,
                             const std::string& what);

/// Reads `path` and parses it as above; InputError "<label>: cannot open ..." if unreadable.
nlohmann::json readJsonFile(const std::string& path, const std::string& label,
                            const std::string& what);

} // namespace ardrone
