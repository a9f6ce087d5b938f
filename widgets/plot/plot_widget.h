#pragma once
/// \file A plot for every panel: QCustomPlot inside, plain vectors outside. It draws what
/// it is given (series, reference lines, regions, text) and computes nothing about them.
#include "widgets/plot/plot_theme.h"
#include "widgets/plot/plot_types.h"

#include <QPointF>
#include <QRectF>
#include <QStringList>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QAction;
class QCustomPlot;
class QCPLayoutGrid;
class QCPRange;
class QCPAbstractPlottable;
class QCPLayerable;
class QCPTextElement;
class QFontMetrics;
class QLabel;
class QToolBar;
class QToolButton;
class QMenu;

namespace ardrone::widgets {

/// `label` as it fits in `length` px: whole, else its quantity elided before the whole unit
/// ("Imagin… [rad/s]"), else the unit alone.
QString fittedAxisLabel(const AxisLabel& label, const QFontMetrics& metrics, int length);

/// A plot with zoom (wheel; Shift: x only, Ctrl: y only), pan (drag), reset view (button,
/// R / Ctrl+0, double click), legend, axis labels with units, a theme that follows the
/// palette, export to PNG / PDF / SVG at a chosen size and of its series to CSV.
class PlotWidget : public QWidget {
    Q_OBJECT
public:
    explicit PlotWidget(QWidget* parent = nullptr);
    ~PlotWidget() override;

    /// The figure's title; `windowHint` (how to use the plot: "drag to pick") is shown after it
    /// in brackets in the window only, never in an exported figure or a list of figures.
    void setTitle(const QString& title, const QString& windowHint = {});
    QString title() const { return m_title; }
    QString titleHint() const { return m_titleHint; }
    /// The title as drawn in the window: with its hint, elided with "…" where it does not fit.
    QString shownTitle() const;
    /// The full title (with its hint) while the window shows it elided, else empty.
    QString titleToolTip() const;
    /// The file name (without suffix) the export dialog suggests, from what the plot shows
    /// ("experiments-table1-kp2.4"); the panel sets it again when the content changes. Empty:
    /// one made from the title (ExportDialog::suggestedBaseName).
    void setExportName(const QString& baseName);
    QString exportName() const;
    void setAxisLabels(const AxisLabel& x, const AxisLabel& y);
    const AxisLabel& xLabel() const { return m_xLabel; }
    const AxisLabel& yLabel() const { return m_yLabel; }

    /// Series (exported to CSV). addSeries returns the index used by setSeriesData.
    int addSeries(const Series& series);
    void setSeriesData(int index, const std::vector<double>& x, const std::vector<double>& y);
    void setSeriesVisible(int index, bool visible);
    bool seriesVisible(int index) const;
    int seriesCount() const;
    const Series& series(int index) const;
    void clearSeries();

    /// Decoration (not exported to CSV): lines, regions, text in plot coordinates.
    /// An invalid colour means the theme's overlay colour.
    void addStraightLine(QPointF through1, QPointF through2, QColor color = {},
                         Qt::PenStyle style = Qt::DashLine, double width = 1.0);
    void addSegment(QPointF from, QPointF to, QColor color = {}, Qt::PenStyle style = Qt::SolidLine,
                    double width = 1.0);
    void addHorizontalLine(double y, QColor color = {}, Qt::PenStyle style = Qt::DashLine);
    void addVerticalLine(double x, QColor color = {}, Qt::PenStyle style = Qt::DashLine);
    /// A filled closed polygon (drawn behind the series).
    void addRegion(const std::vector<double>& x, const std::vector<double>& y, QColor fill,
                   QColor border = Qt::transparent);
    /// A polyline drawn in the given order (damping grid, circles), not exported.
    void addOverlayCurve(const std::vector<double>& x, const std::vector<double>& y,
                         QColor color = {}, Qt::PenStyle style = Qt::DotLine, double width = 1.0);
    /// `keepClear`: the legend never covers this text (as it never covers data); other texts it
    /// avoids where it can.
    void addText(QPointF at, const QString& text, Qt::Alignment alignment = Qt::AlignCenter,
                 QColor color = {}, bool keepClear = false);
    void clearOverlays();

