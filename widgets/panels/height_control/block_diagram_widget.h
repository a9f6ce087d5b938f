#pragma once
/// \file The block diagram of height scheme 1 (Fig. 2) or scheme 2 (Fig. 3), drawn with
/// QPainter: summing junctions, gain / PD / plant blocks with the current numbers, arrows and
/// signal names. Colours follow the palette (light / dark).
#include <QWidget>

namespace ardrone::widgets {

class BlockDiagramWidget : public QWidget {
    Q_OBJECT
public:
    explicit BlockDiagramWidget(QWidget* parent = nullptr);

    /// 1 = Fig. 2 (k_p, inner k_d loop, 1/(m s), 1/s), 2 = Fig. 3 (PD, 1/(m s^2)).
    void setScheme(int scheme);
    int scheme() const { return m_scheme; }
    /// The numbers shown in the blocks: k_p, k_d [N s/m], m [kg].
    void setValues(double kp, double kd, double mass);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    int m_scheme = 1;
    double m_kp = 0.0;
    double m_kd = 0.0;
    double m_mass = 0.0;
};

} // namespace ardrone::widgets
