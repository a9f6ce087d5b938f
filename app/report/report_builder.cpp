#include "app/report/report_builder.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/flight_file.h"
#include "core/height/height_control.h"
#include "core/height/kit_loop.h"
#include "core/ident/identification.h"
#include "core/model/parameters.h"
#include "core/workspace/workspace.h"

#include "app/report/report_cover.h"
#include "app/report/report_output.h"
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

/// InputError for options out of range, naming the option or field they came from.
void checkOptions(const ReportRequest& request)
{
    const ReportOptions& options = request.options;
    const ReportOptionNames& names = request.optionNames;
    if (request.outDir.empty())
        throw InputError("--out DIR is required");
    if (!(options.kp > 0.0) || !std::isfinite(options.kp))
        throw InputError(names.kp + " must be a positive number (got " + num(options.kp) + ")");
    if (options.kd < 0.0 || !std::isfinite(options.kd))
        throw InputError(names.kd + " must be a positive number, or 0 for the kit's (got " +
                         num(options.kd) + ")");
    if (options.padeOrder < 1 || options.padeOrder > 10)
        throw InputError(names.padeOrder + " must be 1..10 (got " +
                         std::to_string(options.padeOrder) + ")");
    try {
        ident::parseStructure(options.identificationStructure);
    } catch (const InputError& error) {
        if (names.structure.empty())
            throw;
        throw InputError(names.structure + ": " + error.what());
    }
}

/// The name the report gives the flights' folder: its own name, never the path to it (none
/// given: the course's name for it).
std::string folderName(const std::string& flightDataDir)
{
    if (flightDataDir.empty())
        return "flight-data";
    const QString name =
        QFileInfo(QDir::cleanPath(QDir(QString::fromStdString(flightDataDir)).absolutePath()))
            .fileName();
    return name.isEmpty() ? std::string(".") : name.toStdString();
}

/// `message` with every spelling of `path` replaced by `shown`.
std::string withPathShown(std::string message, const std::string& path, const std::string& shown)
{
    const std::string absolute =
        QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
    for (const std::string& spelling : {absolute, path})
        for (std::size_t at = message.find(spelling); !spelling.empty() && at != std::string::npos;
             at = message.find(spelling, at + shown.size()))
            message.replace(at, spelling.size(), shown);
    return message;
}

