#include "widgets/common/number_text.h"

#include "core/common/format.h"
#include "core/lti/transfer_function.h"

#include <cmath>

namespace ardrone::widgets {

namespace {
const QString kDash = QStringLiteral("—");
} // namespace

QString fixedText(double value, int decimals)
{
    return std::isfinite(value) ? QString::fromStdString(formatFixed(value, decimals)) : kDash;
}

QString percentText(double percent)
{
    return std::isfinite(percent) ? QString::fromStdString(formatPercent(percent)) : kDash;
}

QString numberText(double value, int significantDigits)
{
    return std::isfinite(value) ? QString::fromStdString(formatNumber(value, significantDigits))
                                : kDash;
}

QString exactText(double value)
{
    return std::isfinite(value) ? QString::number(value, 'g', QLocale::FloatingPointShortest)
                                : kDash;
}

QString complexText(std::complex<double> z, int significantDigits, bool pair)
{
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
        return kDash;
    return QString::fromStdString(lti::formatComplex(z, significantDigits, pair));
}

QString windowText(double start, double end)
{
    return QStringLiteral("%1–%2").arg(fixedText(start, kWindowDecimals),
                                       fixedText(end, kWindowDecimals));
}

std::optional<double> parseNumber(const QString& text, const QLocale& locale)
{
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty())
        return std::nullopt;
    for (QLocale reader : {locale, QLocale::c()}) {
        reader.setNumberOptions(QLocale::RejectGroupSeparator);
        bool ok = false;
        const double value = reader.toDouble(trimmed, &ok);
        if (ok && std::isfinite(value))
            return value;
    }
    return std::nullopt;
}

} // namespace ardrone::widgets
