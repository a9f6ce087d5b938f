#pragma once
/// \file What each plot of a workspace shows (field "plots"): the legend entries the user hid,
/// per plot, so that "only k_p 2.4" is the same figure after reopening:
///     "plots": {"hiddenCurves": {"experiments": ["Table 1 row 1, k_p 0.5 (kit)", ...]}}
/// Plot names and entries are the panels' (at most kMaxWorkspacePlots plots, each at most
/// kMaxWorkspaceHiddenCurves entries); an entry no longer plotted is kept and does nothing.
#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace ardrone::io {

class WorkspaceSection;

constexpr std::size_t kMaxWorkspacePlots = 64;
constexpr std::size_t kMaxWorkspaceHiddenCurves = 256;

struct PlotViewsWorkspace {
    /// Plot name -> the legend entries hidden on it (no empty lists).
    std::map<std::string, std::vector<std::string>> hiddenCurves;
};

nlohmann::json plotViewsToJson(const PlotViewsWorkspace& views);
/// Validates as the rest of the workspace: InputError naming the field path.
PlotViewsWorkspace readPlotViews(const WorkspaceSection& section);

bool operator==(const PlotViewsWorkspace& a, const PlotViewsWorkspace& b);
inline bool operator!=(const PlotViewsWorkspace& a, const PlotViewsWorkspace& b)
{
    return !(a == b);
}

} // namespace ardrone::io
