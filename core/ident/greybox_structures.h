#pragma once
/// \file The grey-box plants of the identification, one table: each structure's name (what
/// parseStructure reads), its plain words and transfer function, and its parameters with names,
/// units, symbols, search ranges and start values. The command line's grammar, the panel's
/// list, the structure search's candidates, the fit, the workspace, the report and the exported
/// script read their lists from here.
///
/// Every plant is the drone's vertical-speed loop V(s) behind the limited input gain of
/// sim::LimitedLinearPlant, then the integrator to the height:
///
///   h/w = e^(-s d) V(s)/s,  the speed asked for u = clamp(K w, +-v_max) (no limit: v_max = Inf),
///
///   scheme1           V = a / (s + a)                              (u = w: the handout's Fig. 2)
///   inner-loop        V = K / (tau s + 1)                           the kit's ssH is of this form
///   inner-loop:osc    V = K wn^2 / (s^2 + 2 zeta wn s + wn^2)       an underdamped onboard loop
///   inner-loop:osc,mode2
///                     V = K wn^2 / (s^2 + 2 zeta wn s + wn^2) + K2 w2^2 / (s^2 + 2 zeta2 w2 s +
///                     w2^2)
///
/// with the options `zero` (times s/z + 1, parameter 1/z [s]), `limit` (v_max [m/s]) and `lag2`
/// (times 1/(tau2 s + 1), not with limit or osc); `mode2` (a second resonant mode in parallel,
/// its own gain K2 of either sign) only with osc alone. The delay d [s] is every structure's last
/// parameter. The kit-like structures keep the kit's Simulink timing (its rate transition adds
/// one controller period to d, as in the hover simulation of 3.1); inner-loop:osc is the real
/// drone's loop, without that artefact: d is the whole latency from the controller's sample to
/// the drone's response (navdata age, Wi-Fi, the onboard loop's own processing).
#include <string>
#include <vector>

namespace ardrone::ident {

/// The velocity loop's shape.
enum class PlantShape {
    Scheme1,  ///< a / (s + a)
    Lag,      ///< K / (tau s + 1)
    Resonance ///< K wn^2 / (s^2 + 2 zeta wn s + wn^2)
};

/// One parameter of a structure.
struct PlantParameter {
    std::string name;   ///< as the results, the JSON and the script name it: "K", "wn", "zeta"
    std::string symbol; ///< for the panel: "K", "ωn", "ζ", "τ", "1/z", "v_max", "a"
    std::string unit;   ///< "m/s per unit command", "rad/s", "" (none)
    std::string words;  ///< "gain from the command to the climb speed"
    double start = 0.0; ///< the fit's start value
    double lower = 0.0; ///< search range (positive parameters: fitted as logarithms)
    double upper = 0.0;
    bool logarithmic = true;   ///< positive, fitted as ln(value); false: fitted as it is
    double typicalScale = 1.0; ///< of the fitted coordinate (linear ones)
    /// Further start values the fit also tries (every combination with the other parameters'),
    /// for a parameter whose fit has several minima.
    std::vector<double> otherStarts = {};
};

struct GreyBoxStructure {
    std::string name; ///< parseStructure's canonical text: "inner-loop:osc,zero"
    PlantShape shape = PlantShape::Lag;
    bool zero = false;       ///< times (s/z + 1)
    bool limit = false;      ///< |K w| <= v_max
    bool secondLag = false;  ///< times 1/(tau2 s + 1)
    bool secondMode = false; ///< plus K2 w2^2 / (s^2 + 2 zeta2 w2 s + w2^2)
    /// A simpler structure fitted first (no start given): its estimates start the parameters
    /// of the same name, the table's starts the others ("" for none).
    std::string startsFrom;
    /// The kit's rate transition (one controller period) precedes the delay d; false: d is the
    /// loop's whole latency.
    bool rateTransition = true;
    std::string title; ///< the panel's words: "Inner loop with a resonance (grey box)"
    std::string formula; ///< Unicode, for the panel: "K ωn²/(s(s²+2ζωn s+ωn²)) e^(−s·delay)"
    /// h/w without the delay in ASCII, for the script and the report: "K / (s (tau s + 1))"
    std::string transferFunction;
    std::string words; ///< describeStructure's: "inner loop K/(s (tau s + 1)), a zero, delay"
    std::vector<PlantParameter> parameters; ///< without the delay
};

/// Every grey-box structure, in the panel's and the search's order.
const std::vector<GreyBoxStructure>& greyBoxStructures();
/// The structure called `name` (canonical or with its options in another order), nullptr if
/// there is none.
const GreyBoxStructure* findGreyBoxStructure(const std::string& name);
/// findGreyBoxStructure, or InputError naming the text and the grammar.
const GreyBoxStructure& greyBoxStructure(const std::string& name);
/// The transport delay d [s] (search range [0, max delay], set by the request).
const PlantParameter& delayParameter();
/// Whether the fit of `structure` runs from more than its table start (a parameter with
/// otherStarts, or startsFrom): a cost with several minima.
bool fitsFromSeveralStarts(const GreyBoxStructure& structure);
/// The options of `inner-loop[:OPTIONS]` in the order structureName writes them.
const std::vector<std::string>& innerLoopOptions();

/// "tf:NP,NZ | tf:NP,NZ,delay | scheme1 | inner-loop[:OPTIONS] with OPTIONS ..." from the table.
const std::string& structureGrammar();

} // namespace ardrone::ident
