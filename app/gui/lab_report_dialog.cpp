#include "app/gui/lab_report_dialog.h"

#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"
#include "core/common/error.h"
#include "core/common/progress.h"
#include "core/workspace/workspace.h"
#include "widgets/panels/shared/flight_files.h"

#include <QApplication>
#include <QCheckBox>
#include <QDesktopServices>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QUrl>
#include <QVBoxLayout>

namespace ardrone::app {

namespace {

const char* const kOutDirKey = "report/outDir";
const char* const kAuthorsKey = "report/authors";
const char* const kIdentificationKey = "report/identification";
const char* const kCoverKey = "report/cover";
/// Width of the folder fields [characters].
constexpr int kFolderFieldChars = 48;

/// A line edit with a "Browse…" button that picks a folder (or, with `fileFilter`, a file).
QWidget* folderField(QLineEdit* edit, const QString& caption, QWidget* parent,
                     const QString& fileFilter = {})
{
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    edit->setMinimumWidth(edit->fontMetrics().averageCharWidth() * kFolderFieldChars);
    auto* browse = new QPushButton(QObject::tr("Browse…"), row);
    browse->setToolTip(caption);
    QObject::connect(browse, &QPushButton::clicked, row, [edit, caption, row, fileFilter] {
        const QString chosen =
            fileFilter.isEmpty()
                ? QFileDialog::getExistingDirectory(row, caption, edit->text())
                : QFileDialog::getOpenFileName(row, caption, edit->text(), fileFilter);
        if (!chosen.isEmpty())
            edit->setText(chosen);
    });
    layout->addWidget(edit, 1);
    layout->addWidget(browse);
    return row;
}

} // namespace

report::ReportRequest labReportRequest(const MainWindow& window, const LabReportSettings& settings)
{
    const io::Workspace session = window.workspace()->collect();
    report::ReportRequest request;
    request.flightDataDir = settings.flightDataDir.toStdString();
    request.outDir = settings.outDir.toStdString();
    request.parameters = session.model.parameters;
    request.options = report::reportOptionsFromWorkspace(session);
    request.options.identification = settings.identification;
    request.options.authors = settings.authors.toStdString();
    request.options.discussion = settings.discussion;
    request.coverPdf = settings.coverPdf.toStdString();
    request.optionNames = report::sessionOptionNames(); // a refusal names the panel's field
    return request;
}

LabReportSettings proposedLabReportSettings()
{
    LabReportSettings settings;
    for (const auto& flight : widgets::FlightLibrary::instance().flights())
        if (flight->experimentKnown) {
            settings.flightDataDir = QFileInfo(flight->path).absolutePath();
            break;
        }
    if (settings.flightDataDir.isEmpty())
        settings.flightDataDir = widgets::flightfiles::courseFlightDirectory();
    const QSettings stored;
    settings.outDir =
        stored.value(kOutDirKey, QDir::home().filePath(QStringLiteral("ardrone-lab-report")))
            .toString();
    settings.authors = stored.value(kAuthorsKey).toString();
    settings.coverPdf = stored.value(kCoverKey).toString();
    settings.identification = stored.value(kIdentificationKey, true).toBool();
    return settings;
}

LabReportDialog::LabReportDialog(const LabReportSettings& proposed, QWidget* parent)
    : QDialog(parent), m_flights(new QLineEdit(proposed.flightDataDir, this)),
      m_out(new QLineEdit(proposed.outDir, this)), m_authors(new QLineEdit(proposed.authors, this)),
      m_cover(new QLineEdit(proposed.coverPdf, this)),
      m_identification(
          new QCheckBox(tr("&Identify the closed loop (3.3, a few seconds more)"), this)),
      m_discussion(new QCheckBox(
          tr("Add the workbench's own &discussion (for teaching staff, not for hand-in)"), this))
{
    setWindowTitle(tr("Write lab report"));
    m_flights->setToolTip(tr("Folder with the Table 1 flights height_step_*.mat; sections without "
                             "their flight say so in the report"));
    m_out->setToolTip(tr("report.pdf, report.tex (LaTeX, to write your discussion in), figures/ "
                         "(PNG and SVG), tables/ (CSV) and report.json go here; an earlier report "
                         "in it is replaced only when the new one is complete, and an edited "
                         "report.tex never"));
    m_authors->setToolTip(tr("Group and student names for the title page"));
    m_authors->setPlaceholderText(tr("Group 7: A. Student, B. Student"));
    m_cover->setToolTip(tr("The course's cover page (PDF): its first page goes first. Empty: the "
                           "report starts with a plain title block"));
    m_cover->setPlaceholderText(tr("optional: the course's cover page (PDF)"));
    m_discussion->setChecked(proposed.discussion);
    m_discussion->setToolTip(
        tr("The report leaves a space \"Discussion (your own words)\" under every question that "
           "asks to discuss. Ticked, the workbench's own discussion follows each space, marked "
           "\"for teaching staff\": a report to hand in is written without it."));
    m_identification->setChecked(proposed.identification);
    m_identification->setToolTip(
        tr("Grey-box identification of the inner loop on the four flights (section 3.3)"));

    auto* form = new QFormLayout;
    form->addRow(tr("&Flights:"), folderField(m_flights, tr("Folder of the flights"), this));
    form->addRow(tr("&Output:"), folderField(m_out, tr("Folder of the report"), this));
    form->addRow(tr("&Group:"), m_authors);
    form->addRow(tr("&Cover:"), folderField(m_cover, tr("The course's cover page"), this,
                                            tr("PDF files (*.pdf)")));
    form->addRow(QString(), m_identification);
    form->addRow(QString(), m_discussion);
    auto* note = new QLabel(tr("The report gives the workbench's results and leaves the "
                               "discussion to you. It uses this session's model, the gains of the "
                               "Height control panel, the Pade order of the Root locus panel and "
                               "the structure of the Identification panel."),
                            this);
    note->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("&Write report"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(note);
    layout->addWidget(buttons);
}

LabReportSettings LabReportDialog::settings() const
{
    LabReportSettings settings;
    settings.flightDataDir = m_flights->text().trimmed();
    settings.outDir = m_out->text().trimmed();
    settings.authors = m_authors->text().trimmed();
    settings.coverPdf = m_cover->text().trimmed();
    settings.identification = m_identification->isChecked();
    settings.discussion = m_discussion->isChecked();
    return settings;
}

void writeLabReportInteractive(MainWindow& window)
{
    LabReportDialog dialog(proposedLabReportSettings(), &window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const LabReportSettings settings = dialog.settings();
    if (settings.outDir.isEmpty()) {
        QMessageBox::warning(&window, dialog.windowTitle(),
                             QObject::tr("Choose an output folder."));
        return;
    }
    QSettings stored;
    stored.setValue(kOutDirKey, settings.outDir);
    stored.setValue(kAuthorsKey, settings.authors);
    stored.setValue(kIdentificationKey, settings.identification);
    stored.setValue(kCoverKey, settings.coverPdf);

    QProgressDialog progress(QObject::tr("Writing the lab report…"), QObject::tr("Cancel"), 0, 1,
                             &window);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    const ProgressCallback onProgress = [&progress](int done, int total) {
        progress.setMaximum(total);
        progress.setValue(done);
        QApplication::processEvents();
        return !progress.wasCanceled();
    };
    report::ReportResult result;
    try {
        result = report::buildReport(labReportRequest(window, settings), onProgress);
    } catch (const Cancelled&) {
        window.statusBar()->showMessage(QObject::tr("Lab report cancelled; nothing was written"),
                                        5000);
        return;
    } catch (const std::exception& error) {
        progress.reset();
        QMessageBox::warning(&window, dialog.windowTitle(), QString::fromStdString(error.what()));
        return;
    }
    progress.reset();
    const QString pdf = QString::fromStdString(result.pdfPath);
    QString summary =
        QObject::tr("Wrote %1 (%2 pages) and report.tex beside it (LaTeX: write your discussion "
                    "there), %3 figures (PNG and SVG) and %4 tables (CSV) in %5 s.")
            .arg(QDir::toNativeSeparators(pdf))
            .arg(result.pages)
            .arg(result.figures)
            .arg(result.tables)
            .arg(result.seconds, 0, 'f', 1);
    if (!result.unreadableFlights.empty())
        summary += QObject::tr("\n%n flight(s) could not be read; the report names each with its "
                               "error.",
                               nullptr, int(result.unreadableFlights.size()));
    window.statusBar()->showMessage(summary, 10000);
    QStringList missing;
    for (const std::string& line : result.missingData)
        missing << QString::fromStdString(line);
    QMessageBox box(result.unreadableFlights.empty() ? QMessageBox::Information
                                                     : QMessageBox::Warning,
                    dialog.windowTitle(), summary, QMessageBox::Close, &window);
    if (!missing.isEmpty())
        box.setDetailedText(QObject::tr("Sections without data:\n") + missing.join('\n'));
    QPushButton* openPdf = box.addButton(QObject::tr("Open &PDF"), QMessageBox::AcceptRole);
    QPushButton* openFolder = box.addButton(QObject::tr("Open &folder"), QMessageBox::ActionRole);
    box.exec();
    if (box.clickedButton() == openPdf)
        QDesktopServices::openUrl(QUrl::fromLocalFile(pdf));
    else if (box.clickedButton() == openFolder)
        QDesktopServices::openUrl(QUrl::fromLocalFile(QString::fromStdString(result.outDir)));
}

} // namespace ardrone::app
