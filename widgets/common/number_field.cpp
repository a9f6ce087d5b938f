#include "widgets/common/number_field.h"

#include "widgets/common/message_colors.h"
#include "widgets/common/number_text.h"

#include <QEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>

#include <cfloat>
#include <cmath>

namespace ardrone::widgets {

namespace {
/// The step of AdaptiveDecimalStepType: a tenth of the value's leading decade.
double adaptiveStep(double value, int steps)
{
    const double magnitude = std::abs(value);
    if (!(magnitude > 0.0))
        return std::pow(10.0, -2);
    double decade = std::pow(10.0, std::floor(std::log10(magnitude)) - 1.0);
    // Stepping down from a power of ten takes the smaller decade's step (1 -> 0.99, as Qt).
    if (steps < 0 && magnitude == 10.0 * decade)
        decade /= 10.0;
    return decade;
}

/// `value` rounded to kExactDecimals decimals: 2.45 + 0.05 is 2.5, not 2.5000000000000004.
double tidy(double value)
{
    if (!(std::abs(value) < 1e15))
        return value;
    return QString::number(value, 'f', NumberSpinBox::kExactDecimals).toDouble();
}
} // namespace

NumberSpinBox::NumberSpinBox(QWidget* parent) : QDoubleSpinBox(parent)
{
    // The range of the box itself is everything: the domain is checked here, never clamped.
    setDecimals(kExactDecimals);
    setRange(-DBL_MAX, DBL_MAX);
    setKeyboardTracking(false);
    setCorrectionMode(QAbstractSpinBox::CorrectToPreviousValue);
    m_message = new QLabel(parent);
    m_message->setWordWrap(true);
    m_message->setVisible(false);
    m_message->setObjectName(QStringLiteral("numberFieldMessage"));
    styleMessage();
    connect(this, &QObject::objectNameChanged, m_message,
            [this](const QString& name) { m_message->setObjectName(name + "Message"); });
    connect(this, &QObject::destroyed, m_message, &QObject::deleteLater);
    // setValue() from outside (a test, a script) is a committed value as if typed.
    connect(this, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double value) {
        if (!m_internal)
            commitValue(value, textFromValue(value));
    });
}

void NumberSpinBox::setDomain(double minimum, double maximum, bool minimumOpen)
{
    m_minimum = minimum;
    m_maximum = maximum;
    m_minimumOpen = minimumOpen;
}

void NumberSpinBox::setSpecialValue(double value, const QString& text)
{
    m_hasSpecial = true;
    m_specialValue = value;
    m_specialText = text;
    setNumber(m_accepted);
}

void NumberSpinBox::setNumber(double value)
{
    m_accepted = value;
    {
        const QSignalBlocker blocker(this);
        m_internal = true;
        setValue(value);
        m_internal = false;
        lineEdit()->setText(textFromValue(value)); // also when the value itself is unchanged
    }
    showMessage(QString());
}

QString NumberSpinBox::message() const
{
    return m_message->isHidden() ? QString() : m_message->text();
}

QString NumberSpinBox::bareText(const QString& text) const
{
    QString bare = text;
    if (!prefix().isEmpty() && bare.startsWith(prefix()))
        bare.remove(0, prefix().size());
    if (!suffix().isEmpty() && bare.endsWith(suffix()))
        bare.chop(suffix().size());
    return bare.trimmed();
}

bool NumberSpinBox::inDomain(double value) const
{
    if (m_hasSpecial && value == m_specialValue)
        return true;
    const bool aboveMinimum = m_minimumOpen ? value > m_minimum : value >= m_minimum;
    return std::isfinite(value) && aboveMinimum && value <= m_maximum;
}

QString NumberSpinBox::domainText() const
{
    const QString unit = suffix().trimmed();
    QString text = QStringLiteral("%1%2, %3]")
                       .arg(m_minimumOpen ? QStringLiteral("(") : QStringLiteral("["),
                            textFromValue(m_minimum).remove(suffix()),
                            textFromValue(m_maximum).remove(suffix()));
    if (m_hasSpecial && m_minimum != m_specialValue)
        text +=
            tr(" or %1 (%2)").arg(textFromValue(m_specialValue).remove(suffix()), m_specialText);
    return unit.isEmpty() ? text : text + QLatin1Char(' ') + unit;
}

