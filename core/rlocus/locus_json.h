#pragma once
/// \file Root loci as JSON (command line, reports): branches as arrays of {"k", "re", "im"},
/// "breakaway" [{"k", "re", "im", "kind", "multiplicity"}], "asymptotes" {"count", "centroid",
/// "angles_deg"}, "crossings" [{"k", "omega"} (+ "theta" when discrete)]; NaN becomes null.
#include "core/rlocus/delay_locus.h"
#include "core/rlocus/root_locus.h"

#include <nlohmann/json_fwd.hpp>

namespace ardrone::rlocus {

nlohmann::json branchesToJson(const std::vector<Branch>& branches);
nlohmann::json breakawaysToJson(const std::vector<Breakaway>& breakaways);
nlohmann::json asymptotesToJson(const Asymptotes& asymptotes);
nlohmann::json crossingsToJson(const std::vector<Crossing>& crossings, bool discrete = false);
nlohmann::json complexVectorToJson(const std::vector<Complex>& values); ///< [{"re","im"}]

/// Everything of a rational locus (also "poles", "zeros", "k_max", "sign", "domain",
/// "step_bound", "warnings").
nlohmann::json toJson(const RootLocus& locus);
/// The exact-delay locus: branches, breakaway, crossings, "stability_limit" {"k","omega"} or
/// null, "pade_comparison" [{"order", "crossing", "relative_gain_error", "warnings"}].
nlohmann::json toJson(const DelayLocus& locus);

} // namespace ardrone::rlocus
