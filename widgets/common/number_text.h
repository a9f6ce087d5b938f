#pragma once
/// \file Numbers in tables and readouts as the core formats them (core/common/format.h), with
/// a dash for a value that does not exist (NaN: no flight, no peak).
#include <QString>

namespace ardrone::widgets {

/// `value` with `decimals` digits after the point ("0.25", "0.0"); "—" when not finite.
QString fixedText(double value, int decimals);
/// A percentage (overshoot, fit) as formatPercent writes it ("16.3", "0.0"); "—" when not
/// finite.
QString percentText(double percent);

} // namespace ardrone::widgets
