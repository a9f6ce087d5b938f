#include "core/ident/greybox_structures.h"

#include "core/common/error.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace ardrone::ident {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// The kit's ssH (devkit.md) as K (s/z + 1)/(s (tau s + 1)): its pole a = 1/tau and its DC
/// velocity gain K; the start of every fit.
constexpr double kKitPole = 5.81998;       ///< 1/s
constexpr double kKitGain = 0.88538;       ///< m/s per unit command
constexpr double kKitLag = 1.0 / kKitPole; ///< s

// The parameters. Search ranges: an estimate stops at a bound instead of running to 0 or Inf,
// and is reported with a warning there.
const PlantParameter kRate = {"kd_over_m", "a",  "1/s", "velocity-loop rate k_d/m",
                              kKitPole,    1e-3, 1e3,   true};
const PlantParameter kGain = {
    "K", "K", "m/s per unit command", "climb speed per unit command", kKitGain, 1e-3, 1e3, true};
const PlantParameter kLag = {"tau", "τ", "s", "velocity-loop lag", kKitLag, 1e-3, 1e2, true};
const PlantParameter kZero = {
    "zero_inverse", "1/z", "s",    "lead of the zero (1/z)", 0.0, -kInfinity,
    kInfinity,      false, kKitLag};
const PlantParameter kLimit = {"velocity_limit",
                               "v_max",
                               "m/s",
                               "limit on the commanded climb speed K w",
                               0.5,
                               1e-3,
                               1e2,
                               true};
const PlantParameter kSecondLag = {"tau2", "τ₂", "s", "second lag", 0.05, 1e-3, 1e2, true};
/// An underdamped loop about as fast as the kit's lag (wn ~ 1/tau) with 5 % overshoot.
const PlantParameter kNaturalFrequency = {
    "wn", "ωn", "rad/s", "natural frequency of the velocity loop", 4.0, 1e-2, 1e3, true};
const PlantParameter kDampingRatio = {"zeta", "ζ",  "-", "damping ratio of the velocity loop",
                                      0.7,    1e-3, 1e2, true};
/// The second mode of inner-loop:osc,mode2: its fit has several minima (two modes can share
/// the gain or one can shape the other's resonance), so the fit tries 12 combinations, each
/// beside the table's start and beside inner-loop:osc's estimate (24 starts).
const PlantParameter kSecondModeGain = {"K2",
                                        "K₂",
                                        "m/s per unit command",
                                        "climb speed per unit command of the second mode",
                                        -0.1,
                                        -1e2,
                                        1e2,
                                        false,
                                        0.1,
                                        {0.1}};
const PlantParameter kSecondModeFrequency = {
    "w2", "ω₂", "rad/s",   "natural frequency of the second mode", 3.0, 1e-2, 1e3,
    true, 1.0,  {2.5, 3.5}};
const PlantParameter kSecondModeDamping = {
    "zeta2", "ζ₂", "-", "damping ratio of the second mode", 0.15, 1e-3, 1e2, true, 1.0, {0.05}};
const PlantParameter kDelay = {"delay",   "d",   "s", "transport delay", 0.26, 0.0,
                               kInfinity, false, 1.0};

const char* const kLagTf = "K / (s (tau s + 1))";
const char* const kLagZeroTf = "K (s/z + 1) / (s (tau s + 1))";
const char* const kOscTf = "K wn^2 / (s (s^2 + 2 zeta wn s + wn^2))";
const char* const kOscZeroTf = "K wn^2 (s/z + 1) / (s (s^2 + 2 zeta wn s + wn^2))";
const char* const kLimitWords = ", the commanded speed K w limited to +-v_max";
const char* const kLimitFormula = ", |K w| ≤ v_max";

