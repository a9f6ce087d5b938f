#include "core/rlocus/locus_json.h"

#include <nlohmann/json.hpp>

namespace ardrone::rlocus {

nlohmann::json branchesToJson(const std::vector<Branch>& branches)
{
    nlohmann::json list = nlohmann::json::array();
    for (const Branch& b : branches) {
        nlohmann::json points = nlohmann::json::array();
        for (const LocusPoint& p : b.points)
            points.push_back({{"k", p.k}, {"re", p.root.real()}, {"im", p.root.imag()}});
        list.push_back(std::move(points));
    }
    return list;
}

nlohmann::json breakawaysToJson(const std::vector<Breakaway>& breakaways)
{
    nlohmann::json list = nlohmann::json::array();
    for (const Breakaway& b : breakaways)
        list.push_back({{"k", b.k},
                        {"re", b.point.real()},
                        {"im", b.point.imag()},
                        {"kind", kindName(b.kind)},
                        {"multiplicity", b.multiplicity}});
    return list;
}

nlohmann::json asymptotesToJson(const Asymptotes& a)
{
    nlohmann::json j = {{"count", a.count}, {"angles_deg", a.anglesDeg}};
    j["centroid"] = a.count > 0 ? nlohmann::json(a.centroid) : nlohmann::json(nullptr);
    return j;
}

nlohmann::json crossingsToJson(const std::vector<Crossing>& crossings, bool discrete)
{
    nlohmann::json list = nlohmann::json::array();
    for (const Crossing& c : crossings) {
        nlohmann::json j = {{"k", c.k}, {"omega", c.omega}};
        if (discrete)
            j["theta"] = c.theta;
        list.push_back(std::move(j));
    }
    return list;
}

nlohmann::json complexVectorToJson(const std::vector<Complex>& values)
{
    nlohmann::json list = nlohmann::json::array();
    for (const Complex& z : values)
        list.push_back({{"re", z.real()}, {"im", z.imag()}});
    return list;
}

nlohmann::json toJson(const RootLocus& locus)
{
    const bool discrete = locus.domain == TimeDomain::Discrete;
    nlohmann::json j;
    j["sign"] = signName(locus.sign);
    j["domain"] = domainName(locus.domain);
    if (discrete)
        j["sample_time"] = locus.sampleTime;
    j["k_max"] = locus.kMax;
    j["step_bound"] = locus.stepBound;
    j["poles"] = complexVectorToJson(locus.poles);
    j["zeros"] = complexVectorToJson(locus.zeros);
    j["branches"] = branchesToJson(locus.branches);
    j["breakaway"] = breakawaysToJson(locus.breakaways);
    j["asymptotes"] = asymptotesToJson(locus.asymptotes);
    j["crossings"] = crossingsToJson(locus.crossings, discrete);
    j["warnings"] = locus.warnings;
    return j;
}

nlohmann::json toJson(const DelayLocus& locus)
{
    nlohmann::json j;
    j["sign"] = signName(locus.sign);
    j["domain"] = domainName(TimeDomain::Continuous);
    j["k_max"] = locus.kMax;
    j["delay"] = locus.delay;
    j["region_radius"] = locus.regionRadius;
    j["tracking_pade_order"] = locus.trackingOrder;
    j["branches"] = branchesToJson(locus.branches);
    j["breakaway"] = breakawaysToJson(locus.breakaways);
    j["crossings"] = crossingsToJson(locus.crossings);
    j["stability_limit"] =
        locus.stabilityLimit.found
            ? nlohmann::json{{"k", locus.stabilityLimit.k}, {"omega", locus.stabilityLimit.omega}}
            : nlohmann::json(nullptr);
    nlohmann::json comparison = nlohmann::json::array();
    for (const PadeComparison& p : locus.pade) {
        nlohmann::json c = {{"order", p.order}, {"warnings", p.locus.warnings}};
        c["crossing"] = p.hasCrossing ? nlohmann::json{{"k", p.firstCrossing.k},
                                                       {"omega", p.firstCrossing.omega}}
                                      : nlohmann::json(nullptr);
        c["relative_gain_error"] = p.hasCrossing && locus.stabilityLimit.found
                                       ? nlohmann::json(p.relativeGainError)
                                       : nlohmann::json(nullptr);
        comparison.push_back(std::move(c));
    }
    j["pade_comparison"] = comparison;
    j["warnings"] = locus.warnings;
    return j;
}

} // namespace ardrone::rlocus
