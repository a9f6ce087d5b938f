#include "app/gui/shortcuts.h"

#include <QAbstractButton>
#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMap>
#include <QShortcut>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace ardrone::app {

namespace {

/// A shortcut binding found on a widget or action.
struct Binding {
    QList<QKeySequence> keys;
    QString what;
    Qt::ShortcutContext context = Qt::WindowShortcut;
    const QWidget* owner = nullptr; ///< the widget whose visibility decides if it is live
};

QString plainText(QString text)
{
    text.remove(QLatin1Char('&'));
    text.remove(QStringLiteral("..."));
    text.remove(QChar(0x2026)); // …
    return text.trimmed();
}

QString keysText(const QList<QKeySequence>& keys)
{
    QStringList parts;
    for (const QKeySequence& key : keys)
        parts << key.toString(QKeySequence::NativeText);
    return parts.join(QStringLiteral(" or "));
}

/// The tab page of `widget` under `root`, or null (menus, the window itself).
const QWidget* pageOf(const QWidget& root, const QWidget* widget)
{
    const auto* tabs = root.findChild<const QTabWidget*>();
    if (!tabs)
        return nullptr;
    for (const QWidget* w = widget; w; w = w->parentWidget())
        for (int i = 0; i < tabs->count(); ++i)
            if (tabs->widget(i) == w)
                return w;
    return nullptr;
}

QString placeOf(const QWidget& root, const Binding& binding)
{
    if (binding.context == Qt::WidgetShortcut || binding.context == Qt::WidgetWithChildrenShortcut)
        return binding.owner && binding.owner->inherits("ardrone::widgets::PlotWidget")
                   ? QObject::tr("in a plot")
                   : QObject::tr("in the focused list");
    const QWidget* page = pageOf(root, binding.owner);
    if (!page)
        return QObject::tr("everywhere");
    const auto* tabs = root.findChild<const QTabWidget*>();
    return QObject::tr("%1 panel").arg(plainText(tabs->tabText(tabs->indexOf(page))));
}

QList<Binding> bindingsUnder(const QWidget& root)
{
    QList<Binding> bindings;
    for (QAction* action : root.findChildren<QAction*>()) {
        if (action->shortcuts().isEmpty())
            continue;
        Binding b{action->shortcuts(), plainText(action->text()), action->shortcutContext(),
                  qobject_cast<const QWidget*>(action->parent())};
        // Menu actions are live whatever panel is shown.
        if (!b.owner || b.owner == &root || b.owner->inherits("QMenu"))
            b.owner = nullptr;
        bindings << b;
    }
    for (QAbstractButton* button : root.findChildren<QAbstractButton*>())
        if (!button->shortcut().isEmpty())
            bindings << Binding{
                {button->shortcut()}, plainText(button->text()), Qt::WindowShortcut, button};
    for (QShortcut* shortcut : root.findChildren<QShortcut*>())
        if (!shortcut->key().isEmpty())
            bindings << Binding{shortcut->keys(), plainText(shortcut->whatsThis()),
                                shortcut->context(),
                                qobject_cast<const QWidget*>(shortcut->parent())};
    return bindings;
}

} // namespace

QList<ShortcutEntry> collectShortcuts(const QWidget& root)
{
    QList<ShortcutEntry> entries;
    for (const Binding& b : bindingsUnder(root)) {
        const ShortcutEntry entry{keysText(b.keys), b.what, placeOf(root, b)};
        const bool seen = std::any_of(entries.begin(), entries.end(), [&](const ShortcutEntry& e) {
            return e.keys == entry.keys && e.what == entry.what && e.where == entry.where;
        });
        if (!seen)
            entries << entry;
    }
    return entries;
}

QStringList ambiguousShortcuts(const QWidget& root)
{
    QMap<QString, QStringList> owners; // key -> what, for the bindings live now
    for (const Binding& b : bindingsUnder(root)) {
        if (b.context == Qt::WidgetShortcut || b.context == Qt::WidgetWithChildrenShortcut)
            continue;
        if (b.owner && !b.owner->isVisible())
            continue;
        for (const QKeySequence& key : b.keys) {
            QStringList& list = owners[key.toString(QKeySequence::PortableText)];
            if (!list.contains(b.what))
                list << b.what;
        }
    }
    QStringList ambiguous;
    for (auto it = owners.cbegin(); it != owners.cend(); ++it)
        if (it.value().size() > 1)
            ambiguous << it.key() + QStringLiteral(": ") + it.value().join(QStringLiteral(" / "));
    return ambiguous;
}

void showShortcutsDialog(QWidget* window)
{
    QList<ShortcutEntry> entries = collectShortcuts(*window);
    // The mouse, which no widget lists.
    entries << ShortcutEntry{QObject::tr("Wheel"),
                             QObject::tr("Zoom (Shift: x only, Ctrl: y only)"),
                             QObject::tr("in a plot")}
            << ShortcutEntry{QObject::tr("Drag"), QObject::tr("Pan"), QObject::tr("in a plot")}
            << ShortcutEntry{QObject::tr("Double click"), QObject::tr("Reset view"),
                             QObject::tr("in a plot")}
            << ShortcutEntry{QObject::tr("Click or drag on a branch"), QObject::tr("Set k_p"),
                             QObject::tr("Root locus panel")}
            << ShortcutEntry{QObject::tr("Drag on the flight"),
                             QObject::tr("Pick the identification window"),
                             QObject::tr("Identification panel")};
    QDialog dialog(window);
    dialog.setWindowTitle(QObject::tr("Keyboard shortcuts and mouse"));
    auto* table = new QTableWidget(int(entries.size()), 3, &dialog);
    table->setHorizontalHeaderLabels(
        {QObject::tr("Keys"), QObject::tr("Does"), QObject::tr("Where")});
    for (int row = 0; row < entries.size(); ++row) {
        const ShortcutEntry& e = entries[row];
        table->setItem(row, 0, new QTableWidgetItem(e.keys));
        table->setItem(row, 1, new QTableWidgetItem(e.what));
        table->setItem(row, 2, new QTableWidgetItem(e.where));
    }
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setStretchLastSection(true);
    table->resizeColumnsToContents();
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addWidget(table);
    layout->addWidget(buttons);
    dialog.resize(620, 520);
    dialog.exec();
}

} // namespace ardrone::app
