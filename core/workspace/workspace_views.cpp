#include "core/workspace/workspace_views.h"

#include "core/workspace/workspace_section.h"

#include <nlohmann/json.hpp>

namespace ardrone::io {

nlohmann::json plotViewsToJson(const PlotViewsWorkspace& views)
{
    nlohmann::json hidden = nlohmann::json::object();
    for (const auto& [plot, entries] : views.hiddenCurves)
        if (!entries.empty())
            hidden[plot] = entries;
    return {{"hiddenCurves", hidden}};
}

PlotViewsWorkspace readPlotViews(const WorkspaceSection& s)
{
    s.onlyKeys({"hiddenCurves"});
    PlotViewsWorkspace views;
    const nlohmann::json* hidden = s.object("hiddenCurves");
    if (!hidden)
        return views;
    if (hidden->size() > kMaxWorkspacePlots)
        s.refuse("hiddenCurves",
                 "an object of at most " + std::to_string(kMaxWorkspacePlots) + " plots", *hidden);
    const WorkspaceSection plots = s.child("hiddenCurves");
    for (const auto& item : hidden->items()) {
        std::vector<std::string> entries;
        plots.textArray(item.key(), entries, kMaxWorkspaceHiddenCurves);
        plots.checkedText(item.key(), nlohmann::json(item.key())); // the name's length
        if (!entries.empty())
            views.hiddenCurves[item.key()] = std::move(entries);
    }
    return views;
}

bool operator==(const PlotViewsWorkspace& a, const PlotViewsWorkspace& b)
{
    return a.hiddenCurves == b.hiddenCurves;
}

} // namespace ardrone::io
