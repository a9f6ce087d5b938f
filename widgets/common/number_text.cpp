#include "widgets/common/number_text.h"

#include "core/common/format.h"

#include <cmath>

namespace ardrone::widgets {

QString fixedText(double value, int decimals)
{
    return std::isfinite(value) ? QString::fromStdString(formatFixed(value, decimals))
                                : QStringLiteral("—");
}

QString percentText(double percent)
{
    return std::isfinite(percent) ? QString::fromStdString(formatPercent(percent))
                                  : QStringLiteral("—");
}

} // namespace ardrone::widgets
