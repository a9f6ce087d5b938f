#pragma once
/// \file The one-click lab report: the workbench's results for every question of the handout
/// (2.1-2.11, 3.1-3.3) computed by the cores, written as one PDF (A4, a plain title block, a
/// section per question, page numbers), the same as editable LaTeX (report.tex), every figure as
/// PNG and SVG, every table as CSV and an index report.json:
///
///   <out>/report.pdf, <out>/report.tex, <out>/figures/<name>.png|.svg,
///   <out>/tables/<name>.csv, <out>/report.json [, <out>/cover.pdf, <out>/parameters.json]
///
/// Results, not answers: the report gives numbers, tables, figures and facts, and under every
/// question that asks to discuss, comment, relate or interpret an empty space "Discussion (your
/// own words)"; the workbench's own discussion is added only on request (ReportOptions::
/// discussion, for teaching staff). Under each table the `ardrone-lab` commands that print its
/// numbers. With a cover (the course's), its first page comes first.
///
/// report.json lists the files and, under "layout", the page each section starts on (and the
/// number the contents print for it) and where each table landed.
///
/// Everything is first written into a staging folder inside <out> and moved into place when
/// complete, so an interrupted or failed run never leaves a half-written report and keeps the
/// previous one whole. Missing or unreadable flights do not stop the report: the sections that
/// need them say so, an unreadable one with its error (ReportResult::unreadableFlights). Needs a
/// QApplication (offscreen works); the GUI calls buildReport() from a worker-free slot or the
/// command line `ardrone-lab report`.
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
    std::string authors; ///< group line of the title block (optional)
    /// The workbench's own discussion under each discussion space, marked for teaching staff.
    bool discussion = false;
};

/// What a refused option is called where the user set it: the command line's option, or the
/// workbench session's field (sessionOptionNames(), for the Write lab report dialog).
struct ReportOptionNames {
    std::string kp = "--kp";
    std::string kd = "--kd";
    std::string padeOrder = "--pade";
    std::string structure; ///< empty: the structure's own message ("structure 'tf:x': ...")
};

/// The fields of the session that reportOptionsFromWorkspace() reads the options from.
ReportOptionNames sessionOptionNames();

struct ReportRequest {
    std::string flightDataDir;  ///< folder with the height_step_*.mat flights (may be empty)
    std::string outDir;         ///< created if missing
    std::string parametersFile; ///< empty: the built-in ardrone2-indoor-hull.json
    /// When set, used instead of parametersFile (the workbench's current model).
    std::optional<model::QuadrotorParameters> parameters;
    ReportOptions options;
    std::string coverPdf;          ///< its first page goes first (the course's cover); empty: none
    ReportOptionNames optionNames; ///< named by a refusal of the options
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

/// The commands that print a table's numbers.
struct TableEvidence {
    std::string table; ///< ReportTable::name (tables/<name>.csv)
    std::vector<std::string> commands;
};

struct ReportResult {
    std::string outDir;
    std::string pdfPath; ///< absolute
    int pages = 0;       ///< pages of report.pdf
    int figures = 0;     ///< figures (each as PNG and SVG)
    int tables = 0;      ///< tables (each as CSV)
    std::vector<ReportFile> files;
    std::vector<std::string> flightsFound; ///< read
    /// Present but unreadable: "flight-data/height_step_2_4_0_25.mat: <error>".
    std::vector<std::string> unreadableFlights;
    std::vector<std::string> missingData;        ///< one line per section that lacks data, and why
    std::vector<std::string> discussionSections; ///< the questions given a discussion space
    std::vector<TableEvidence> evidence;         ///< per table of the documents, in order
    double seconds = 0.0;                        ///< wall-clock time of the whole build [s]
    /// 3.3's structure search came from the cache of an identical earlier run.
    bool structureSearchFromCache = false;
    std::string latexSha256; ///< of report.tex as written (a later edit is then recognized)
    PrintedLayout layout;    ///< pagination of report.pdf (also in report.json under "layout")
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
