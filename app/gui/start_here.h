#pragma once
#include <QFrame>

class QLabel;

namespace ardrone::app {

/// A one-line path through the handout above the panels: each step is a link that opens its
/// panel ("2.10 Height control"), one loads the course's four flights, one writes the report.
/// "Hide" remembers the choice (QSettings "startHere/hidden"); View > Start here shows it again.
class StartHereBar : public QFrame {
    Q_OBJECT
public:
    explicit StartHereBar(QWidget* parent = nullptr);

    static bool hiddenByUser();
    static void setHiddenByUser(bool hidden);

signals:
    /// A panel link: its tab title ("Model", "Height control", ...).
    void panelRequested(const QString& panelTitle);
    void courseFlightsRequested();
    void reportRequested();
    /// The user pressed Hide.
    void dismissed();

protected:
    void changeEvent(QEvent* event) override;

private:
    void linkActivated(const QString& link);
    void refreshText();

    QLabel* m_text = nullptr;
};

} // namespace ardrone::app
