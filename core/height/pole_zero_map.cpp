#include "core/height/pole_zero_map.h"

#include "core/common/error.h"
#include "core/height/height_control.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace ardrone::height {

namespace {

/// Significant digits that give back any value typed with up to 15 digits.
constexpr int kTypedDigits = 15;

std::vector<std::string> splitFields(const std::string& text)
{
    std::vector<std::string> fields;
    std::string::size_type start = 0;
    while (true) {
        const auto colon = text.find(':', start);
        fields.push_back(text.substr(start, colon - start));
        if (colon == std::string::npos)
            break;
        start = colon + 1;
    }
    return fields;
}

/// A whole field as a finite decimal number (no spaces, no trailing characters).
double parseNumber(const std::string& entry, const std::string& field, const std::string& what)
{
    const auto fail = [&] {
        return InputError("pole-zero entry '" + entry + "': " + what + " '" + field +
                          "' is not a finite number");
    };
    if (field.empty() || std::isspace(static_cast<unsigned char>(field.front())))
        throw fail();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(field.c_str(), &end);
    if (end != field.c_str() + field.size() || errno == ERANGE || !std::isfinite(value))
        throw fail();
    return value;
}

/// Shortest decimal text that reads back to the same double.
std::string numberText(double value)
{
    char buffer[64];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        if (std::strtod(buffer, nullptr) == value)
            break;
    }
    return buffer;
}

} // namespace

PoleZeroEntry parsePoleZeroEntry(const std::string& text)
{
    const std::vector<std::string> fields = splitFields(text);
    const auto refuse = [&](const std::string& reason) {
        return InputError("pole-zero entry '" + text + "': " + reason);
    };
    PoleZeroEntry entry;
    try {
        entry.loop = parseLoopKind(fields[0]);
    } catch (const InputError&) {
        throw refuse("unknown loop '" + fields[0] + "' (scheme1, scheme2 or kit)");
    }
    const bool kit = entry.loop == LoopKind::Kit;
    const std::size_t maxFields = kit ? 4 : 3;
    if (fields.size() < 2)
        throw refuse(kit ? "expected kit:<k_p>[:<Pade order>[:<delay>]]"
                         : "expected " + fields[0] + ":<k_p>[:<k_d>]");
    if (fields.size() > maxFields)
        throw refuse(
            "too many fields (" +
            std::string(kit ? "kit:<k_p>[:<Pade order>[:<delay>]]" : fields[0] + ":<k_p>[:<k_d>]") +
            ")");
    entry.kp = parseNumber(text, fields[1], "k_p");
    if (!(entry.kp > 0.0))
        throw refuse("k_p must be > 0 (got " + fields[1] + ")");
    if (kit) {
        if (fields.size() >= 3) {
            const std::string& order = fields[2];
            const bool digits = !order.empty() && order.size() <= 2 &&
                                std::all_of(order.begin(), order.end(), [](char c) {
                                    return std::isdigit(static_cast<unsigned char>(c));
                                });
            const int value = digits ? std::atoi(order.c_str()) : -1;
            if (value < 1 || value > 10)
                throw refuse("Pade order must be an integer 1..10 (got '" + order + "')");
            entry.padeOrder = value;
        }
        if (fields.size() == 4) {
            entry.delay = parseNumber(text, fields[3], "delay");
            if (entry.delay < 0.0)
                throw refuse("delay must be >= 0 s (got " + fields[3] + ")");
        }
    } else if (fields.size() == 3) {
        entry.kd = parseNumber(text, fields[2], "k_d");
        if (!(entry.kd > 0.0))
            throw refuse("k_d must be > 0 N s/m (got " + fields[2] + ")");
    }
    return entry;
}

std::string formatPoleZeroEntry(const PoleZeroEntry& entry)
{
    std::string text = loopName(entry.loop) + ":" + numberText(entry.kp);
    if (entry.loop == LoopKind::Kit) {
        const bool defaultDelay = entry.delay == kKitDelay;
        if (entry.padeOrder != kDefaultPadeOrder || !defaultDelay)
            text += ":" + std::to_string(entry.padeOrder);
        if (!defaultDelay)
            text += ":" + numberText(entry.delay);
    } else if (entry.kd > 0.0) {
        text += ":" + numberText(entry.kd);
    }
    return text;
}

std::string poleZeroLabel(const PoleZeroEntry& entry)
{
    // The entry's values as typed (15 digits: a typed 5.6431 stays 5.6431, never 5.643).
    std::ostringstream label;
    label.precision(kTypedDigits);
    label << loopName(entry.loop) << ", k_p = " << entry.kp;
    if (entry.loop == LoopKind::Kit) {
        if (entry.delay > 0.0) {
            label << ", Pade " << entry.padeOrder;
            if (entry.delay != kKitDelay)
                label << ", tau = " << entry.delay << " s";
        } else {
            label << ", no delay";
        }
    } else if (entry.kd > 0.0) {
        label << ", k_d = " << entry.kd << " N s/m";
    }
    return label.str();
}

HeightLoopConfig poleZeroConfig(const PoleZeroEntry& entry, double mass)
{
    HeightLoopConfig config;
    config.loop = entry.loop;
    config.kp = entry.kp;
    config.mass = mass;
    if (entry.loop == LoopKind::Kit) {
        config.delay = entry.delay;
        config.padeOrder = entry.padeOrder;
    } else {
        config.kd = entry.kd > 0.0 ? entry.kd : defaultInnerGain(mass);
        config.delay = 0.0;
    }
    return config;
}

PoleZeroMap closedLoopPoleZero(const HeightLoopConfig& config)
{
    const lti::TransferFunction closed = closedLoop(config);
    return {closed.poles(), closed.zeros()};
}

} // namespace ardrone::height
