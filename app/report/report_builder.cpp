#include "app/report/report_builder.h"

// The core headers first: core/io/flight_file.h has a field named `signals`, which Qt's
// keyword macro would turn into `public`.
#include "core/common/error.h"
#include "core/common/format.h"
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"
#include "core/height/height_control.h"
#include "core/height/kit_loop.h"
#include "core/ident/identification.h"
#include "core/io/flight_file.h"
#include "core/io/flight_window.h"
#include "core/io/workspace.h"
#include "core/lti/step_info.h"
#include "core/lti/time_response.h"
#include "core/model/equilibrium.h"
#include "core/model/forces.h"
#include "core/model/linearization.h"
#include "core/model/parameters.h"
#include "core/model/transfer_functions.h"
#include "core/rlocus/delay_locus.h"
#include "core/rlocus/root_locus.h"
#include "core/sim/hover_simulation.h"

#include "app/report/report_document.h"
#include "app/report/report_figures.h"
#include "app/report/report_table.h"
#include "widgets/plot/plot_widget.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace ardrone::report {

namespace {

using widgets::AxisLabel;
using widgets::MarkerShape;
using widgets::PlotWidget;
using widgets::Series;
using widgets::SeriesStyle;

constexpr double kStepDuration = 5.0;             ///< step responses of 2.10 [s]
constexpr double kStepSampleTime = 0.005;         ///< their sample time [s]
constexpr double kScheme1LocusMaxKp = 16.0;       ///< k_p range of the scheme-1 locus [(m/s)/m]
constexpr double kScheme1LocusMaxKdFactor = 12.0; ///< k_d range: this many times m [N s/m]
constexpr double kKitLocusGainFactor = 2.0; ///< kit loci to this many times the stability limit
constexpr double kLocusMargin = 0.12;       ///< free space around a locus' points (fraction)
constexpr int kLocusPoints = 300;           ///< gain grid hint of the plotted loci
constexpr double kPlotPadding = 0.08;       ///< free space above and below curves (fraction)
/// Poles of the sampled loops beyond this radius are the delay's (aliased) poles, not the height
/// dynamics: left out of the pole-zero map's view and the PDF table (kept in the CSV) [rad/s].
constexpr double kDominantRadius = 12.0;
constexpr const char* kCourse = "Unmanned Aerial Vehicles, M.Sc. in Aerospace Engineering";
constexpr const char* kLabTitle = "Modeling and Identification of the Parrot AR.Drone";

const QColor kBlue(31, 119, 180), kOrange(230, 120, 20), kGreen(44, 160, 44), kRed(214, 39, 40),
    kPurple(148, 103, 189), kGrey(110, 110, 110), kBrown(140, 86, 75);
const std::vector<QColor> kGainColors = {kBlue, kOrange, kGreen, kRed};

std::string num(double value, int digits = 4)
{
    return formatNumber(value, digits);
}

std::string complexText(std::complex<double> c, int digits = 4)
{
    const double scale = std::max(1.0, std::abs(c));
    if (std::abs(c.imag()) <= 1e-9 * scale)
        return num(c.real(), digits);
    return num(c.real(), digits) + (c.imag() < 0 ? " - " : " + ") +
           num(std::abs(c.imag()), digits) + "j";
}

/// Roots as text, a conjugate pair once as "a ± bj".
std::string rootsText(std::vector<std::complex<double>> roots, int digits = 4)
{
    std::sort(roots.begin(), roots.end(), [](auto a, auto b) {
        return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
    });
    std::string text;
    for (const auto& r : roots) {
        const double scale = std::max(1.0, std::abs(r));
        if (r.imag() < -1e-9 * scale)
            continue;
        if (!text.empty())
            text += ", ";
        if (r.imag() > 1e-9 * scale)
            text += num(r.real(), digits) + " ± " + num(r.imag(), digits) + "j";
        else
            text += num(r.real(), digits);
    }
    return text.empty() ? "none" : text;
}

std::string tfText(const lti::TransferFunction& tf)
{
    std::string text = "(" + tf.num.toString("s", 5) + ") / (" + tf.den.toString("s", 5) + ")";
    if (tf.delay > 0.0)
        text += " e^(-" + num(tf.delay) + " s)";
    return text;
}

std::string polyText(const std::vector<double>& coefficients)
{
    return lti::Polynomial(coefficients).toString("s", 5);
}

std::string fileStem(double kp)
{
    std::string text = num(kp, 3);
    std::replace(text.begin(), text.end(), '.', '_');
    if (text.find('_') == std::string::npos)
        text += "_0";
    return text;
}

/// Axis range of a set of points with a margin; the imaginary axis is kept visible.
struct PlaneRange {
    std::pair<double, double> x, y;
};
PlaneRange planeRange(const std::vector<std::complex<double>>& points)
{
    double xMin = 0.0, xMax = 0.0, yMax = 1.0;
    for (const auto& p : points) {
        if (!std::isfinite(p.real()) || !std::isfinite(p.imag()))
            continue;
        xMin = std::min(xMin, p.real());
        xMax = std::max(xMax, p.real());
        yMax = std::max(yMax, std::abs(p.imag()));
    }
    const double span = std::max(xMax - xMin, 1.0);
    return {{xMin - kLocusMargin * span, xMax + kLocusMargin * span},
            {-(1.0 + kLocusMargin) * yMax, (1.0 + kLocusMargin) * yMax}};
}

void addBranches(PlotWidget& plot, const std::vector<rlocus::Branch>& branches, const QString& name,
                 QColor color, Qt::PenStyle pen = Qt::SolidLine, double width = 1.8)
{
    bool first = true;
    for (const rlocus::Branch& branch : branches) {
        Series s;
        s.name = name;
        for (const auto& p : branch.points) {
            s.x.push_back(p.root.real());
            s.y.push_back(p.root.imag());
        }
        s.parametric = true;
        s.color = color;
        s.penStyle = pen;
        s.lineWidth = width;
        s.inLegend = first;
        first = false;
        plot.addSeries(s);
    }
}

void addRoots(PlotWidget& plot, const std::vector<std::complex<double>>& roots, const QString& name,
              MarkerShape marker, QColor color, double size = 9.0)
{
    if (roots.empty())
        return;
    Series s;
    s.name = name;
    for (const auto& r : roots) {
        s.x.push_back(r.real());
        s.y.push_back(r.imag());
    }
    s.style = SeriesStyle::Markers;
    s.marker = marker;
    s.markerSize = size;
    s.color = color;
    s.parametric = true;
    plot.addSeries(s);
}

Series line(const QString& name, const std::vector<double>& x, const std::vector<double>& y,
            QColor color, Qt::PenStyle pen = Qt::SolidLine, double width = 1.8)
{
    Series s;
    s.name = name;
    s.x = x;
    s.y = y;
    s.color = color;
    s.penStyle = pen;
    s.lineWidth = width;
    return s;
}

void splanePlot(PlotWidget& plot, const QString& title, const PlaneRange& range)
{
    plot.setTitle(title);
    plot.setAxisLabels({"Real axis σ", "1/s"}, {"Imaginary axis ω", "rad/s"});
    plot.addHorizontalLine(0.0, kGrey, Qt::DotLine);
    plot.addVerticalLine(0.0, kGrey, Qt::DotLine);
    plot.setHomeRange(range.x, range.y);
    plot.setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
}

std::vector<std::complex<double>> dominantRoots(const std::vector<std::complex<double>>& roots)
{
    std::vector<std::complex<double>> out;
    for (const auto& r : roots)
        if (std::abs(r) < kDominantRadius)
            out.push_back(r);
    return out;
}

/// Range of several curves with padding (step plots).
std::pair<double, double> valueRange(const std::vector<const std::vector<double>*>& curves)
{
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (const auto* c : curves)
        for (double v : *c)
            if (std::isfinite(v)) {
                lo = any ? std::min(lo, v) : v;
                hi = any ? std::max(hi, v) : v;
                any = true;
            }
    const double span = std::max(hi - lo, 0.1);
    return {lo - kPlotPadding * span, hi + kPlotPadding * span};
}

/// Flight of one Table 1 row, if present and readable.
struct RowFlight {
    experiment::Table1Row row;
    std::string path;
    std::optional<io::FlightRecord> record;
    std::string problem; ///< why there is no record
};

/// Staging folder inside outDir, removed unless released.
class Staging {
public:
    explicit Staging(const QString& outDir)
        : m_path(QDir(outDir).filePath(
              QStringLiteral(".report-staging-%1").arg(QDateTime::currentMSecsSinceEpoch())))
    {
        if (!QDir().mkpath(m_path + "/figures") || !QDir().mkpath(m_path + "/tables"))
            throw InputError("--out " + outDir.toStdString() + ": cannot create files there");
    }
    ~Staging() { QDir(m_path).removeRecursively(); }
    Staging(const Staging&) = delete;
    Staging& operator=(const Staging&) = delete;
    const QString& path() const { return m_path; }
    QString file(const std::string& relative) const
    {
        return QDir(m_path).filePath(QString::fromStdString(relative));
    }

private:
    QString m_path;
};

void writeText(const QString& path, const std::string& text)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(text.data(), qint64(text.size())) != qint64(text.size()) || !file.commit())
        throw InputError(path.toStdString() + ": cannot write (" +
                         file.errorString().toStdString() + ")");
}

