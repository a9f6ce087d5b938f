#pragma once
/// \file What the emulator flies (`emulate --dynamics`, the built-in emulator): the kit's ssH
/// ("kit"), or an identified inner-loop:osc model (core/ident/identified_plant.h) from a file,
/// by default data/inner-loop-osc-mode2.json, the two-resonance model identified from the
/// course's four flights (it follows the k_p 3.2 flight's ringing; the one-resonance
/// data/inner-loop-osc.json predicts a flight left out of its fit better, but rings slow at
/// k_p 3.2),
/// found where the program is installed (share/ardrone-lab/ beside its bin/) or in the source
/// tree it was built from. The model's file also gives the altimeter (noise, resolution, stale
/// packets).
#include "core/emulator/drone_emulator.h"

#include <string>
#include <vector>

namespace ardrone::app {

/// The `--dynamics` choice that flies the kit's ssH.
inline constexpr const char* kKitDynamics = "kit";
/// The default model's file name.
inline constexpr const char* kDefaultDynamicsFile = "inner-loop-osc-mode2.json";

/// Where the default model is looked for, in order.
std::vector<std::string> defaultDynamicsCandidates();
/// The first candidate that exists; InputError naming every place looked when none does.
std::string defaultDynamicsFile();

/// Sets `drone`'s plant for `choice` ("" the default file, "kit", or a model file) and, for an
/// identified model, the altimeter's noise, resolution and stale fraction from its file (the
/// freeze and the seed stay as given). InputError naming the file and field at fault.
void applyDynamics(const std::string& choice, emulator::EmulatorConfig& drone);

/// One line for the log: "flying the kit's ssH" or "flying inner-loop:osc from FILE (K ...)".
std::string dynamicsDescription(const emulator::EmulatorConfig& drone);

} // namespace ardrone::app
