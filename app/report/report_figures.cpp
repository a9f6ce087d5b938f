#include "app/report/report_figures.h"

#include "core/common/error.h"
#include "core/io/output_file.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QDir>
#include <QFile>
#include <QToolBar>
#include <qcustomplot.h>

#include <fcntl.h>
#include <unistd.h>

#include <utility>

namespace ardrone::report {

namespace {

/// An exported figure must end as its format ends (PNG's IEND chunk, SVG's closing tag): the
/// plot library does not tell a write cut short by a full disk from a complete one.
void checkWritten(bool exported, const QString& path, const QByteArray& ending)
{
    QFile file(path);
    bool complete = exported && file.open(QIODevice::ReadOnly) && file.size() > ending.size() &&
                    file.seek(file.size() - 64 > 0 ? file.size() - 64 : 0);
    complete = complete && file.readAll().contains(ending);
    if (!complete)
        throw InputError("cannot write file '" + path.toStdString() +
                         "': " + io::writeFailureReason(path.toStdString()));
}

/// libpng reports a failed write (a full disk) on stderr itself ("libpng error: Write Error"),
/// past Qt's message handler; while a PNG is saved stderr goes to /dev/null (the failure is
/// reported once, by checkWritten).
class StderrMuted {
public:
    StderrMuted() : m_saved(::dup(STDERR_FILENO))
    {
        const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (m_saved >= 0 && null >= 0)
            ::dup2(null, STDERR_FILENO);
        if (null >= 0)
            ::close(null);
    }
    ~StderrMuted()
    {
        if (m_saved < 0)
            return;
        ::dup2(m_saved, STDERR_FILENO);
        ::close(m_saved);
    }
    StderrMuted(const StderrMuted&) = delete;
    StderrMuted& operator=(const StderrMuted&) = delete;

private:
    int m_saved;
};

bool exportMuted(widgets::PlotWidget& plot, const QString& path, widgets::ExportFormat format,
                 const widgets::ExportOptions& options)
{
    const StderrMuted muted;
    QString error;
    return plot.exportImage(path, format, options, &error);
}

FigureInspector& figureInspector()
{
    static FigureInspector inspector;
    return inspector;
}

} // namespace

void FigureRenderer::setInspector(FigureInspector inspector)
{
    figureInspector() = std::move(inspector);
}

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
    checkWritten(exportMuted(plot, figure.pngPath, widgets::ExportFormat::Png, options),
                 figure.pngPath, QByteArrayLiteral("IEND"));
    options.scale = 1.0;
    checkWritten(exportMuted(plot, figure.svgPath, widgets::ExportFormat::Svg, options),
                 figure.svgPath, QByteArrayLiteral("</svg>"));
    if (figureInspector()) {
        plot.customPlot()->replot(); // the export's layout: the legend where the files have it
        figureInspector()(name, plot);
    }
    if (!figure.image.load(figure.pngPath))
        throw ComputationError("figure " + name + ": cannot read back " +
                               figure.pngPath.toStdString());
    return figure;
}

} // namespace ardrone::report