std::vector<GreyBoxStructure> makeTable()
{
    std::vector<GreyBoxStructure> table;
    const auto row = [&table](std::string name, PlantShape shape, bool zero, bool limit, bool lag2,
                              std::string title, std::string formula, std::string transferFunction,
                              std::string words, std::vector<PlantParameter> parameters) {
        GreyBoxStructure s;
        s.name = std::move(name);
        s.shape = shape;
        s.zero = zero;
        s.limit = limit;
        s.secondLag = lag2;
        s.rateTransition = shape != PlantShape::Resonance;
        s.title = std::move(title);
        s.formula = std::move(formula);
        s.transferFunction = std::move(transferFunction);
        s.words = std::move(words);
        s.parameters = std::move(parameters);
        table.push_back(std::move(s));
    };
    using P = PlantShape;
    row("inner-loop", P::Lag, false, false, false, "Inner loop", "K/(s(τs+1)) e^(−s·delay)", kLagTf,
        "inner loop K/(s (tau s + 1)), delay", {kGain, kLag});
    row("inner-loop:zero", P::Lag, true, false, false, "Inner loop with zero",
        "K(s/z+1)/(s(τs+1)) e^(−s·delay)", kLagZeroTf,
        "inner loop K/(s (tau s + 1)), a zero, delay", {kGain, kLag, kZero});
    row("inner-loop:limit", P::Lag, false, true, false, "Inner loop with speed limit",
        std::string("K/(s(τs+1)) e^(−s·delay)") + kLimitFormula, std::string(kLagTf) + kLimitWords,
        "inner loop K/(s (tau s + 1)), a speed limit, delay", {kGain, kLag, kLimit});
    row("inner-loop:zero,limit", P::Lag, true, true, false, "Inner loop with zero and speed limit",
        std::string("K(s/z+1)/(s(τs+1)) e^(−s·delay)") + kLimitFormula,
        std::string(kLagZeroTf) + kLimitWords,
        "inner loop K/(s (tau s + 1)), a zero, a speed limit, delay", {kGain, kLag, kZero, kLimit});
    row("inner-loop:lag2", P::Lag, false, false, true, "Inner loop with second lag",
        "K/(s(τs+1)(τ₂s+1)) e^(−s·delay)", "K / (s (tau s + 1) (tau2 s + 1))",
        "inner loop K/(s (tau s + 1)), a second lag, delay", {kGain, kLag, kSecondLag});
    row("inner-loop:zero,lag2", P::Lag, true, false, true, "Inner loop with zero and second lag",
        "K(s/z+1)/(s(τs+1)(τ₂s+1)) e^(−s·delay)", "K (s/z + 1) / (s (tau s + 1) (tau2 s + 1))",
        "inner loop K/(s (tau s + 1)), a zero, a second lag, delay",
        {kGain, kLag, kZero, kSecondLag});
    const std::string osc = "K ωn²/(s(s²+2ζωn s+ωn²)) e^(−s·delay)";
    const std::string oscZero = "K ωn²(s/z+1)/(s(s²+2ζωn s+ωn²)) e^(−s·delay)";
    const std::string oscWords =
        "inner loop with a resonance K wn^2/(s (s^2 + 2 zeta wn s + wn^2))";
    row("inner-loop:osc", P::Resonance, false, false, false, "Inner loop with a resonance", osc,
        kOscTf, oscWords + ", delay", {kGain, kNaturalFrequency, kDampingRatio});
    row("inner-loop:osc,zero", P::Resonance, true, false, false,
        "Inner loop with a resonance and zero", oscZero, kOscZeroTf, oscWords + ", a zero, delay",
        {kGain, kNaturalFrequency, kDampingRatio, kZero});
    row("inner-loop:osc,limit", P::Resonance, false, true, false,
        "Inner loop with a resonance and speed limit", osc + kLimitFormula,
        std::string(kOscTf) + kLimitWords, oscWords + ", a speed limit, delay",
        {kGain, kNaturalFrequency, kDampingRatio, kLimit});
    row("inner-loop:osc,zero,limit", P::Resonance, true, true, false,
        "Inner loop with a resonance, zero and speed limit", oscZero + kLimitFormula,
        std::string(kOscZeroTf) + kLimitWords, oscWords + ", a zero, a speed limit, delay",
        {kGain, kNaturalFrequency, kDampingRatio, kZero, kLimit});
    row("inner-loop:osc,mode2", P::Resonance, false, false, false, "Inner loop with two resonances",
        "(K ωn²/(s²+2ζωn s+ωn²) + K₂ω₂²/(s²+2ζ₂ω₂ s+ω₂²))/s e^(−s·delay)",
        "(K wn^2 / (s^2 + 2 zeta wn s + wn^2) + K2 w2^2 / (s^2 + 2 zeta2 w2 s + w2^2)) / s",
        oscWords + ", a second resonant mode K2 w2^2/(s^2 + 2 zeta2 w2 s + w2^2), delay",
        {kGain, kNaturalFrequency, kDampingRatio, kSecondModeGain, kSecondModeFrequency,
         kSecondModeDamping});
    table.back().secondMode = true;
    table.back().startsFrom = "inner-loop:osc"; // the second mode beside the first's estimate
    row("scheme1", P::Scheme1, false, false, false, "Scheme 1",
        "a/(s(s+a)) e^(−s·delay), a = k_d/m", "a / (s (s + a)), a = k_d/m",
        "scheme 1: velocity loop a/(s (s + a)) with delay", {kRate});
    return table;
}

