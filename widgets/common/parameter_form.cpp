#include "widgets/common/parameter_form.h"

#include "widgets/common/message_colors.h"
#include "widgets/common/number_text.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>

#include <cmath>

namespace ardrone::widgets {

ParameterForm::ParameterForm(QWidget* parent) : QWidget(parent), m_grid(new QGridLayout(this))
{
    m_grid->setContentsMargins(0, 0, 0, 0);
    m_grid->setHorizontalSpacing(8);
    m_grid->setVerticalSpacing(4);
    m_grid->setColumnStretch(1, 1);
}

void ParameterForm::addSection(const QString& title)
{
    auto* label = new QLabel(QStringLiteral("<b>%1</b>").arg(title.toHtmlEscaped()), this);
    m_grid->addWidget(label, m_nextRow++, 0, 1, 3);
}

void ParameterForm::addField(const ParameterField& field)
{
    auto* label = new QLabel(field.label, this);
    auto* edit = new QLineEdit(this);
    auto* unit = new QLabel(field.unit, this);
    auto* error = new QLabel(this);
    error->setWordWrap(true);
    error->setVisible(false);
    label->setBuddy(edit);
    label->setToolTip(field.toolTip);
    edit->setToolTip(field.toolTip);
    unit->setToolTip(field.toolTip);
    edit->setObjectName(field.key);
    edit->setText(exactText(field.value));
    edit->setAlignment(Qt::AlignRight);
    m_grid->addWidget(label, m_nextRow, 0);
    m_grid->addWidget(edit, m_nextRow, 1);
    m_grid->addWidget(unit, m_nextRow, 2);
    ++m_nextRow;
    m_grid->addWidget(error, m_nextRow++, 0, 1, 3);

    Row row{edit, error, field.errorKey, edit->text()};
    m_rows.insert(field.key, row);
    m_order << field.key;
    const QString key = field.key;
    // While typing: only whether the text is a number. The value counts when it is committed
    // (Enter, leaving the field), never half-typed ("3," of "3,2" is not 3).
    connect(edit, &QLineEdit::textEdited, this, [this, key] {
        Row& current = m_rows[key];
        showError(current, parse(current.edit->text()) ? QString() : tr("not a number"));
    });
    connect(edit, &QLineEdit::editingFinished, this, [this, key] {
        Row& current = m_rows[key];
        if (current.edit->text() == current.committed)
            return;
        current.committed = current.edit->text();
        emit edited(key);
    });
}

std::optional<double> ParameterForm::parse(const QString& text)
{
    return parseNumber(text);
}

std::optional<double> ParameterForm::value(const QString& key) const
{
    const auto it = m_rows.find(key);
    if (it == m_rows.end())
        return std::nullopt;
    return parse(it->edit->text());
}

bool ParameterForm::allNumbers() const
{
    for (const Row& row : m_rows)
        if (!parse(row.edit->text()))
            return false;
    return true;
}

void ParameterForm::setValue(const QString& key, double value)
{
    const auto it = m_rows.find(key);
    if (it == m_rows.end())
        return;
    const QSignalBlocker blocker(it->edit);
    it->edit->setText(exactText(value));
    it->committed = it->edit->text();
    showError(*it, QString());
}

QLineEdit* ParameterForm::editor(const QString& key) const
{
    const auto it = m_rows.find(key);
    return it == m_rows.end() ? nullptr : it->edit;
}

QString ParameterForm::fieldForKey(const QString& key) const
{
    if (m_rows.contains(key))
        return key;
    for (const QString& field : m_order)
        if (m_rows.value(field).errorKey == key)
            return field;
    return {};
}

void ParameterForm::showError(Row& row, const QString& message)
{
    row.error->setText(message);
    row.error->setVisible(!message.isEmpty());
    styleError(row);
}

void ParameterForm::styleError(Row& row)
{
    const QString red = errorTextColor(palette()).name();
    row.error->setStyleSheet(QStringLiteral("color: %1;").arg(red));
    row.edit->setStyleSheet(row.error->text().isEmpty()
                                ? QString()
                                : QStringLiteral("QLineEdit { border: 1px solid %1; }").arg(red));
}

void ParameterForm::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        for (Row& row : m_rows)
            styleError(row);
}

bool ParameterForm::setError(const QString& key, const QString& message)
{
    const QString field = fieldForKey(key);
    if (field.isEmpty())
        return false;
    showError(m_rows[field], message);
    return true;
}

QString ParameterForm::error(const QString& key) const
{
    const QString field = fieldForKey(key);
    return field.isEmpty() ? QString() : m_rows.value(field).error->text();
}

void ParameterForm::clearErrors()
{
    for (auto it = m_rows.begin(); it != m_rows.end(); ++it)
        if (parse(it->edit->text()))
            showError(*it, QString());
}

bool ParameterForm::hasErrors() const
{
    for (const Row& row : m_rows)
        if (!row.error->text().isEmpty())
            return true;
    return false;
}

} // namespace ardrone::widgets
