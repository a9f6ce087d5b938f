#pragma once
/// \file The Experiments panel's tables, shared by its two source files (experiments_panel.cpp:
/// the controls; experiments_runs.cpp: the simulations and the comparison): their columns and
/// their cells.
#include <QBrush>
#include <QColor>
#include <QTableWidgetItem>

namespace ardrone::widgets::experiments {

enum Table1Column { T1Run, T1Kp, T1First, T1Second, T1Flight, T1Count };
enum CustomColumn { CKp, CSteps, CCount };
enum ComparisonColumn {
    CmpExperiment,
    CmpKp,
    CmpSource,
    CmpFit,
    CmpRmse,
    CmpOvershoot,
    CmpSettling,
    CmpSteadyState,
    CmpWindow,
    CmpAgainst,
    CmpCount
};

/// Largest k_p of a custom row [(m/s)/m].
constexpr double kMaxCustomGain = 100.0;

inline QTableWidgetItem* readOnly(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

/// A cell that does not parse: light red with dark text, readable on both themes (the dark
/// theme's light text on light red was not).
inline void markInvalid(QTableWidgetItem* item, bool invalid)
{
    static const QColor invalidBackground(255, 205, 210);
    item->setBackground(invalid ? QBrush(invalidBackground) : QBrush());
    item->setForeground(invalid ? QBrush(Qt::black) : QBrush());
}

} // namespace ardrone::widgets::experiments
