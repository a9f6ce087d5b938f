#pragma once
/// \file The report's PDF: HTML composed section by section (title page, contents with page
/// numbers, one section per handout question with its text quoted briefly, tables, figures),
/// laid out by QTextDocument on A4 pages and painted page by page with a header and a footer
/// "n / N".
///
/// Pagination rules: a heading, a question quote and a table caption stay on the page of what
/// follows them; a table up to 0.4 of a page is kept on one page with its caption (a page break
/// goes before the caption when needed); a taller one starts with its caption, header and at
/// least three rows on the page (moved whole it would leave most of a page empty) and repeats its
/// header row on every page; a figure stays with its caption; a discussion space with its
/// heading. The contents' page numbers are filled in after pagination (a second layout pass) and
/// checked against where each heading is finally drawn.
#include "app/report/report_figures.h"
#include "app/report/report_layout.h"
#include "app/report/report_sink.h"
#include "app/report/report_table.h"

#include <functional>
#include <string>
#include <vector>

namespace ardrone::report {

class ReportDocument : public ReportSink {
public:
    void titleBlock(const TitleBlock& block) override;
    void section(const std::string& number, const std::string& title,
                 const std::string& quote) override;
    /// Plain text (escaped).
    void paragraph(const std::string& text) override;
    void subheading(const std::string& text) override;
    void bullets(const std::vector<std::string>& items) override;
    void missing(const std::string& why) override;
    void table(const ReportTable& table) override;
    void figure(const RenderedFigure& figure) override;
    void discussion(const std::vector<std::string>& staff, bool space) override;

    /// Lays out, paginates and prints to `path` (A4). Throws InputError naming the file if it
    /// cannot be written.
    /// `betweenSteps` (optional) is called after each pagination pass and each printed page, so
    /// a caller can keep its window alive and cancel (by throwing). `pagesBefore` pages (a cover)
    /// will be put in front of the file: the printed page numbers, the contents and the layout
    /// count them.
    PrintedLayout print(const QString& path, const std::string& title,
                        const std::function<void()>& betweenSteps = {}, int pagesBefore = 0) const;

private:
    struct Heading {
        std::string number, title;
        bool part = false;
    };
    /// The contents table, page numbers still "000".
    std::string contentsHtml() const;
    std::string m_title;
    std::vector<Heading> m_headings;
    std::string m_body;
    std::vector<RenderedFigure> m_figures;
    std::vector<std::string> m_tableNames;
};

} // namespace ardrone::report
