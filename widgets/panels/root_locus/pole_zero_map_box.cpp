#include "widgets/panels/root_locus/pole_zero_map_box.h"

#include "widgets/common/gain_colors.h"
#include "widgets/common/message_colors.h"
#include "widgets/plot/root_locus_plot.h"

#include <QAction>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>

namespace ardrone::widgets {

namespace {
/// The view: this much room around the points (fraction of their extent).
constexpr double kPoleZeroMargin = 0.15;
/// The current loop (the same colour as its marks on the locus).
const QColor kCurrentColor(220, 0, 120);
constexpr double kCurrentMarkerSize = 13.0;
constexpr double kItemMarkerSize = 11.0;

QIcon colorIcon(const QColor& color)
{
    QPixmap pixmap(12, 12);
    pixmap.fill(color);
    return QIcon(pixmap);
}

QString addTooltip(bool addable)
{
    return addable ? PoleZeroMapBox::tr(
                         "Keep the current loop at the current k_p on the pole-zero map, "
                         "in its own colour, to compare loops and gains")
                   : PoleZeroMapBox::tr(
                         "The exact delay has infinitely many poles: choose a Pade order "
                         "to add this loop to the pole-zero map");
}

} // namespace

PoleZeroMapBox::PoleZeroMapBox(QWidget* parent)
    : QGroupBox(tr("Pole-zero map (closed loop)"), parent), m_mass(height::defaultMass())
{
    auto* layout = new QVBoxLayout(this);
    m_add = new QPushButton(tr("&Add to pole-zero map"), this);
    m_add->setToolTip(addTooltip(true));
    layout->addWidget(m_add);
    m_entry = new QLineEdit(this);
    m_entry->setPlaceholderText(tr("or type e.g. kit:3.2:3 and press Enter"));
    m_entry->setClearButtonEnabled(true);
    m_entry->setToolTip(tr("Add a loop by text: kit:k_p[:Pade order[:τ in s]] or "
                           "scheme1:k_p[:k_d in N s/m] (scheme2 likewise); Enter adds it"));
    layout->addWidget(m_entry);
    m_list = new QListWidget(this);
    m_list->setMaximumHeight(90);
    m_list->setToolTip(tr("Loops overlaid on the pole-zero map (x poles, o zeros); Delete "
                          "removes the selected one"));
    layout->addWidget(m_list);
    auto* buttons = new QHBoxLayout;
    m_remove = new QPushButton(tr("&Remove"), this);
    m_remove->setToolTip(tr("Remove the selected loop from the pole-zero map (Delete)"));
    m_clear = new QPushButton(tr("&Clear all"), this);
    m_clear->setToolTip(tr("Remove every added loop (the current loop stays)"));
    buttons->addWidget(m_remove);
    buttons->addWidget(m_clear);
    layout->addLayout(buttons);
    m_message = new QLabel(this);
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: %1").arg(errorTextColor(palette()).name()));
    m_message->setVisible(false);
    layout->addWidget(m_message);
    auto* deleteAction = new QAction(tr("Remove"), m_list);
    deleteAction->setShortcut(QKeySequence::Delete);
    deleteAction->setShortcutContext(Qt::WidgetShortcut);
    m_list->addAction(deleteAction);

    // Object names for GUI tests.
    m_add->setObjectName(QStringLiteral("poleZeroAdd"));
    m_entry->setObjectName(QStringLiteral("poleZeroEntry"));
    m_list->setObjectName(QStringLiteral("poleZeroList"));
    m_remove->setObjectName(QStringLiteral("poleZeroRemove"));
    m_clear->setObjectName(QStringLiteral("poleZeroClear"));

    connect(m_add, &QPushButton::clicked, this, &PoleZeroMapBox::addCurrentRequested);
    connect(m_entry, &QLineEdit::returnPressed, this, [this] {
        if (addEntry(m_entry->text().trimmed())) {
            m_entry->clear();
            emit userEdited();
        }
    });
    connect(m_remove, &QPushButton::clicked, this, &PoleZeroMapBox::removeSelected);
    connect(deleteAction, &QAction::triggered, this, &PoleZeroMapBox::removeSelected);
    connect(m_clear, &QPushButton::clicked, this, [this] {
        if (m_items.empty())
            return;
        clear();
        emit userEdited();
    });
    connect(m_list, &QListWidget::currentRowChanged, this,
            [this](int row) { m_remove->setEnabled(row >= 0); });
    refreshList();
}

void PoleZeroMapBox::removeSelected()
{
    const int row = m_list->currentRow();
    if (row < 0)
        return;
    removeEntry(row);
    emit userEdited();
}

void PoleZeroMapBox::setMass(double mass)
{
    m_mass = mass;
    for (Item& item : m_items) {
        try {
            item.map = height::closedLoopPoleZero(height::poleZeroConfig(item.entry, m_mass));
        } catch (const std::exception&) {
            item.map = {};
        }
    }
}

void PoleZeroMapBox::setCurrentLoop(const height::PoleZeroMap& map, const QString& label)
{
    m_currentMap = map;
    m_currentLabel = label;
    redraw(false);
}

void PoleZeroMapBox::setCurrentLoopAddable(bool addable)
{
    m_add->setEnabled(addable);
    m_add->setToolTip(addTooltip(addable));
}

bool PoleZeroMapBox::addText(const std::string& text, QString* error)
{
    try {
        Item item;
        item.entry = height::parsePoleZeroEntry(text);
        item.text = text;
        item.map = height::closedLoopPoleZero(height::poleZeroConfig(item.entry, m_mass));
        // One gain, one colour (the Table 1 gains' own, as in every panel).
        item.color = gainColor(m_plot->theme(), item.entry.kp);
        m_items.push_back(std::move(item));
        return true;
    } catch (const std::exception& e) {
        const QString message = QString::fromUtf8(e.what());
        if (error)
            *error =
                message.startsWith(QLatin1String("pole-zero entry"))
                    ? message
                    : tr("pole-zero entry '%1': %2").arg(QString::fromStdString(text), message);
        return false;
    }
}

bool PoleZeroMapBox::addEntry(const QString& entry, QString* error)
{
    QString message;
    const bool ok = addText(entry.toStdString(), &message);
    showMessage(message);
    if (error)
        *error = message;
    if (ok) {
        refreshList();
        redraw(true);
    }
    return ok;
}

void PoleZeroMapBox::removeEntry(int index)
{
    if (index < 0 || index >= static_cast<int>(m_items.size()))
        return;
    m_items.erase(m_items.begin() + index);
    refreshList();
    redraw(true);
}

void PoleZeroMapBox::clear()
{
    m_items.clear();
    refreshList();
    redraw(true);
}

void PoleZeroMapBox::restoreEntries(const std::vector<std::string>& texts)
{
    m_items.clear();
    QStringList refused;
    for (const std::string& text : texts) {
        QString error;
        if (!addText(text, &error))
            refused << error;
    }
    refreshList();
    showMessage(refused.isEmpty()
                    ? QString()
                    : tr("Left out of the pole-zero map: %1").arg(refused.join("; ")));
}

QStringList PoleZeroMapBox::entries() const
{
    QStringList entries;
    for (const Item& item : m_items)
        entries << QString::fromStdString(item.text);
    return entries;
}

std::vector<std::string> PoleZeroMapBox::entryTexts() const
{
    std::vector<std::string> texts;
    for (const Item& item : m_items)
        texts.push_back(item.text);
    return texts;
}

const height::PoleZeroEntry& PoleZeroMapBox::entry(int index) const
{
    return m_items.at(static_cast<std::size_t>(index)).entry;
}

QString PoleZeroMapBox::message() const
{
    return m_message->text();
}

void PoleZeroMapBox::showMessage(const QString& message)
{
    m_message->setText(message);
    m_message->setVisible(!message.isEmpty());
}

void PoleZeroMapBox::changeEvent(QEvent* event)
{
    QGroupBox::changeEvent(event);
    if (event->type() == QEvent::PaletteChange) {
        m_message->setStyleSheet(QStringLiteral("color: %1").arg(errorTextColor(palette()).name()));
        refreshList();
    }
}

void PoleZeroMapBox::refreshList()
{
    const QSignalBlocker blocker(m_list);
    m_list->clear();
    for (const Item& item : m_items) {
        // The swatch in the plot's colour for the current theme (the plot adapts it too).
        auto* row =
            new QListWidgetItem(colorIcon(PlotTheme::fromPalette(palette()).adapt(item.color)),
                                QString::fromStdString(height::poleZeroLabel(item.entry)), m_list);
        row->setToolTip(
            tr("Entry '%1' (saved with the workspace)").arg(QString::fromStdString(item.text)));
    }
    m_remove->setEnabled(m_list->currentRow() >= 0);
    m_clear->setEnabled(!m_items.empty());
}

void PoleZeroMapBox::redraw(bool refit)
{
    m_plot->clearLocus();
    std::vector<std::complex<double>> points;
    const auto draw = [&](const height::PoleZeroMap& map, const QString& label, const QColor& color,
                          double markerSize) {
        m_plot->addPoleZeroSet(map.poles, map.zeros, label, color, markerSize);
        points.insert(points.end(), map.poles.begin(), map.poles.end());
        points.insert(points.end(), map.zeros.begin(), map.zeros.end());
    };
    for (const Item& item : m_items)
        draw(item.map, QString::fromStdString(height::poleZeroLabel(item.entry)), item.color,
             kItemMarkerSize);
    if (!m_currentLabel.isEmpty())
        draw(m_currentMap, m_currentLabel, kCurrentColor, kCurrentMarkerSize);
    // The view frames the points that matter; far ones are marked at its edge.
    double reMin = 0.0, reMax = 0.0, imMax = 0.0;
    for (const auto& z : RootLocusPlot::pointsToFrame(points)) {
        reMin = std::min(reMin, z.real());
        reMax = std::max(reMax, z.real());
        imMax = std::max(imMax, std::abs(z.imag()));
    }
    const double span = std::max({reMax - reMin, 2.0 * imMax, 1.0});
    const double margin = kPoleZeroMargin * span;
    // Refit when asked or when a point left the home view (no jumping while the gain moves).
    const bool inside =
        m_homeValid && reMin >= m_homeX.first && reMax <= m_homeX.second && imMax <= m_homeY.second;
    if (refit || !inside) {
        m_homeX = {reMin - margin, std::max(reMax, 0.0) + margin};
        m_homeY = {-imMax - margin, imMax + margin};
        m_homeValid = true;
        m_plot->setHomeRange(m_homeX, m_homeY);
        m_plot->resetView();
    } else {
        m_plot->refreshDecoration(); // the edge labels of the points now outside the view
    }
}

} // namespace ardrone::widgets
