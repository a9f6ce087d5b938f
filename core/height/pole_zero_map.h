#pragma once
/// \file Closed-loop pole-zero maps of the height loops, for overlaying several loops and gains,
/// and the text form of one overlaid loop (workspace field rootLocus.poleZeroLoops):
///     "kit:<k_p>[:<Pade order>[:<delay tau [s]>]]"   e.g. "kit:3.2", "kit:3.2:3", "kit:2:5:0.26"
///     "scheme1:<k_p>[:<k_d [N s/m]>]"                 e.g. "scheme1:1.5", "scheme2:4:0.3"
/// Omitted fields take the defaults: Pade order 3, tau = 4 Ts = 0.26 s, k_d = m * 5.81998 (the
/// mass then follows the model). Pade order 1..10 (the exact delay has no finite pole set);
/// tau = 0 means no delay. k_p > 0, k_d > 0 and tau >= 0 are finite decimal numbers.
#include "core/height/height_loops.h"
#include "core/rlocus/root_locus.h"

#include <string>
#include <vector>

namespace ardrone::height {

struct PoleZeroEntry {
    LoopKind loop = LoopKind::Kit;
    double kp = 1.0;                   ///< [1/s] (scheme 1, kit) or [N/m] (scheme 2)
    double kd = 0.0;                   ///< [N s/m], schemes; 0 = m * 5.81998
    int padeOrder = kDefaultPadeOrder; ///< kit, 1..10
    double delay = kKitDelay;          ///< tau [s], kit; 0 = no delay
};

/// Strict parse of the form above; InputError "pole-zero entry '<text>': <reason>".
PoleZeroEntry parsePoleZeroEntry(const std::string& text);
/// The shortest text that parses back to `entry` (defaults omitted, numbers round-trip exactly).
std::string formatPoleZeroEntry(const PoleZeroEntry& entry);
/// "kit, k_p = 3.2, Pade 3", "kit, k_p = 3.2, no delay", "scheme1, k_p = 1.5, k_d = 0.3 N s/m".
std::string poleZeroLabel(const PoleZeroEntry& entry);
/// The loop configuration of an entry with the model's mass m [kg].
HeightLoopConfig poleZeroConfig(const PoleZeroEntry& entry, double mass);

struct PoleZeroMap {
    std::vector<rlocus::Complex> poles; ///< closed-loop poles h/h_ref [1/s]
    std::vector<rlocus::Complex> zeros; ///< closed-loop zeros [1/s]
};
/// Poles and zeros of closedLoop(config) (the delay as Pade(config.padeOrder)).
/// InputError for the exact delay (padeOrder 0 with tau > 0) or bad gains.
PoleZeroMap closedLoopPoleZero(const HeightLoopConfig& config);

} // namespace ardrone::height
