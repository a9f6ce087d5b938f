#pragma once
/// \file Inline messages of the panels (load errors, saturation warnings, confirmations): each
/// line in its kind's colour (message_colors.h), drawn again when the theme changes; a failure is
/// revealed where the user looks: its label scrolled into view in the panel's scroll area and
/// the message repeated in the window's status bar.
#include "widgets/common/message_colors.h"

#include <QLabel>
#include <QString>
#include <QStringList>

#include <vector>

namespace ardrone::widgets {

class MessageLabel : public QLabel {
    Q_OBJECT
public:
    struct Line {
        MessageKind kind = MessageKind::Plain;
        QString text; ///< plain text (escaped when shown)
    };

    explicit MessageLabel(QWidget* parent = nullptr);

    /// Shows `lines` (hidden when empty).
    void setLines(std::vector<Line> lines);
    /// One line per text, all of `kind`.
    void setMessages(MessageKind kind, const QStringList& texts);
    const std::vector<Line>& lines() const { return m_lines; }
    /// The text of the lines, one a line (what the user reads, without markup).
    QString plainText() const;
    /// Scrolls the scroll areas around this label so that it is in view and shows `status` in
    /// the status bar of the main window it is in (if any) for `timeoutMs` (0: until replaced).
    void reveal(const QString& status, int timeoutMs = 0);

protected:
    void changeEvent(QEvent* event) override;

private:
    void render();

    std::vector<Line> m_lines;
};

/// Scrolls every scroll area around `widget` so that it is in view, after laying out what
/// changed (a message label that just grew).
void scrollIntoView(QWidget* widget);

} // namespace ardrone::widgets
