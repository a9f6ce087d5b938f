// PlotWidget: the figure as PNG / PDF / SVG at a chosen size or on the clipboard, and the
// exported series as CSV (core/io/csv_writer.h: RFC 4180 quoting, shortest round-trip numbers).
#include "widgets/plot/plot_widget.h"

#include "core/io/csv_writer.h"
#include "widgets/plot/drawing_export.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget_private.h"

#include <QApplication>
#include <QClipboard>
#include <QFileInfo>
#include <QMessageBox>
#include <QSaveFile>
#include <QSvgGenerator>

#include <qcustomplot.h>

#include <algorithm>

namespace ardrone::widgets {

bool PlotWidget::exportImage(const QString& path, const ExportOptions& options, QString* error)
{
    ExportFormat format = ExportFormat::Png;
    return exportFormatFromPath(path, &format, error) && exportImage(path, format, options, error);
}

bool PlotWidget::exportImage(const QString& path, ExportFormat format, const ExportOptions& options,
                             QString* error)
{
    if (options.width <= 0 || options.height <= 0 || !(options.scale > 0.0)) {
        if (error)
            *error = tr("%1: figure size %2 x %3 px is not positive")
                         .arg(path)
                         .arg(options.width)
                         .arg(options.height);
        return false;
    }
    const PlotTheme screenTheme = m_theme;
    const bool switchTheme = options.lightTheme && m_theme.isDark;
    if (switchTheme)
        applyTheme(PlotTheme::light());
    m_titleFit = TitleFit::Wrap; // the title alone (no window hint), all of it
    fitTitle(options.width);
    m_exporting = true; // the figure is what is shown: no "n hidden" line in its legend
    refreshLegendItems();
    bool ok = false;
    switch (format) {
    case ExportFormat::Png:
        ok = m_plot->savePng(path, options.width, options.height, options.scale);
        break;
    case ExportFormat::Pdf:
        ok = m_plot->savePdf(path, options.width, options.height, QCP::epNoCosmetic,
                             QStringLiteral("AR.Drone Lab Workbench"), m_title);
        break;
    case ExportFormat::Svg: {
        QSvgGenerator generator;
        prepareSvgGenerator(generator, path, options.width, options.height, m_title);
        QCPPainter painter;
        if (painter.begin(&generator)) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            m_plot->toPainter(&painter, options.width, options.height);
            ok = painter.end();
        }
        ok = ok && QFileInfo(path).size() > 0;
        break;
    }
    }
    if (switchTheme)
        applyTheme(screenTheme);
    m_titleFit = TitleFit::Elide;
    fitTitle(m_plot->width());
    m_exporting = false;
    refreshLegendItems();
    // The export laid the plot out (legend, ticks) at its own size: back to the screen's.
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    if (!ok && error)
        *error = tr("%1: could not write the figure (check the folder exists and is writable)")
                     .arg(path);
    return ok;
}

QString PlotWidget::csvText() const
{
    io::CsvWriter csv;
    std::size_t rows = 0;
    std::vector<const Series*> exported;
    for (const SeriesEntry& entry : m_series) {
        // A hidden curve is not part of the figure, nor of its data.
        if (!entry.spec.exported || !entry.plottable->visible())
            continue;
        exported.push_back(&entry.spec);
        const QString name =
            entry.spec.name.isEmpty() ? tr("series %1").arg(exported.size()) : entry.spec.name;
        csv.text((name + ": " + m_xLabel.text()).toStdString());
        csv.text((name + ": " + m_yLabel.text()).toStdString());
        rows = std::max(rows, std::min(entry.spec.x.size(), entry.spec.y.size()));
    }
    csv.endRow();
    for (std::size_t row = 0; row < rows; ++row) {
        for (const Series* series : exported) {
            if (row < std::min(series->x.size(), series->y.size()))
                csv.number(series->x[row]).number(series->y[row]);
            else
                csv.blank().blank();
        }
        csv.endRow();
    }
    return QString::fromStdString(csv.take());
}

bool PlotWidget::exportCsv(const QString& path, QString* error) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        if (error)
            *error = tr("%1: cannot open for writing (%2)").arg(path, file.errorString());
        return false;
    }
    file.write(csvText().toUtf8());
    if (!file.commit()) {
        if (error)
            *error = tr("%1: could not write (%2)").arg(path, file.errorString());
        return false;
    }
    return true;
}

void PlotWidget::exportImageInteractive()
{
    exportInteractive(false);
}

void PlotWidget::exportCsvInteractive()
{
    exportInteractive(true);
}

void PlotWidget::exportInteractive(bool csv)
{
    ExportDialog dialog(exportName(), size(), this);
    dialog.offerCsv(csv);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QString error;
    if (dialog.csvChosen()) {
        if (!exportCsv(dialog.filePath(), &error))
            QMessageBox::warning(this, tr("Export data"), error);
    } else if (!exportImage(dialog.filePath(), dialog.options(), &error)) {
        QMessageBox::warning(this, tr("Export figure"), error);
    }
}

void PlotWidget::copyImageToClipboard()
{
    QApplication::clipboard()->setPixmap(m_plot->toPixmap());
}

} // namespace ardrone::widgets