    /// The view "reset" returns to: fixed ranges, or (nullopt) the data's extent.
    void setHomeRange(std::optional<std::pair<double, double>> x,
                      std::optional<std::pair<double, double>> y);
    /// One unit on x as long as one unit on y (s-plane plots, so damping lines keep angles).
    void setEqualAspect(bool equal);
    void setLegendVisible(bool visible);
    bool legendVisible() const;
    /// The corner the legend prefers. With automatic placement (the default) the legend goes to
    /// a corner of the axis rect where it covers no data point, line or marker (the preferred
    /// corner first, then the one covering the fewest texts); where no corner is free it goes
    /// outside the axes: to the right, or below when the plot is too narrow (MATLAB's
    /// legend('Location','eastoutside')). The same rule runs at every export size.
    void setLegendAlignment(Qt::Alignment alignment);
    void setLegendAutoPlacement(bool automatic);
    /// `width` > 0: the legend always beside the axes, in a column at least `width` px wide, so
    /// plots stacked over one time axis with this same width keep their axes equally wide
    /// whatever their legends say; 0: the automatic placement above.
    void setLegendColumnWidth(int width);
    /// The width [px] the legend with its present entries needs.
    int legendWidthHint() const;
    /// The axes start at least `px` from the figure's left edge (0: where their labels need);
    /// with axesLeftMargin and laidOut, plots stacked over one time axis line up.
    void setMinimumAxesLeftMargin(int px);
    /// The space [px] left of the axes after the last layout.
    int axesLeftMargin() const;
    /// The corner the legend is drawn in after the last layout (inside the axes).
    Qt::Alignment legendAlignment() const;
    /// True when the last layout put the legend outside the axes (beside or below them).
    bool legendOutside() const;
    /// Shows or hides the curves of one legend entry, as a click on the entry does. A hidden
    /// entry leaves the figure: its curves, the decoration it owns (setOverlayOwner), its place
    /// in the legend, the automatic view and every export (picture and CSV); the window's legend
    /// ends with "n hidden: click to show" to bring them back. It stays hidden when the panel
    /// redraws its series (and a workspace keeps it: hiddenEntries()).
    void setLegendEntryShown(const QString& entry, bool shown);
    /// The legend entries hidden (by a click or setHiddenEntries), in the order hidden.
    QStringList hiddenEntries() const { return m_hiddenEntries; }
    /// Hides exactly these entries (others shown), e.g. from a workspace; no signal.
    void setHiddenEntries(const QStringList& entries);
    /// Every legend entry of the series plotted now, shown or hidden, in legend order.
    QStringList legendEntries() const;
    /// Decoration added from now on (lines, regions, texts) belongs to the legend entry `entry`
    /// and hides with it (a flight's identification window); empty: to none.
    void setOverlayOwner(const QString& entry) { m_overlayOwner = entry; }
    void resetView();
    void replot();

    /// Export: format from the file suffix (.png, .pdf, .svg). False and a message on failure.
    bool exportImage(const QString& path, const ExportOptions& options = {},
                     QString* error = nullptr);
    bool exportImage(const QString& path, ExportFormat format, const ExportOptions& options,
                     QString* error = nullptr);
    /// Each series' x and y as two columns headed "<series>: <x axis> [unit]", ...
    QString csvText() const;
    bool exportCsv(const QString& path, QString* error = nullptr) const;

    const PlotTheme& theme() const { return m_theme; }

    /// Plot coordinates <-> pixels of customPlot() (for hit tests and GUI tests).
    QPointF coordToPixel(double x, double y) const;
    QPointF pixelToCoord(QPointF pixel) const;
    QCustomPlot* customPlot() const { return m_plot; }
    QToolBar* toolBar() const { return m_toolBar; }
    /// True when the tool bar is too narrow for its buttons: they are in the "⋯" menu.
    bool toolsFolded() const;
    /// The "⋯" button whose menu holds the tools of a narrow plot.
    QToolButton* toolsMenuButton() const { return m_toolsMenuButton; }

