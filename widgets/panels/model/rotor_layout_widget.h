#pragma once
/// \file Drawing of the rotor layout seen from above: body x forward (up on the page), y right,
/// z down (into the page); rotor numbers, spin directions and the body axes.
#include <QPointF>
#include <QString>
#include <QWidget>

#include <vector>

namespace ardrone::widgets {

struct RotorDrawing {
    QPointF position;              ///< (x_B, y_B) of the rotor axis [m]
    bool counterClockwise = false; ///< spin direction seen from above
};

class RotorLayoutWidget : public QWidget {
    Q_OBJECT
public:
    explicit RotorLayoutWidget(QWidget* parent = nullptr);

    /// Rotors in order 1..n and a title (e.g. "plus configuration").
    void setRotors(const std::vector<RotorDrawing>& rotors, const QString& title);
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<RotorDrawing> m_rotors;
    QString m_title;
};

} // namespace ardrone::widgets
