#pragma once
/// \file Figures of the lab report, drawn offscreen by widgets::PlotWidget and exported by its
/// own PNG/SVG export (no export code here). Needs a QApplication (the offscreen platform works).
#include "widgets/plot/plot_types.h"

#include <QImage>
#include <QString>

#include <functional>
#include <string>

namespace ardrone::widgets {
class PlotWidget;
class RootLocusPlot;
} // namespace ardrone::widgets

namespace ardrone::report {

/// One exported figure.
struct RenderedFigure {
    std::string name;    ///< file stem: figures/<name>.png and .svg
    std::string caption; ///< shown under the figure in the PDF
    QString pngPath, svgPath;
    QImage image; ///< the PNG, for embedding in the PDF
};

/// Picture size of every figure [px at 96 dpi]; the PNG has kFigureScale times as many pixels
/// (sharp when printed).
constexpr int kFigureWidth = 720;
constexpr int kFigureHeight = 420;
constexpr double kFigureScale = 2.0;

/// Called with every figure's plot once it is exported, laid out at the export size (GUI tests
/// check its legend); empty by default.
using FigureInspector = std::function<void(const std::string& name, widgets::PlotWidget& plot)>;

class FigureRenderer {
public:
    /// Sets the inspector of every FigureRenderer (process-wide; tests only).
    static void setInspector(FigureInspector inspector);

    /// Figures are written into `directory` (which must exist).
    explicit FigureRenderer(QString directory);

    /// Builds a PlotWidget, lets `draw` fill it (series, labels, decoration, home range), resets
    /// the view and exports PNG and SVG. Throws ComputationError naming the file on failure.
    RenderedFigure render(const std::string& name, const std::string& caption,
                          const std::function<void(widgets::PlotWidget&)>& draw,
                          int height = kFigureHeight) const;
    /// The same with an s-plane plot (widgets::RootLocusPlot: damping grid, poles x, zeros o).
    RenderedFigure renderSPlane(const std::string& name, const std::string& caption,
                                const std::function<void(widgets::RootLocusPlot&)>& draw,
                                int height = kFigureHeight) const;

private:
    /// Draws into `plot` (by `draw`) at the export size and exports it.
    RenderedFigure exportPlot(widgets::PlotWidget& plot, const std::string& name,
                              const std::string& caption, const std::function<void()>& draw,
                              int height) const;
    QString m_directory;
};

} // namespace ardrone::report
