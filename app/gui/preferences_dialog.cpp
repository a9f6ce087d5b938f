#include "app/gui/preferences_dialog.h"

#include "core/experiment/step_experiments.h"
#include "widgets/common/message_colors.h"
#include "widgets/panels/shared/flight_files.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>

namespace ardrone::app {

namespace {
QString courseFileNames()
{
    QStringList names;
    for (const experiment::Table1Row& row : experiment::table1())
        names << QString::fromStdString(row.flightFile);
    return names.join(QStringLiteral(", "));
}
} // namespace

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Preferences"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    auto* row = new QHBoxLayout;
    m_folder = new QLineEdit(this);
    m_folder->setObjectName(QStringLiteral("courseFolder"));
    m_folder->setPlaceholderText(tr("not known yet: found the first time you load the four"));
    m_folder->setToolTip(
        tr("The folder holding the course's four flights (%1)").arg(courseFileNames()));
    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* detect = new QPushButton(tr("Find ../shared/flight-data"), this);
    detect->setToolTip(tr("The course's folder next to the working directory or the program"));
    row->addWidget(m_folder, 1);
    row->addWidget(browse);
    row->addWidget(detect);
    form->addRow(tr("Course flights:"), row);
    layout->addLayout(form);
    auto* note = new QLabel(tr("The Start here link \"course flights\", File > Load the course's "
                               "four flights and the panels' buttons load %1 from this folder.")
                                .arg(courseFileNames()),
                            this);
    note->setWordWrap(true);
    layout->addWidget(note);
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("preferencesMessage"));
    m_message->setWordWrap(true);
    m_message->setStyleSheet(widgets::errorStyleSheet(palette()));
    layout->addWidget(m_message);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browse, &QPushButton::clicked, this, &PreferencesDialog::browse);
    connect(detect, &QPushButton::clicked, this, [this] {
        const QString found = widgets::flightfiles::detectedCourseFolder();
        if (found.isEmpty())
            m_message->setText(tr("No ../shared/flight-data with the four flights next to the "
                                  "working directory or the program: choose the folder."));
        else
            setCourseFolder(found);
    });
    connect(m_folder, &QLineEdit::textChanged, this, &PreferencesDialog::check);
    setCourseFolder(widgets::flightfiles::courseFolderSetting());
    resize(640, sizeHint().height());
}

QString PreferencesDialog::courseFolder() const
{
    return m_folder->text().trimmed();
}

void PreferencesDialog::setCourseFolder(const QString& folder)
{
    m_folder->setText(folder);
    check();
}

void PreferencesDialog::browse()
{
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("Folder of the course's flights"), courseFolder());
    if (!folder.isEmpty())
        setCourseFolder(folder);
}

void PreferencesDialog::check()
{
    const QString folder = courseFolder();
    m_message->setText(
        folder.isEmpty() || widgets::flightfiles::holdsCourseFlights(folder)
            ? QString()
            : tr("%1 does not hold the four flights (%2).").arg(folder, courseFileNames()));
}

void PreferencesDialog::accept()
{
    check();
    if (!m_message->text().isEmpty())
        return;
    widgets::flightfiles::setCourseFolderSetting(courseFolder());
    QDialog::accept();
}

} // namespace ardrone::app
