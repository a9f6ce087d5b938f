#include "core/common/error.h"
#include "core/io/csv_writer.h"
#include "core/io/flight_file.h"
#include "core/io/mat_file.h"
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

FlightRecord readFlightCsv(const std::string& path)
{
    const std::uintmax_t size = detail::checkRegularFile(path, kMaxFlightFileBytes);
    std::ifstream in(path, std::ios::binary);
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.find('\0') != std::string::npos)
        throw InputError(fileLabel(path) + " is not a CSV text file (it holds zero bytes)");

    std::vector<std::string> lines;
    std::stringstream stream(text);
    for (std::string line; std::getline(stream, line);)
        lines.push_back(line);
    const bool endsWithNewline = !text.empty() && text.back() == '\n';
    if (lines.empty() || trim(lines.front()).empty())
        throw InputError(fileLabel(path) + " has no header row");

    FlightRecord record;
    record.sourcePath = path;
    const std::vector<std::string> header = splitCommas(lines.front());
    if (header.size() < 2)
        throw InputError(fileLabel(path) +
                         ": the header needs a time column and at least one signal");
    int heightColumn = -1;
    for (std::size_t c = 1; c < header.size(); ++c) {
        std::string name = header[c], unit;
        if (const auto open = name.rfind(" ["); open != std::string::npos && name.back() == ']') {
            unit = name.substr(open + 2, name.size() - open - 3);
            name = trim(name.substr(0, open));
        }
        if (heightColumn < 0 && (name == "h" || name == "height"))
            heightColumn = static_cast<int>(c) - 1;
        record.signalNames.push_back(name);
        record.signalUnits.push_back(unit);
    }
    if (heightColumn < 0)
        throw InputError(fileLabel(path) + ": no column named 'h' or 'height' in the header");
    const std::size_t columns = header.size();

    std::vector<double> values;
    std::size_t rows = 0;
    for (std::size_t l = 1; l < lines.size(); ++l) {
        if (trim(lines[l]).empty())
            continue;
        const bool lastLine = l + 1 == lines.size();
        const std::vector<std::string> cells = splitCommas(lines[l]);
        std::vector<double> row(columns);
        bool ok = cells.size() == columns;
        for (std::size_t c = 0; ok && c < columns; ++c)
            ok = parseCell(cells[c], row[c]);
        if (!ok) {
            if (lastLine && !endsWithNewline) {
                record.warnings.push_back("the last line (" + std::to_string(l + 1) +
                                          ") is incomplete and was dropped: the recording was "
                                          "cut off while writing");
                break;
            }
            throw InputError(fileLabel(path) + ": line " + std::to_string(l + 1) + " has " +
                             (cells.size() != columns
                                  ? std::to_string(cells.size()) + " cells, the header " +
                                        std::to_string(columns)
                                  : std::string("a cell that is not a number")));
        }
        values.insert(values.end(), row.begin(), row.end());
        ++rows;
    }
    record.time.resize(rows);
    record.height.resize(rows);
    record.channels.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(columns - 1));
    for (std::size_t r = 0; r < rows; ++r) {
        record.time[r] = values[r * columns];
        for (std::size_t c = 1; c < columns; ++c)
            record.channels(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c - 1)) =
                values[r * columns + c];
        record.height[r] = values[r * columns + 1 + static_cast<std::size_t>(heightColumn)];
    }
    record.heightColumn = heightColumn;
    record.layout = "CSV, " + std::to_string(columns) + " columns, h = column " +
                    std::to_string(heightColumn + 2);
    if (rows == 0)
        throw InputError(fileLabel(path) + " has a header but no data rows");
    validateFlightRecord(record, fileLabel(path));
    return record;
}

} // namespace ardrone::io