QValidator::State NumberSpinBox::validate(QString& text, int& position) const
{
    Q_UNUSED(position);
    const QString bare = bareText(text);
    if (m_hasSpecial && bare == m_specialText)
        return QValidator::Acceptable;
    // Anything else may be on its way to a number: judged (and refused) when committed.
    return parseNumber(bare, locale()) ? QValidator::Acceptable : QValidator::Intermediate;
}

double NumberSpinBox::valueFromText(const QString& text) const
{
    const QString bare = bareText(text);
    if (m_hasSpecial && bare == m_specialText)
        return m_specialValue;
    return parseNumber(bare, locale()).value_or(m_accepted);
}

QString NumberSpinBox::textFromValue(double value) const
{
    if (m_hasSpecial && value == m_specialValue)
        return m_specialText;
    QLocale shown = locale();
    shown.setNumberOptions(QLocale::OmitGroupSeparator);
    return shown.toString(value, 'g', QLocale::FloatingPointShortest);
}

void NumberSpinBox::fixup(QString& input) const
{
    // Never completed or clamped: what cannot be read is refused in commitText().
    Q_UNUSED(input);
}

void NumberSpinBox::commitText()
{
    const QString typed = bareText(lineEdit()->text());
    const QString name = m_quantity.isEmpty() ? tr("The value") : m_quantity;
    std::optional<double> value;
    if (m_hasSpecial && typed == m_specialText)
        value = m_specialValue;
    else
        value = parseNumber(typed, locale());
    if (!value) {
        const QString refusal =
            tr("%1: '%2' is not a number; %3 is kept.").arg(name, typed, textFromValue(m_accepted));
        setNumber(m_accepted);
        showMessage(refusal);
        emit refused(refusal);
        return;
    }
    commitValue(*value, typed);
}

void NumberSpinBox::commitValue(double value, const QString& typed)
{
    const QString name = m_quantity.isEmpty() ? tr("The value") : m_quantity;
    if (!inDomain(value)) {
        const QString refusal = tr("%1 = %2 is outside %3; %4 is kept.")
                                    .arg(name, typed, domainText(), textFromValue(m_accepted));
        setNumber(m_accepted);
        showMessage(refusal);
        emit refused(refusal);
        return;
    }
    showMessage(QString());
    if (value == m_accepted) {
        setNumber(m_accepted); // "3.250" typed shows as 3.25
        return;
    }
    m_accepted = value;
    {
        const QSignalBlocker blocker(this);
        m_internal = true;
        setValue(value);
        m_internal = false;
    }
    lineEdit()->setText(textFromValue(value));
    emit numberCommitted(value);
}

void NumberSpinBox::stepBy(int steps)
{
    const double step = stepType() == QAbstractSpinBox::AdaptiveDecimalStepType
                            ? adaptiveStep(m_accepted, steps)
                            : singleStep();
    const double next = tidy(m_accepted + steps * step);
    if (!inDomain(next))
        return; // the arrows stop at the domain's edge
    showMessage(QString());
    m_accepted = next;
    m_internal = true;
    setValue(next);
    m_internal = false;
    lineEdit()->setText(textFromValue(next));
    emit numberCommitted(next);
}

QAbstractSpinBox::StepEnabled NumberSpinBox::stepEnabled() const
{
    if (isReadOnly() || !isEnabled())
        return StepNone;
    StepEnabled enabled = StepNone;
    const double up = singleStep() > 0.0 ? m_accepted + singleStep() : m_accepted;
    if (inDomain(tidy(up)) || stepType() == QAbstractSpinBox::AdaptiveDecimalStepType)
        enabled |= StepUpEnabled;
    if (m_accepted > m_minimum)
        enabled |= StepDownEnabled;
    return enabled;
}

void NumberSpinBox::focusOutEvent(QFocusEvent* event)
{
    commitText();
    QDoubleSpinBox::focusOutEvent(event);
}

void NumberSpinBox::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter)
        commitText();
    QDoubleSpinBox::keyPressEvent(event);
}

void NumberSpinBox::changeEvent(QEvent* event)
{
    QDoubleSpinBox::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        styleMessage();
    if (event->type() == QEvent::LocaleChange)
        setNumber(m_accepted);
}

void NumberSpinBox::showMessage(const QString& message)
{
    m_message->setText(message);
    m_message->setVisible(!message.isEmpty());
}

void NumberSpinBox::styleMessage()
{
    m_message->setStyleSheet(errorStyleSheet(palette()));
}

} // namespace ardrone::widgets
