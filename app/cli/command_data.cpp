// `ardrone-lab data`: what a flight file holds and what the loader recognizes; CSV/MAT export.
#include "app/cli/cli_values.h"
#include "app/cli/commands.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <ostream>

namespace ardrone::cli {

namespace {

using namespace ardrone::io;

bool isCsvPath(const std::string& path)
{
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".csv";
}

bool hasSelection(const CliArgs& args)
{
    return args.has("time") || args.has("height") || args.has("sample-time");
}

/// Reads FILE as the options say: CSV by extension, a selection if --height is given, else
/// the lab's Structure With Time.
FlightRecord loadFlight(const std::string& path, const CliArgs& args)
{
    if (isCsvPath(path)) {
        if (hasSelection(args))
            throw InputError("--time, --height and --sample-time apply to MAT files, not to the "
                             "CSV file '" +
                             path + "'");
        return readFlightCsv(path);
    }
    if (!hasSelection(args))
        return readFlightFile(path);
    if (!args.has("height"))
        throw InputError("--height VAR[:COLUMN] is needed with --time or --sample-time");
    SignalSelection selection;
    selection.height = parseSignalRef(args.text("height"));
    if (args.has("time"))
        selection.time = parseSignalRef(args.text("time"));
    selection.sampleTime = args.number("sample-time", 0.0);
    if (!args.has("time") && !args.has("sample-time"))
        throw InputError("give --time VAR[:COLUMN] or --sample-time SECONDS with --height");
    return readFlightFile(path, selection);
}

FlightWindow windowFor(const FlightRecord& record, const CliArgs& args)
{
    FlightWindow window = detectFlightWindow(record, args.number("step-time", 15.0));
    if (args.has("window")) {
        const auto [start, end] = parseWindowText(args.text("window"), "--window");
        window = overrideIdentificationWindow(record, window, start, end);
    }
    return window;
}

nlohmann::json variableJson(const MatVariableInfo& info)
{
    nlohmann::json json = {{"name", info.name},
                           {"class", info.className},
                           {"size", info.dimensions},
                           {"size_text", dimensionsText(info.dimensions)}};
    if (info.isComplex)
        json["complex"] = true;
    if (!info.fields.empty()) {
        nlohmann::json fields = nlohmann::json::array();
        for (const auto& field : info.fields)
            fields.push_back(variableJson(field));
        json["fields"] = fields;
    }
    return json;
}

void printVariables(std::ostream& out, const std::vector<MatVariableInfo>& infos, int depth)
{
    for (const auto& info : infos) {
        std::string name = std::string(std::size_t(2 + 2 * depth), ' ') + info.name;
        if (name.size() < 34)
            name.resize(34, ' ');
        out << name << " " << info.className << " " << dimensionsText(info.dimensions)
            << (info.isComplex ? " complex" : "") << "\n";
        printVariables(out, info.fields, depth + 1);
    }
}

nlohmann::json recordJson(const FlightRecord& record)
{
    const auto [lo, hi] = std::minmax_element(record.height.begin(), record.height.end());
    nlohmann::json signalList = nlohmann::json::array();
    for (std::size_t j = 0; j < record.signalNames.size(); ++j)
        signalList.push_back(
            {{"name", record.signalNames[j]},
             {"unit", j < record.signalUnits.size() ? record.signalUnits[j] : ""}});
    return {{"layout", record.layout},
            {"samples", record.time.size()},
            {"sample_time", sampleInterval(record)},
            {"uniform", isUniformlySampled(record)},
            {"start_time", record.time.front()},
            {"end_time", record.time.back()},
            {"duration", record.time.back() - record.time.front()},
            {"height_min", *lo},
            {"height_max", *hi},
            {"height_column", record.heightColumn < 0 ? nlohmann::json(nullptr)
                                                      : nlohmann::json(record.heightColumn + 1)},
            {"signals", signalList},
            {"warnings", record.warnings}};
}

nlohmann::json windowJson(const FlightWindow& window)
{
    return {{"takeoff", window.takeoffTime},
            {"airborne_start", window.airborneStart},
            {"landing_start", window.landingStart},
            {"touchdown", window.touchdownTime},
            {"landed", window.landed},
            {"identification_start", window.identificationStart},
            {"identification_end", window.identificationEnd},
            {"notes", window.notes}};
}

std::string seconds(double t)
{
    return formatNumber(t, 6) + " s";
}

int runInfo(const std::string& path, const CliArgs& args, std::ostream& out)
{
    const bool json = args.has("json");
    nlohmann::json report = {{"file", path}};
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    std::vector<MatVariableInfo> variables;
    std::string format;
    if (isCsvPath(path)) {
        format = "CSV";
    } else {
        format = matFormatName(path);
        variables = listMatVariables(path);
    }
    report["format"] = format;
    if (!ec)
        report["size_bytes"] = bytes;
    nlohmann::json vars = nlohmann::json::array();
    for (const auto& info : variables)
        vars.push_back(variableJson(info));
    report["variables"] = vars;

    std::optional<FlightRecord> record;
    std::optional<FlightWindow> window;
    std::string problem;
    try {
        record = loadFlight(path, args);
        window = windowFor(*record, args);
    } catch (const InputError& error) {
        problem = error.what();
    }
    report["recognized"] = record ? recordJson(*record) : nlohmann::json(nullptr);
    report["window"] = window ? windowJson(*window) : nlohmann::json(nullptr);
    if (!problem.empty())
        report["problem"] = problem;

    if (json) {
        writeJson(out, report);
    } else {
        out << "file        " << path << " (" << format
            << (ec ? std::string() : ", " + std::to_string(bytes) + " bytes") << ")\n";
        if (!variables.empty()) {
            out << "variables\n";
            printVariables(out, variables, 0);
        }
        if (record) {
            const auto [lo, hi] = std::minmax_element(record->height.begin(), record->height.end());
            out << "recognized  " << record->layout << "\n"
                << "  samples   " << record->time.size() << ", sample time "
                << seconds(sampleInterval(*record))
                << (isUniformlySampled(*record) ? " (uniform)" : " (not uniform)") << ", "
                << seconds(record->time.front()) << " to " << seconds(record->time.back())
                << " (duration " << seconds(record->time.back() - record->time.front()) << ")\n"
                << "  height    " << formatNumber(*lo, 4) << " m to " << formatNumber(*hi, 4)
                << " m\n"
                << "  signals   ";
            for (std::size_t j = 0; j < record->signalNames.size(); ++j) {
                const std::string unit =
                    j < record->signalUnits.size() ? record->signalUnits[j] : std::string();
                out << (j ? ", " : "") << record->signalNames[j]
                    << (unit.empty() ? "" : " [" + unit + "]");
            }
            out << "\n";
            for (const auto& warning : record->warnings)
                out << "  warning   " << warning << "\n";
        }
        if (window) {
            out << "window\n"
                << "  take-off        " << seconds(window->takeoffTime) << "\n"
                << "  airborne from   " << seconds(window->airborneStart) << "\n"
                << "  landing starts  " << seconds(window->landingStart)
                << (window->landed ? " (touch-down " + seconds(window->touchdownTime) + ")"
                                   : std::string(" (no landing in the record)"))
                << "\n"
                << "  identification  " << seconds(window->identificationStart) << " to "
                << seconds(window->identificationEnd) << "\n";
            for (const auto& note : window->notes)
                out << "  note            " << note << "\n";
        }
    }
    if (!problem.empty())
        throw InputError(problem); // the listing above helps to pick --time/--height
    return 0;
}

int runExport(const std::string& path, const CliArgs& args, std::ostream& out, bool mat)
{
    if (!args.has("out"))
        throw InputError(std::string("--out FILE") + (mat ? "" : "|-") + " is needed with " +
                         (mat ? "--export-mat" : "--export-csv"));
    const std::string target = args.text("out");
    FlightRecord record = loadFlight(path, args);
    if (args.has("window")) {
        const FlightWindow window = windowFor(record, args);
        (void)window; // validated; export keeps the whole record
    }
    if (mat) {
        if (target == "-")
            throw InputError("--export-mat needs a file name for --out, not '-'");
        MatWriteOptions options;
        if (args.has("v73"))
            options.version = MatVersion::Mat73;
        writeFlightFile(target, record, options);
        out << "wrote " << record.time.size() << " samples to " << target << "\n";
    } else if (target == "-") {
        writeFlightCsv(out, record);
    } else {
        writeFlightCsv(target, record);
        out << "wrote " << record.time.size() << " samples to " << target << "\n";
    }
    return 0;
}

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    const int modes =
        int(args.has("info")) + int(args.has("export-csv")) + int(args.has("export-mat"));
    if (modes != 1)
        throw InputError("give exactly one of --info FILE, --export-csv FILE, --export-mat FILE");
    const bool info = args.has("info");
    args.requireContext("json", info, "with --info");
    args.requireContext("out", !info, "with --export-csv or --export-mat");
    args.requireContext("v73", args.has("export-mat"), "with --export-mat");
    args.requireContext("step-time", info || args.has("window"),
                        "with --info or --window (it places the identification window)");
    args.refuseTogether("time", "sample-time", "time is the variable's, or k * S");
    if (args.has("info"))
        return runInfo(args.text("info"), args, out);
    if (args.has("export-csv"))
        return runExport(args.text("export-csv"), args, out, false);
    return runExport(args.text("export-mat"), args, out, true);
}

} // namespace

