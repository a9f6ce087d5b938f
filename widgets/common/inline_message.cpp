#include "widgets/common/inline_message.h"

#include <QCoreApplication>
#include <QEvent>
#include <QLayout>
#include <QMainWindow>
#include <QScrollArea>
#include <QStatusBar>

namespace ardrone::widgets {

namespace {

/// Layout levels between a message label and its scroll area's widget (label, group box, column,
/// scroll area) and a spare one.
constexpr int kLayoutPasses = 5;

/// The sign before a line of each kind (the colour is not the only cue).
QString kindSign(MessageKind kind)
{
    switch (kind) {
    case MessageKind::Error:
        return QStringLiteral("✖ ");
    case MessageKind::Warning:
        return QStringLiteral("⚠ ");
    case MessageKind::Ok:
        return QStringLiteral("✔ ");
    case MessageKind::Plain:
        break;
    }
    return {};
}

} // namespace

MessageLabel::MessageLabel(QWidget* parent) : QLabel(parent)
{
    setWordWrap(true);
    setTextFormat(Qt::RichText);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    hide();
}

void MessageLabel::setLines(std::vector<Line> lines)
{
    m_lines = std::move(lines);
    render();
}

void MessageLabel::setMessages(MessageKind kind, const QStringList& texts)
{
    std::vector<Line> lines;
    for (const QString& text : texts)
        lines.push_back({kind, text});
    setLines(std::move(lines));
}

QString MessageLabel::plainText() const
{
    QStringList texts;
    for (const Line& line : m_lines)
        texts << line.text;
    return texts.join(QLatin1Char('\n'));
}

void MessageLabel::render()
{
    QString html;
    for (const Line& line : m_lines) {
        const QString text = (kindSign(line.kind) + line.text).toHtmlEscaped();
        html += line.kind == MessageKind::Plain
                    ? QStringLiteral("<div>%1</div>").arg(text)
                    : QStringLiteral("<div style='color:%1'>%2</div>")
                          .arg(messageColor(line.kind, palette()).name(), text);
    }
    setText(html);
    setVisible(!m_lines.empty());
}

void MessageLabel::changeEvent(QEvent* event)
{
    QLabel::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        render();
}

void MessageLabel::reveal(const QString& status, int timeoutMs)
{
    scrollIntoView(this);
    if (auto* mainWindow = qobject_cast<QMainWindow*>(window()))
        mainWindow->statusBar()->showMessage(status, timeoutMs);
}

void scrollIntoView(QWidget* widget)
{
    // The label's new height reaches the scroll area through posted layout requests, one level
    // of nesting per pass (a request posted while handling one waits for the next pass): handle
    // them now, so the area scrolls to where the label is, not where it was.
    for (int pass = 0; pass < kLayoutPasses; ++pass)
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    QWidget* inner = widget;
    for (QWidget* w = widget->parentWidget(); w; w = w->parentWidget()) {
        if (auto* area = qobject_cast<QScrollArea*>(w)) {
            area->ensureWidgetVisible(inner);
            inner = area;
        }
    }
}

} // namespace ardrone::widgets
