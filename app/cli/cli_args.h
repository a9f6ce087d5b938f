#pragma once
/// \file Command-line options of one subcommand: `--name value`, `--name=value`, `--flag`.
/// A numeric option declares its domain (NumericDomain); CliArgs checks every given value
/// against it before any work starts, and usageText() shows it.
#include "core/model/parameters.h"

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ardrone::cli {

/// The values of a numeric option: finite numbers (whole numbers when `integer`) from `min` to
/// `max`, each bound excluded when its `...Open` is set; `words` are accepted as they are (e.g.
/// "exact"); a non-zero `separator` makes the value a list whose every item is in the domain.
struct NumericDomain {
    double min = std::numeric_limits<double>::lowest();
    double max = std::numeric_limits<double>::max();
    bool minOpen = false;
    bool maxOpen = false;
    bool integer = false;
    std::string unit;
    std::vector<std::string> words;
    char separator = 0;

    bool contains(double value) const;
    /// "a number > 0 and <= 1e+04 kg", "1..10 or 'exact'", "a list of ..."
    std::string text() const;
    /// Throws InputError "<what> must be <text()> (got <item>)" unless `item` is in the domain;
    /// returns the number (NaN for one of `words`).
    double check(const std::string& item, const std::string& what) const;
    /// check() for every item of the value.
    void checkValue(const std::string& value, const std::string& what) const;

    NumericDomain orWord(std::string word) const;
    NumericDomain listOf(char itemSeparator) const;
};

/// [min, max] with a unit.
NumericDomain numberIn(double min, double max, std::string unit = {});
/// (0, max] with a unit.
NumericDomain positiveUpTo(double max, std::string unit = {});
/// Whole numbers min..max.
NumericDomain wholeIn(long long min, long long max);

/// Domains shared by the lab's commands (stated in every --help that uses them).
namespace domains {
constexpr double kMaxGain = 1e4; ///< k_p, k_d, K: [1e-6, 1e4]
constexpr double kMinGain = 1e-6;
constexpr double kMinMass = model::kMinMass; ///< [kg], the model's range
constexpr double kMaxMass = model::kMaxMass; ///< [kg]
constexpr double kMaxDelay = 10.0;           ///< loop delay [s]
constexpr int kMaxPadeOrder = 10;
NumericDomain gain(std::string unit = {});
NumericDomain mass();
NumericDomain delay();
NumericDomain padeOrder();
NumericDomain port();
NumericDomain percent();
} // namespace domains

struct OptionSpec {
    std::string name;       ///< without the leading dashes
    std::string valueName;  ///< shown in the usage text; empty for a flag
    std::string help;       ///< one line for the usage text
    bool takesValue = true; ///< false: a flag
    bool repeatable = false;
    std::optional<NumericDomain> domain; ///< numeric options: checked by CliArgs
};

/// `--name VALUE`.
inline OptionSpec valueOption(std::string name, std::string valueName, std::string help)
{
    return {std::move(name), std::move(valueName), std::move(help), true, false, std::nullopt};
}
/// `--name NUMBER` in `domain`.
inline OptionSpec numberOption(std::string name, std::string valueName, std::string help,
                               NumericDomain domain)
{
    return {std::move(name), std::move(valueName), std::move(help), true, false, std::move(domain)};
}
/// `--name VALUE`, may be given several times.
inline OptionSpec repeatedOption(std::string name, std::string valueName, std::string help)
{
    return {std::move(name), std::move(valueName), std::move(help), true, true, std::nullopt};
}
/// `--name` without a value.
inline OptionSpec flagOption(std::string name, std::string help)
{
    return {std::move(name), {}, std::move(help), false, false, std::nullopt};
}

/// Parsed options; every value of a numeric option is checked against its domain on
/// construction, and an argument that is no option (or no option's value) is refused; every
/// accessor that converts throws InputError naming the option.
class CliArgs {
public:
    CliArgs(const std::vector<std::string>& arguments, const std::vector<OptionSpec>& spec);

    /// An option either acts or is refused (called before any work starts):
    /// InputError "--NAME applies only <when>" when --NAME is given and `applies` is false.
    void requireContext(const std::string& name, bool applies, const std::string& when) const;
    /// InputError "--A and --B exclude each other: <why>" when both are given.
    void refuseTogether(const std::string& a, const std::string& b, const std::string& why) const;

    bool has(const std::string& name) const;
    std::string text(const std::string& name, const std::string& fallback = {}) const;
    std::vector<std::string> all(const std::string& name) const;
    double number(const std::string& name, double fallback) const;
    int integer(const std::string& name, int fallback) const;
    /// A UDP/TCP port 0..65535 (InputError naming the option otherwise).
    std::uint16_t port(const std::string& name, int fallback) const;
    /// The declared domain of a numeric option (e.g. to check a value given elsewhere).
    const NumericDomain& domain(const std::string& name) const;

private:
    std::map<std::string, std::vector<std::string>> m_values;
    std::map<std::string, NumericDomain> m_domains;
};

/// Parses a plain decimal number (core/common/decimal.h); throws InputError "<what>: '<text>' is
/// not a plain decimal number".
double parseNumber(const std::string& text, const std::string& what);
int parseInteger(const std::string& text, const std::string& what);

/// Usage text: "usage: ardrone-lab NAME ...", then one line per option (with its domain).
std::string usageText(const std::string& command, const std::string& synopsis,
                      const std::vector<OptionSpec>& spec);

} // namespace ardrone::cli
