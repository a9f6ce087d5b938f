#include "app/cli/cli_args.h"

#include "core/common/decimal.h"
#include "core/common/error.h"
#include "core/common/format.h"

#include <cmath>
#include <optional>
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

std::vector<std::string> splitItems(const std::string& value, char separator)
{
    if (separator == 0)
        return {value};
    std::vector<std::string> items;
    std::size_t begin = 0;
    while (true) {
        const std::size_t end = value.find(separator, begin);
        items.push_back(value.substr(begin, end == std::string::npos ? end : end - begin));
        if (end == std::string::npos)
            return items;
        begin = end + 1;
    }
}

/// The number of a plain decimal text (core/common/decimal.h); nullopt when it is none. A whole
/// number beyond long long is outside every whole-number domain: +-HUGE_VAL.
std::optional<double> parseWhole(const std::string& text, bool integer)
{
    if (integer) {
        if (const std::optional<long long> value = parseWholeDecimal(text))
            return double(*value);
        if (isPlainDecimal(text, true))
            return text.front() == '-' ? -HUGE_VAL : HUGE_VAL;
        return std::nullopt;
    }
    return parseDecimal(text);
}
} // namespace

bool NumericDomain::contains(double value) const
{
    if (!std::isfinite(value) || (integer && value != std::floor(value)))
        return false;
    const bool aboveMin = minOpen ? value > min : value >= min;
    const bool belowMax = maxOpen ? value < max : value <= max;
    return aboveMin && belowMax;
}

std::string NumericDomain::text() const
{
    std::string bounds;
    const bool hasMin = min > std::numeric_limits<double>::lowest();
    const bool hasMax = max < std::numeric_limits<double>::max();
    if (integer) {
        bounds = formatNumber(min, 15) + ".." + formatNumber(max, 15);
    } else if (hasMin && hasMax && !minOpen && !maxOpen) {
        bounds = "a number from " + formatNumber(min) + " to " + formatNumber(max);
    } else {
        bounds = "a number";
        if (hasMin)
            bounds += (minOpen ? " > " : " >= ") + formatNumber(min);
        if (hasMin && hasMax)
            bounds += " and";
        if (hasMax)
            bounds += (maxOpen ? " < " : " <= ") + formatNumber(max);
    }
    if (!unit.empty())
        bounds += " " + unit;
    for (const std::string& word : words)
        bounds += " or '" + word + "'";
    if (separator != 0)
        return "a '" + std::string(1, separator) + "'-separated list of " + bounds;
    return bounds;
}

double NumericDomain::check(const std::string& item, const std::string& what) const
{
    for (const std::string& word : words)
        if (item == word)
            return std::numeric_limits<double>::quiet_NaN();
    const std::optional<double> value = parseWhole(item, integer);
    if (!value || !contains(*value)) {
        NumericDomain single = *this;
        single.separator = 0;
        throw InputError(what + " must be " + single.text() + " (got '" + item + "')");
    }
    return *value;
}

void NumericDomain::checkValue(const std::string& value, const std::string& what) const
{
    for (const std::string& item : splitItems(value, separator))
        check(item, what);
}

NumericDomain NumericDomain::orWord(std::string word) const
{
    NumericDomain copy = *this;
    copy.words.push_back(std::move(word));
    return copy;
}

NumericDomain NumericDomain::listOf(char itemSeparator) const
{
    NumericDomain copy = *this;
    copy.separator = itemSeparator;
    return copy;
}

NumericDomain numberIn(double min, double max, std::string unit)
{
    NumericDomain domain;
    domain.min = min;
    domain.max = max;
    domain.unit = std::move(unit);
    return domain;
}

NumericDomain positiveUpTo(double max, std::string unit)
{
    NumericDomain domain = numberIn(0.0, max, std::move(unit));
    domain.minOpen = true;
    return domain;
}

NumericDomain wholeIn(long long min, long long max)
{
    NumericDomain domain = numberIn(double(min), double(max));
    domain.integer = true;
    return domain;
}

namespace domains {
NumericDomain gain(std::string unit)
{
    return numberIn(kMinGain, kMaxGain, std::move(unit));
}
NumericDomain mass()
{
    return numberIn(kMinMass, kMaxMass, "kg");
}
NumericDomain delay()
{
    return numberIn(0.0, kMaxDelay, "s");
}
NumericDomain padeOrder()
{
    return wholeIn(1, kMaxPadeOrder);
}
NumericDomain port()
{
    return wholeIn(0, 65535);
}
NumericDomain percent()
{
    return numberIn(0.0, 100.0, "%");
}
} // namespace domains

CliArgs::CliArgs(const std::vector<std::string>& arguments, const std::vector<OptionSpec>& spec)
{
    for (const OptionSpec& option : spec)
        if (option.domain)
            m_domains.emplace(option.name, *option.domain);
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.rfind("--", 0) != 0 || argument.size() == 2)
            throw InputError("unexpected argument '" + argument +
                             "': every value follows its option (--name VALUE)");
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
        if (option->domain)
            option->domain->checkValue(value, "--" + name);
        values.push_back(value);
    }
}

void CliArgs::requireContext(const std::string& name, bool applies, const std::string& when) const
{
    if (has(name) && !applies)
        throw InputError("--" + name + " applies only " + when);
}

void CliArgs::refuseTogether(const std::string& a, const std::string& b,
                             const std::string& why) const
{
    if (has(a) && has(b))
        throw InputError("--" + a + " and --" + b + " exclude each other: " + why);
}

const NumericDomain& CliArgs::domain(const std::string& name) const
{
    static const NumericDomain anyNumber;
    const auto found = m_domains.find(name);
    return found == m_domains.end() ? anyNumber : found->second;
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
    const std::optional<double> value = parseDecimal(text);
    if (!value)
        throw InputError(what + ": '" + text + "' is not a plain decimal number" +
                         (isPlainDecimal(text) ? " within the range of a double" : ""));
    return *value;
}

int parseInteger(const std::string& text, const std::string& what)
{
    const std::optional<long long> value = parseWholeDecimal(text);
    if (!value || *value < -1000000000LL || *value > 1000000000LL)
        throw InputError(what + ": '" + text + "' is not a whole number");
    return static_cast<int>(*value);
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
        text << left << option.help;
        if (option.domain)
            text << " [" << option.domain->text() << "]";
        text << "\n";
    }
    return text.str();
}

} // namespace ardrone::cli
