#pragma once
/// \file The one-click lab report: every answer of the handout (2.1-2.11, 3.1-3.3) computed by the
/// cores, written as one PDF (A4, title page, a section per question, page numbers) plus every
/// figure as PNG and SVG, every table as CSV and an index report.json:
///
///   <out>/report.pdf, <out>/figures/<name>.png|.svg, <out>/tables/<name>.csv, <out>/report.json
///
/// report.json lists the files and, under "layout", the page each section starts on (and the
/// number the contents print for it) and where each table landed.
///
/// Everything is first written into a staging folder inside <out> and moved into place when
/// complete, so an interrupted run never leaves a half-written report. Missing flights do not stop
/// the report: the sections that need them say so. Needs a QApplication (offscreen works); the
/// GUI calls buildReport() from a worker-free slot or the command line `ardrone-lab report`.
#include "app/report/report_layout.h"
#include "core/common/progress.h"
#include "core/model/parameters.h"
#include "core/workspace/workspace.h"

#include <optional>
#include <string>
#include <vector>

namespace ardrone::report {

/// Poles of the identified sampled loops beyond this radius are the delay's (aliased) poles, not
/// the height dynamics: left out of the pole-zero map's view and the PDF table of 3.3 (kept in the
/// CSV), and out of the exported script's comparison [rad/s].
constexpr double kDominantPoleRadius = 12.0;

struct ReportOptions {
    double kp = 1.0;   ///< k_p of the schemes' closed loops in 2.10 [(m/s)/m]
    double kd = 0.0;   ///< k_d of scheme 1 [N s/m]; 0 = m * 5.81998 1/s (the kit's lag pole)
    int padeOrder = 3; ///< Pade order of the kit loop's delay (1..10)
    bool identification = true;                         ///< section 3.3's grey-box identification
    std::string identificationStructure = "inner-loop"; ///< see ident::parseStructure
    std::string authors;                                ///< group line on the title page (optional)
};

struct ReportRequest {
    std::string flightDataDir;  ///< folder with the height_step_*.mat flights (may be empty)
    std::string outDir;         ///< created if missing
    std::string parametersFile; ///< empty: the built-in ardrone2-indoor-hull.json
    /// When set, used instead of parametersFile (the workbench's current model).
    std::optional<model::QuadrotorParameters> parameters;
    ReportOptions options;
};

/// The report options of a workbench session: k_p and k_d of the Height control panel (the
/// report compares both schemes at the same gains, as the panel's overlay does), the Root locus
/// panel's Pade order (exact -> the default 3: the report's kit loop is rational) and the
/// Identification panel's structure.
ReportOptions reportOptionsFromWorkspace(const io::Workspace& workspace);

/// One file written, relative to outDir.
struct ReportFile {
    std::string path;    ///< "figures/rlocus_scheme1.png"
    std::string kind;    ///< "pdf", "png", "svg", "csv", "json"
    std::string title;   ///< caption of the figure or table
    std::string section; ///< handout question ("2.11"), empty for the PDF and the index
};

struct ReportResult {
    std::string outDir;
    std::string pdfPath; ///< absolute
    int pages = 0;       ///< pages of report.pdf
    int figures = 0;     ///< figures (each as PNG and SVG)
    int tables = 0;      ///< tables (each as CSV)
    std::vector<ReportFile> files;
    std::vector<std::string> flightsFound;
    std::vector<std::string> missingData; ///< one line per section that lacks data, and why
    double seconds = 0.0;                 ///< wall-clock time of the whole build [s]
    PrintedLayout layout; ///< pagination of report.pdf (also in report.json under "layout")
};

/// Builds the report. InputError for a data folder that exists but cannot be read, an out
/// folder that cannot be created or written, bad options or a bad parameter file;
/// Cancelled when `progress` returns false (nothing is left in outDir then). `progress` is called
/// at each section and again after every figure, table, identification step and printed page
/// (with the same count), so a window that processes its events there stays responsive.
class ReportBuilder {
public:
    explicit ReportBuilder(ReportRequest request);
    ReportResult build(const ProgressCallback& progress = {});

private:
    ReportRequest m_request;
};

/// ReportBuilder(request).build(progress).
ReportResult buildReport(const ReportRequest& request, const ProgressCallback& progress = {});

/// Counts the page objects ("/Type /Page", not "/Pages") of a PDF file; 0 if unreadable.
int countPdfPages(const std::string& path);

} // namespace ardrone::report
