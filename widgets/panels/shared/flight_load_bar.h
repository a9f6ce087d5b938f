#pragma once
/// \file The buttons that load flights into the shared library, as Experiments and
/// Identification show them: Open… (the file dialog), Recent (optional) and the course's four
/// flights (from their folder in the Preferences; the file dialog when it is not known yet), with
/// the outcome beside them: "loading NAME ...", then the errors naming each file (repeated in the
/// status bar), cleared by the next load.
#include <QStringList>
#include <QWidget>

class QPushButton;
class QToolButton;

namespace ardrone::widgets {

class MessageLabel;

class FlightLoadBar : public QWidget {
    Q_OBJECT
public:
    FlightLoadBar(bool withRecent, QWidget* parent = nullptr);

    /// Reads `paths` off the GUI thread into the library; the outcome is shown here.
    void loadInBackground(const QStringList& paths);
    /// The course's four flights (flightfiles::askForCourseFlights), in the background.
    void loadCourseFlights();
    /// The same, read now; false (errors shown) when one failed or none was chosen.
    bool loadCourseFlightsNow();
    /// Reads `paths` now; false when one failed (the errors shown).
    bool loadNow(const QStringList& paths);
    /// The message beside the buttons (loading, load errors), plain text.
    QString statusText() const;
    QPushButton* courseButton() const { return m_course; }

private:
    void showErrors(const QStringList& errors);

    QPushButton* m_course = nullptr;
    QToolButton* m_recent = nullptr;
    MessageLabel* m_status = nullptr;
};

} // namespace ardrone::widgets
