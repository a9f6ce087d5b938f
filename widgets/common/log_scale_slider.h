#pragma once
/// \file A horizontal slider for a positive gain on a logarithmic scale:
/// position = round(stepsPerDecade * log10(value)), so equal moves multiply the gain equally.
#include <QSlider>

namespace ardrone::widgets {

class LogScaleSlider : public QSlider {
    Q_OBJECT
public:
    explicit LogScaleSlider(int stepsPerDecade, QWidget* parent = nullptr);

    /// The slider spans [minimum, maximum] (> 0); Page Up/Down move a tenth of a decade.
    void setValueRange(double minimum, double maximum);
    /// Moves to the position nearest to `value` (clamped to the range).
    void setLogValue(double value);
    /// The value of a position, in three significant digits (a gain the user can read and
    /// type again: 2.41, not 2.4109660...).
    double valueAt(int position) const;
    int positionOf(double value) const;

private:
    int m_stepsPerDecade;
};

} // namespace ardrone::widgets
