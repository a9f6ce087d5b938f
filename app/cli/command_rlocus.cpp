// ardrone-lab rlocus: root locus of a height loop (handout 2.11, 3.3), rational or with the exact
// delay, as JSON or a short text summary.
#include "app/cli/cli_values.h"
#include "app/cli/commands.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/height/height_loops.h"
#include "core/lti/pade.h"
#include "core/rlocus/locus_json.h"

#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

namespace ardrone::cli {

namespace {

constexpr int kDefaultPoints = 400;
constexpr double kDefaultKitKMax = 20.0;    ///< beyond the kit's stability limit (~5.7)
constexpr double kBreakawayMultiple = 10.0; ///< scheme loci: default k_max = 10 x breakaway gain

constexpr int kMaxPoints = 20000; ///< bounds the locus' work and memory (~0.1 MB per 1000)
constexpr double kMaxKMax = 1e9;

/// --pade N|exact -> 1..10 (domain-checked), or 0 for exact.
int padeOrder(const CliArgs& args, int fallback)
{
    if (!args.has("pade"))
        return fallback;
    return args.text("pade") == "exact" ? 0 : args.integer("pade", fallback);
}

std::vector<int> compareOrders(const CliArgs& args)
{
    std::vector<int> orders;
    std::stringstream list(args.text("compare", "1,2,3,5"));
    std::string item;
    while (std::getline(list, item, ','))
        orders.push_back(parseInteger(item, "--compare")); // 1..10 by the option's domain
    return orders;
}

nlohmann::json polynomialJson(const lti::Polynomial& p)
{
    return p.coefficients();
}

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    if (!args.has("loop"))
        throw InputError("--loop is required (scheme1, scheme2 or kit)");
    const height::LoopKind kind = height::parseLoopKind(args.text("loop"));
    const double mass = args.number("m", height::defaultMass());
    const double kd = args.number("kd", height::defaultInnerGain(mass));
    const double kpFixed = args.number("kp", 1.0);
    const std::string gainText = args.text("gain", "kp");
    if (gainText != "kp" && gainText != "kd")
        throw InputError("--gain must be kp or kd (got " + gainText + ")");
    const bool inKd = gainText == "kd";
    if (kind == height::LoopKind::Kit && inKd)
        throw InputError("--gain kd: the kit loop has no k_d (its inner loop is ssH)");
    const double delay =
        args.number("delay", kind == height::LoopKind::Kit ? height::kKitDelay : 0.0);
    const int order = padeOrder(args, height::kDefaultPadeOrder);
    const bool kit = kind == height::LoopKind::Kit;
    args.requireContext("kp", inKd, "with --gain kd (the fixed k_p while k_d varies)");
    args.requireContext("kd", !inKd && !kit,
                        "to scheme1 and scheme2 while k_p varies (the fixed k_d)");
    args.requireContext("m", !kit, "to scheme1 and scheme2 (the kit's inner loop is ssH)");
    args.requireContext("pade", delay > 0.0, "with a loop delay (--delay > 0, or the kit)");
    args.requireContext("compare", delay > 0.0 && order == 0, "with --pade exact");
    const int points = args.integer("points", kDefaultPoints);
    const rlocus::LocusSign sign =
        args.has("negative") ? rlocus::LocusSign::Negative : rlocus::LocusSign::Positive;

    height::LocusLoop loop;
    double defaultKMax = kDefaultKitKMax;
    nlohmann::json parameters;
    switch (kind) {
    case height::LoopKind::Scheme1:
        loop = inKd ? height::scheme1LocusInKd(kpFixed, mass) : height::scheme1LocusInKp(kd, mass);
        defaultKMax = kBreakawayMultiple * (inKd ? 4.0 * mass * kpFixed : kd / (4.0 * mass));
        parameters = inKd ? nlohmann::json{{"kp", kpFixed}, {"m", mass}}
                          : nlohmann::json{{"kd", kd}, {"m", mass}};
        break;
    case height::LoopKind::Scheme2:
        loop = inKd ? height::scheme2LocusInKd(kpFixed, mass) : height::scheme2LocusInKp(kd, mass);
        defaultKMax =
            kBreakawayMultiple * (inKd ? 2.0 * std::sqrt(mass * kpFixed) : kd * kd / (4.0 * mass));
        parameters = inKd ? nlohmann::json{{"kp", kpFixed}, {"m", mass}}
                          : nlohmann::json{{"kd", kd}, {"m", mass}};
        break;
    case height::LoopKind::Kit:
        loop = height::kitLocus(0.0, 0);
        loop.description = "kit loop k_p ssH (devkit.md)";
        break;
    }
    const double kMax = args.number("kmax", defaultKMax);

    nlohmann::json j;
    j["loop"] = height::loopName(kind);
    j["gain"] = height::gainName(loop.gain);
    j["parameters"] = parameters;
    j["description"] = loop.description;
    j["characteristic"] = loop.characteristic;
    j["delay"] = delay;
    j["open_loop"] = {{"num", polynomialJson(loop.num)}, {"den", polynomialJson(loop.den)}};

