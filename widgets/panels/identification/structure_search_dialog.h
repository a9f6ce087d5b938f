#pragma once
/// \file The result of a structure search (handout 3.3): every candidate with its fit,
/// leave-one-flight-out fit, AICc and warnings, the proposal in words, and "Use" to take the
/// proposed (or the selected) structure into the panel.
#include <QDialog>

class QTableWidget;

namespace ardrone::ident {
struct StructureSearchResult;
}

namespace ardrone::widgets {

class StructureSearchDialog : public QDialog {
    Q_OBJECT
public:
    StructureSearchDialog(const ident::StructureSearchResult& result, QWidget* parent = nullptr);

    /// The parseStructure text of the selected row (the proposal until the user picks another).
    QString chosenStructure() const;

private:
    QTableWidget* m_table = nullptr;
};

/// Shows the search and returns the structure the user took ("" when cancelled).
QString chooseStructure(const ident::StructureSearchResult& result, QWidget* parent);

} // namespace ardrone::widgets
