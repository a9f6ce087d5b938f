#include "core/common/error.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/mat_file.h"
#include "core/io/csv_writer.h"
#include "core/io/output_file.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

namespace ardrone::io {

using detail::fileLabel;

namespace {

std::string trim(const std::string& text)
{
    const auto begin = text.find_first_not_of(" \t\r");
    if (begin == std::string::npos)
        return {};
    const auto end = text.find_last_not_of(" \t\r");
    return text.substr(begin, end - begin + 1);
}

std::vector<std::string> splitCommas(const std::string& line)
{
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream stream(line);
    while (std::getline(stream, cell, ','))
        cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',')
        cells.emplace_back();
    return cells;
}

bool parseCell(const std::string& cell, double& value)
{
    if (cell.empty())
        return false;
    const char* begin = cell.data();
    if (*begin == '+')
        ++begin;
    const auto result = std::from_chars(begin, cell.data() + cell.size(), value);
    return result.ec == std::errc() && result.ptr == cell.data() + cell.size();
}

} // namespace

std::string csvColumnHeader(const std::string& name, const std::string& unit)
{
    return unit.empty() ? name : name + " [" + unit + "]";
}

void writeFlightCsv(std::ostream& out, const FlightRecord& record)
{
    validateFlightRecord(record, "the flight to export as CSV");
    const bool extraHeight = record.channels.size() == 0 || record.heightColumn < 0;
    CsvWriter csv;
    csv.text("time [s]");
    for (Eigen::Index j = 0; j < record.channels.cols(); ++j) {
        const auto c = static_cast<std::size_t>(j);
        const std::string name = c < record.signalNames.size() ? record.signalNames[c]
                                                               : "signal" + std::to_string(j + 1);
        const std::string unit = c < record.signalUnits.size() ? record.signalUnits[c] : "";
        csv.text(csvColumnHeader(name, unit));
    }
    if (extraHeight)
        csv.text("h [m]");
    csv.endRow();
    csv.writeTo(out);
    for (std::size_t i = 0; i < record.time.size(); ++i) {
        csv.number(record.time[i]);
        for (Eigen::Index j = 0; j < record.channels.cols(); ++j)
            csv.number(record.channels(static_cast<Eigen::Index>(i), j));
        if (extraHeight)
            csv.number(record.height[i]);
        csv.endRow();
        csv.writeTo(out);
    }
}

void writeFlightCsv(const std::string& path, const FlightRecord& record)
{
    validateFlightRecord(record, "the flight to write to " + fileLabel(path));
    AtomicFile file(path);
    writeFlightCsv(file.stream(), record);
    file.commit();
}

namespace {

/// First pass over the file: the lines holding anything but blanks (the header and the data
/// rows), so that the sample limit is checked and the arrays are sized before parsing.
std::size_t countTextLines(std::istream& in, const std::string& path)
{
    std::size_t lines = 0;
    bool blank = true;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        const auto got = static_cast<std::size_t>(in.gcount());
        for (std::size_t i = 0; i < got; ++i) {
            const char c = buffer[i];
            if (c == '\0')
                throw InputError(fileLabel(path) + " is not a CSV text file (it holds zero bytes)");
            if (c == '\n') {
                lines += blank ? 0 : 1;
                blank = true;
            } else if (c != ' ' && c != '\t' && c != '\r') {
                blank = false;
            }
        }
    }
    return lines + (blank ? 0 : 1);
}

/// A unit a CSV header may give, and its factor to the workbench's unit.
struct UnitFactor {
    const char* unit;
    double factor;
};

/// The quantities whose units are converted: the time, the height and the lab layout's other
/// signals; `units` lists the accepted spellings (the first is the workbench's).
struct Quantity {
    const char* what;
    std::vector<UnitFactor> units;
};

const Quantity kTime{
    "a time",
    {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"\u00b5s", 1e-6}, {"\u03bcs", 1e-6}, {"min", 60.0}}};
const Quantity kLength{
    "a length",
    {{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"km", 1e3}, {"ft", 0.3048}, {"in", 0.0254}}};
