#include "core/common/json_file.h"

#include "core/common/error.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& error) {
        const TextPosition at = textPosition(text, error.byte);
        throw InputError(label + ": malformed JSON at line " + std::to_string(at.line) +
                         ", column " + std::to_string(at.column) + " (" + what + ")");
    }
}

nlohmann::json readJsonFile(const std::string& path, const std::string& label,
                            const std::string& what)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(label + ": cannot open the file (" + what + ")");
    std::ostringstream text;
    text << in.rdbuf();
    return parseJsonText(text.str(), label, what);
}

} // namespace ardrone
