#pragma once
/// \file Edit > Preferences: the settings the workbench remembers between sessions that belong to
/// no workspace — the folder of the course's four flights (found the first time they are loaded
/// from a folder that holds them; the Start here link, File > Load the course's flights and the
/// panels' buttons load them from there).
#include <QDialog>

class QLabel;
class QLineEdit;

namespace ardrone::app {

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);

    QString courseFolder() const;
    void setCourseFolder(const QString& folder);

public slots:
    /// Saves the folder (an empty one forgets it); refuses a folder without the four flights.
    void accept() override;

private:
    void browse();
    void check();

    QLineEdit* m_folder = nullptr;
    QLabel* m_message = nullptr;
};

} // namespace ardrone::app