    QAction* resetViewAction() const { return m_resetAction; }
    QAction* legendAction() const { return m_legendAction; }
    QAction* exportImageAction() const { return m_exportAction; }
    QAction* exportCsvAction() const { return m_csvAction; }

public slots:
    /// The export dialog (ExportDialog: file, format, size, background), the figure chosen
    /// first or the data as CSV.
    void exportImageInteractive();
    void exportCsvInteractive();
    void copyImageToClipboard();

signals:
    /// A left click without drag at plot coordinates (x, y).
    void clicked(double x, double y);
    /// The visible range changed (zoom, pan, reset).
    void viewChanged();
    /// The user showed or hid curves (a legend click, the hidden entries' menu).
    void legendEntriesToggled();
    /// The hidden entries changed (by the user or setHiddenEntries, e.g. from a workspace).
    void hiddenEntriesChanged();
    /// The figure was laid out (axes and legend placed), before it is drawn.
    void laidOut();

protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    /// For subclasses that handle a press themselves (return true to take the gesture).
    virtual bool handleMousePress(QPointF /*pixel*/, Qt::MouseButton /*button*/) { return false; }
    virtual void handleMouseDrag(QPointF /*pixel*/) {}
    virtual void handleMouseRelease(QPointF /*pixel*/) {}
    /// Called after the theme changed (subclasses recolour their own decoration).
    virtual void themeChanged() {}
    /// The box [plot coordinates] "reset view" fits without a home range: by default every
    /// finite point of the visible series; nullopt without data.
    virtual std::optional<QRectF> dataExtent() const;
    /// True when `area` [px] covers a data point, a line segment or marker of a visible series,
    /// or a keep-clear text.
    bool coversData(const QRectF& area) const;

private:
    struct SeriesEntry;
    struct OverlayEntry;
    void applyTheme(const PlotTheme& theme);
    void styleSeries(SeriesEntry& entry);
    void styleOverlay(OverlayEntry& entry);
    /// Adds a decoration owned by m_overlayOwner (hidden with it).
    void pushOverlay(OverlayEntry& entry);
    void updateAspect();
    void buildToolBar();
    /// The tool buttons, or the "⋯" menu button when they do not fit the tool bar's width.
    void fitToolButtons();
    /// The title fitted to `width` [px] as m_titleFit says.
    void fitTitle(int width);
    /// Each axis label fitted (fittedAxisLabel) to the room around its axis, once laid out.
    void fitAxisLabels();
    /// The title's text element, null without a title.
    QCPTextElement* titleElement() const;
    /// The title with its hint in brackets.
    QString windowTitleText() const;
    /// The export dialog with the figure (or with `csv`, the data) chosen; writes the file.
    void exportInteractive(bool csv);
    void showContextMenu(const QPoint& position);
    void updateCursorReadout(QPointF pixel);
    enum class LegendPlace { Inside, Right, Below };
    /// What the legend's place depends on; the place is decided again when it changes.
    struct LegendKey {
        QSize viewport;
        quint64 revision = 0;
        double xLower = 0.0, xUpper = 0.0, yLower = 0.0, yUpper = 0.0;
        bool operator==(const LegendKey& other) const;
    };
    LegendKey currentLegendKey() const;
    /// After each layout: the legend to a free corner or outside the axes; tick counts fitted.
    void placeLegend();
    void moveLegendInside();
    void moveLegendOutside(LegendPlace place);
    /// Lays the plot out again (QCustomPlot's three update phases) after a change of layout.
    void relayout();
    /// The place of the legend and the view before it moved.
    struct LegendView {
        LegendPlace place;
        std::pair<double, double> x, y;
    };
    /// relayout() after the legend moved; with equal aspect the view `before` fitted to the new
    /// axis rect.
    void relayoutForLegend(const LegendView& before);
    /// `x` and `y` with one widened so one unit is as long on both axes in the axis rect.
    std::pair<QCPRange, QCPRange> equalAspectRanges(const QCPRange& x, const QCPRange& y) const;
    void setViewRanges(const QCPRange& x, const QCPRange& y);
    /// The corner where the legend covers no data (fewest texts first), nullopt when none is.
    /// Tries the legend in each corner; leaves it in the one it picks.
    std::optional<Qt::Alignment> freeLegendCorner();
    /// How many of the other texts `area` [px] covers.
    int coveredTexts(const QRectF& area) const;
    /// Fewer ticks where their labels would touch (the count follows the axis length).
    void fitTickCounts();
    /// The legend entry under `pixel`, or null.
    QCPAbstractPlottable* legendEntryAt(QPointF pixel) const;
    /// The legend entry that shows and hides `series`.
    static QString legendEntryOf(const Series& series);
    /// The legend again from the series: the shown entries in order, then (in the window, not
    /// in an export) the item that brings the hidden ones back.
    void refreshLegendItems();
    /// Curves and owned decoration shown or hidden as m_hiddenEntries says.
    void applyHiddenEntries();
    /// The item "n hidden: click to show" under `pixel`.
    bool hiddenItemAt(QPointF pixel) const;
    /// The menu of the hidden entries (each shows its curves) and "Show all".
    void showHiddenEntriesMenu(QPointF pixel);
    /// After curves were shown or hidden: the automatic view follows them.
    void visibilityChanged();

