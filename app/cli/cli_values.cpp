#include "app/cli/cli_values.h"

#include "core/common/decimal.h"
#include "core/common/error.h"
#include "core/experiment/step_experiments.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <ostream>

namespace ardrone::cli {

namespace {

/// The text between separators, blanks around it removed as parseSteps does.
std::string trimmed(const std::string& text)
{
    const auto begin = text.find_first_not_of(" \t");
    if (begin == std::string::npos)
        return {};
    return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

} // namespace

std::vector<sim::HoverStep> parseStepsOption(const std::string& text, const std::string& what)
{
    for (std::size_t begin = 0; begin <= text.size();) {
        const std::size_t end = std::min(text.find(',', begin), text.size());
        const std::string item = trimmed(text.substr(begin, end - begin));
        for (std::size_t from = 0; from <= item.size();) {
            const std::size_t colon = std::min(item.find(':', from), item.size());
            const std::string number = trimmed(item.substr(from, colon - from));
            if (!number.empty() && !isPlainDecimal(number)) // the rest is parseSteps's
                throw InputError("'" + item + "' in " + what + ": '" + number +
                                 "' is not a plain decimal number");
            from = colon + 1;
        }
        begin = end + 1;
    }
    const std::vector<sim::HoverStep> steps = experiment::parseSteps(text, what);
    if (steps.size() > kMaxReferenceSteps)
        throw InputError(what + ": " + std::to_string(steps.size()) +
                         " steps, above the limit of " + std::to_string(kMaxReferenceSteps) +
                         " reference steps");
    return steps;
}

std::vector<std::string> splitOptionList(const std::string& text, char separator,
                                         const std::string& what, std::size_t maxItems)
{
    std::vector<std::string> items;
    std::size_t begin = 0;
    while (true) {
        const std::size_t end = text.find(separator, begin);
        const std::string item =
            text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        if (item.empty())
            throw InputError(what + ": an empty entry in '" + text +
                             "' (entries are separated by '" + std::string(1, separator) + "')");
        items.push_back(item);
        if (items.size() > maxItems)
            throw InputError(what + ": more than " + std::to_string(maxItems) +
                             " entries, above the limit");
        if (end == std::string::npos)
            return items;
        begin = end + 1;
    }
}

void writeJson(std::ostream& out, const nlohmann::json& value)
{
    out << value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

} // namespace ardrone::cli