/// The options of `text` after "inner-loop:" as a sorted list ("" for none).
std::vector<std::string> optionsOf(const std::string& name)
{
    std::vector<std::string> options;
    const std::size_t colon = name.find(':');
    if (colon == std::string::npos)
        return options;
    std::stringstream list(name.substr(colon + 1));
    std::string option;
    while (std::getline(list, option, ','))
        options.push_back(option);
    if (name.back() == ',') // "inner-loop:zero,": an empty option, which no structure has
        options.push_back("");
    std::sort(options.begin(), options.end());
    return options;
}

std::string familyOf(const std::string& name)
{
    return name.substr(0, name.find(':'));
}

} // namespace

const std::vector<GreyBoxStructure>& greyBoxStructures()
{
    static const std::vector<GreyBoxStructure> table = makeTable();
    return table;
}

const GreyBoxStructure* findGreyBoxStructure(const std::string& name)
{
    for (const GreyBoxStructure& s : greyBoxStructures()) // the canonical name: no parsing
        if (s.name == name)
            return &s;
    const std::vector<std::string> options = optionsOf(name);
    for (const GreyBoxStructure& s : greyBoxStructures())
        if (familyOf(s.name) == familyOf(name) && optionsOf(s.name) == options &&
            (name.find(':') == std::string::npos) == (s.name.find(':') == std::string::npos))
            return &s;
    return nullptr;
}

const GreyBoxStructure& greyBoxStructure(const std::string& name)
{
    if (const GreyBoxStructure* s = findGreyBoxStructure(name))
        return *s;
    throw InputError("structure '" + name + "': expected " + structureGrammar());
}

const PlantParameter& delayParameter()
{
    return kDelay;
}

bool fitsFromSeveralStarts(const GreyBoxStructure& structure)
{
    return !structure.startsFrom.empty() ||
           std::any_of(structure.parameters.begin(), structure.parameters.end(),
                       [](const PlantParameter& p) { return !p.otherStarts.empty(); });
}

const std::vector<std::string>& innerLoopOptions()
{
    static const std::vector<std::string> options = {"osc", "zero", "limit", "lag2", "mode2"};
    return options;
}

const std::string& structureGrammar()
{
    static const std::string grammar =
        "tf:NP,NZ | tf:NP,NZ,delay | scheme1 | inner-loop[:OPTIONS] with OPTIONS a "
        "comma-separated list of osc (a resonance: K wn^2/(s (s^2 + 2 zeta wn s + wn^2)) for "
        "K/(s (tau s + 1))), zero, limit, lag2 (lag2 excludes limit and osc), mode2 (a second "
        "resonance in parallel: only as inner-loop:osc,mode2), e.g. inner-loop:osc or "
        "inner-loop:zero,limit";
    return grammar;
}

} // namespace ardrone::ident
