#include "app/report/report_builder.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/flight_file.h"
#include "core/height/height_control.h"
#include "core/height/kit_loop.h"
#include "core/ident/identification.h"
#include "core/model/parameters.h"
#include "core/workspace/workspace.h"

#include "app/report/report_part.h"
#include "app/report/report_text.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>

#include <nlohmann/json.hpp>

#include <cmath>

namespace ardrone::report {

namespace {

constexpr const char* kCourse = "Unmanned Aerial Vehicles, M.Sc. in Aerospace Engineering";
constexpr const char* kLabTitle = "Modeling and Identification of the Parrot AR.Drone";
/// Progress steps: the parts' eight, report.json and one to spare.
constexpr int kProgressSteps = 10;

/// InputError for options out of range.
void checkOptions(const ReportRequest& request)
{
    const ReportOptions& options = request.options;
    if (request.outDir.empty())
        throw InputError("--out DIR is required");
    if (!(options.kp > 0.0) || !std::isfinite(options.kp))
        throw InputError("--kp must be a positive number (got " + num(options.kp) + ")");
    if (options.kd < 0.0 || !std::isfinite(options.kd))
        throw InputError("--kd must be a positive number (got " + num(options.kd) + ")");
    if (options.padeOrder < 1 || options.padeOrder > 10)
        throw InputError("--pade must be 1..10 (got " + std::to_string(options.padeOrder) + ")");
    ident::parseStructure(options.identificationStructure);
}

/// The Table 1 flights: a folder that is given must exist and be readable; missing or
/// unreadable files are noted in their row.
std::vector<RowFlight> readFlights(const std::string& flightDataDir)
{
    const QString dataDir = QString::fromStdString(flightDataDir);
    if (!flightDataDir.empty()) {
        const QFileInfo info(dataDir);
        if (!info.exists())
            throw InputError("--data " + flightDataDir + ": no such folder");
        if (!info.isDir())
            throw InputError("--data " + flightDataDir + ": not a folder");
        if (!info.isReadable() || !QDir(dataDir).isReadable())
            throw InputError("--data " + flightDataDir + ": folder is not readable");
    }
    std::vector<RowFlight> flights;
    for (const experiment::Table1Row& row : experiment::table1()) {
        RowFlight f;
        f.row = row;
        if (flightDataDir.empty()) {
            f.problem = "no flight-data folder given";
        } else {
            f.path = QDir(dataDir).filePath(QString::fromStdString(row.flightFile)).toStdString();
            if (!QFileInfo::exists(QString::fromStdString(f.path))) {
                f.problem = row.flightFile + " not found in " + flightDataDir;
            } else {
                try {
                    f.record = io::readFlightFile(f.path);
                } catch (const InputError& error) {
                    f.problem = error.what();
                }
            }
        }
        flights.push_back(std::move(f));
    }
    return flights;
}

model::QuadrotorParameters parametersOf(const ReportRequest& request)
{
    if (request.parameters)
        request.parameters->validate("the workbench's model");
    return request.parameters               ? *request.parameters
           : request.parametersFile.empty() ? model::defaultParameters()
                                            : model::loadParameters(request.parametersFile);
}

/// The title page with the data and settings used.
void writeTitlePage(ReportDocument& document, const ReportContext& context,
                    const ReportRequest& request, std::size_t flightsFound)
{
    std::vector<std::string> status;
    status.push_back(
        "Parameters: " +
        (request.parameters               ? std::string("the workbench's current model")
         : request.parametersFile.empty() ? std::string("built-in ardrone2-indoor-hull.json")
                                          : request.parametersFile) +
        " (" + model::configurationName(context.parameters.configuration) + " configuration)");
    status.push_back(
        "Flight data: " +
        (request.flightDataDir.empty() ? std::string("none given") : request.flightDataDir) + " (" +
        std::to_string(flightsFound) + " of " + std::to_string(context.flights.size()) +
        " Table 1 flights found)");
    for (const RowFlight& f : context.flights)
        if (!f.record)
            status.push_back("Missing flight for k_p = " + num(f.row.kp) + ": " + f.problem);
    status.push_back("Gains of 2.10: k_p = " + num(context.kp) + " (m/s)/m, k_d = " +
                     num(context.kd) + " N s/m; kit delay " + num(height::kKitDelay) +
                     " s, Pade order " + std::to_string(context.options.padeOrder));
    document.titlePage(kCourse, kLabTitle, request.options.authors,
                       QDateTime::currentDateTime().toString("d MMMM yyyy, HH:mm").toStdString(),
                       status);
}

/// The PDF's pagination for report.json: page of each heading (and the number the contents
/// print for it) and where each table landed.
nlohmann::json layoutJson(const PrintedLayout& layout)
{
    nlohmann::json sections = nlohmann::json::array();
    for (const SectionPlacement& s : layout.sections)
        sections.push_back({{"number", s.number},
                            {"title", s.title},
                            {"part", s.part},
                            {"page", s.page},
                            {"contents_page", s.contentsPage}});
    nlohmann::json tables = nlohmann::json::array();
    for (const TablePlacement& t : layout.tables)
        tables.push_back({{"name", t.name},
                          {"first_page", t.firstPage},
                          {"last_page", t.lastPage},
                          {"caption_top_mm", t.captionTopMm},
                          {"head_end_mm", t.headEndMm},
                          {"bottom_mm", t.bottomMm},
                          {"height_mm", t.heightMm},
                          {"rows", t.rows},
                          {"header_rows", t.headerRows},
                          {"rows_on_first_page", t.rowsOnFirstPage}});
    return {{"pages", layout.pages},
            {"page_height_mm", layout.pageHeightMm},
            {"body_top_mm", layout.bodyTopMm},
            {"body_height_mm", layout.bodyHeightMm},
            {"page_breaks_added", layout.pageBreaksAdded},
            {"sections", sections},
            {"tables", tables}};
}

/// report.json: the files, the data found and missing, the counts and the layout.
nlohmann::json indexJson(const ReportRequest& request, const ReportResult& result)
{
    nlohmann::json files = nlohmann::json::array();
    for (const ReportFile& f : result.files)
        files.push_back(
            {{"path", f.path}, {"kind", f.kind}, {"title", f.title}, {"section", f.section}});
    return nlohmann::json{
        {"title", kLabTitle},
        {"generator", std::string("ardrone-lab ") + ARDRONE_VERSION},
        {"created", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString()},
        {"flight_data", request.flightDataDir},
        {"flights_found", result.flightsFound},
        {"missing_data", result.missingData},
        {"pages", result.pages},
        {"figures", result.figures},
        {"tables", result.tables},
        {"seconds", result.seconds},
        {"files", files},
        {"layout", layoutJson(result.layout)}};
}

} // namespace

int countPdfPages(const std::string& path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return 0;
    const QByteArray data = file.readAll();
    int pages = 0;
    for (qsizetype at = data.indexOf("/Type /Page"); at >= 0;
         at = data.indexOf("/Type /Page", at + 1)) {
        const qsizetype after = at + qsizetype(std::string("/Type /Page").size());
        if (after >= data.size() || data[after] != 's')
            ++pages;
    }
    return pages;
}

ReportBuilder::ReportBuilder(ReportRequest request) : m_request(std::move(request)) {}

ReportOptions reportOptionsFromWorkspace(const io::Workspace& workspace)
{
    ReportOptions options;
    options.kp = workspace.heightControl.kp;
    options.kd = workspace.heightControl.kd;
    options.padeOrder = workspace.rootLocus.padeOrder > 0 ? workspace.rootLocus.padeOrder
                                                          : height::kDefaultPadeOrder;
    options.identificationStructure = workspace.identification.structure;
    return options;
}

ReportResult buildReport(const ReportRequest& request, const ProgressCallback& progress)
{
    return ReportBuilder(request).build(progress);
}

ReportResult ReportBuilder::build(const ProgressCallback& progressCallback)
{
    QElapsedTimer timer;
    timer.start();
    const ReportRequest& request = m_request;
    checkOptions(request);
    const std::vector<RowFlight> flights = readFlights(request.flightDataDir);
    const model::QuadrotorParameters parameters = parametersOf(request);
    const double kd =
        request.options.kd > 0.0 ? request.options.kd : height::defaultInnerGain(parameters.mass);

    const QString outDir = QString::fromStdString(request.outDir);
    if (!QDir().mkpath(outDir))
        throw InputError("--out " + request.outDir + ": cannot create the folder");
    ReportResult result;
    result.outDir = QDir(outDir).absolutePath().toStdString();
    for (const RowFlight& f : flights)
        if (f.record)
            result.flightsFound.push_back(f.row.flightFile);
    const Staging staging(outDir);
    Progress progress(progressCallback, kProgressSteps);
    ReportWriter writer(staging, result, progress);
    const height::KitLoopAnalysis kit = height::analyzeKitLoop(height::kKitDelay);
    ReportContext context{request.options, parameters, request.options.kp, kd, flights, kit,
                          writer,          progress};

    writeTitlePage(writer.document(), context, request, result.flightsFound.size());
    std::vector<std::unique_ptr<ReportPart>> parts;
    parts.push_back(modelPart());
    parts.push_back(heightControlPart());
    parts.push_back(experimentsPart());
    parts.push_back(identificationPart());
    for (const auto& part : parts)
        part->write(context);

    const std::string pdfRelative = "report.pdf";
    result.layout = writer.document().print(staging.file(pdfRelative), kLabTitle,
                                            [&progress] { progress.poll(); });
    result.files.insert(result.files.begin(), ReportFile{pdfRelative, "pdf", kLabTitle, ""});
    result.pages = countPdfPages(staging.file(pdfRelative).toStdString());
    result.files.push_back(ReportFile{"report.json", "json", "index of the report's files", ""});
    result.seconds = double(timer.nsecsElapsed()) * 1e-9;
    writeText(staging.file("report.json"), indexJson(request, result).dump(2) + "\n");
    progress.next();
    staging.commit();
    const QDir out(outDir);
    result.pdfPath = out.absoluteFilePath(QString::fromStdString(pdfRelative)).toStdString();
    result.seconds = double(timer.nsecsElapsed()) * 1e-9;
    return result;
}

} // namespace ardrone::report
