#pragma once
/// \file Command-line options of one subcommand: `--name value`, `--name=value`, `--flag`.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ardrone::cli {

struct OptionSpec {
    std::string name;       ///< without the leading dashes
    std::string valueName;  ///< shown in the usage text; empty for a flag
    std::string help;       ///< one line for the usage text
    bool takesValue = true; ///< false: a flag
    bool repeatable = false;
};

/// `--name VALUE`.
inline OptionSpec valueOption(std::string name, std::string valueName, std::string help)
{
    return {std::move(name), std::move(valueName), std::move(help), true, false};
}
/// `--name VALUE`, may be given several times.
inline OptionSpec repeatedOption(std::string name, std::string valueName, std::string help)
{
    return {std::move(name), std::move(valueName), std::move(help), true, true};
}
/// `--name` without a value.
inline OptionSpec flagOption(std::string name, std::string help)
{
    return {std::move(name), {}, std::move(help), false, false};
}

/// Parsed options; every accessor that converts throws InputError naming the option.
class CliArgs {
public:
    CliArgs(const std::vector<std::string>& arguments, const std::vector<OptionSpec>& spec);

    bool has(const std::string& name) const;
    std::string text(const std::string& name, const std::string& fallback = {}) const;
    std::vector<std::string> all(const std::string& name) const;
    double number(const std::string& name, double fallback) const;
    int integer(const std::string& name, int fallback) const;
    /// A UDP/TCP port 0..65535 (InputError naming the option otherwise).
    std::uint16_t port(const std::string& name, int fallback) const;
    const std::vector<std::string>& positional() const { return m_positional; }

private:
    std::map<std::string, std::vector<std::string>> m_values;
    std::vector<std::string> m_positional;
};

/// Parses a whole decimal number; throws InputError "<what>: '<text>' is not a number".
double parseNumber(const std::string& text, const std::string& what);
int parseInteger(const std::string& text, const std::string& what);

/// Usage text: "usage: ardrone-lab NAME ...", then one line per option.
std::string usageText(const std::string& command, const std::string& synopsis,
                      const std::vector<OptionSpec>& spec);

} // namespace ardrone::cli
