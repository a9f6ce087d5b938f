#pragma once
/// \file Where the report's PDF put its headings and tables (ReportDocument::print), as plain
/// structs without Qt so report_builder.h stays free of Qt headers.
#include <string>
#include <vector>

namespace ardrone::report {

/// Where a part or section heading ended up.
struct SectionPlacement {
    std::string number;   ///< "2.11"; a part's number ("2") for part headings
    std::string title;    ///< "Root locus of scheme 1"
    bool part = false;    ///< part heading ("2 Modeling") rather than a section
    int page = 0;         ///< page (1-based) on which the heading is drawn
    int contentsPage = 0; ///< page number printed for it in the contents
};

/// Where a table of the PDF ended up. Lengths in millimetres from the top of the text body
/// (the page less its top margin).
struct TablePlacement {
    std::string name;        ///< ReportTable::name
    int firstPage = 0;       ///< page (1-based) of its caption and header row
    int lastPage = 0;        ///< page of its last row
    double captionTopMm = 0; ///< top of the caption's first line on firstPage [mm]
    double headEndMm = 0;    ///< bottom of the header and first data row on firstPage [mm]
    double bottomMm = 0;     ///< bottom of the last row on lastPage [mm]
    double heightMm = 0;     ///< caption top to last row without page ends [mm]
    int rows = 0;            ///< data rows (header not counted)
    int headerRows = 0;      ///< header rows, repeated on every page of the table
    int rowsOnFirstPage = 0; ///< data rows whose bottom is on firstPage
};

/// The printed PDF's layout.
struct PrintedLayout {
    int pages = 0;
    double pageHeightMm = 0; ///< A4
    double bodyTopMm = 0;    ///< top margin: the text body starts here [mm]
    double bodyHeightMm = 0; ///< height of the text body of every page [mm]
    /// A table up to this tall is kept on one page; a taller one may start on the page of what
    /// precedes it with its header and its first rows there [mm].
    double keepWholeMm = 0;
    int rowsWithHeader = 0; ///< data rows a split table has on its first page, at least
    std::vector<SectionPlacement> sections; ///< in reading order, parts included
    std::vector<TablePlacement> tables;     ///< in reading order
    int pageBreaksAdded = 0;                ///< breaks the pagination rules inserted
};

} // namespace ardrone::report