const Quantity kAngle{"an angle", {{"rad", 1.0}, {"deg", 0.017453292519943295}}};
const Quantity kSpeed{"a speed",
                      {{"m/s", 1.0}, {"cm/s", 1e-2}, {"mm/s", 1e-3}, {"km/h", 1.0 / 3.6}}};

std::string lowercase(std::string text)
{
    for (char& c : text)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    return text;
}

bool isHeightName(const std::string& name)
{
    const std::string lower = lowercase(name);
    return lower == "h" || lower == "height" || lower == "altitude";
}

/// The lab layout's quantity of a column named `name`, or nullptr for any other name.
const Quantity* labQuantity(const std::string& name)
{
    const std::string lower = lowercase(name);
    if (lower == "phi" || lower == "theta" || lower == "psi")
        return &kAngle;
    if (lower == "u" || lower == "v" || lower == "w")
        return &kSpeed;
    if (lower == "x_e" || lower == "y_e")
        return &kLength;
    return nullptr;
}

/// One column of the header: its name, its unit as given and the factor to the workbench's.
struct CsvColumn {
    std::string header, name, unit;
    double factor = 1.0;
};

CsvColumn parseColumnHeader(const std::string& cell)
{
    CsvColumn column{cell, cell, "", 1.0};
    if (const auto open = cell.rfind(" ["); open != std::string::npos && cell.back() == ']') {
        column.unit = trim(cell.substr(open + 2, cell.size() - open - 3));
        column.name = trim(cell.substr(0, open));
    }
    return column;
}

/// Converts a known unit of `quantity` (no unit: the workbench's); refuses any other.
void resolveUnit(CsvColumn& column, const Quantity& quantity, std::size_t index,
                 const std::string& path, FlightRecord& record)
{
    if (column.unit.empty())
        return;
    std::string known;
    for (const UnitFactor& u : quantity.units) {
        if (column.unit == u.unit) {
            column.factor = u.factor;
            if (u.factor != 1.0)
                record.warnings.push_back("column " + std::to_string(index + 1) + " '" +
                                          column.header + "' converted from " + column.unit +
                                          " to " + quantity.units.front().unit);
            column.unit = quantity.units.front().unit;
            return;
        }
        known += std::string(known.empty() ? "" : ", ") + u.unit;
    }
    throw InputError(fileLabel(path) + ": column " + std::to_string(index + 1) + " '" +
                     column.header + "' has the unit '" + column.unit + "', which is not " +
                     quantity.what + " the reader knows (" + known + ")");
}

/// The header: time first (its unit converted to s), exactly one height column (h, height or
/// altitude, converted to m), the lab layout's other signals converted to rad, m/s and m.
std::vector<CsvColumn> readCsvHeader(std::string line, const std::string& path,
                                     FlightRecord& record)
{
    if (line.rfind("\xEF\xBB\xBF", 0) == 0) // a UTF-8 byte-order mark (spreadsheets)
        line = line.substr(3);
    const std::vector<std::string> cells = splitCommas(line);
    if (cells.size() < 2)
        throw InputError(fileLabel(path) +
                         ": the header needs a time column and at least one signal");
    if (cells.size() - 1 > kMaxCsvSignals)
        throw InputError(fileLabel(path) + ": the header has " + std::to_string(cells.size()) +
                         " columns, above the limit of " + std::to_string(kMaxCsvSignals + 1) +
                         " columns of a flight (not read)");
    std::vector<CsvColumn> columns;
    for (const std::string& cell : cells)
        columns.push_back(parseColumnHeader(cell));
    const std::string timeName = lowercase(columns[0].name);
    if (timeName != "time" && timeName != "t")
        throw InputError(fileLabel(path) +
                         ": the first column must be the time ('time [s]'), not '" +
                         columns[0].header + "'");
    resolveUnit(columns[0], kTime, 0, path, record);
    for (std::size_t c = 1; c < columns.size(); ++c) {
        CsvColumn& column = columns[c];
        if (isHeightName(column.name)) {
            if (record.heightColumn >= 0)
                throw InputError(fileLabel(path) + ": columns " +
                                 std::to_string(record.heightColumn + 2) + " '" +
                                 columns[std::size_t(record.heightColumn) + 1].header + "' and " +
                                 std::to_string(c + 1) + " '" + column.header +
                                 "' both name the height: keep one");
            record.heightColumn = static_cast<int>(c) - 1;
            resolveUnit(column, kLength, c, path, record);
            column.unit = "m";
        } else if (const Quantity* quantity = labQuantity(column.name)) {
            resolveUnit(column, *quantity, c, path, record);
        }
        record.signalNames.push_back(column.name);
        record.signalUnits.push_back(column.unit);
    }
    if (record.heightColumn < 0)
        throw InputError(fileLabel(path) + ": no column named 'h' or 'height' in the header");
    return columns;
}

