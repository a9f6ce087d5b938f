#pragma once
/// \file Table rows one line high; table cells too narrow for their text: a file name elided at
/// its start ("…_2_4_0_25.mat": the course's flights differ only after "height_step_"), another
/// name in the middle, words at the end, the full text in the cell's tooltip.
#include <QString>
#include <Qt>

class QAbstractItemView;
class QModelIndex;
class QTableView;

namespace ardrone::widgets {

/// Where a cell too narrow for `text` cuts it: a file name (ending in a dot and 2-4 letters) at
/// its start, words (text with a space) at the end, another name in the middle.
Qt::TextElideMode elideModeFor(const QString& text);

/// The height of `table` showing its header and `rows` rows of the default height [px].
int rowsHeight(const QTableView* table, int rows);

/// Makes every cell of `view` that is too narrow for its text show it on one line, elided as
/// elideModeFor says, with the full text as its tooltip (a tooltip the cell has of its own
/// wins).
/// Replaces the view's item delegate; one call per table.
void elideCellsWithToolTips(QAbstractItemView* view);

/// The tooltip the cell at `index` shows: its own, else its full text when the cell elides it,
/// else empty.
QString cellToolTip(const QAbstractItemView* view, const QModelIndex& index);

/// Rows one text line high (plus a little air), so a small window shows every row it can.
void setCompactRows(QTableView* table);

} // namespace ardrone::widgets
