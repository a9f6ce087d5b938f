// `ardrone-lab report`: the one-click lab report (PDF, figures as PNG and SVG, tables as CSV,
// report.json), headless. See app/report/report_builder.h.
#include "app/cli/commands.h"

#include "app/report/report_builder.h"
#include "core/common/error.h"
#include "core/common/format.h"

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

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    if (!args.has("out"))
        throw InputError("--out DIR is required (the folder the report is written to)");
    if (!args.has("data"))
        throw InputError("--data DIR is required (the folder with the height_step_*.mat flights; "
                         "an empty folder writes the report without them)");
    report::ReportRequest request;
    request.flightDataDir = args.text("data");
    request.outDir = args.text("out");
    request.parametersFile = args.text("params");
    request.options.kp = args.number("kp", request.options.kp);
    request.options.kd = args.number("kd", 0.0);
    request.options.padeOrder = args.integer("pade", request.options.padeOrder);
    request.options.identificationStructure =
        args.text("structure", request.options.identificationStructure);
    request.options.identification = !args.has("no-ident");
    request.options.authors = args.text("authors");
    if (request.flightDataDir.empty())
        throw InputError("--data: the folder name is empty");

    const QuietQtMessages quiet;
    const auto application = ensureApplication();
    const report::ReportResult result = report::buildReport(request);

    out << "wrote " << result.pdfPath << " (" << result.pages << " pages), " << result.figures
        << " figures (PNG and SVG) and " << result.tables << " tables (CSV) in "
        << formatNumber(result.seconds, 3) << " s\n"
        << "flights: " << result.flightsFound.size() << " of 4 Table 1 flights found\n";
    for (const std::string& line : result.missingData)
        out << "missing data: " << line << "\n";
    out << "index: " << result.outDir << "/report.json\n";
    return 0;
}

} // namespace

const Command reportCommand = {
    "report",
    "one-click lab report: PDF answering 2.1-3.3, figures (PNG, SVG), tables (CSV)",
    "--data DIR --out DIR [--params FILE] [--kp K] [--kd KD] [--pade N] [--structure S] "
    "[--no-ident] [--authors TEXT]",
    {valueOption("data", "DIR", "folder with the Table 1 flights height_step_*.mat"),
     valueOption("out", "DIR", "output folder (report.pdf, figures/, tables/, report.json)"),
     valueOption("params", "FILE", "parameter file (default data/ardrone2-indoor-hull.json)"),
     numberOption("kp", "K", "k_p of the schemes' closed loops in 2.10 (default 1)",
                  domains::gain()),
     numberOption("kd", "KD", "k_d of scheme 1 [N s/m] (default m x 5.81998 1/s)",
                  domains::gain("N s/m")),
     numberOption("pade", "N", "Pade order of the kit loop's delay (default 3)",
                  domains::padeOrder()),
     valueOption("structure", "S",
                 "identification structure of 3.3: inner-loop[:zero][,limit], scheme1, "
                 "tf:NP,NZ[,delay] (default inner-loop)"),
     flagOption("no-ident", "leave out the identification of 3.3 (faster)"),
     valueOption("authors", "TEXT", "group and student names for the title page")},
    &run};

} // namespace ardrone::cli
