#pragma once
/// \file Export of painted figures that are not plots (the block diagrams, the rotor layout):
/// the widget paints itself into a PNG, PDF or SVG file, as plots do.
#include "widgets/plot/plot_types.h"

#include <QString>

class QSvgGenerator;
class QWidget;

namespace ardrone::widgets {

/// The format of a figure file from its suffix (.png, .pdf, .svg); false and a message naming
/// the path otherwise.
bool exportFormatFromPath(const QString& path, ExportFormat* format, QString* error = nullptr);

/// Points `generator` at `path`: width x height px at 96 dpi, titled, described as a workbench
/// figure (plots and drawings alike).
void prepareSvgGenerator(QSvgGenerator& generator, const QString& path, int width, int height,
                         const QString& title);

/// Saves `widget` as drawn, scaled uniformly into options.width x options.height (centred), on
/// white with the standard light palette when options.lightTheme; the format follows the
/// suffix.
bool exportDrawing(QWidget* widget, const QString& title, const QString& path,
                   const ExportOptions& options, QString* error = nullptr);

/// Adds "Export figure…" (PNG, PDF, SVG at a chosen size) to the widget's context menu.
void addDrawingExport(QWidget* widget, const QString& title);

} // namespace ardrone::widgets