const Command dataCommand = {
    "data",
    "flight files: variables, recognized layout and window; export as CSV or MAT",
    "--info FILE [--json] | --export-csv FILE --out FILE|- | --export-mat FILE --out FILE",
    {valueOption("info", "FILE", "what a .mat (or recording .csv) holds and what is recognized"),
     flagOption("json", "print --info as JSON"),
     valueOption("export-csv", "FILE", "write the flight as CSV with units in the header"),
     valueOption("export-mat", "FILE", "write the flight in the lab's MAT layout (states)"),
     valueOption("out", "FILE|-", "output of --export-csv/--export-mat ('-' = stdout for CSV)"),
     flagOption("v73", "with --export-mat: write MAT v7.3 (HDF5) instead of v5"),
     valueOption("time", "VAR[:COL]", "other layouts: the time variable or matrix column"),
     valueOption("height", "VAR[:COL]", "other layouts: the height [m], e.g. log.h or data:9"),
     numberOption("sample-time", "S", "other layouts without time: time = k * S seconds",
                  numberIn(1e-6, io::kMaxFlightSampleInterval, "s")),
     numberOption("step-time", "S", "time of the second reference step [s] (default 15)",
                  numberIn(0.0, 1e6, "s")),
     valueOption("window", "A:B", "check a user identification window [s] against the flight")},
    &run};

} // namespace ardrone::cli
