#include "widgets/common/log_scale_slider.h"

#include <cmath>

namespace ardrone::widgets {

LogScaleSlider::LogScaleSlider(int stepsPerDecade, QWidget* parent)
    : QSlider(Qt::Horizontal, parent), m_stepsPerDecade(stepsPerDecade)
{
    setSingleStep(1);
    setPageStep(stepsPerDecade / 10);
}

void LogScaleSlider::setValueRange(double minimum, double maximum)
{
    setRange(static_cast<int>(std::floor(std::log10(minimum) * m_stepsPerDecade)),
             static_cast<int>(std::ceil(std::log10(maximum) * m_stepsPerDecade)));
}

int LogScaleSlider::positionOf(double value) const
{
    if (!(value > 0.0))
        return minimum();
    return static_cast<int>(std::lround(std::log10(value) * m_stepsPerDecade));
}

void LogScaleSlider::setLogValue(double value)
{
    setValue(positionOf(value)); // QSlider clamps to its range
}

double LogScaleSlider::valueAt(int position) const
{
    const double exact = std::pow(10.0, static_cast<double>(position) / m_stepsPerDecade);
    // Divided by a power of ten that is an exact integer: 241 / 100 is the double nearest 2.41.
    const double decimals = 2.0 - std::floor(std::log10(exact));
    if (decimals > 0.0) {
        const double scale = std::pow(10.0, decimals);
        return std::round(exact * scale) / scale;
    }
    const double unit = std::pow(10.0, -decimals);
    return std::round(exact / unit) * unit;
}

} // namespace ardrone::widgets
