#include "app/report/report_table.h"

#include "core/common/format.h"
#include "core/io/csv_writer.h"

#include <cctype>
#include <sstream>

namespace ardrone::report {

namespace {

/// Cells up to this many bytes (numbers, names) are kept on one line in the PDF.
constexpr std::size_t kShortCellChars = 14;
/// Characters of a command line in the PDF (7 pt DejaVu Sans Mono: 1.49 mm each, 170 mm wide):
/// a command is broken into lines of at most this many at its spaces, never inside an option.
constexpr std::size_t kCommandLineChars = 104;

/// `command` broken at spaces into lines of at most kCommandLineChars, continuation lines
/// indented, as HTML.
std::string commandHtml(const std::string& command)
{
    std::string html, line;
    std::istringstream words(command);
    for (std::string word; words >> word;) {
        if (!line.empty() && line.size() + 1 + word.size() > kCommandLineChars) {
            html += escapeHtml(line) + "<br>&nbsp;&nbsp;";
            line = word;
            continue;
        }
        line += (line.empty() ? "" : " ") + word;
    }
    return html + escapeHtml(line);
}

} // namespace

std::string escapeHtml(const std::string& text)
{
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string roleStyle(int role)
{
    return "-qt-user-state:" + std::to_string(role) + ";";
}

std::string tableCsv(const ReportTable& table)
{
    io::CsvWriter csv;
    csv.row(table.headers);
    for (const auto& row : table.rows)
        csv.row(row);
    return csv.take();
}

DisplayedTable displayedTable(const ReportTable& table)
{
    DisplayedTable shown{table.headers, table.rows};
    if (!table.transposed || table.headers.empty())
        return shown;
    shown.headers = {""};
    const std::string& name = table.headers[0];
    for (const auto& row : table.rows) {
        const std::string cell = row.empty() ? "" : row[0];
        if (cell.rfind(name, 0) == 0)
            shown.headers.push_back(cell);
        else if (!cell.empty() && std::isdigit(static_cast<unsigned char>(cell[0])))
            shown.headers.push_back(name + " = " + cell);
        else
            shown.headers.push_back(name + " " + cell);
    }
    shown.rows.clear();
    for (std::size_t c = 1; c < table.headers.size(); ++c) {
        std::vector<std::string> line = {table.headers[c]};
        for (const auto& row : table.rows)
            line.push_back(c < row.size() ? row[c] : "");
        shown.rows.push_back(std::move(line));
    }
    return shown;
}

std::string tableHtml(const ReportTable& table)
{
    const DisplayedTable shown = displayedTable(table);
    const std::vector<std::string>& headers = shown.headers;
    const std::vector<std::vector<std::string>>& rows = shown.rows;
    std::ostringstream out;
    const char* size = table.compact ? "7pt" : "8.5pt";
    out << "<p class=\"caption\" style=\"" << roleStyle(kRoleTableCaption) << "\"><b>Table:</b> "
        << escapeHtml(table.title) << "</p>\n"
        << "<table class=\"data\" border=\"1\" cellspacing=\"0\" cellpadding=\"2\" "
        // Wide tables take the whole text width so headers do not break inside words.
        << (headers.size() > 6 ? "width=\"100%\" " : "") << "style=\"font-size:" << size
        << "; border-collapse:collapse;\">\n<thead><tr>";
    for (const auto& header : headers)
        out << "<th bgcolor=\"#e8e8e8\">" << escapeHtml(header) << "</th>";
    out << "</tr></thead>\n<tbody>";
    // Columns of short cells (numbers) are right-aligned; short cells and single words never
    // break, long text wraps at its spaces.
    std::vector<bool> rightAligned(headers.size(), true);
    for (const auto& row : rows)
        for (std::size_t i = 0; i < row.size() && i < rightAligned.size(); ++i)
            if (row[i].size() > kShortCellChars)
                rightAligned[i] = false;
    for (const auto& row : rows) {
        out << "<tr>";
        for (std::size_t i = 0; i < row.size(); ++i) {
            // Short cells and single words (file names) never break.
            const bool shortCell =
                row[i].size() <= kShortCellChars || row[i].find(' ') == std::string::npos;
            const bool right = i > 0 && i < rightAligned.size() && rightAligned[i];
            out << "<td" << (right ? " align=\"right\"" : "")
                << (shortCell ? " style=\"white-space:nowrap;\"" : "") << ">"
                << (i == 0 ? "<b>" : "") << escapeHtml(row[i]) << (i == 0 ? "</b>" : "") << "</td>";
        }
        out << "</tr>\n";
    }
    out << "</tbody></table>\n";
    if (!table.note.empty())
        out << "<p class=\"note\" style=\"" << roleStyle(kRoleKeepWithPrevious) << "\">"
            << escapeHtml(table.note) << "</p>\n";
    if (!table.commands.empty()) {
        out << "<p class=\"evidence\" style=\"" << roleStyle(kRoleKeepWithPrevious)
            << "\">Reproduced by:";
        for (const std::string& command : table.commands)
            out << "<br><span class=\"command\">" << commandHtml(command) << "</span>";
        out << "</p>\n";
    }
    return out.str();
}

ReportTable matrixTable(std::string name, std::string title, const Eigen::MatrixXd& matrix,
                        const std::vector<std::string>& rowNames,
                        const std::vector<std::string>& columnNames, const std::string& corner,
                        int digits)
{
    ReportTable table;
    table.name = std::move(name);
    table.title = std::move(title);
    table.headers.push_back(corner);
    for (Eigen::Index j = 0; j < matrix.cols(); ++j)
        table.headers.push_back(std::size_t(j) < columnNames.size() ? columnNames[std::size_t(j)]
                                                                    : std::to_string(j + 1));
    for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
        std::vector<std::string> row;
        row.push_back(std::size_t(i) < rowNames.size() ? rowNames[std::size_t(i)]
                                                       : std::to_string(i + 1));
        for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
            const double value = matrix(i, j);
            row.push_back(value == 0.0 ? "0" : formatNumber(value, digits));
        }
        table.rows.push_back(std::move(row));
    }
    table.compact = matrix.cols() > 8;
    return table;
}

} // namespace ardrone::report
