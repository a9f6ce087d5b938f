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

void readCsvHeader(const std::string& line, const std::string& path, FlightRecord& record)
{
    const std::vector<std::string> header = splitCommas(line);
    if (header.size() < 2)
        throw InputError(fileLabel(path) +
                         ": the header needs a time column and at least one signal");
    for (std::size_t c = 1; c < header.size(); ++c) {
        std::string name = header[c], unit;
        if (const auto open = name.rfind(" ["); open != std::string::npos && name.back() == ']') {
            unit = name.substr(open + 2, name.size() - open - 3);
            name = trim(name.substr(0, open));
        }
        if (record.heightColumn < 0 && (name == "h" || name == "height"))
            record.heightColumn = static_cast<int>(c) - 1;
        record.signalNames.push_back(name);
        record.signalUnits.push_back(unit);
    }
    if (record.heightColumn < 0)
        throw InputError(fileLabel(path) + ": no column named 'h' or 'height' in the header");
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
    readCsvHeader(line, path, record);
    const std::size_t columns = record.signalNames.size() + 1;
    const std::size_t capacity = textLines - 1;
    record.time.resize(capacity);
    record.channels.resize(static_cast<Eigen::Index>(capacity),
                           static_cast<Eigen::Index>(columns - 1));
    std::vector<double> row(columns);
    std::size_t rows = 0;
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
                             (cells != columns ? std::to_string(cells) + " cells, the header " +
                                                     std::to_string(columns)
                                               : std::string("a cell that is not a number")));
        }
        record.time[rows] = row[0];
        for (std::size_t c = 1; c < columns; ++c)
            record.channels(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(c - 1)) =
                row[c];
        ++rows;
    }
    record.time.resize(rows);
    record.channels.conservativeResize(static_cast<Eigen::Index>(rows), Eigen::NoChange);
    const Eigen::VectorXd h = record.channels.col(record.heightColumn);
    record.height.assign(h.data(), h.data() + h.size());
    record.layout = "CSV, " + std::to_string(columns) + " columns, h = column " +
                    std::to_string(record.heightColumn + 2);
    if (rows == 0)
        throw InputError(fileLabel(path) + " has a header but no data rows");
    validateFlightRecord(record, fileLabel(path));
    return record;
}

} // namespace ardrone::io
