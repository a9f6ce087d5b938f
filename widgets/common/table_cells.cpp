#include "widgets/common/table_cells.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QHeaderView>
#include <QHelpEvent>
#include <QRegularExpression>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QToolTip>

#include <algorithm>

namespace ardrone::widgets {

namespace {

/// Space above and below a compact row's line [px].
constexpr int kRowAirPx = 6;

/// Draws as the standard delegate, eliding as elideModeFor says, and gives an elided cell its
/// full text as tooltip.
class ElidingCellDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override
    {
        QStyledItemDelegate::initStyleOption(option, index);
        option->textElideMode = elideModeFor(option->text);
    }

    /// The cell's full text when it is wider than the cell's text area in `option`, else empty.
    QString elidedFullText(QStyleOptionViewItem option, const QModelIndex& index) const
    {
        initStyleOption(&option, index);
        if (option.text.isEmpty())
            return {};
        const QWidget* widget = option.widget;
        const QStyle* style = widget ? widget->style() : QApplication::style();
        // The style draws the text inside the text rectangle less a focus margin on each side.
        const int margin = style->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, widget) + 1;
        const int available =
            style->subElementRect(QStyle::SE_ItemViewItemText, &option, widget).width() -
            2 * margin;
        const QFontMetrics metrics(option.font);
        int widest = 0;
        for (const QString& line : option.text.split('\n'))
            widest = std::max(widest, metrics.horizontalAdvance(line));
        return widest > available ? option.text : QString();
    }

    bool helpEvent(QHelpEvent* event, QAbstractItemView* view, const QStyleOptionViewItem& option,
                   const QModelIndex& index) override
    {
        if (event->type() == QEvent::ToolTip && index.isValid() &&
            index.data(Qt::ToolTipRole).toString().isEmpty()) {
            const QString full = elidedFullText(option, index);
            if (!full.isEmpty()) {
                QToolTip::showText(event->globalPos(), full, view->viewport(),
                                   view->visualRect(index));
                return true;
            }
        }
        return QStyledItemDelegate::helpEvent(event, view, option, index);
    }
};

} // namespace

Qt::TextElideMode elideModeFor(const QString& text)
{
    static const QRegularExpression fileName(QStringLiteral("^\\S.*\\.[A-Za-z]{2,4}$"));
    if (fileName.match(text).hasMatch())
        return Qt::ElideLeft;
    return text.contains(' ') ? Qt::ElideRight : Qt::ElideMiddle;
}

void elideCellsWithToolTips(QAbstractItemView* view)
{
    if (auto* table = qobject_cast<QTableView*>(view))
        table->setWordWrap(false); // a wrapped name breaks anywhere; elided it keeps its ends
    view->setItemDelegate(new ElidingCellDelegate(view));
}

QString cellToolTip(const QAbstractItemView* view, const QModelIndex& index)
{
    const QString own = index.data(Qt::ToolTipRole).toString();
    if (!own.isEmpty() || !index.isValid())
        return own;
    const auto* delegate =
        dynamic_cast<const ElidingCellDelegate*>(view->itemDelegateForIndex(index));
    if (!delegate)
        return {};
    QStyleOptionViewItem option;
    option.initFrom(view);
    option.rect = view->visualRect(index);
    option.widget = view;
    return delegate->elidedFullText(option, index);
}

int rowsHeight(const QTableView* table, int rows)
{
    return table->horizontalHeader()->sizeHint().height() +
           rows * table->verticalHeader()->defaultSectionSize() + 2 * table->frameWidth();
}

void setCompactRows(QTableView* table)
{
    table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + kRowAirPx);
}

} // namespace ardrone::widgets