/// Parses one data row into `row` (time first); false if a cell is missing or not a number.
bool parseRow(const std::string& line, std::vector<double>& row, std::size_t& cellCount)
{
    const std::vector<std::string> cells = splitCommas(line);
    cellCount = cells.size();
    if (cells.size() != row.size())
        return false;
    for (std::size_t c = 0; c < row.size(); ++c)
        if (!parseCell(cells[c], row[c]))
            return false;
    return true;
}

/// The data rows after the header, converted to the workbench's units. Memory follows the rows
/// read (never a count the file declares), within kMaxVariableBytes of numbers.
void readCsvRows(std::istream& in, const std::string& path, const std::vector<CsvColumn>& columns,
                 FlightRecord& record)
{
    const std::size_t width = columns.size();
    std::vector<double> values; // row after row
    std::vector<double> row(width);
    std::string line;
    for (std::size_t l = 2; std::getline(in, line); ++l) {
        if (trim(line).empty())
            continue;
        std::size_t cells = 0;
        if (!parseRow(line, row, cells)) {
            if (in.eof()) { // the last line has no newline: cut off while writing
                record.warnings.push_back("the last line (" + std::to_string(l) +
                                          ") is incomplete and was dropped: the recording was "
                                          "cut off while writing");
                break;
            }
            throw InputError(fileLabel(path) + ": line " + std::to_string(l) + " has " +
                             (cells != width ? std::to_string(cells) + " cells, the header " +
                                                   std::to_string(width)
                                             : std::string("a cell that is not a number")));
        }
        if ((values.size() + width) * sizeof(double) > kMaxVariableBytes)
            throw InputError(fileLabel(path) + " holds more than " +
                             detail::byteSizeText(kMaxVariableBytes) +
                             " of numbers, above the limit of a flight (not read)");
        for (std::size_t c = 0; c < width; ++c)
            values.push_back(row[c] * columns[c].factor);
    }
    const std::size_t rows = values.size() / width;
    record.time.resize(rows);
    record.channels.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(width - 1));
    for (std::size_t r = 0; r < rows; ++r) {
        record.time[r] = values[r * width];
        for (std::size_t c = 1; c < width; ++c)
            record.channels(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c - 1)) =
                values[r * width + c];
    }
}

} // namespace

FlightRecord readFlightCsv(const std::string& path)
{
    detail::checkFlightFile(path);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(fileLabel(path) + " cannot be opened for reading");
    const std::size_t textLines = countTextLines(in, path);
    if (textLines == 0)
        throw InputError(fileLabel(path) + " has no header row");
    if (textLines - 1 > kMaxFlightSamples)
        throw InputError(fileLabel(path) + " has " + std::to_string(textLines - 1) +
                         " data rows, above the limit of " + std::to_string(kMaxFlightSamples) +
                         " samples per flight (not read)");
    in.clear();
    in.seekg(0);

    FlightRecord record;
    record.sourcePath = path;
    std::string line;
    std::getline(in, line);
    if (trim(line).empty())
        throw InputError(fileLabel(path) + " has no header row");
    const std::vector<CsvColumn> columns = readCsvHeader(line, path, record);
    readCsvRows(in, path, columns, record);
    if (record.time.empty())
        throw InputError(fileLabel(path) + " has a header but no data rows");
    const Eigen::VectorXd h = record.channels.col(record.heightColumn);
    record.height.assign(h.data(), h.data() + h.size());
    record.layout = "CSV, " + std::to_string(columns.size()) + " columns, h = column " +
                    std::to_string(record.heightColumn + 2);
    validateFlightRecord(record, fileLabel(path));
    checkPlausibleFlight(record, fileLabel(path));
    return record;
}

} // namespace ardrone::io