    QCustomPlot* m_plot = nullptr;
    QToolBar* m_toolBar = nullptr;
    QLabel* m_cursorLabel = nullptr;
    QAction* m_resetAction = nullptr;
    QAction* m_legendAction = nullptr;
    QAction* m_exportAction = nullptr;
    QAction* m_csvAction = nullptr;
    QAction* m_copyAction = nullptr;
    QList<QAction*> m_toolButtonActions; ///< the tool bar's buttons (hidden while folded)
    QToolButton* m_toolsMenuButton = nullptr;
    QAction* m_toolsMenuAction = nullptr;
    QString m_title;
    QString m_titleHint;
    bool m_titleElided = false;
    /// In the window the title (with its hint) is elided to one line; in an export the title
    /// alone is broken into lines (a file has no tooltip).
    enum class TitleFit { Elide, Wrap };
    TitleFit m_titleFit = TitleFit::Elide;
    QString m_exportName;
    AxisLabel m_xLabel;
    AxisLabel m_yLabel;
    PlotTheme m_theme;
    std::vector<SeriesEntry> m_series;
    std::vector<OverlayEntry> m_overlays;
    int m_nextColorSlot = 0;
    std::optional<std::pair<double, double>> m_homeX;
    std::optional<std::pair<double, double>> m_homeY;
    bool m_equalAspect = false;
    bool m_viewIsHome = true; ///< the view is resetView()'s (not panned or zoomed since)
    Qt::Alignment m_preferredLegendCorner = Qt::AlignTop | Qt::AlignRight;
    bool m_autoLegend = true;
    int m_legendColumnWidth = 0;           ///< setLegendColumnWidth
    QCPLayoutGrid* m_legendSlot = nullptr; ///< holds the legend outside the axes, else null
    LegendPlace m_legendPlace = LegendPlace::Inside;
    std::optional<LegendKey> m_legendKey;
    quint64 m_layoutRevision = 0; ///< bumped by every change that can move the legend
    bool m_placingLegend = false;
    QStringList m_hiddenEntries;                   ///< legend entries hidden by a click
    QString m_overlayOwner;                        ///< legend entry of the decoration added now
    bool m_exporting = false;                      ///< drawing an export: no "n hidden" legend item
    bool m_hiddenPress = false;                    ///< a press landed on the "n hidden" legend item
    QCPAbstractPlottable* m_legendPress = nullptr; ///< the entry a press landed on
    bool m_applyingAspect = false;
    bool m_subclassGesture = false;
    QPointF m_pressPixel;
    bool m_pressed = false;
};

} // namespace ardrone::widgets