/// Steps the progress callback through the sections; throws Cancelled on request.
class Progress {
public:
    Progress(const ProgressCallback& callback, int total) : m_callback(callback), m_total(total) {}
    void next()
    {
        ++m_done;
        poll();
    }
    /// Reports the same step again: the caller's window repaints and sees a Cancel click
    /// between two figures, not only between two sections.
    void poll() const
    {
        if (m_callback && !m_callback(std::min(m_done, m_total), m_total))
            throw Cancelled{};
    }

private:
    const ProgressCallback& m_callback;
    int m_total;
    int m_done = 0;
};

/// The state while the report is composed.
class Composer {
public:
    Composer(const Staging& staging, ReportResult& result, const Progress& progress)
        : m_staging(staging), m_renderer(staging.path() + "/figures"), m_result(result),
          m_progress(progress)
    {
    }

    ReportDocument document;

    void section(const std::string& number, const std::string& title, const std::string& quote)
    {
        m_section = number;
        document.section(number, title, quote);
    }
    void text(const std::string& paragraph) { document.paragraph(paragraph); }
    void html(const std::string& html) { document.html(html); }
    void bullets(const std::vector<std::string>& items) { document.bullets(items); }
    void missing(const std::string& why)
    {
        m_result.missingData.push_back(m_section + ": " + why);
        document.missing(why);
    }

    void table(ReportTable table)
    {
        const std::string relative = "tables/" + table.name + ".csv";
        writeText(m_staging.file(relative), tableCsv(table));
        m_result.files.push_back({relative, "csv", table.title, m_section});
        ++m_result.tables;
        document.table(table);
        m_progress.poll();
    }

    void figure(const std::string& name, const std::string& caption,
                const std::function<void(PlotWidget&)>& draw, int height = kFigureHeight)
    {
        RenderedFigure figure = m_renderer.render(name, caption, draw, height);
        m_result.files.push_back({"figures/" + name + ".png", "png", caption, m_section});
        m_result.files.push_back({"figures/" + name + ".svg", "svg", caption, m_section});
        ++m_result.figures;
        document.figure(figure);
        m_progress.poll();
    }

private:
    const Staging& m_staging;
    FigureRenderer m_renderer;
    ReportResult& m_result;
    const Progress& m_progress;
    std::string m_section;
};

