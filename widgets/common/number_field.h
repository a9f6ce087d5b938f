#pragma once
/// \file A numeric field that keeps exactly what the user typed. QDoubleSpinBox rounds a value
/// to its decimals, clamps it to its range and commits every keystroke; this one:
///  - commits on Enter, on leaving the field and on the arrow keys (never half-typed: "3.25" is
///    not first "3");
///  - keeps the typed number exactly (up to kExactDecimals decimals) and shows it in its
///    shortest form ("3.25", "1e-06"), in the widget's locale ("3,2" in a comma locale; the C
///    locale's "3.2" is read too);
///  - refuses a number outside its domain, or a text that is not a number, with a message beside
///    the field (messageLabel()) naming the quantity, the value and the domain; the value before
///    stays. Nothing is clamped.
/// Owners listen to numberCommitted (a value in the domain the user committed), not to
/// valueChanged.
#include <QDoubleSpinBox>
#include <QString>

class QLabel;

namespace ardrone::widgets {

/// The domain of a gain (k_p, k_d) in every panel: the command line's (`--kp`, `--kd`).
constexpr double kGainMinimum = 1e-6;
constexpr double kGainMaximum = 1e4;

class NumberSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    /// Decimals kept of a typed number (more than any lab value has; below a double's noise).
    static constexpr int kExactDecimals = 12;

    explicit NumberSpinBox(QWidget* parent = nullptr);

    /// The values accepted: [minimum, maximum], or (minimum, maximum] when `minimumOpen`.
    void setDomain(double minimum, double maximum, bool minimumOpen = false);
    double domainMinimum() const { return m_minimum; }
    double domainMaximum() const { return m_maximum; }
    /// The name the messages give the value ("k_p", "Plot length").
    void setQuantityName(const QString& name) { m_quantity = name; }
    /// A value shown as a word ("automatic" for 0), accepted as typed.
    void setSpecialValue(double value, const QString& text);

    /// The value held (the last accepted one).
    double number() const { return m_accepted; }
    /// Shows `value` without numberCommitted (no check: the owner's value). Clears the message.
    void setNumber(double value);
    /// The message of the last refusal (empty when the last commit was accepted).
    QString message() const;
    /// The label that shows the message: created with the field, hidden while there is none;
    /// the owner puts it in its layout beside or below the field.
    QLabel* messageLabel() const { return m_message; }

    QValidator::State validate(QString& text, int& position) const override;
    double valueFromText(const QString& text) const override;
    QString textFromValue(double value) const override;
    void fixup(QString& input) const override;
    void stepBy(int steps) override;

signals:
    /// The user committed `value` (typed and Enter, left the field, arrows), within the domain.
    void numberCommitted(double value);
    /// The user committed a value the domain refuses; `message` is shown beside the field.
    void refused(const QString& message);

protected:
    StepEnabled stepEnabled() const override;
    void focusOutEvent(QFocusEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    /// The text without prefix and suffix, trimmed.
    QString bareText(const QString& text) const;
    bool inDomain(double value) const;
    QString domainText() const;
    /// Checks what was typed: accepts (numberCommitted), or refuses (message, value kept).
    void commitText();
    /// `value` (typed as `typed`) accepted, or refused when outside the domain.
    void commitValue(double value, const QString& typed);
    void showMessage(const QString& message);
    void styleMessage();

    double m_minimum = 0.0;
    double m_maximum = 1e4;
    bool m_minimumOpen = false;
    QString m_quantity;
    bool m_hasSpecial = false;
    double m_specialValue = 0.0;
    QString m_specialText;
    double m_accepted = 0.0; ///< the value held
    bool m_internal = false; ///< setValue() of this class, not a value committed from outside
    QLabel* m_message = nullptr;
};

} // namespace ardrone::widgets
