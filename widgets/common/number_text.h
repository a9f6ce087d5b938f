#pragma once
/// \file The one formatter of the numbers the panels show, and the one parser of the numbers the
/// user types. Numbers are written as the core writes them (core/common/format.h: formatNumber,
/// formatFixed, formatPercent), so a panel, the command line's text and the report agree digit
/// for digit; a value that does not exist (NaN: no flight, no peak) is a dash.
#include <QLocale>
#include <QString>

#include <complex>
#include <optional>

namespace ardrone::widgets {

/// Significant digits of the figures the panels show (poles, times, gains).
constexpr int kShownDigits = 4;
/// Decimals of a time window [s] (the window fields have as many).
constexpr int kWindowDecimals = 3;

/// `value` with `decimals` digits after the point ("0.25", "0.0"); "—" when not finite.
QString fixedText(double value, int decimals);
/// A percentage (overshoot, fit) as formatPercent writes it ("16.3", "0.0"); "—" when not
/// finite.
QString percentText(double percent);
/// `value` in at most `significantDigits` significant digits as formatNumber writes it ("2.444",
/// "1e-06", "-13.9"); "—" when not finite.
QString numberText(double value, int significantDigits = kShownDigits);
/// The shortest text that reads back to `value` ("2.4", "5.6431", "1e-06"): a value the user
/// typed, shown as typed.
QString exactText(double value);
/// "-13.9 + 17.55j" (a proper minus sign, numberText for each part), or the real part alone
/// when the imaginary part is negligible; `pair` writes a conjugate pair as "-13.9 ± 17.55j".
QString complexText(std::complex<double> z, int significantDigits = kShownDigits,
                    bool pair = false);
/// "14.800–37.435" [s]: a window's two ends with kWindowDecimals decimals.
QString windowText(double start, double end);

/// A number typed by the user: in `locale` ("3,2" in a comma locale), else in the C locale
/// ("3.25", "1e-6"); group separators are refused (so "3,2" is never 32). nullopt when it is not
/// a finite number.
std::optional<double> parseNumber(const QString& text, const QLocale& locale = QLocale());

} // namespace ardrone::widgets
