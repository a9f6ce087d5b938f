#pragma once
/// \file A table of the lab report: title, header row, text cells. Written as CSV (one file per
/// table) and as an HTML table in the PDF. Only arranges text; computes nothing.
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace ardrone::report {

struct ReportTable {
    std::string name;                           ///< file stem: tables/<name>.csv
    std::string title;                          ///< caption in the PDF
    std::vector<std::string> headers;           ///< one per column (units in brackets)
    std::vector<std::vector<std::string>> rows; ///< each as long as headers
    std::string note;                           ///< one line under the table (may be empty)
    bool compact = false;                       ///< smaller font (wide matrices such as A)
    /// The PDF shows the columns as rows ("<first header> <first cell>" heads each column), for
    /// a few rows with many columns; the CSV keeps the rows.
    bool transposed = false;
    /// The evidence: `ardrone-lab` command lines that print every number of the table (printed
    /// small under it; run from the folder that holds the flights' folder).
    std::vector<std::string> commands;
};

/// What a document shows of a table: its rows, or for a transposed one its columns as rows
/// ("k_p" and "0.5" head a column as "k_p = 0.5"; "Scheme 1" stays as it is).
struct DisplayedTable {
    std::vector<std::string> headers;
    std::vector<std::vector<std::string>> rows;
};
DisplayedTable displayedTable(const ReportTable& table);

/// Roles of the PDF's paragraphs, carried through the HTML as `-qt-user-state` (the block's
/// user state) and read by ReportDocument's pagination.
enum BlockRole : int {
    kRoleKeepWithNext = 1,     ///< heading, question quote, figure picture
    kRoleTableCaption = 2,     ///< kept on one page with its whole table when it fits
    kRoleKeepWithPrevious = 3, ///< figure caption, table note
    kRoleSectionBase = 1000,   ///< + index of the heading: section headings (kept with next)
    kRolePartBase = 2000,      ///< + index of the heading: part headings (new page)
    kRoleContentsPage = 3000,  ///< + index of the heading: its page number in the contents
};
/// The style attribute that gives a paragraph `role`.
std::string roleStyle(int role);

/// RFC 4180 CSV: header row, then the rows; fields with a comma, quote or line break quoted.
std::string tableCsv(const ReportTable& table);
/// An HTML <table> with the caption and note; text is escaped. The header row is a <thead>
/// (repeated on every page the table spans).
std::string tableHtml(const ReportTable& table);

/// A matrix as a table with named rows and columns: the first column holds the row names,
/// `corner` heads it. Numbers with `digits` significant digits.
ReportTable matrixTable(std::string name, std::string title, const Eigen::MatrixXd& matrix,
                        const std::vector<std::string>& rowNames,
                        const std::vector<std::string>& columnNames, const std::string& corner = "",
                        int digits = 5);

/// `table` with its evidence.
inline ReportTable withCommands(ReportTable table, std::vector<std::string> commands)
{
    table.commands = std::move(commands);
    return table;
}

/// HTML-escaped text (&, <, >, ").
std::string escapeHtml(const std::string& text);

} // namespace ardrone::report
