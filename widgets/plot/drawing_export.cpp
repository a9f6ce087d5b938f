#include "widgets/plot/drawing_export.h"

#include "widgets/plot/export_dialog.h"

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QPainter>
#include <QPdfWriter>
#include <QStyle>
#include <QSvgGenerator>
#include <QWidget>

#include <algorithm>

namespace ardrone::widgets {

namespace {

/// Screen pixels per inch the export sizes assume (PDF points: 72 per inch).
constexpr int kDotsPerInch = 96;

/// Paints `widget` scaled into `target` (uniformly, centred) on `background`.
void paintScaled(QPainter& painter, QWidget* widget, QSizeF target, const QColor& background)
{
    painter.fillRect(QRectF(QPointF(0.0, 0.0), target), background);
    const QSizeF source = widget->size();
    const double scale =
        std::min(target.width() / source.width(), target.height() / source.height());
    painter.translate((target.width() - source.width() * scale) / 2.0,
                      (target.height() - source.height() * scale) / 2.0);
    painter.scale(scale, scale);
    painter.setRenderHint(QPainter::Antialiasing);
    widget->render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
}

} // namespace

bool exportFormatFromPath(const QString& path, ExportFormat* format, QString* error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("png"))
        *format = ExportFormat::Png;
    else if (suffix == QLatin1String("pdf"))
        *format = ExportFormat::Pdf;
    else if (suffix == QLatin1String("svg"))
        *format = ExportFormat::Svg;
    else {
        if (error)
            *error = QObject::tr("%1: unknown figure format '.%2' (use .png, .pdf or .svg)")
                         .arg(path, suffix);
        return false;
    }
    return true;
}

void prepareSvgGenerator(QSvgGenerator& generator, const QString& path, int width, int height,
                         const QString& title)
{
    generator.setFileName(path);
    generator.setSize(QSize(width, height));
    generator.setViewBox(QRect(0, 0, width, height));
    generator.setResolution(kDotsPerInch);
    generator.setTitle(title);
    generator.setDescription(QStringLiteral("AR.Drone Lab Workbench figure"));
}

bool exportDrawing(QWidget* widget, const QString& title, const QString& path,
                   const ExportOptions& options, QString* error)
{
    ExportFormat format = ExportFormat::Png;
    if (!exportFormatFromPath(path, &format, error))
        return false;
    if (options.width <= 0 || options.height <= 0 || !(options.scale > 0.0) ||
        widget->width() <= 0 || widget->height() <= 0) {
        if (error)
            *error = QObject::tr("%1: figure size %2 x %3 px is not positive")
                         .arg(path)
                         .arg(options.width)
                         .arg(options.height);
        return false;
    }
    // A light export of a dark screen: the widget paints from the standard (light) palette.
    const bool hadPalette = widget->testAttribute(Qt::WA_SetPalette);
    const QPalette screenPalette = widget->palette();
    if (options.lightTheme)
        widget->setPalette(QApplication::style()->standardPalette());
    // On white for reports (as plots export), else on the screen's window colour.
    const QColor background =
        options.lightTheme ? QColor(Qt::white) : widget->palette().color(QPalette::Window);
    const QSizeF size(options.width, options.height);
    bool ok = false;
    switch (format) {
    case ExportFormat::Png: {
        QImage image(QSize(int(options.width * options.scale), int(options.height * options.scale)),
                     QImage::Format_ARGB32);
        image.setDevicePixelRatio(options.scale);
        {
            QPainter painter(&image);
            paintScaled(painter, widget, size, background);
        }
        ok = image.save(path);
        break;
    }
    case ExportFormat::Pdf: {
        QPdfWriter writer(path);
        writer.setTitle(title);
        writer.setCreator(QStringLiteral("AR.Drone Lab Workbench"));
        writer.setResolution(kDotsPerInch);
        writer.setPageSize(QPageSize(QSizeF(options.width, options.height) * 72.0 / kDotsPerInch,
                                     QPageSize::Point));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter painter;
        if (painter.begin(&writer)) {
            paintScaled(painter, widget, size, background);
            ok = painter.end();
        }
        break;
    }
    case ExportFormat::Svg: {
        QSvgGenerator generator;
        prepareSvgGenerator(generator, path, options.width, options.height, title);
        QPainter painter;
        if (painter.begin(&generator)) {
            paintScaled(painter, widget, size, background);
            ok = painter.end();
        }
        break;
    }
    }
    if (options.lightTheme)
        widget->setPalette(hadPalette ? screenPalette : QPalette());
    ok = ok && QFileInfo(path).size() > 0;
    if (!ok && error)
        *error = QObject::tr("%1: could not write the figure (check the folder exists and is "
                             "writable)")
                     .arg(path);
    return ok;
}

void addDrawingExport(QWidget* widget, const QString& title)
{
    auto* action = new QAction(QObject::tr("Export figure…"), widget);
    action->setToolTip(QObject::tr("Save this drawing as PNG, PDF or SVG at a chosen size"));
    QObject::connect(action, &QAction::triggered, widget, [widget, title] {
        ExportDialog dialog(ExportDialog::suggestedBaseName(title), widget->size(), widget);
        if (dialog.exec() != QDialog::Accepted)
            return;
        QString error;
        if (!exportDrawing(widget, title, dialog.filePath(), dialog.options(), &error))
            QMessageBox::warning(widget, QObject::tr("Export figure"), error);
    });
    widget->addAction(action);
    widget->setContextMenuPolicy(Qt::ActionsContextMenu);
}

} // namespace ardrone::widgets
