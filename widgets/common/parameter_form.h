#pragma once
/// \file A form of numeric fields with units and tooltips. Bad input is reported next to the
/// field in red (never in a dialog); the owner decides what is valid (usually the core's
/// validate()) and keeps its previous valid result while a field is in error.
#include <QHash>
#include <QString>
#include <QWidget>

#include <optional>

class QFormLayout;
class QGridLayout;
class QLabel;
class QLineEdit;

namespace ardrone::widgets {

/// One numeric field.
struct ParameterField {
    QString key;     ///< identifier (the core's field name, e.g. "mass")
    QString label;   ///< shown left of the field, e.g. "Mass m"
    QString unit;    ///< shown right of the field, e.g. "kg"
    QString toolTip; ///< what the value means and its unit
    double value = 0.0;
    /// Errors reported for this key are shown on this field (e.g. "inertia" on J_xx).
    QString errorKey;
};

class ParameterForm : public QWidget {
    Q_OBJECT
public:
    explicit ParameterForm(QWidget* parent = nullptr);

    void addField(const ParameterField& field);
    /// A heading row between fields.
    void addSection(const QString& title);
    /// The value typed in `key`, or nullopt when it is not a number (the field shows why).
    std::optional<double> value(const QString& key) const;
    /// True when every field holds a number.
    bool allNumbers() const;
    /// Sets the text without emitting edited().
    void setValue(const QString& key, double value);
    /// The raw text of a field (tests type into it).
    QLineEdit* editor(const QString& key) const;

    /// Shows `message` in red next to the field `key` (or the field whose errorKey is `key`).
    /// Returns false when no field matches.
    bool setError(const QString& key, const QString& message);
    /// The error text shown next to `key` (empty when none).
    QString error(const QString& key) const;
    void clearErrors();
    bool hasErrors() const;

signals:
    /// The user committed a new text in a field (Enter, or leaving it); while typing, the field
    /// only says whether its text is a number.
    void edited(const QString& key);

private:
    struct Row {
        QLineEdit* edit = nullptr;
        QLabel* error = nullptr;
        QString errorKey;
        QString committed; ///< the text last committed (edited() once per change)
    };
    QString fieldForKey(const QString& key) const;
    void showError(Row& row, const QString& message);
    /// The error's red for the current palette.
    void styleError(Row& row);
    void changeEvent(QEvent* event) override;
    static std::optional<double> parse(const QString& text);

    QGridLayout* m_grid = nullptr;
    int m_nextRow = 0;
    QHash<QString, Row> m_rows;
    QStringList m_order;
};

} // namespace ardrone::widgets
