#include "app/cli/cli_args.h"

#include "core/common/error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ardrone::cli {

namespace {
const OptionSpec* findSpec(const std::vector<OptionSpec>& spec, const std::string& name)
{
    for (const auto& option : spec)
        if (option.name == name)
            return &option;
    return nullptr;
}
} // namespace

CliArgs::CliArgs(const std::vector<std::string>& arguments, const std::vector<OptionSpec>& spec)
{
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.rfind("--", 0) != 0 || argument.size() == 2) {
            m_positional.push_back(argument);
            continue;
        }
        std::string name = argument.substr(2);
        std::string value;
        bool hasInlineValue = false;
        if (const auto equals = name.find('='); equals != std::string::npos) {
            value = name.substr(equals + 1);
            name = name.substr(0, equals);
            hasInlineValue = true;
        }
        const OptionSpec* option = findSpec(spec, name);
        if (!option)
            throw InputError("unknown option --" + name);
        if (option->takesValue && !hasInlineValue) {
            if (i + 1 >= arguments.size())
                throw InputError("option --" + name + " needs a value (" + option->valueName + ")");
            value = arguments[++i];
        } else if (!option->takesValue && hasInlineValue) {
            throw InputError("option --" + name + " takes no value");
        }
        auto& values = m_values[name];
        if (!values.empty() && !option->repeatable)
            throw InputError("option --" + name + " given twice");
        values.push_back(value);
    }
}

bool CliArgs::has(const std::string& name) const
{
    return m_values.count(name) > 0;
}

std::string CliArgs::text(const std::string& name, const std::string& fallback) const
{
    const auto found = m_values.find(name);
    return found == m_values.end() ? fallback : found->second.front();
}

std::vector<std::string> CliArgs::all(const std::string& name) const
{
    const auto found = m_values.find(name);
    return found == m_values.end() ? std::vector<std::string>{} : found->second;
}

double CliArgs::number(const std::string& name, double fallback) const
{
    return has(name) ? parseNumber(text(name), "--" + name) : fallback;
}

int CliArgs::integer(const std::string& name, int fallback) const
{
    return has(name) ? parseInteger(text(name), "--" + name) : fallback;
}

std::uint16_t CliArgs::port(const std::string& name, int fallback) const
{
    const int value = integer(name, fallback);
    if (value < 0 || value > 65535)
        throw InputError("--" + name + ": port " + std::to_string(value) + " is outside 0..65535");
    return std::uint16_t(value);
}

double parseNumber(const std::string& text, const std::string& what)
{
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
        throw InputError(what + ": '" + text + "' is not a number");
    if (!std::isfinite(value))
        throw InputError(what + ": '" + text + "' is not a finite number");
    return value;
}

int parseInteger(const std::string& text, const std::string& what)
{
    errno = 0;
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
        value < -1000000000L || value > 1000000000L)
        throw InputError(what + ": '" + text + "' is not a whole number");
    return static_cast<int>(value);
}

std::string usageText(const std::string& command, const std::string& synopsis,
                      const std::vector<OptionSpec>& spec)
{
    std::ostringstream text;
    text << "usage: ardrone-lab " << command << " " << synopsis << "\n";
    for (const auto& option : spec) {
        std::string left = "  --" + option.name + (option.takesValue ? " " + option.valueName : "");
        if (left.size() < 28)
            left.resize(28, ' ');
        else
            left += "  ";
        text << left << option.help << "\n";
    }
    return text.str();
}

} // namespace ardrone::cli
