#pragma once
/// \file The closed-loop pole-zero map of the Root locus panel: the box where loops are overlaid
/// ("Add" for the current loop at its gain, or an entry such as "kit:3.2:3", see
/// core/height/pole_zero_map.h), listed in their colours and removed, and their drawing on the
/// map together with the panel's current loop, live.
#include "core/height/pole_zero_map.h"

#include <QColor>
#include <QGroupBox>

#include <string>
#include <utility>
#include <vector>

class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace ardrone::widgets {

class RootLocusPlot;

class PoleZeroMapBox : public QGroupBox {
    Q_OBJECT
public:
    explicit PoleZeroMapBox(QWidget* parent = nullptr);
    /// The map drawn on, placed by the panel (beside the step response); set before any other
    /// call.
    void setPlot(RootLocusPlot* plot) { m_plot = plot; }

    /// m [kg] of the schemes' entries: recomputes them (those with the default k_d follow it).
    void setMass(double mass);
    /// The panel's current loop, drawn in its own colour (an empty label: none), and redrawn
    /// without moving the view unless a point left it.
    void setCurrentLoop(const height::PoleZeroMap& map, const QString& label);
    /// Enables "Add" (off in exact-delay mode, which has no finite pole set).
    void setCurrentLoopAddable(bool addable);
    /// Redraws the map; `refit` fits the view to the points.
    void redraw(bool refit);

    /// Overlays one entry; false and the message naming the entry (shown in the box) for a bad
    /// one.
    bool addEntry(const QString& entry, QString* error = nullptr);
    void removeEntry(int index);
    void clear();
    /// Replaces the entries by `texts`; the refused ones are named in the box. No redraw.
    void restoreEntries(const std::vector<std::string>& texts);
    /// The overlaid entries in their text form.
    QStringList entries() const;
    std::vector<std::string> entryTexts() const;
    const height::PoleZeroEntry& entry(int index) const;
    /// The inline message (last refused entry), empty when none.
    QString message() const;

signals:
    /// "Add to pole-zero map" was pressed: the panel adds its current loop.
    void addCurrentRequested();
    /// After an entry typed, removed or the map cleared by the user.
    void userEdited();

protected:
    void changeEvent(QEvent* event) override;

private:
    struct Item {
        std::string text;
        height::PoleZeroEntry entry;
        height::PoleZeroMap map;
        QColor color;
    };

    bool addText(const std::string& text, QString* error);
    void refreshList();
    void showMessage(const QString& message);
    void removeSelected();

    RootLocusPlot* m_plot = nullptr;
    QPushButton* m_add = nullptr;
    QLineEdit* m_entry = nullptr;
    QListWidget* m_list = nullptr;
    QPushButton* m_remove = nullptr;
    QPushButton* m_clear = nullptr;
    QLabel* m_message = nullptr;
    std::vector<Item> m_items;
    height::PoleZeroMap m_currentMap;
    QString m_currentLabel;
    double m_mass;
    std::pair<double, double> m_homeX, m_homeY; ///< home view of the map
    bool m_homeValid = false;
};

} // namespace ardrone::widgets
