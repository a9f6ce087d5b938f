#include "app/report/report_table.h"

#include "core/common/format.h"

#include <sstream>

namespace ardrone::report {

namespace {

std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\n\r") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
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
    std::ostringstream out;
    auto line = [&out](const std::vector<std::string>& fields) {
        for (std::size_t i = 0; i < fields.size(); ++i)
            out << (i ? "," : "") << csvField(fields[i]);
        out << "\n";
    };
    line(table.headers);
    for (const auto& row : table.rows)
        line(row);
    return out.str();
}

std::string tableHtml(const ReportTable& table)
{
    std::ostringstream out;
    const char* size = table.compact ? "7pt" : "8.5pt";
    out << "<p class=\"caption\" style=\"" << roleStyle(kRoleTableCaption) << "\"><b>Table:</b> "
        << escapeHtml(table.title) << "</p>\n"
        << "<table class=\"data\" border=\"1\" cellspacing=\"0\" cellpadding=\"2\" "
        // Wide tables take the whole text width so headers do not break inside words.
        << (table.headers.size() > 6 ? "width=\"100%\" " : "") << "style=\"font-size:" << size
        << "; border-collapse:collapse;\">\n<thead><tr>";
    for (const auto& header : table.headers)
        out << "<th bgcolor=\"#e8e8e8\">" << escapeHtml(header) << "</th>";
    out << "</tr></thead>\n<tbody>";
    for (const auto& row : table.rows) {
        out << "<tr>";
        for (std::size_t i = 0; i < row.size(); ++i)
            out << (i == 0 ? "<td><b>" : "<td align=\"right\">") << escapeHtml(row[i])
                << (i == 0 ? "</b></td>" : "</td>");
        out << "</tr>\n";
    }
    out << "</tbody></table>\n";
    if (!table.note.empty())
        out << "<p class=\"note\" style=\"" << roleStyle(kRoleKeepWithPrevious) << "\">"
            << escapeHtml(table.note) << "</p>\n";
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
