#pragma once
/// \file s-plane plot for root loci and pole-zero maps: branches, poles (x), zeros (o), marks,
/// a damping / natural-frequency grid and shaded design-requirement regions. It only draws; a
/// click or a drag along a branch is reported as an s-plane point (the panel asks the core for
/// the gain there).
#include "widgets/plot/plot_widget.h"

#include <complex>
#include <optional>
#include <vector>

class QCPRange;

namespace ardrone::widgets {

class RootLocusPlot : public PlotWidget {
    Q_OBJECT
public:
    using Complex = std::complex<double>;
    /// One branch as real and imaginary parts.
    struct Curve {
        std::vector<double> re, im;
    };

    explicit RootLocusPlot(QWidget* parent = nullptr);

    /// Removes branches, poles, zeros and marks.
    void clearLocus();
    /// Branches of one locus (one legend entry); `width` is the pen width [px].
    void addBranches(const std::vector<Curve>& branches, const QString& name, QColor color = {},
                     Qt::PenStyle style = Qt::SolidLine, double width = Series().lineWidth);
    void addPoles(const std::vector<Complex>& poles, const QString& name, QColor color = {});
    void addZeros(const std::vector<Complex>& zeros, const QString& name, QColor color = {});
    /// One loop of a pole-zero map: poles (x) and zeros (o) in one colour under one legend entry
    /// `name` (the zeros' series is "<name> (zeros)", left out of the legend).
    void addPoleZeroSet(const std::vector<Complex>& poles, const std::vector<Complex>& zeros,
                        const QString& name, QColor color, double markerSize = 11.0);
    /// Special points (breakaways, crossings, closed-loop roots at chosen gains), diamonds unless
    /// `shape` says otherwise; `size` in px.
    void addPoints(const std::vector<Complex>& points, const QString& name, QColor color = {},
                   MarkerShape shape = MarkerShape::Diamond, double size = 10.0);
    /// The closed-loop poles at the current gain (filled squares, replaced on each call).
    void setMarkers(const std::vector<Complex>& poles);
    /// Asymptotes: rays from the centroid at the angles [deg].
    void setAsymptotes(std::optional<double> centroid, const std::vector<double>& anglesDeg);
    /// Shaded regions the poles must avoid: damping below zetaMin (overshoot requirement) and
    /// real part above sigmaMax (settling-time requirement, sigmaMax < 0) [1/s].
    void setRequirements(std::optional<double> zetaMin, std::optional<double> sigmaMax);
    void setGridVisible(bool visible);
    bool gridVisible() const { return m_grid; }
    /// Draws the grid, regions, asymptotes and the edge labels of the points outside the view
    /// again (after the points changed without the view moving).
    void refreshDecoration();
    /// The labels at the edge of the view ("← × −13.9 ± 17.55j") as drawn now.
    QStringList edgeLabelTexts() const { return m_edgeTexts; }
    /// Dotted lines along the real and imaginary axes (off by default).
    void setAxisLinesVisible(bool visible);

    /// Pixel distance within which a press grabs a branch.
    static constexpr double kGrabDistancePx = 10.0;

    /// The points a view should frame: all but those beyond a wide gap in |s| from the rest
    /// (zeros at -5e6 beside poles within |s| < 50), when those are fewer than half. The others
    /// are marked at the edge of the view with their value.
    static std::vector<Complex> pointsToFrame(const std::vector<Complex>& points);

signals:
    /// The user clicked (finished = true) or is dragging (false) at s.
    void pointPicked(std::complex<double> s, bool finished);

protected:
    bool handleMousePress(QPointF pixel, Qt::MouseButton button) override;
    void handleMouseDrag(QPointF pixel) override;
    void handleMouseRelease(QPointF pixel) override;
    void themeChanged() override;
    /// The poles, zeros and points to frame (pointsToFrame), the branches near them, the
    /// imaginary axis.
    std::optional<QRectF> dataExtent() const override;

private:
    /// A text at the edge of the view for a point beyond it; `box` in pixels.
    struct EdgeLabel {
        QPointF at;
        QString text;
        Qt::Alignment alignment;
        QColor color;
        QRectF box;
    };
    void redrawDecoration();
    /// Every pole, zero or point outside the view: a mark at the edge with its value (placed
    /// first, so that the grid's labels give way to them; drawn last, over the grid).
    std::vector<EdgeLabel> edgeLabels(const QCPRange& xr, const QCPRange& yr);
    /// The lowest edge [px] of the markers in view that `box` touches, nullopt when none.
    std::optional<double> markersUnder(const QRectF& box) const;
    std::vector<int> m_branchSeries;
    int m_markerSeries = -1;
    std::optional<double> m_centroid;
    std::vector<double> m_asymptoteAngles;
    std::optional<double> m_zetaMin;
    std::optional<double> m_sigmaMax;
    bool m_grid = true;
    bool m_axisLines = false;
    bool m_redrawing = false;
    QStringList m_edgeTexts;
};

} // namespace ardrone::widgets