constexpr int kProgressSteps = 10;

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
    const ReportOptions& options = request.options;
    if (request.outDir.empty())
        throw InputError("--out DIR is required");
    if (!(options.kp > 0.0) || !std::isfinite(options.kp))
        throw InputError("--kp must be a positive number (got " + num(options.kp) + ")");
    if (options.kd < 0.0 || !std::isfinite(options.kd))
        throw InputError("--kd must be a positive number (got " + num(options.kd) + ")");
    if (options.padeOrder < 1 || options.padeOrder > 10)
        throw InputError("--pade must be 1..10 (got " + std::to_string(options.padeOrder) + ")");
    const ident::StructureSpec structure = ident::parseStructure(options.identificationStructure);

    // Flights: a folder that is given must exist and be readable; missing files are noted.
    std::vector<RowFlight> flights;
    const QString dataDir = QString::fromStdString(request.flightDataDir);
    if (!request.flightDataDir.empty()) {
        const QFileInfo info(dataDir);
        if (!info.exists())
            throw InputError("--data " + request.flightDataDir + ": no such folder");
        if (!info.isDir())
            throw InputError("--data " + request.flightDataDir + ": not a folder");
        if (!info.isReadable() || !QDir(dataDir).isReadable())
            throw InputError("--data " + request.flightDataDir + ": folder is not readable");
    }
    for (const experiment::Table1Row& row : experiment::table1()) {
        RowFlight f;
        f.row = row;
        if (request.flightDataDir.empty()) {
            f.problem = "no flight-data folder given";
        } else {
            f.path = QDir(dataDir).filePath(QString::fromStdString(row.flightFile)).toStdString();
            if (!QFileInfo::exists(QString::fromStdString(f.path))) {
                f.problem = row.flightFile + " not found in " + request.flightDataDir;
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

    if (request.parameters)
        request.parameters->validate("the workbench's model");
    const model::QuadrotorParameters parameters =
        request.parameters               ? *request.parameters
        : request.parametersFile.empty() ? model::defaultParameters()
                                         : model::loadParameters(request.parametersFile);
    const double mass = parameters.mass;
    const double kp = options.kp;
    const double kd = options.kd > 0.0 ? options.kd : height::defaultInnerGain(mass);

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
    Composer c(staging, result, progress);

    // ---------------------------------------------------------------- title page
    {
        std::vector<std::string> status;
        status.push_back(
            "Parameters: " +
            (request.parameters               ? std::string("the workbench's current model")
             : request.parametersFile.empty() ? std::string("built-in ardrone2-indoor-hull.json")
                                              : request.parametersFile) +
            " (" + model::configurationName(parameters.configuration) + " configuration)");
        status.push_back(
            "Flight data: " +
            (request.flightDataDir.empty() ? std::string("none given") : request.flightDataDir) +
            " (" + std::to_string(result.flightsFound.size()) + " of " +
            std::to_string(flights.size()) + " Table 1 flights found)");
        for (const RowFlight& f : flights)
            if (!f.record)
                status.push_back("Missing flight for k_p = " + num(f.row.kp) + ": " + f.problem);
        status.push_back("Gains of 2.10: k_p = " + num(kp) + " (m/s)/m, k_d = " + num(kd) +
                         " N s/m; kit delay " + num(height::kKitDelay) + " s, Pade order " +
                         std::to_string(options.padeOrder));
        c.document.titlePage(
            kCourse, kLabTitle, options.authors,
            QDateTime::currentDateTime().toString("d MMMM yyyy, HH:mm").toStdString(), status);
    }

    // ---------------------------------------------------------------- 2.1 - 2.3
    model::QuadrotorParameters plus = parameters, cross = parameters;
    plus.configuration = model::RotorConfiguration::Plus;
    cross.configuration = model::RotorConfiguration::X;
    const std::vector<std::string> rotors = {"f1", "f2", "f3", "f4"};
    const std::vector<std::string> inputs = model::inputNames();
    {
        c.section("2.1", "Forces and torques of the rotors",
                  "Show that f and n can be written as f = M f_g + N f_T and n = P f_T. "
                  "Determine M, N and P.");
        ReportTable p;
        p.name = "parameters";
        p.title = "Model parameters";
        p.headers = {"Parameter", "Symbol", "Value", "Unit"};
        p.rows = {{"mass", "m", num(parameters.mass, 6), "kg"},
                  {"gravity", "g", num(parameters.gravity, 6), "m/s^2"},
                  {"inertia", "Jxx", num(parameters.inertia(0, 0), 6), "kg m^2"},
                  {"inertia", "Jyy", num(parameters.inertia(1, 1), 6), "kg m^2"},
                  {"inertia", "Jzz", num(parameters.inertia(2, 2), 6), "kg m^2"},
                  {"arm length", "l", num(parameters.armLength, 6), "m"},
                  {"torque coefficient", "c", num(parameters.torqueCoefficient, 6), "m"},
                  {"configuration", "", model::configurationName(parameters.configuration), ""}};
        c.table(p);
        c.text("Gravity f_g = m g e3 is given in {I}, the thrusts act along -z_B and each rotor "
               "adds a reaction torque ±c f_i about z_B (rotors 1 and 3: +, rotors 2 and 4: -). "
               "Expressed in {B}:");
        c.bullets(
            {"M = R(λ)^T (gravity rotated into the body frame); at hover λ0 = [0, 0, ψ0].",
             "N = -e3 [1 1 1 1]: every thrust points up (-z_B); the layout does not matter.",
             "Column i of P is r_i × (-e3 f_i) + s_i c e3 with r_i the rotor position. For the "
             "plus layout of Fig. 1 (rotor 1 front, 2 left, 3 back, 4 right): n_x = l (f2 - "
             "f4), n_y = l (f1 - f3), n_z = c (f1 - f2 + f3 - f4)."});
        c.table(matrixTable("M_hover", "M = R(λ0)^T at λ0 = 0 (body axes = NED)",
                            model::gravityForceMatrix(Eigen::Vector3d::Zero()), {"fx", "fy", "fz"},
                            {"fg_x", "fg_y", "fg_z"}, "M"));
        c.table(matrixTable("N", "N (f = M f_g + N f_T), both layouts", model::thrustForceMatrix(),
                            {"fx", "fy", "fz"}, rotors, "N"));
        ReportTable ps;
        ps.name = "P_plus_symbolic";
        ps.title = "P of the plus layout (Fig. 1), symbolic";
        ps.headers = {"P", "f1", "f2", "f3", "f4"};
        ps.rows = {
            {"nx", "0", "l", "0", "-l"}, {"ny", "l", "0", "-l", "0"}, {"nz", "c", "-c", "c", "-c"}};
        c.table(ps);
        c.table(matrixTable("P_plus", "P of the plus layout [m], numeric",
                            model::torqueMatrix(plus), {"nx", "ny", "nz"}, rotors, "P"));
        progress.next();

        c.section("2.2", "The AR.Drone's 45-degree rotor layout",
                  "The rotor axes form 45 degrees with the x and y body axes. Do f and n change?");
        c.text("f does not change: N only says that all thrusts point along -z_B. The torque n "
               "changes, because the rotor positions turn by 45 degrees: each rotor now has an arm "
               "k = l/√2 about both x_B and y_B (rotor 1 front-right, 2 front-left, 3 rear-left, 4 "
               "rear-right). n_z is unchanged.");
        ReportTable xs;
        xs.name = "P_x_symbolic";
        xs.title = "P of the X layout (AR.Drone), symbolic, k = l/√2";
        xs.headers = {"P", "f1", "f2", "f3", "f4"};
        xs.rows = {{"nx", "-k", "k", "k", "-k"},
                   {"ny", "k", "k", "-k", "-k"},
                   {"nz", "c", "-c", "c", "-c"}};
        c.table(xs);
        c.table(matrixTable("P_x", "P of the X layout [m], numeric", model::torqueMatrix(cross),
                            {"nx", "ny", "nz"}, rotors, "P"));

        c.section("2.3", "Input transformation u = L f_T",
                  "Define u = [T; n] = L f_T. Discuss its usefulness and give the inverse "
                  "transformation from u to f_T.");
        c.text("L = [1 1 1 1; P] decouples the inputs: T drives the height, n_x, n_y, n_z drive "
               "roll, pitch and yaw independently, so one controller per axis can be designed and "
               "the mixer L^-1 turns its outputs into rotor thrusts. L is invertible for l > 0 and "
               "c ≠ 0. Written out (" +
               model::configurationName(parameters.configuration) +
               " layout of the parameter file):");
        if (parameters.configuration == model::RotorConfiguration::Plus)
            c.bullets({"f1 = T/4 + n_y/(2l) + n_z/(4c),  f2 = T/4 + n_x/(2l) - n_z/(4c)",
                       "f3 = T/4 - n_y/(2l) + n_z/(4c),  f4 = T/4 - n_x/(2l) - n_z/(4c)"});
        else
            c.bullets({"f_i = T/4 + (a_i n_x + b_i n_y)/(4k) + s_i n_z/(4c),  k = l/√2",
                       "a = [-1 1 1 -1], b = [1 1 -1 -1], s = [1 -1 1 -1]"});
        c.table(
            matrixTable("L", "L (u = L f_T)", model::inputMatrix(parameters), inputs, rotors, "L"));
        c.table(matrixTable("L_inverse", "L^-1 (f_T = L^-1 u)",
                            model::inputMatrixInverse(parameters), rotors, inputs, "L^-1"));
        progress.next();
    }

    // ---------------------------------------------------------------- 2.4 - 2.9
    const model::Equilibrium equilibrium = model::hoverEquilibrium(parameters);
    const model::LinearModel linear =
        model::hoverLinearization(parameters, equilibrium, model::StateVector::X);
    {
        c.section("2.4", "Nonlinear dynamics", "Determine g(x, u) and g1(x1, u).");
        c.text("With Bp = R^T p and R_dot = R S(ω):");
        c.bullets({"g(x, u):  d(Bp)/dt = -S(ω) Bp + v;  v_dot = -S(ω) v + g R^T e3 - (T/m) e3;  "
                   "λ_dot = Q(λ) ω;  ω_dot = J^-1 (-S(ω) J ω + n)",
                   "g1(x1, u):  p_dot = p_dot;  p_ddot = g e3 - (T/m) R(λ) e3;  λ_dot = Q(λ) ω;  "
                   "ω_dot = J^-1 (-S(ω) J ω + n)"});

        c.section("2.5", "Differential flatness",
                  "Show that u1, φ and θ are functions of y_ddot and ψ; interpret.");
        c.text("From m p_ddot = m g e3 - T R e3: a = g e3 - p_ddot, T = u1 = m |a| and the thrust "
               "axis z_B = R e3 = a/|a|. With b = Rz(ψ)^T z_B = [cos φ sin θ; -sin φ; cos φ cos "
               "θ]: φ = atan2(-b_y, sqrt(b_x^2 + b_z^2)), θ = atan2(b_x, b_z). So T, φ, θ depend "
               "only on p_ddot and ψ: to accelerate, the quadrotor must tilt its thrust towards "
               "the acceleration (plus gravity compensation); the yaw is free.");

        c.section("2.6", "Hover equilibrium", "Determine x0 and u0 for hover at p0 with yaw ψ0.");
        c.text("x0 = [R(λ0)^T p0; 0; λ0; 0] with λ0 = [0; 0; ψ0], and u0 = [m g; 0; 0; 0]: the "
               "thrust carries the weight, no torque. Numerically at p0 = 0, ψ0 = 0:");
        Eigen::MatrixXd eq(1, 16);
        eq << linear.x0.transpose(), linear.u0.transpose();
        std::vector<std::string> names = linear.stateNames;
        names.insert(names.end(), inputs.begin(), inputs.end());
        c.table(matrixTable("equilibrium", "Hover equilibrium x0 (first 12) and u0 [N, N m]", eq,
                            {"value"}, names, ""));
        progress.next();

        c.section("2.7", "Linearization about hover", "Determine A (12 x 12) and B (12 x 4).");
        c.text("δp_dot = δv;  δv_dot = g [-δθ; δφ; 0] - e3 δT/m;  δλ_dot = δω;  δω_dot = J^-1 "
               "δn. Rows are the derivatives of the states named on the left; columns the states "
               "(A) and inputs (B).");
        c.table(matrixTable("A", "A (state x, hover)", linear.A, linear.stateNames,
                            linear.stateNames, "d/dt", 4));
        c.table(matrixTable("B", "B (state x, hover)", linear.B, linear.stateNames,
                            linear.inputNames, "d/dt", 5));

        c.section("2.8", "Transfer functions",
                  "Determine G_φ, G_θ, G_ψ, G_x, G_y, G_z (J diagonal).");
        const model::HoverTransferFunctions tf = model::hoverTransferFunctions(parameters, linear);
        ReportTable t;
        t.name = "transfer_functions";
        t.title = "Transfer functions of the hover linearization (state x)";
        t.headers = {"Transfer function", "Symbolic", "Numerator", "Denominator"};
        const std::pair<const char*, const model::RationalFunction*> rows[] = {
            {"G_φ = Φ/N_x", &tf.phi}, {"G_θ = Θ/N_y", &tf.theta}, {"G_ψ = Ψ/N_z", &tf.psi},
            {"G_x = X/N_y", &tf.x},   {"G_y = Y/N_x", &tf.y},     {"G_z = Z/T", &tf.z}};
        for (const auto& [name, f] : rows)
            t.rows.push_back({name, f->text, polyText(f->num), polyText(f->den)});
        c.table(t);

        c.section("2.9", "Attitude and position",
                  "Relate G_φ with G_y and G_θ with G_x; discuss ψ0.");
        c.bullets({tf.yVersusPhi, tf.xVersusTheta, tf.interpretation});
        const double yaw = M_PI / 6.0; // 30 degrees, an example of psi0
        const model::Equilibrium turned =
            model::hoverEquilibrium(parameters, Eigen::Vector3d::Zero(), yaw);
        const model::LinearModel inertial =
            model::hoverLinearization(parameters, turned, model::StateVector::X1);
        const model::HoverTransferFunctions tf1 =
            model::hoverTransferFunctions(parameters, inertial);
        ReportTable t1;
        t1.name = "transfer_functions_psi0_30deg";
        t1.title = "Inertial state x1 at ψ0 = 30 deg: the horizontal axes couple";
        t1.headers = {"Transfer function", "Symbolic", "Numerator", "Denominator"};
        const std::pair<const char*, const model::RationalFunction*> rows1[] = {
            {"X/N_y", &tf1.x}, {"Y/N_x", &tf1.y}, {"X/N_x", &tf1.xFromNx}, {"Y/N_y", &tf1.yFromNy}};
        for (const auto& [name, f] : rows1)
            t1.rows.push_back({name, f->text, polyText(f->num), polyText(f->den)});
        c.table(t1);
        progress.next();
    }

    // ---------------------------------------------------------------- 2.10
    {
        c.section("2.10", "Height control schemes",
                  "Determine the closed-loop transfer functions of both schemes (Fig. 2, Fig. 3) "
                  "and discuss their differences, advantages and disadvantages.");
        const height::SchemeComparison cmp = height::compareSchemes(kp, kd, mass);
        c.text("With h = -z the plant is m h_ddot = u. Scheme 1 closes an inner velocity loop "
               "(k_d) inside the outer height loop (k_p); scheme 2 is a PD controller on the "
               "height error. Gains used for the numbers: k_p = " +
               num(kp) + ", k_d = " + num(kd) + " N s/m, m = " + num(mass) + " kg.");
        ReportTable t;
        t.name = "schemes_closed_loop";
        t.title = "Closed loops h/h_ref of the two schemes";
        t.headers = {"Scheme",      "Symbolic", "Numeric",       "Poles [1/s]",    "Zeros [1/s]",
                     "ω_n [rad/s]", "ζ",        "Overshoot [%]", "Settling 2% [s]"};
        t.transposed = true;
        for (const height::SchemeFigures* f : {&cmp.scheme1, &cmp.scheme2}) {
            const lti::StepInfo info = lti::stepInfo(f->closedLoop);
            t.rows.push_back({f->name == "scheme1" ? "Scheme 1 (Fig. 2)" : "Scheme 2 (Fig. 3)",
                              f->symbolic.text(), tfText(f->closedLoop), rootsText(f->poles),
                              rootsText(f->zeros),
                              num(f->naturalFrequency) + " = " + f->naturalFrequencyText,
                              num(f->dampingRatio) + " = " + f->dampingRatioText,
                              num(info.overshootPercent, 3), num(info.settlingTime, 3)});
        }
        c.table(t);
        c.bullets(cmp.notes);
        const lti::TimeResponse s1 =
            lti::step(height::scheme1ClosedLoop(kp, kd, mass), kStepDuration, kStepSampleTime);
        const lti::TimeResponse s2 =
            lti::step(height::scheme2ClosedLoop(kp, kd, mass), kStepDuration, kStepSampleTime);
        const lti::TimeResponse s2eq =
            lti::step(height::scheme2ClosedLoop(cmp.equivalentScheme2Kp, kd, mass), kStepDuration,
                      kStepSampleTime);
        c.figure("schemes_step",
                 "Unit step responses of the closed loops of both schemes (k_p = " + num(kp) +
                     ", k_d = " + num(kd) + " N s/m)",
                 [&](PlotWidget& plot) {
                     plot.setTitle("Height step responses, schemes 1 and 2");
                     plot.setAxisLabels({"Time t", "s"}, {"Height h", "m"});
                     plot.addSeries(line("Scheme 1", s1.time, s1.output, kBlue));
                     plot.addSeries(line("Scheme 2, same gains", s2.time, s2.output, kOrange));
                     plot.addSeries(line(
                         "Scheme 2, k_p = " + QString::fromStdString(num(cmp.equivalentScheme2Kp)) +
                             " (scheme 1's poles)",
                         s2eq.time, s2eq.output, kGreen, Qt::DashLine));
                     plot.addHorizontalLine(1.0, kGrey, Qt::DotLine);
                     plot.setHomeRange(std::make_pair(0.0, kStepDuration),
                                       valueRange({&s1.output, &s2.output, &s2eq.output}));
                     plot.setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
                 });
        progress.next();
    }

    // ---------------------------------------------------------------- 2.11
    const height::KitLoopAnalysis kit = height::analyzeKitLoop(height::kKitDelay);
    {
        c.section("2.11", "Root locus of scheme 1",
                  "Sketch the root locus with respect to k_p > 0 for a fixed k_d > 0; discuss the "
                  "effect of the gains on the step response.");
        const height::LocusLoop loop = height::scheme1LocusInKp(kd, mass);
        rlocus::RootLocusOptions lo;
        lo.kMax = kScheme1LocusMaxKp;
        lo.pointsHint = kLocusPoints;
        const rlocus::RootLocus locus = rlocus::rootLocus(loop.num, loop.den, lo);
        const height::AnalyticBreakaway br = height::scheme1Breakaway(kd, mass);
        c.text(
            "Characteristic equation " + loop.characteristic +
            ". Open-loop poles at 0 and -k_d/m = " + num(-kd / mass) +
            " 1/s, no zeros: the two branches meet at the breakaway s = -k_d/(2m) "
            "= " +
            num(br.point) + " 1/s for k_p = k_d/(4m) = " + num(br.gain) +
            " and then leave vertically along the asymptote Re s = " +
            num(locus.asymptotes.centroid) +
            " (angles ±90 deg). For k_p below the breakaway gain the response is overdamped "
            "and slow; above it the real part (hence the settling time, about 4/|Re s|) stays "
            "fixed while ω_n = sqrt(k_p k_d/m) grows and ζ = (1/2) sqrt(k_d/(m k_p)) falls: "
            "faster rise, more overshoot. A larger k_d moves the asymptote left (faster settling) "
            "and raises the breakaway gain. The loop is stable for every k_p > 0.");
        std::vector<std::complex<double>> table1Roots;
        for (const auto& row : experiment::table1())
            for (const auto& r : rlocus::closedLoopRoots(loop.num, loop.den, row.kp))
                table1Roots.push_back(r);
        std::vector<std::complex<double>> extent = locus.poles;
        extent.push_back(locus.breakaways.empty() ? std::complex<double>(br.point, 0.0)
                                                  : locus.breakaways.front().point);
        extent.insert(extent.end(), table1Roots.begin(), table1Roots.end());
        c.figure("rlocus_scheme1_kp",
                 "Root locus of scheme 1 in k_p (0..." + num(kScheme1LocusMaxKp) + ", k_d = " +
                     num(kd) + " N s/m); markers: closed-loop poles at the Table 1 gains",
                 [&](PlotWidget& plot) {
                     splanePlot(plot, "Scheme 1: root locus in k_p", planeRange(extent));
                     addBranches(plot, locus.branches, "Locus", kBlue);
                     addRoots(plot, locus.poles, "Open-loop poles", MarkerShape::Cross, kRed, 11);
                     std::vector<std::complex<double>> brk;
                     for (const auto& b : locus.breakaways)
                         brk.push_back(b.point);
                     addRoots(plot, brk, "Breakaway", MarkerShape::Square, kPurple);
                     addRoots(plot, table1Roots, "k_p = 0.5, 1, 2.4, 3.2", MarkerShape::Diamond,
                              kGreen, 8);
                 });

        const height::LocusLoop inKd = height::scheme1LocusInKd(kp, mass);
        rlocus::RootLocusOptions ko;
        ko.kMax = kScheme1LocusMaxKdFactor * mass;
        ko.pointsHint = kLocusPoints;
        const rlocus::RootLocus locusKd = rlocus::rootLocus(inKd.num, inKd.den, ko);
        std::vector<std::complex<double>> extentKd = locusKd.poles;
        extentKd.insert(extentKd.end(), locusKd.zeros.begin(), locusKd.zeros.end());
        for (const auto& b : locusKd.breakaways)
            extentKd.push_back(b.point);
        c.figure("rlocus_scheme1_kd",
                 "Root locus of scheme 1 in k_d (0..." + num(ko.kMax) + " N s/m, k_p = " + num(kp) +
                     "): the circle around the zero -k_p and the break-in at -2 k_p",
                 [&](PlotWidget& plot) {
                     splanePlot(plot, "Scheme 1: root locus in k_d", planeRange(extentKd));
                     addBranches(plot, locusKd.branches, "Locus", kBlue);
                     addRoots(plot, locusKd.poles, "Open-loop poles", MarkerShape::Cross, kRed, 11);
                     addRoots(plot, locusKd.zeros, "Zero", MarkerShape::Circle, kRed, 10);
                 });

        ReportTable pts;
        pts.name = "rlocus_scheme1_points";
        pts.title = "Special points of the scheme-1 loci";
        pts.headers = {"Locus", "Kind", "Point [1/s]", "Gain"};
        for (const auto& b : locus.breakaways)
            pts.rows.push_back(
                {"in k_p", rlocus::kindName(b.kind), complexText(b.point), "k_p = " + num(b.k)});
        pts.rows.push_back({"in k_p", "asymptote centroid", num(locus.asymptotes.centroid),
                            std::to_string(locus.asymptotes.count) + " asymptotes"});
        for (const auto& b : locusKd.breakaways)
            pts.rows.push_back(
                {"in k_d", rlocus::kindName(b.kind), complexText(b.point), "k_d = " + num(b.k)});
        c.table(pts);

        // The kit's loop: k_p H(s) e^(-s tau).
        c.document.subheading("The kit's height loop with the delay");
        c.text("The kit closes the loop around its identified model H(s) = " + tfText(kit.plant) +
               " with a communication delay of " + num(kit.delay) +
               " s. Without the delay its locus never leaves the left half-plane; with it, the "
               "dominant pair crosses the imaginary axis at the stability limit below. A Pade "
               "approximant replaces the delay by poles and right-half-plane zeros.");
        const double kMax = kKitLocusGainFactor * (kit.exactLimit.found ? kit.exactLimit.k : 5.0);
        const height::LocusLoop pade = height::kitLocus(height::kKitDelay, options.padeOrder);
        const height::LocusLoop free = height::kitLocus(0.0, options.padeOrder);
        rlocus::RootLocusOptions po;
        po.kMax = kMax;
        po.pointsHint = kLocusPoints;
        const rlocus::RootLocus padeLocus = rlocus::rootLocus(pade.num, pade.den, po);
        const rlocus::RootLocus freeLocus = rlocus::rootLocus(free.num, free.den, po);
        std::vector<std::complex<double>> kitRoots;
        for (const auto& row : experiment::table1())
            for (const auto& r : rlocus::closedLoopRoots(pade.num, pade.den, row.kp))
                kitRoots.push_back(r);
        std::vector<std::complex<double>> kitExtent = padeLocus.poles;
        kitExtent.insert(kitExtent.end(), padeLocus.zeros.begin(), padeLocus.zeros.end());
        for (const auto& cr : padeLocus.crossings)
            kitExtent.push_back(cr.root);
        const std::string padeName = "Pade(" + std::to_string(options.padeOrder) + ")";
        c.figure(
            "rlocus_kit_pade",
            "Root locus of the kit loop k_p H(s) with the delay as " + padeName + " (k_p 0..." +
                num(kMax) + "), beside the delay-free locus; markers: Table 1 gains",
            [&](PlotWidget& plot) {
                splanePlot(plot, QString::fromStdString("Kit loop, delay as " + padeName),
                           planeRange(kitExtent));
                addBranches(plot, freeLocus.branches, "Without delay", kGrey, Qt::DashLine, 1.2);
                addBranches(plot, padeLocus.branches, QString::fromStdString(padeName), kBlue);
                addRoots(plot, padeLocus.poles, "Open-loop poles", MarkerShape::Cross, kRed, 11);
                addRoots(plot, padeLocus.zeros, "Open-loop zeros", MarkerShape::Circle, kRed, 10);
                addRoots(plot, kitRoots, "k_p = 0.5, 1, 2.4, 3.2", MarkerShape::Diamond, kGreen, 8);
            });

        rlocus::DelayLocusOptions dopt;
        dopt.kMax = kMax;
        dopt.pointsHint = kLocusPoints;
        dopt.padeOrders = {options.padeOrder};
        const rlocus::DelayLocus exact =
            rlocus::delayRootLocus(kit.plant.num, kit.plant.den, height::kKitDelay, dopt);
        std::vector<std::complex<double>> exactExtent = kit.plant.poles();
        for (const auto& b : exact.branches)
            for (const auto& p : b.points)
                if (std::abs(p.root) < 0.5 * exact.regionRadius)
                    exactExtent.push_back(p.root);
        std::vector<std::complex<double>> exactCrossings;
        for (const auto& cr : exact.crossings) {
            exactCrossings.push_back(cr.root);
            exactCrossings.push_back(std::conj(cr.root));
        }
        c.figure(
            "rlocus_kit_exact",
            "Root locus of the kit loop with the exact delay e^(-" + num(height::kKitDelay) +
                " s) (dominant roots, |s| < " + num(exact.regionRadius, 3) + " rad/s) against " +
                padeName,
            [&](PlotWidget& plot) {
                splanePlot(plot, "Kit loop, exact delay", planeRange(exactExtent));
                if (!exact.pade.empty())
                    addBranches(plot, exact.pade.front().locus.branches,
                                QString::fromStdString(padeName), kOrange, Qt::DashLine, 1.2);
                addBranches(plot, exact.branches, "Exact delay", kBlue);
                addRoots(plot, kit.plant.poles(), "Open-loop poles", MarkerShape::Cross, kRed, 11);
                addRoots(plot, exactCrossings, "Stability limit", MarkerShape::Square, kPurple);
            });

        ReportTable lim;
        lim.name = "kit_stability_limit";
        lim.title = "Stability limit of the kit loop (first imaginary-axis crossing)";
        lim.headers = {"Delay model", "k_p limit", "ω [rad/s]", "Error vs exact [%]"};
        lim.rows.push_back({"exact e^(-s tau)",
                            kit.exactLimit.found ? num(kit.exactLimit.k) : "none",
                            kit.exactLimit.found ? num(kit.exactLimit.omega) : "", "0"});
        for (const auto& p : kit.padeLimits)
            lim.rows.push_back({"Pade(" + std::to_string(p.order) + ")",
                                p.found ? num(p.k) : "none", p.found ? num(p.omega) : "",
                                p.found ? num(100.0 * p.relativeError, 3) : ""});
        lim.note = "Without the delay: breakaway at s = " + num(kit.breakawayPoint) +
                   " 1/s for k_p = " + num(kit.breakawayGain) + ", no crossing.";
        c.table(lim);
        progress.next();
    }

    // ---------------------------------------------------------------- 3.1 - 3.2
    struct RowResult {
        RowFlight* flight;
        std::optional<experiment::FlightComparison> comparison;
        sim::HoverResult simulation;
        sim::HoverResult theory;
        experiment::SaturationCheck saturation;
    };
    std::vector<RowResult> rows;
    {
        c.section("3.1", "Step responses of Table 1",
                  "Simulate step responses for the four gains of Table 1 (1 m at 5 s, a cumulative "
                  "step at 15 s), plot them with the real responses and comment on the steps of "
                  "decreasing magnitude.");
        if (result.flightsFound.empty())
            c.missing("no real flights: the figures show the simulation only (put the "
                      "height_step_*.mat files in the --data folder).");
        for (RowFlight& f : flights) {
            RowResult r;
            r.flight = &f;
            const std::vector<sim::HoverStep> steps = experiment::table1Steps(f.row);
            r.saturation = experiment::checkSaturation(f.row.kp, steps);
            double duration = experiment::kDefaultDuration;
            if (f.record) {
                r.comparison =
                    experiment::compareWithFlight(*f.record, experiment::table1Experiment(f.row));
                r.simulation = r.comparison->simulation;
                duration = f.record->time.back();
            } else {
                r.simulation = sim::simulateHover(experiment::table1Experiment(f.row));
            }
            r.theory = experiment::simulateTheory(f.row.kp, steps, duration);
            rows.push_back(std::move(r));
        }
        ReportTable sat;
        sat.name = "table1_saturation";
        sat.title = "Table 1 and the command each step asks for (limit ±1)";
        sat.headers = {"k_p",          "Step at 5 s [m]", "Step at 15 s [m]",
                       "k_p × step 1", "k_p × step 2",    "Largest unsaturated step [m]",
                       "Flight file"};
        for (const RowResult& r : rows) {
            const auto& s = r.saturation.steps;
            sat.rows.push_back(
                {num(r.flight->row.kp), num(r.flight->row.firstStep), num(r.flight->row.secondStep),
                 s.size() > 0 ? num(s[0].demand, 3) : "", s.size() > 1 ? num(s[1].demand, 3) : "",
                 num(experiment::largestUnsaturatedStep(r.flight->row.kp), 3),
                 r.flight->record ? r.flight->row.flightFile : "missing"});
        }
        c.table(sat);
        c.text("Why the steps shrink as k_p grows: right after a step the P controller commands "
               "k_p × (step) of the normalized vertical speed, which saturates at ±1. Keeping "
               "k_p × (second step) between 0.5 and 0.64 keeps the loop linear, so the responses "
               "of different gains can be compared with the linear model (the 1 m first step is "
               "mixed with the take-off and saturates for the larger gains; it is not used).");
        for (const RowResult& r : rows) {
            const RowFlight& f = *r.flight;
            const std::string caption =
                "k_p = " + num(f.row.kp) + ": kit simulation" +
                (f.record ? ", real flight " + f.row.flightFile : std::string(" (no flight)")) +
                " and the delay-free theory (scheme 1 matched to ssH)";
            c.figure("table1_kp_" + fileStem(f.row.kp), caption, [&](PlotWidget& plot) {
                plot.setTitle(QString::fromStdString("Height steps, k_p = " + num(f.row.kp)));
                plot.setAxisLabels({"Time t", "s"}, {"Height h", "m"});
                plot.addSeries(line("Reference", r.simulation.time, r.simulation.heightReference,
                                    kGrey, Qt::DashLine, 1.2));
                if (f.record)
                    plot.addSeries(line("Real flight", f.record->time, f.record->height, kOrange,
                                        Qt::SolidLine, 1.4));
                plot.addSeries(
                    line("Simulation (kit model)", r.simulation.time, r.simulation.height, kBlue));
                plot.addSeries(line("Theory (no delay)", r.theory.time, r.theory.height, kGreen,
                                    Qt::DotLine, 1.6));
                if (r.comparison) {
                    plot.addVerticalLine(r.comparison->windowStart, kPurple, Qt::DotLine);
                    plot.addVerticalLine(r.comparison->windowEnd, kPurple, Qt::DotLine);
                }
                const double end = r.simulation.time.empty() ? 30.0 : r.simulation.time.back();
                std::vector<const std::vector<double>*> curves = {&r.simulation.height,
                                                                  &r.simulation.heightReference};
                if (f.record)
                    curves.push_back(&f.record->height);
                plot.setHomeRange(std::make_pair(0.0, end), valueRange(curves));
                plot.setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
            });
        }
        progress.next();

        c.section("3.2", "Theory, simulation and experiment",
                  "Relate the responses with the structure of Fig. 2 and discuss whether theory, "
                  "simulation and experiment are consistent.");
        bool any = false;
        ReportTable cmp;
        cmp.name = "comparison";
        cmp.title = "Simulation and theory against the real flights, second step (window in s)";
        cmp.headers = {"k_p",
                       "Window [s]",
                       "Fit sim [%]",
                       "RMSE sim [m]",
                       "Fit theory [%]",
                       "RMSE theory [m]",
                       "Overshoot flight [%]",
                       "Overshoot sim [%]",
                       "Overshoot theory [%]",
                       "Settling flight [s]",
                       "Settling sim [s]",
                       "Settling theory [s]"};
        cmp.transposed = true;
        for (const RowResult& r : rows) {
            if (!r.comparison)
                continue;
            any = true;
            const experiment::FlightComparison& m = *r.comparison;
            cmp.rows.push_back(
                {num(r.flight->row.kp), num(m.windowStart, 3) + "-" + num(m.windowEnd, 3),
                 num(m.fitPercent, 3), num(m.rmse, 3), num(m.theoryFitPercent, 3),
                 num(m.theoryRmse, 3), num(m.flightMetrics.overshootPercent, 3),
                 num(m.simulationMetrics.overshootPercent, 3),
                 num(m.theoryMetrics.overshootPercent, 3), num(m.flightMetrics.settlingTime, 3),
                 num(m.simulationMetrics.settlingTime, 3), num(m.theoryMetrics.settlingTime, 3)});
        }
        if (any) {
            cmp.note = "Fit = 100 (1 - |y - ŷ| / |y - mean y|) as MATLAB compare; settling band "
                       "±5 % of the step; NaN = does not settle inside the window.";
            c.table(cmp);
        } else {
            c.missing("no real flights: the comparison table needs the Table 1 flights.");
        }
        ReportTable theory;
        theory.name = "theory_vs_kit";
        theory.title =
            "Prediction of Fig. 2 (scheme 1 matched to the kit, no delay) and the kit loop";
        theory.headers = {"k_p", "ω_n [rad/s]", "ζ", "Overshoot theory [%]",
                          "Kit closed-loop poles, " + std::string("Pade(") +
                              std::to_string(options.padeOrder) + ") [1/s]"};
        for (const RowResult& r : rows) {
            const experiment::TheoryModel t = experiment::theoryModel(r.flight->row.kp);
            const lti::TransferFunction closed =
                height::kitClosedLoop(r.flight->row.kp, height::kKitDelay, options.padeOrder);
            std::vector<std::complex<double>> dominant;
            for (const auto& p : closed.poles())
                if (std::abs(p) < 15.0) // the Pade poles far left are not the height dynamics
                    dominant.push_back(p);
            theory.rows.push_back({num(r.flight->row.kp), num(t.naturalFrequency),
                                   num(t.dampingRatio), num(t.overshootPercent, 3),
                                   rootsText(dominant)});
        }
        theory.note = "Poles with |s| < 15 rad/s shown (the dominant ones).";
        c.table(theory);
        c.text("The structure of Fig. 2 predicts a second-order loop whose damping falls as k_p "
               "grows (root locus of 2.11), always stable. The kit simulation adds the sampling "
               "and the " +
               num(sim::kKitLoopDelay) +
               " s loop delay: its dominant poles move towards the imaginary axis much faster "
               "and cross it at k_p ≈ " +
               num(kit.exactLimit.k, 3) +
               " (table of 2.11), so overshoot grows quickly with k_p. The real flights follow the "
               "kit simulation far better than the delay-free theory at the higher gains: the "
               "delay, not the inner loop alone, shapes the response. Remaining differences come "
               "from the drone's onboard vertical-speed limit, the sonar and the take-off.");
        progress.next();
    }

    // ---------------------------------------------------------------- 3.3
    {
        c.section("3.3", "Identification of the closed-loop height dynamics",
                  "Find plausible values for k_d or an alternative inner-loop structure; for each "
                  "k_p plot the pole-zero map of the closed loop and compare with the root locus "
                  "of 2.11.");
        std::vector<ident::FlightData> data;
        for (const RowFlight& f : flights) {
            if (!f.record)
                continue;
            try {
                const io::FlightWindow w = io::detectFlightWindow(*f.record);
                data.push_back(ident::prepareFlight(*f.record, f.row.kp,
                                                    experiment::table1Steps(f.row),
                                                    w.identificationStart, w.identificationEnd));
                data.back().name = f.row.flightFile;
            } catch (const InputError& error) {
                c.missing(f.row.flightFile + ": " + error.what());
            }
        }
        if (!options.identification) {
            c.missing("identification switched off (--no-ident).");
        } else if (data.empty()) {
            c.missing("no real flights: nothing to identify (put the height_step_*.mat files in "
                      "the --data folder).");
        } else {
            ident::IdentificationRequest ir;
            ir.flights = data;
            ir.structure = structure;
            ir.mass = mass;
            ir.progress = [&progress](int, int) {
                progress.poll();
                return true;
            };
            const ident::IdentificationResult id = ident::identify(ir);
            c.text("Structure " + ident::structureName(structure) +
                   (id.greyBox ? std::string(", fitted jointly to all flights through the kit's "
                                             "sampled P controller, rate transition, saturation "
                                             "and delay.")
                               : std::string(", fitted per flight.")) +
                   (id.innerLoop ? " Identified inner loop h/w = " + tfText(*id.innerLoop) + "."
                                 : std::string()));
            if (id.greyBox) {
                ReportTable p;
                p.name = "ident_parameters";
                p.title = "Identified parameters (± one standard deviation)";
                p.headers = {"Parameter", "Value", "Std", "Unit"};
                for (const auto& np : id.greyBox->params)
                    p.rows.push_back({np.name, num(np.value), num(np.std, 2), np.unit});
                c.table(p);
            }
            ReportTable fl;
            fl.note = "Identified poles with |s| < " + num(kDominantRadius) +
                      " rad/s (the dominant ones); tables/ident_pole_zero.csv lists all.";
            fl.name = "ident_flights";
            fl.title =
                "Per flight: fit, closed-loop poles identified and predicted by the delay-free "
                "root locus";
            fl.headers = {"k_p",
                          "Fit [%]",
                          "Residuals white",
                          "Identified poles [1/s]",
                          "ζ identified",
                          "Root-locus poles [1/s]",
                          "ζ root locus"};
            for (const auto& f : id.flights)
                fl.rows.push_back({num(f.kp), num(f.fitPercent, 3),
                                   f.residualAnalysis.whiteResiduals ? "yes" : "no",
                                   rootsText(dominantRoots(f.closedLoop.poles)),
                                   num(f.closedLoop.dampingRatio, 3),
                                   rootsText(f.closedLoop.rootLocusPoles),
                                   num(f.closedLoop.rootLocusDampingRatio, 3)});
            c.table(fl);
            ReportTable pz;
            pz.name = "ident_pole_zero";
            pz.title = "Pole-zero data of the identified closed loops";
            pz.headers = {"k_p", "Kind", "Real [1/s]", "Imaginary [rad/s]"};
            for (const auto& f : id.flights) {
                for (const auto& p : f.closedLoop.poles)
                    pz.rows.push_back({num(f.kp), "identified pole", num(p.real()), num(p.imag())});
                for (const auto& z : f.closedLoop.zeros)
                    pz.rows.push_back({num(f.kp), "zero", num(z.real()), num(z.imag())});
                for (const auto& p : f.closedLoop.rootLocusPoles)
                    pz.rows.push_back({num(f.kp), "root-locus pole", num(p.real()), num(p.imag())});
            }
            // The CSV holds everything; the PDF shows the per-flight table above instead.
            {
                const std::string relative = "tables/" + pz.name + ".csv";
                writeText(staging.file(relative), tableCsv(pz));
                result.files.push_back({relative, "csv", pz.title, "3.3"});
                ++result.tables;
            }
            // Identified model against each flight.
            for (std::size_t i = 0; i < id.flights.size(); ++i) {
                const ident::FlightIdentification& f = id.flights[i];
                std::vector<double> t, measured, simulated;
                if (f.greyBox) {
                    t = f.greyBox->time;
                    measured = f.greyBox->measured;
                    simulated = f.greyBox->simulated;
                } else if (f.transferFunction) {
                    t = data[i].time;
                    measured = data[i].height;
                    simulated = f.transferFunction->simulated;
                }
                if (t.empty())
                    continue;
                c.figure(
                    "ident_fit_kp_" + fileStem(f.kp),
                    "Identified model against the flight, k_p = " + num(f.kp) + " (fit " +
                        num(f.fitPercent, 3) + " %)",
                    [&](PlotWidget& plot) {
                        plot.setTitle(QString::fromStdString("Identification, k_p = " + num(f.kp)));
                        plot.setAxisLabels({"Time t", "s"}, {"Height h", "m"});
                        plot.addSeries(
                            line("Real flight", t, measured, kOrange, Qt::SolidLine, 1.4));
                        plot.addSeries(line("Identified model", t, simulated, kBlue));
                        plot.setHomeRange(std::make_pair(t.front(), t.back()),
                                          valueRange({&measured, &simulated}));
                        plot.setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
                    },
                    kFigureHeight * 3 / 4);
            }
            // Pole-zero map against the root locus of the identified delay-free inner loop.
            std::optional<rlocus::RootLocus> innerLocus;
            if (id.innerLoop) {
                rlocus::RootLocusOptions io;
                io.kMax = 2.0 * experiment::table1().back().kp;
                io.pointsHint = kLocusPoints;
                innerLocus = rlocus::rootLocus(id.innerLoop->num, id.innerLoop->den, io);
            }
            std::vector<std::complex<double>> pzExtent;
            for (const auto& f : id.flights) {
                for (const auto& p : dominantRoots(f.closedLoop.poles))
                    pzExtent.push_back(p);
                pzExtent.insert(pzExtent.end(), f.closedLoop.rootLocusPoles.begin(),
                                f.closedLoop.rootLocusPoles.end());
            }
            c.figure("ident_pole_zero",
                     "Pole-zero map of the identified closed loops (crosses, one colour per k_p) "
                     "and the poles the delay-free root locus predicts (diamonds)",
                     [&](PlotWidget& plot) {
                         splanePlot(plot, "Identified closed loops against the root locus",
                                    planeRange(pzExtent));
                         if (innerLocus)
                             addBranches(plot, innerLocus->branches, "Root locus (no delay)", kGrey,
                                         Qt::DashLine, 1.2);
                         for (std::size_t i = 0; i < id.flights.size(); ++i) {
                             const auto& f = id.flights[i];
                             const QColor color = kGainColors[i % kGainColors.size()];
                             const QString k = QString::fromStdString(num(f.kp));
                             addRoots(plot, f.closedLoop.poles, "Identified, k_p = " + k,
                                      MarkerShape::Cross, color, 11);
                             addRoots(plot, f.closedLoop.rootLocusPoles, "Root locus, k_p = " + k,
                                      MarkerShape::Diamond, color, 8);
                         }
                         std::vector<std::complex<double>> zeros;
                         if (!id.flights.empty())
                             for (const auto& z : id.flights.front().closedLoop.zeros)
                                 if (std::abs(z) < kDominantRadius)
                                     zeros.push_back(z);
                         addRoots(plot, zeros, "Zeros", MarkerShape::Circle, kBrown, 10);
                     });
            // Residual whiteness.
            c.figure(
                "ident_residuals", "Autocorrelation of the residuals per flight with the 99 % band",
                [&](PlotWidget& plot) {
                    plot.setTitle("Residual autocorrelation");
                    plot.setAxisLabels({"Lag", "samples"}, {"Autocorrelation", ""});
                    double band = 0.0;
                    for (std::size_t i = 0; i < id.flights.size(); ++i) {
                        const auto& ra = id.flights[i].residualAnalysis;
                        std::vector<double> lags(ra.autoLags.begin(), ra.autoLags.end());
                        plot.addSeries(
                            line("k_p = " + QString::fromStdString(num(id.flights[i].kp)), lags,
                                 ra.autocorrelation, kGainColors[i % kGainColors.size()]));
                        band = std::max(band, ra.autocorrelationBand);
                    }
                    plot.addHorizontalLine(band, kGrey, Qt::DashLine);
                    plot.addHorizontalLine(-band, kGrey, Qt::DashLine);
                    plot.setHomeRange(std::nullopt, std::make_pair(-1.05, 1.05));
                },
                kFigureHeight * 3 / 4);
            c.text(id.summary);
            c.text("Compared with the root locus of 2.11: the identified poles lie to the right of "
                   "the delay-free prediction and lose damping faster as k_p grows, which the "
                   "delay (and the sampled controller) explains; the inner loop is not a pure "
                   "first-order velocity loop with gain k_d/m, and the drone limits its climb "
                   "rate, which a linear model cannot reproduce.");
        }
        progress.next();
    }

    // ---------------------------------------------------------------- PDF and index
    const std::string pdfRelative = "report.pdf";
    result.layout =
        c.document.print(staging.file(pdfRelative), kLabTitle, [&progress] { progress.poll(); });
    result.files.insert(result.files.begin(), ReportFile{pdfRelative, "pdf", kLabTitle, ""});
    result.pages = countPdfPages(staging.file(pdfRelative).toStdString());
    result.files.push_back(ReportFile{"report.json", "json", "index of the report's files", ""});

    // Move everything into place (each file replaced as a whole).
    auto index = [&](double seconds) {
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
            {"seconds", seconds},
            {"files", files},
            {"layout", layoutJson(result.layout)}};
    };
    result.seconds = double(timer.nsecsElapsed()) * 1e-9;
    writeText(staging.file("report.json"), index(result.seconds).dump(2) + "\n");
    progress.next();
    const QDir out(outDir);
    for (const ReportFile& f : result.files) {
        const QString from = staging.file(f.path);
        const QString to = out.filePath(QString::fromStdString(f.path));
        QDir().mkpath(QFileInfo(to).absolutePath());
        if (QFileInfo::exists(to) && !QFile::remove(to))
            throw InputError(to.toStdString() + ": cannot replace the existing file");
        if (!QFile::rename(from, to))
            throw InputError(to.toStdString() + ": cannot write");
    }
    result.pdfPath = out.absoluteFilePath(QString::fromStdString(pdfRelative)).toStdString();
    result.seconds = double(timer.nsecsElapsed()) * 1e-9;
    return result;
}

} // namespace ardrone::report