    if (delay > 0.0 && order == 0) {
        rlocus::DelayLocusOptions options;
        options.kMax = kMax;
        options.sign = sign;
        options.pointsHint = points;
        options.padeOrders = compareOrders(args);
        const rlocus::DelayLocus locus = rlocus::delayRootLocus(loop.num, loop.den, delay, options);
        j["pade"] = "exact";
        j.update(rlocus::toJson(locus));
        j["asymptotes"] = nullptr; // infinitely many branches: no finite set of asymptotes
    } else {
        lti::Polynomial num = loop.num, den = loop.den;
        std::string warning;
        if (delay > 0.0) {
            const lti::TransferFunction p = lti::pade(delay, order, &warning);
            num = num * p.num;
            den = den * p.den;
            j["pade"] = order;
            j["open_loop_with_pade"] = {{"num", polynomialJson(num)}, {"den", polynomialJson(den)}};
        } else {
            j["pade"] = nullptr;
        }
        rlocus::RootLocusOptions options;
        options.kMax = kMax;
        options.sign = sign;
        options.pointsHint = points;
        const rlocus::RootLocus locus = rlocus::rootLocus(num, den, options);
        j.update(rlocus::toJson(locus));
        if (!warning.empty())
            j["warnings"].push_back(warning);
        const auto all =
            rlocus::boundaryCrossings(num, den, std::numeric_limits<double>::max(), sign);
        j["stability_limit"] =
            all.empty() ? nlohmann::json(nullptr)
                        : nlohmann::json{{"k", all.front().k}, {"omega", all.front().omega}};
        if (delay > 0.0) {
            const rlocus::StabilityLimit exact =
                rlocus::delayStabilityLimit(loop.num, loop.den, delay, sign);
            j["exact_delay_stability_limit"] =
                exact.found ? nlohmann::json{{"k", exact.k}, {"omega", exact.omega}}
                            : nlohmann::json(nullptr);
        }
    }

    if (args.has("json")) {
        writeJson(out, j);
        return 0;
    }
    out << j["description"].get<std::string>() << "\n"
        << "characteristic equation: " << j["characteristic"].get<std::string>() << "\n"
        << "gain varied: " << j["gain"].get<std::string>() << " in [0, " << formatNumber(kMax)
        << "], " << j["branches"].size() << " branches\n";
    for (const auto& b : j["breakaway"])
        out << "  " << b["kind"].get<std::string>() << " at s = " << formatNumber(b["re"])
            << (b["im"].get<double>() != 0.0 ? " + j " + formatNumber(b["im"]) : std::string())
            << ", k = " << formatNumber(b["k"]) << "\n";
    if (j["asymptotes"].is_object() && j["asymptotes"]["count"].get<int>() > 0) {
        out << "  asymptotes: centroid " << formatNumber(j["asymptotes"]["centroid"]) << ", angles";
        for (const auto& a : j["asymptotes"]["angles_deg"])
            out << " " << formatNumber(a) << "";
        out << " deg\n";
    }
    for (const auto& c : j["crossings"])
        out << "  crossing at omega = " << formatNumber(c["omega"])
            << " rad/s, k = " << formatNumber(c["k"]) << "\n";
    if (j.contains("exact_delay_stability_limit") && j["exact_delay_stability_limit"].is_object())
        out << "  stability limit with the exact delay: k = "
            << formatNumber(j["exact_delay_stability_limit"]["k"]) << "\n";
    if (j.contains("stability_limit") && j["stability_limit"].is_object())
        out << "  stability limit: k = " << formatNumber(j["stability_limit"]["k"])
            << " at omega = " << formatNumber(j["stability_limit"]["omega"]) << " rad/s\n";
    for (const auto& w : j["warnings"])
        out << "  warning: " << w.get<std::string>() << "\n";
    return 0;
}

} // namespace

const Command rlocusCommand = {
    "rlocus",
    "root locus of a height loop (scheme1, scheme2, kit), Pade or exact delay",
    "--loop scheme1|scheme2|kit [options] [--json]",
    {
        valueOption("loop", "LOOP", "scheme1 (Fig. 2), scheme2 (Fig. 3) or kit (k_p ssH)"),
        valueOption("gain", "kp|kd", "the varied gain (schemes; default kp)"),
        numberOption("kd", "D",
                     "fixed k_d [N s/m] when k_p varies (default m * 5.81998, ssH's lag)",
                     domains::gain("N s/m")),
        numberOption("kp", "K", "fixed k_p when k_d varies (default 1)", domains::gain()),
        numberOption("m", "M", "mass [kg] (default: the model's parameter file, 0.42)",
                     domains::mass()),
        numberOption("delay", "S", "loop delay [s] (default 0.26 for kit, 0 for the schemes)",
                     domains::delay()),
        numberOption("pade", "N|exact", "the delay as Pade(N) (default 3), or exact",
                     domains::padeOrder().orWord("exact")),
        numberOption("compare", "N,N,...", "with --pade exact: Pade orders to compare (1,2,3,5)",
                     domains::padeOrder().listOf(',')),
        numberOption("kmax", "K", "largest gain (default 20 for kit, 10x the breakaway gain)",
                     positiveUpTo(kMaxKMax)),
        numberOption("points", "N", "at least N gains (default 400)", wholeIn(2, kMaxPoints)),
        flagOption("negative", "0-degree locus (positive feedback)"),
        flagOption("json", "print JSON"),
    },
    &run};

} // namespace ardrone::cli
