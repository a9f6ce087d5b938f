// `ardrone-lab report`: the one-click lab report (PDF, figures as PNG and SVG, tables as CSV,
// report.json), headless. See app/report/report_builder.h.
#include "app/cli/commands.h"
#include "app/cli/report_settings.h"

#include "app/report/report_builder.h"
#include "core/common/error.h"
#include "core/common/format.h"
#include "core/ident/greybox_structures.h"

#include <QApplication>

#include <cstdlib>
#include <memory>
#include <ostream>

namespace ardrone::cli {

namespace {

/// Qt's own messages (libpng's "Write Error" on a full disk, QStandardPaths) stay off stderr
/// while the report is built: its outcome is the one line of the exit path (a qFatal still
/// aborts).
class QuietQtMessages {
public:
    QuietQtMessages()
        : m_previous(
              qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString&) {}))
    {
    }
    ~QuietQtMessages() { qInstallMessageHandler(m_previous); }
    QuietQtMessages(const QuietQtMessages&) = delete;
    QuietQtMessages& operator=(const QuietQtMessages&) = delete;

private:
    QtMessageHandler m_previous;
};

/// Widgets (the figures are drawn by PlotWidget) need a QApplication; without a display the
/// offscreen platform draws them.
std::unique_ptr<QApplication> ensureApplication()
{
    if (QCoreApplication::instance()) {
        if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
            throw ComputationError(
                "the report needs a QApplication (figures are drawn by widgets)");
        return nullptr;
    }
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") &&
        !std::getenv("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "ardrone-lab";
    static char* argv[] = {name, nullptr};
    return std::make_unique<QApplication>(argc, argv);
}

int run(const CliArgs& args, std::ostream& out, std::ostream& err)
{
    report::ReportRequest request = reportRequestFromArgs(args, "the report is written to");
    request.options.identification = !args.has("no-ident");
    request.options.authors = args.text("authors");
    request.options.discussion = args.has("discussion");
    request.coverPdf = args.text("cover");
    if (args.has("cover") && request.coverPdf.empty())
        throw InputError("--cover: the file name is empty");

    const QuietQtMessages quiet;
    const auto application = ensureApplication();
    const report::ReportResult result = report::buildReport(request);

    out << "wrote " << result.pdfPath << " (" << result.pages << " pages), " << result.figures
        << " figures (PNG and SVG) and " << result.tables << " tables (CSV) in "
        << formatNumber(result.seconds, 3) << " s\n"
        << "flights: " << result.flightsFound.size() << " of 4 Table 1 flights read"
        << (result.unreadableFlights.empty()
                ? std::string()
                : ", " + std::to_string(result.unreadableFlights.size()) + " unreadable")
        << "\n";
    for (const std::string& line : result.missingData)
        out << "missing data: " << line << "\n";
    out << "index: " << result.outDir << "/report.json\n";
    if (result.unreadableFlights.empty())
        return 0;
    // The report is whole, but an input is bad: say which, and exit as for bad input.
    std::string flights;
    for (const std::string& problem : result.unreadableFlights)
        flights += (flights.empty() ? "" : "; ") + problem;
    err << "ardrone-lab report: " << result.unreadableFlights.size()
        << " of 4 flights cannot be read (" << flights
        << "); the report was written without them\n";
    return kExitBadInput;
}

} // namespace

const Command reportCommand = {
    "report",
    "lab report: the results of 2.1-3.3 with a space for your discussion, as PDF and LaTeX, "
    "figures (PNG, SVG), tables (CSV)",
    "--data DIR --out DIR [--params FILE] [--kp K] [--kd KD] [--pade N] [--structure S] "
    "[--no-ident] [--authors TEXT] [--discussion] [--cover FILE.pdf]",
    reportSettingOptions(
        "output folder (report.pdf, report.tex, figures/, tables/, report.json)",
        "identification structure of 3.3 (default inner-loop): " + ident::structureGrammar(),
        {flagOption("no-ident", "leave out the identification of 3.3 (faster)"),
         valueOption("authors", "TEXT", "group and student names for the title block"),
         flagOption("discussion", "add the workbench's own discussion under each discussion "
                                  "space, marked for teaching staff (students write their own)"),
         valueOption("cover", "FILE.pdf",
                     "put the first page of FILE.pdf (the course's cover page) first")}),
    &run};

} // namespace ardrone::cli
