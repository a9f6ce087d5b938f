#pragma once
/// \file Table rows one line high; table cells too narrow for their text: a name elided in the
/// middle ("height_s…_0_25.mat" keeps both ends of a file name), words at the end, the full text in
/// the cell's tooltip.
#include <QString>

class QAbstractItemView;
class QModelIndex;
class QTableView;

namespace ardrone::widgets {

/// Makes every cell of `view` that is too narrow for its text show it on one line, elided (a
/// name without spaces in the middle, words at the end), with the full text as its tooltip (a
/// tooltip the cell has of its own wins).
/// Replaces the view's item delegate; one call per table.
void elideCellsWithToolTips(QAbstractItemView* view);

/// The tooltip the cell at `index` shows: its own, else its full text when the cell elides it,
/// else empty.
QString cellToolTip(const QAbstractItemView* view, const QModelIndex& index);

/// Rows one text line high (plus a little air), so a small window shows every row it can.
void setCompactRows(QTableView* table);

} // namespace ardrone::widgets
