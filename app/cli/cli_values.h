#pragma once
/// \file Option values with structure, read one way by every command: reference steps
/// ("5:1.0,15:0.25"), ';'- or ','-separated lists, and the JSON that --json prints.
#include "core/sim/hover_simulation.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace ardrone::cli {

/// Most reference steps of one flight or experiment (Table 1 has 2): each costs work per sample.
constexpr std::size_t kMaxReferenceSteps = 100;

/// "T:A,..." as experiment::parseSteps reads it, with every number plain decimal and at most
/// kMaxReferenceSteps steps; InputError naming `what` otherwise.
std::vector<sim::HoverStep> parseStepsOption(const std::string& text, const std::string& what);

/// The items of `text` between `separator`s, none empty ("a;;b", "" and "a;" are refused naming
/// `what`) and at most `maxItems` of them (refused naming the limit).
std::vector<std::string> splitOptionList(const std::string& text, char separator,
                                         const std::string& what, std::size_t maxItems);

/// `value` as --json prints it (2-space indent, newline): a byte of a name that is not UTF-8 (a
/// Latin-1 file name, a MAT variable name) is written as U+FFFD, as JSON text must be UTF-8.
void writeJson(std::ostream& out, const nlohmann::json& value);

} // namespace ardrone::cli
