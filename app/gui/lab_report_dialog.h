#pragma once
/// \file File > Write lab report: the report of `ardrone-lab report` for the session on screen
/// (the Model panel's parameters, the Height control gains, the Root locus Pade order, the
/// Identification structure), with the flights' folder, the output folder, the group line, the
/// course's cover page and (for teaching staff) the workbench's own discussion asked in one
/// dialog, a progress dialog that can cancel, and the PDF offered at the end.
#include "app/report/report_builder.h"

#include <QDialog>
#include <QString>

class QCheckBox;
class QLineEdit;

namespace ardrone::app {

class MainWindow;

struct LabReportSettings {
    QString flightDataDir; ///< the Table 1 flights height_step_*.mat (may be empty)
    QString outDir;        ///< report.pdf, figures/, tables/, report.json
    QString authors;       ///< group line of the title block
    QString coverPdf;      ///< the course's cover page (its first page goes first); may be empty
    bool identification = true;
    /// The workbench's own discussion under each discussion space (teaching staff); never
    /// remembered: every report starts without it.
    bool discussion = false;
};

/// The request for the window's session (no dialogs).
report::ReportRequest labReportRequest(const MainWindow& window, const LabReportSettings& settings);

/// Proposed settings: the folder of the loaded Table 1 flights (else the course's folder), the
/// last output folder used (else ~/ardrone-lab-report), the last group line and cover.
LabReportSettings proposedLabReportSettings();

/// The dialog that asks for the settings.
class LabReportDialog : public QDialog {
    Q_OBJECT
public:
    explicit LabReportDialog(const LabReportSettings& proposed, QWidget* parent = nullptr);
    LabReportSettings settings() const;

private:
    QLineEdit* m_flights = nullptr;
    QLineEdit* m_out = nullptr;
    QLineEdit* m_authors = nullptr;
    QLineEdit* m_cover = nullptr;
    QCheckBox* m_identification = nullptr;
    QCheckBox* m_discussion = nullptr;
};

/// The whole action: dialog, report with progress and cancel, result message. The figures are
/// drawn by widgets, so the report runs on the GUI thread; its progress callback keeps the
/// window painting and carries the cancel button.
void writeLabReportInteractive(MainWindow& window);

} // namespace ardrone::app