/// The Table 1 flights: a folder that is given must exist and be readable; a missing file is
/// noted in its row, an unreadable one with its error.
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
    const std::string folder = folderName(flightDataDir);
    std::vector<RowFlight> flights;
    for (const experiment::Table1Row& row : experiment::table1()) {
        RowFlight f;
        f.row = row;
        f.shown = folder + "/" + row.flightFile;
        if (flightDataDir.empty()) {
            f.problem = "no flight-data folder given";
        } else {
            f.path = QDir(dataDir).filePath(QString::fromStdString(row.flightFile)).toStdString();
            // A link to nowhere is there too: it is named as unreadable, not as missing.
            f.present = QFileInfo(QString::fromStdString(f.path)).isSymLink() ||
                        QFileInfo::exists(QString::fromStdString(f.path));
            if (!f.present) {
                f.problem = row.flightFile + " is not in " + folder + "/";
            } else {
                try {
                    f.record = io::readFlightFile(f.path);
                } catch (const InputError& error) {
                    f.problem = withPathShown(error.what(), f.path, f.shown);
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

/// The parameters as the title block names them (a file by its name only).
std::string parametersText(const ReportRequest& request, const ReportContext& context)
{
    const std::string source =
        request.parameters ? std::string("the workbench's current model")
        : request.parametersFile.empty()
            ? std::string("built-in ardrone2-indoor-hull.json")
            : QFileInfo(QString::fromStdString(request.parametersFile)).fileName().toStdString();
    return "Parameters: " + source + " (" +
           model::configurationName(context.parameters.configuration) + " configuration" +
           (context.evidence.customParameters()
                ? std::string("; written to ") + kParametersFileName + " beside this report"
                : std::string()) +
           ")";
}

/// The title block with the data and settings used.
TitleBlock titleBlock(const ReportContext& context, const ReportRequest& request,
                      const ReportResult& result)
{
    TitleBlock block{kCourse,
                     kLabTitle,
                     request.options.authors,
                     QDateTime::currentDateTime().toString("d MMMM yyyy, HH:mm").toStdString(),
                     std::string("AR.Drone Lab Workbench ") + ARDRONE_VERSION +
                         " (ardrone-lab report)",
                     {}};
    std::vector<std::string>& lines = block.settings;
    lines.push_back(parametersText(request, context));
    const std::string folder = context.evidence.flightFolder() + "/";
    lines.push_back(
        "Flight data: " + (request.flightDataDir.empty() ? std::string("none given") : folder) +
        " (" + std::to_string(result.flightsFound.size()) + " of " +
        std::to_string(context.flights.size()) + " Table 1 flights read" +
        (result.unreadableFlights.empty()
             ? std::string()
             : ", " + std::to_string(result.unreadableFlights.size()) + " present but unreadable") +
        ")");
    for (const RowFlight& f : context.flights)
        if (!f.record)
            lines.push_back((f.present ? "Unreadable flight for k_p = " : "No flight for k_p = ") +
                            num(f.row.kp) + ": " + f.problem);
    lines.push_back("Gains of 2.10: k_p = " + num(context.kp) + " (m/s)/m, k_d = " +
                    num(context.kd) + " N s/m; kit delay " + num(height::kKitDelay) +
                    " s, Pade order " + std::to_string(context.options.padeOrder));
    lines.push_back("Evidence: under each table the ardrone-lab commands that print its numbers; "
                    "run them from the folder that holds " +
                    folder +
                    (context.evidence.customParameters() ? std::string(" with this report's ") +
                                                               kParametersFileName + " copied there"
                                                         : std::string()) +
                    ". The exported script (ardrone-lab script) recomputes the report's numbers in "
                    "MATLAB/Octave.");
    if (request.options.discussion)
        lines.push_back("This copy is for teaching staff: it adds the workbench's own discussion "
                        "under each discussion space.");
    return block;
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
            {"keep_whole_mm", layout.keepWholeMm},
            {"rows_with_header", layout.rowsWithHeader},
            {"sections", sections},
            {"tables", tables}};
}

/// report.json: the files, the data found and missing, the counts and the layout.
nlohmann::json indexJson(const ReportRequest& request, const ReportResult& result)
{
    nlohmann::json evidence = nlohmann::json::array();
    for (const TableEvidence& e : result.evidence)
        evidence.push_back({{"table", e.table}, {"commands", e.commands}});
    nlohmann::json files = nlohmann::json::array();
    for (const ReportFile& f : result.files)
        files.push_back(
            {{"path", f.path}, {"kind", f.kind}, {"title", f.title}, {"section", f.section}});
    return nlohmann::json{
        {"title", kLabTitle},
        {"generator", std::string("ardrone-lab ") + ARDRONE_VERSION},
        {"created", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString()},
        {"flight_data", request.flightDataDir},
        {"cover", !request.coverPdf.empty()},
        {"flights_found", result.flightsFound},
        {"unreadable_flights", result.unreadableFlights},
        {"missing_data", result.missingData},
        {"discussion", request.options.discussion},
        {"discussion_sections", result.discussionSections},
        {"pages", result.pages},
        {"figures", result.figures},
        {"tables", result.tables},
        {"seconds", result.seconds},
        {"structure_search_from_cache", result.structureSearchFromCache},
        {kLatexHashField, result.latexSha256},
        {"files", files},
        {"evidence", evidence},
        {"layout", layoutJson(result.layout)}};
}

/// report.pdf (behind the cover, when there is one), report.tex with the cover beside it, and
/// the parameters used when they are not the built-in ones.
void writeDocuments(const Staging& staging, const ReportWriter& writer,
                    const ReportRequest& request, const model::QuadrotorParameters* custom,
                    ReportResult& result, Progress& progress)
{
    const std::string pdf = "report.pdf";
    const bool withCover = !request.coverPdf.empty();
    const QString body = staging.file(withCover ? "report-body.pdf" : pdf);
    result.layout = writer.document().print(
        body, kLabTitle, [&progress] { progress.poll(); }, withCover ? 1 : 0);
    if (withCover) {
        prependCover(request.coverPdf, body.toStdString(), staging.file(pdf).toStdString());
        QFile::remove(body);
        if (!QFile::copy(QString::fromStdString(request.coverPdf), staging.file("cover.pdf")))
            throw InputError("cannot write file '" + staging.file("cover.pdf").toStdString() + "'");
    }
    result.files.insert(result.files.begin(), ReportFile{pdf, "pdf", kLabTitle, ""});
    result.pages = countPdfPages(staging.file(pdf).toStdString());
    writeText(staging.file("report.tex"), writer.latex().text());
    result.latexSha256 = fileSha256(staging.file("report.tex").toStdString());
    result.files.push_back(ReportFile{"report.tex", "tex", "the report as LaTeX (pdflatex)", ""});
    if (withCover)
        result.files.push_back(ReportFile{"cover.pdf", "pdf", "the cover page", ""});
    if (custom) {
        writeText(staging.file(kParametersFileName),
                  model::parametersToJson(*custom).dump(2) + "\n");
        result.files.push_back(
            ReportFile{kParametersFileName, "json", "the parameters of this report", ""});
    }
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

ReportOptionNames sessionOptionNames()
{
    ReportOptionNames names;
    names.kp = "k_p of the Height control panel";
    names.kd = "k_d of the Height control panel";
    names.padeOrder = "the Pade order of the Root locus panel";
    names.structure = "the structure of the Identification panel";
    return names;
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
    if (!request.coverPdf.empty())
        checkCover(request.coverPdf);
    const std::vector<RowFlight> flights = readFlights(request.flightDataDir);
    const model::QuadrotorParameters parameters = parametersOf(request);
    const double kd =
        request.options.kd > 0.0 ? request.options.kd : height::defaultInnerGain(parameters.mass);
    const bool customParameters =
        model::parametersToJson(parameters) != model::parametersToJson(model::defaultParameters());

    // 3.3's computations run from here on, while the other sections are drawn.
    std::vector<std::string> identificationProblems;
    std::unique_ptr<IdentificationJobs> identification;
    if (request.options.identification) {
        std::vector<ident::FlightData> data =
            identificationFlights(flights, identificationProblems);
        if (!data.empty())
            identification = std::make_unique<IdentificationJobs>(
                std::move(data), request.options.identificationStructure, parameters.mass);
    }

    const QString outDir = QString::fromStdString(request.outDir);
    if (!QDir().mkpath(outDir))
        throw InputError("--out " + request.outDir + ": cannot create the folder");
    ReportResult result;
    result.outDir = QDir(outDir).absolutePath().toStdString();
    for (const RowFlight& f : flights) {
        if (f.record)
            result.flightsFound.push_back(f.row.flightFile);
        else if (f.present)
            result.unreadableFlights.push_back(f.problem);
    }
    for (const std::string& problem : result.unreadableFlights)
        result.missingData.push_back("data: " + problem);
    const Staging staging(outDir);
    Progress progress(progressCallback, kProgressSteps);
    const std::string cover = request.coverPdf.empty() ? std::string() : "cover.pdf";
    ReportWriter writer(staging, result, progress, request.options.discussion, cover);
    const height::KitLoopAnalysis kit = height::analyzeKitLoop(height::kKitDelay);
    const Evidence evidence(folderName(request.flightDataDir),
                            customParameters ? parameters.mass : 0.0);
    ReportContext context{
        request.options, parameters,           request.options.kp,     kd,     flights, kit,
        evidence,        identification.get(), identificationProblems, writer, progress};

    writer.titleBlock(titleBlock(context, request, result));
    std::vector<std::unique_ptr<ReportPart>> parts;
    parts.push_back(modelPart());
    parts.push_back(heightControlPart());
    parts.push_back(experimentsPart());
    parts.push_back(identificationPart());
    for (const auto& part : parts)
        part->write(context);
    result.discussionSections = writer.discussedSections();
    result.structureSearchFromCache = identification && identification->searchFromCache();

    writeDocuments(staging, writer, request, customParameters ? &parameters : nullptr, result,
                   progress);
    result.files.push_back(ReportFile{"report.json", "json", "index of the report's files", ""});
    result.seconds = double(timer.nsecsElapsed()) * 1e-9;
    writeText(staging.file("report.json"), indexJson(request, result).dump(2) + "\n");
    progress.next();
    staging.commit();
    result.pdfPath = QDir(outDir).absoluteFilePath(QStringLiteral("report.pdf")).toStdString();
    result.seconds = double(timer.nsecsElapsed()) * 1e-9;
    return result;
}

} // namespace ardrone::report
