#include "app/report/report_figures.h"

#include "core/common/error.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QDir>
#include <QToolBar>
#include <qcustomplot.h>

#include <utility>

namespace ardrone::report {

FigureRenderer::FigureRenderer(QString directory) : m_directory(std::move(directory)) {}

RenderedFigure FigureRenderer::render(const std::string& name, const std::string& caption,
                                      const std::function<void(widgets::PlotWidget&)>& draw,
                                      int height) const
{
    widgets::PlotWidget plot;
    return exportPlot(
        plot, name, caption, [&] { draw(plot); }, height);
}

RenderedFigure
FigureRenderer::renderSPlane(const std::string& name, const std::string& caption,
                             const std::function<void(widgets::RootLocusPlot&)>& draw,
                             int height) const
{
    widgets::RootLocusPlot plot;
    return exportPlot(
        plot, name, caption, [&] { draw(plot); }, height);
}

RenderedFigure FigureRenderer::exportPlot(widgets::PlotWidget& plot, const std::string& name,
                                          const std::string& caption,
                                          const std::function<void()>& draw, int height) const
{
    RenderedFigure figure;
    figure.name = name;
    figure.caption = caption;
    const QString stem = QDir(m_directory).filePath(QString::fromStdString(name));
    figure.pngPath = stem + QStringLiteral(".png");
    figure.svgPath = stem + QStringLiteral(".svg");

    plot.toolBar()->hide();
    // Lay the axes out at the export size so the home view is computed for it.
    plot.customPlot()->setViewport(QRect(0, 0, kFigureWidth, height));
    draw();
    // Lay out with the title and labels first: the home view and the s-plane grid's labels are
    // placed in pixels of the final axes.
    plot.customPlot()->replot();
    plot.resetView();

    widgets::ExportOptions options;
    options.width = kFigureWidth;
    options.height = height;
    options.scale = kFigureScale;
    options.lightTheme = true;
    QString error;
    if (!plot.exportImage(figure.pngPath, widgets::ExportFormat::Png, options, &error))
        throw ComputationError("figure " + name + ": " + error.toStdString());
    options.scale = 1.0;
    if (!plot.exportImage(figure.svgPath, widgets::ExportFormat::Svg, options, &error))
        throw ComputationError("figure " + name + ": " + error.toStdString());
    if (!figure.image.load(figure.pngPath))
        throw ComputationError("figure " + name + ": cannot read back " +
                               figure.pngPath.toStdString());
    return figure;
}

} // namespace ardrone::report
