#include "app/report/report_document.h"

#include "core/common/error.h"

#include <QAbstractTextDocumentLayout>
#include <QFont>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextTable>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace ardrone::report {

namespace {

/// Width of a figure on the page [px at 96 dpi]: the A4 text width less a little.
constexpr int kFigureDisplayWidth = 520;
/// Printer resolution [dpi]; images keep their own pixels (kFigureScale x 96 dpi).
constexpr int kPdfResolution = 300;
constexpr double kMmPerInch = 25.4;
/// Resolution of the document's own units (frame margins, image sizes) [dpi]; QTextDocument
/// scales them to the printer.
constexpr double kDocumentDpi = 96.0;
constexpr double kMarginLeftMm = 20.0, kMarginRightMm = 20.0; ///< text body to the page edge
constexpr double kMarginTopMm = 22.0;                         ///< room for the running header
constexpr double kMarginBottomMm = 20.0;                      ///< room for the footer
constexpr double kHeaderBaselineMm = 13.0;                    ///< from the top of the page
constexpr double kHeaderRuleMm = 15.0;     ///< rule under the header, from the top
constexpr double kFooterBaselineMm = 10.0; ///< from the bottom of the page
constexpr double kHeaderFontPt = 7.5;
/// A block taller than this fraction of the body only needs its first line on the page of what
/// precedes it (long paragraphs may break).
constexpr double kShortBlockFraction = 0.25;
/// Tolerance for "already at the top of the page" [mm].
constexpr double kTopToleranceMm = 8.0;
/// Page height of the copy that measures tables without page ends, in A4 pages (kept well
/// inside QFixed's range).
constexpr double kTallPageFactor = 50.0;
/// A table taller than this fraction of the page may start on the page of what precedes it and
/// go on on the next (its header repeated) with kRowsWithHeader rows on the first; a shorter one
/// is kept on one page.
constexpr double kSplitTableFraction = 0.4;
constexpr int kRowsWithHeader = 3;
/// Pagination passes (contents page numbers checked after each); one suffices in practice.
constexpr int kMaxPaginationPasses = 3;
/// Empty lines of a discussion space.
constexpr int kDiscussionLines = 5;
/// Where the title block ends: the contents go there.
constexpr const char* kContentsMarker = "<!--contents-->";

const char* kStyle = "body { font-family: 'DejaVu Sans'; font-size: 9pt; }"
                     "h1 { font-size: 15pt; color: #1f3b66; margin-top: 6px; }"
                     "h2 { font-size: 12pt; color: #1f3b66; margin-top: 14px; margin-bottom: 2px; }"
                     "h3 { font-size: 10pt; margin-top: 10px; }"
                     "p.quote { font-style: italic; color: #444444; margin-left: 12px; }"
                     "p.caption { font-size: 8.5pt; margin-top: 8px; margin-bottom: 2px; }"
                     "p.figcaption { font-size: 8.5pt; color: #333333; margin-bottom: 10px; }"
                     "p.note { font-size: 7.5pt; color: #444444; }"
                     "p.missing { color: #9a1010; font-weight: bold; }"
                     "p.evidence { font-size: 7pt; color: #505050; margin-top: 1px; }"
                     "span.command { font-family: 'DejaVu Sans Mono'; }"
                     "h3.discussion { font-size: 9.5pt; color: #1f3b66; margin-top: 12px; }"
                     "h3.staff { font-size: 9pt; color: #6a3d00; margin-top: 10px; }"
                     "p.staff { color: #4a3000; margin-left: 8px; }"
                     "p.space { color: #9a9a9a; font-size: 8pt; }"
                     "table.data { margin-bottom: 4px; }"
                     "table.contents { margin-top: 2px; }";

/// One top-level piece of the document: a paragraph or a table.
struct Element {
    QTextBlock block;
    QTextTable* table = nullptr;
    int role() const { return table ? -1 : block.userState(); }
};

bool keepsWithNext(const Element& e)
{
    const int role = e.role();
    return role == kRoleKeepWithNext || role == kRoleTableCaption ||
           (role >= kRoleSectionBase && role < kRoleContentsPage);
}

bool keepsWithPrevious(const Element& e)
{
    return e.role() == kRoleKeepWithPrevious;
}

/// Geometry of the laid-out document in device pixels.
class Geometry {
public:
    Geometry(const QTextDocument& document, double pageHeight, double topMargin)
        : m_layout(document.documentLayout()), m_pageHeight(pageHeight), m_topMargin(topMargin)
    {
    }
    double pageHeight() const { return m_pageHeight; }
    int pageOf(double y) const { return int(std::floor(y / m_pageHeight)); }
    double onPage(double y) const { return y - pageOf(y) * m_pageHeight; }

    /// Top of the first line of a block. blockBoundingRect() puts the block layout's position at
    /// its top; lines that were pushed to the next page keep their offset in QTextLine::y().
    double blockTop(const QTextBlock& block) const
    {
        const QRectF r = m_layout->blockBoundingRect(block);
        const QTextLayout* tl = block.layout();
        if (!tl || tl->lineCount() == 0)
            return r.top();
        return r.top() + tl->lineAt(0).y();
    }
    double firstLineBottom(const QTextBlock& block) const
    {
        const QTextLayout* tl = block.layout();
        if (!tl || tl->lineCount() == 0)
            return blockBottom(block);
        return blockTop(block) + tl->lineAt(0).height();
    }
    double blockBottom(const QTextBlock& block) const
    {
        const QRectF r = m_layout->blockBoundingRect(block);
        const QTextLayout* tl = block.layout();
        if (!tl || tl->lineCount() == 0)
            return r.bottom();
        const QTextLine last = tl->lineAt(tl->lineCount() - 1);
        return r.top() + last.y() + last.height();
    }
    double rowTop(QTextTable* table, int row) const
    {
        return blockTop(table->cellAt(row, 0).firstCursorPosition().block());
    }
    double rowBottom(QTextTable* table, int row) const
    {
        double bottom = 0.0;
        for (int c = 0; c < table->columns(); ++c)
            bottom =
                std::max(bottom, blockBottom(table->cellAt(row, c).lastCursorPosition().block()));
        return bottom;
    }
    double tableBottom(QTextTable* table) const
    {
        return m_layout->frameBoundingRect(table).bottom();
    }
    /// Header rows plus the first data row.
    int headRows(QTextTable* table) const
    {
        return std::min(table->rows(), table->format().headerRowCount() + 1);
    }
    /// Bottom of the header and the first kRowsWithHeader data rows.
    double firstRowsBottom(QTextTable* table) const
    {
        return rowBottom(
            table, std::min(table->rows(), table->format().headerRowCount() + kRowsWithHeader) - 1);
    }
    /// The rows' heights added up: the table's height without the gaps of page ends.
    double tableHeight(QTextTable* table) const
    {
        double height = 0.0;
        for (int r = 0; r < table->rows(); ++r)
            height += rowBottom(table, r) - rowTop(table, r);
        return height;
    }

    double top(const Element& e) const { return e.table ? rowTop(e.table, 0) : blockTop(e.block); }
    /// The part of the last element of a group that must share the page of the group's start:
    /// a whole table or short block, else the block's first line.
    double anchor(const Element& e) const
    {
        if (e.table)
            return tableBottom(e.table);
        const double bottom = blockBottom(e.block);
        if (bottom - blockTop(e.block) <= kShortBlockFraction * m_pageHeight)
            return bottom;
        return firstLineBottom(e.block);
    }
    bool atPageTop(const Element& e, double tolerance) const
    {
        return onPage(top(e)) <= m_topMargin + tolerance;
    }

private:
    QAbstractTextDocumentLayout* m_layout;
    double m_pageHeight;
    double m_topMargin;
};

std::vector<Element> topLevelElements(const QTextDocument& document)
{
    std::vector<Element> elements;
    for (auto it = document.rootFrame()->begin(); !it.atEnd(); ++it) {
        if (QTextFrame* frame = it.currentFrame()) {
            if (auto* table = qobject_cast<QTextTable*>(frame))
                elements.push_back({QTextBlock(), table});
            continue;
        }
        const QTextBlock block = it.currentBlock();
        // Empty separator paragraphs around tables carry no content and no role.
        if (block.length() <= 1 && block.userState() < 0)
            continue;
        elements.push_back({block, nullptr});
    }
    return elements;
}

void setBreakBefore(const QTextBlock& block, bool on)
{
    QTextBlockFormat format;
    format.setPageBreakPolicy(on ? QTextFormat::PageBreak_AlwaysBefore
                                 : QTextFormat::PageBreak_Auto);
    QTextCursor(block).mergeBlockFormat(format);
}

/// Height of each captioned table from its caption's top to its last row as laid out without
/// page ends (a copy of the document on one very tall page) [device px].
std::vector<double> captionedTableHeights(const QTextDocument& document, QPaintDevice* device)
{
    const std::unique_ptr<QTextDocument> tall(document.clone());
    tall->documentLayout()->setPaintDevice(device);
    tall->rootFrame()->setFrameFormat(document.rootFrame()->frameFormat());
    tall->setPageSize(
        QSizeF(document.pageSize().width(), kTallPageFactor * document.pageSize().height()));
    const Geometry g(*tall, tall->pageSize().height(), 0.0);
    const std::vector<Element> elements = topLevelElements(*tall);
    std::vector<double> heights;
    for (std::size_t i = 1; i < elements.size(); ++i)
        if (elements[i].table && elements[i - 1].role() == kRoleTableCaption)
            heights.push_back(g.tableBottom(elements[i].table) - g.blockTop(elements[i - 1].block));
    return heights;
}

/// Applies the keep-together rules from the top down; returns the page breaks inserted.
int paginate(const QTextDocument& document, const Geometry& g, double tolerance)
{
    const std::vector<Element> elements = topLevelElements(document);
    int breaks = 0;
    std::size_t i = 0;
    while (i < elements.size()) {
        std::size_t j = i;
        while (j + 1 < elements.size() &&
               (keepsWithNext(elements[j]) || keepsWithPrevious(elements[j + 1])))
            ++j;
        const Element& first = elements[i];
        const Element& last = elements[j];
        const Element* table = nullptr;
        for (std::size_t k = i; k <= j && !table; ++k)
            if (elements[k].table)
                table = &elements[k];
        const bool single = j == i;
        i = j + 1;
        if (single || first.table)
            continue;
        const int firstPage = g.pageOf(g.top(first));
        auto onFirstPage = [&](double y) { return g.pageOf(y - 1.0) == firstPage; };
        // The group's last element (a table: the whole of it) shares the page of its start; a
        // table taller than kSplitTableFraction of a page only its header and first rows (moved
        // whole it would leave most of a page empty).
        const double needed =
            table && g.tableHeight(table->table) > kSplitTableFraction * g.pageHeight()
                ? g.firstRowsBottom(table->table)
                : g.anchor(last);
        if (onFirstPage(needed) || g.atPageTop(first, tolerance))
            continue;
        setBreakBefore(first.block, true);
        ++breaks;
    }
    return breaks;
}

/// The document on A4 pages of `writer`: fonts, style sheet, figures, margins.
void setUpDocument(QTextDocument& document, QPdfWriter& writer, const std::string& body,
                   const std::vector<RenderedFigure>& figures)
{
    document.setDefaultFont(QFont(QStringLiteral("DejaVu Sans"), 9));
    document.setDefaultStyleSheet(QString::fromLatin1(kStyle));
    for (const RenderedFigure& figure : figures)
        document.addResource(QTextDocument::ImageResource,
                             QUrl(QStringLiteral("figure:") + QString::fromStdString(figure.name)),
                             figure.image);
    document.setHtml(QStringLiteral("<html><body>") + QString::fromStdString(body) +
                     QStringLiteral("</body></html>"));
    document.documentLayout()->setPaintDevice(&writer);
    // Frame margins are in the document's 96-dpi units; the layout scales them.
    const double docPerMm = kDocumentDpi / kMmPerInch;
    QTextFrameFormat frame = document.rootFrame()->frameFormat();
    frame.setLeftMargin(kMarginLeftMm * docPerMm);
    frame.setRightMargin(kMarginRightMm * docPerMm);
    frame.setTopMargin(kMarginTopMm * docPerMm);
    frame.setBottomMargin(kMarginBottomMm * docPerMm);
    document.rootFrame()->setFrameFormat(frame);
    document.setPageSize(QSizeF(writer.width(), writer.height()));
}

/// The blocks of each heading and of its page number in the contents, by heading index.
struct HeadingBlocks {
    std::vector<QTextBlock> headings, pageCells;
};

HeadingBlocks headingBlocks(const QTextDocument& document, int headings)
{
    HeadingBlocks blocks{std::vector<QTextBlock>(std::size_t(headings)),
                         std::vector<QTextBlock>(std::size_t(headings))};
    for (QTextBlock b = document.begin(); b.isValid(); b = b.next()) {
        const int role = b.userState();
        for (int base : {kRoleSectionBase, kRolePartBase})
            if (role >= base && role < base + headings)
                blocks.headings[std::size_t(role - base)] = b;
    }
    // Blocks inside the contents table are not top-level: walk every block of the tables.
    for (const Element& e : topLevelElements(document)) {
        if (!e.table)
            continue;
        for (int r = 0; r < e.table->rows(); ++r)
            for (int c = 0; c < e.table->columns(); ++c) {
                const QTextBlock b = e.table->cellAt(r, c).firstCursorPosition().block();
                const int role = b.userState();
                if (role >= kRoleContentsPage && role < kRoleContentsPage + headings)
                    blocks.pageCells[std::size_t(role - kRoleContentsPage)] = b;
            }
    }
    return blocks;
}

/// Paginates and writes each heading's page (counting `pagesBefore` in front of the document)
/// into the contents until the numbers hold (they can move the text); returns the page breaks
/// inserted.
int paginateAndNumber(QTextDocument& document, const Geometry& g, HeadingBlocks& blocks,
                      int pagesBefore, const std::function<void()>& step)
{
    const double tolerance = kTopToleranceMm * kPdfResolution / kMmPerInch;
    const std::size_t headings = blocks.headings.size();
    int breaks = 0;
    std::vector<int> printed(headings, 0);
    for (int pass = 0; pass < kMaxPaginationPasses; ++pass) {
        breaks += paginate(document, g, tolerance);
        step();
        std::vector<int> pages(headings, 0);
        for (std::size_t k = 0; k < headings; ++k)
            if (blocks.headings[k].isValid())
                pages[k] = g.pageOf(g.blockTop(blocks.headings[k])) + 1 + pagesBefore;
        if (pages == printed)
            break;
        // One edit block: the document is laid out again once, not after every number.
        QTextCursor edit(&document);
        edit.beginEditBlock();
        for (std::size_t k = 0; k < headings; ++k) {
            if (!blocks.pageCells[k].isValid())
                continue;
            QTextCursor cursor(blocks.pageCells[k]);
            cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
            cursor.insertText(QString::number(pages[k]));
        }
        edit.endEditBlock();
        printed = pages;
    }
    return breaks;
}

/// Where each data table (the ones right after a caption, in the order they were added,
/// named by `names`) landed.
std::vector<TablePlacement> tablePlacements(const QTextDocument& document, const Geometry& g,
                                            QPdfWriter& writer,
                                            const std::vector<std::string>& names,
                                            double bodyHeightMm, int pagesBefore)
{
    const double pxPerMm = kPdfResolution / kMmPerInch;
    auto mm = [&](double y) { return (g.onPage(y) - kMarginTopMm * pxPerMm) / pxPerMm; };
    const std::vector<Element> elements = topLevelElements(document);
    const std::vector<double> natural = captionedTableHeights(document, &writer);
    std::vector<TablePlacement> placements;
    for (std::size_t i = 1; i < elements.size(); ++i) {
        QTextTable* table = elements[i].table;
        if (!table || elements[i - 1].role() != kRoleTableCaption)
            continue;
        const std::size_t index = placements.size();
        TablePlacement t;
        t.name = index < names.size() ? names[index] : "";
        const double captionTop = g.blockTop(elements[i - 1].block);
        const double headEnd = g.rowBottom(table, g.headRows(table) - 1);
        const double end = g.tableBottom(table);
        t.firstPage = g.pageOf(captionTop) + 1 + pagesBefore;
        t.lastPage = g.pageOf(end - 1.0) + 1 + pagesBefore;
        t.captionTopMm = mm(captionTop);
        t.headEndMm = g.pageOf(headEnd - 1.0) + 1 + pagesBefore == t.firstPage ? mm(headEnd - 1.0)
                                                                               : bodyHeightMm + 1;
        t.bottomMm = mm(end - 1.0);
        t.headerRows = table->format().headerRowCount();
        t.rows = table->rows() - t.headerRows;
        for (int r = t.headerRows; r < table->rows(); ++r)
            if (g.pageOf(g.rowBottom(table, r) - 1.0) + 1 + pagesBefore == t.firstPage)
                ++t.rowsOnFirstPage;
        t.heightMm = index < natural.size() ? natural[index] / pxPerMm : 0.0;
        placements.push_back(t);
    }
    return placements;
}

/// Paints page by page: the body clipped to its page, then header and footer "n / N" (the
/// layout's pages and numbers count `pagesBefore` pages in front of the document).
void paintPages(QTextDocument& document, QPdfWriter& writer, const PrintedLayout& layout,
                int pagesBefore, const QString& runningTitle, const std::function<void()>& step)
{
    const double pxPerMm = kPdfResolution / kMmPerInch;
    const QSizeF page(writer.width(), writer.height());
    QPainter painter(&writer);
    QFont small(QStringLiteral("DejaVu Sans"));
    small.setPointSizeF(kHeaderFontPt);
    const QFontMetricsF metrics(small, &writer);
    const QColor grey(90, 90, 90);
    for (int p = 0; p < layout.pages - pagesBefore; ++p) {
        const int printed = p + 1 + pagesBefore;
        if (p > 0)
            writer.newPage();
        painter.save();
        const QRectF view(0, p * page.height(), page.width(), page.height());
        painter.translate(0, -view.top());
        painter.setClipRect(view);
        QAbstractTextDocumentLayout::PaintContext context;
        context.clip = view;
        context.palette.setColor(QPalette::Text, Qt::black);
        document.documentLayout()->draw(&painter, context);
        painter.restore();

        painter.setFont(small);
        painter.setPen(grey);
        const double left = kMarginLeftMm * pxPerMm;
        const double right = page.width() - kMarginRightMm * pxPerMm;
        if (p > 0) {
            // Header: the lab's title and the part the page belongs to.
            QString part;
            for (const SectionPlacement& s : layout.sections)
                if (s.part && s.page <= printed)
                    part = QString::fromStdString(s.number + " " + s.title);
            const double baseline = kHeaderBaselineMm * pxPerMm;
            painter.drawText(QPointF(left, baseline), runningTitle);
            painter.drawText(QPointF(right - metrics.horizontalAdvance(part), baseline), part);
            painter.drawLine(QPointF(left, kHeaderRuleMm * pxPerMm),
                             QPointF(right, kHeaderRuleMm * pxPerMm));
        }
        const QString number = QStringLiteral("%1 / %2").arg(printed).arg(layout.pages);
        painter.drawText(QPointF(0.5 * (left + right - metrics.horizontalAdvance(number)),
                                 page.height() - kFooterBaselineMm * pxPerMm),
                         number);
        step();
    }
    painter.end();
}

} // namespace

void ReportDocument::titleBlock(const TitleBlock& block)
{
    m_title = block.title;
    std::ostringstream out;
    out << "<p align=\"center\" style=\"font-size:11pt;\">" << escapeHtml(block.course) << "</p>"
        << "<p align=\"center\" style=\"font-size:17pt; font-weight:bold; color:#1f3b66;\">"
        << escapeHtml(block.title) << "</p>"
        << "<p align=\"center\" style=\"font-size:12pt;\">Laboratory report</p>";
    if (!block.authors.empty())
        out << "<p align=\"center\" style=\"font-size:11pt;\">" << escapeHtml(block.authors)
            << "</p>";
    out << "<p align=\"center\">" << escapeHtml(block.date) << "</p>"
        << "<p align=\"center\" style=\"color:#555555; font-size:8pt;\">Generated by the "
        << escapeHtml(block.generator) << "</p><h3>Data and settings</h3><ul>";
    for (const auto& line : block.settings)
        out << "<li>" << escapeHtml(line) << "</li>";
    out << "</ul>" << kContentsMarker;
    m_body = out.str() + m_body;
}

void ReportDocument::section(const std::string& number, const std::string& title,
                             const std::string& quote)
{
    const std::string part = partHeading(number);
    const bool newPart = m_headings.empty() || partHeading(m_headings.back().number) != part;
    std::ostringstream out;
    if (newPart && !part.empty()) {
        const std::size_t space = part.find(' ');
        m_headings.push_back({part.substr(0, space), part.substr(space + 1), true});
        // A part follows what precedes it (no page of its own: no half-empty pages).
        out << "<h1 style=\"" << roleStyle(kRolePartBase + int(m_headings.size() - 1)) << "\">"
            << escapeHtml(part) << "</h1>";
    }
    m_headings.push_back({number, title, false});
    out << "<h2 style=\"" << roleStyle(kRoleSectionBase + int(m_headings.size() - 1)) << "\">"
        << escapeHtml(number) << "  " << escapeHtml(title) << "</h2>"
        << "<p class=\"quote\" style=\"" << roleStyle(kRoleKeepWithNext) << "\">Question: “"
        << escapeHtml(quote) << "”</p>";
    m_body += out.str();
}

void ReportDocument::paragraph(const std::string& text)
{
    m_body += "<p>" + escapeHtml(text) + "</p>\n";
}

void ReportDocument::subheading(const std::string& text)
{
    m_body += "<h3 style=\"" + roleStyle(kRoleKeepWithNext) + "\">" + escapeHtml(text) + "</h3>\n";
}

void ReportDocument::bullets(const std::vector<std::string>& items)
{
    m_body += "<ul>";
    for (const auto& item : items)
        m_body += "<li>" + escapeHtml(item) + "</li>";
    m_body += "</ul>\n";
}

void ReportDocument::missing(const std::string& why)
{
    m_body += "<p class=\"missing\">Data missing: " + escapeHtml(why) + "</p>\n";
}

void ReportDocument::discussion(const std::vector<std::string>& staff, bool space)
{
    // The space: a framed cell of empty lines, kept with its heading.
    std::ostringstream out;
    if (space) {
        out << "<h3 class=\"discussion\" style=\"" << roleStyle(kRoleKeepWithNext) << "\">"
            << kOwnDiscussionHeading << "</h3>"
            << "<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"6\" "
               "style=\"border-collapse:collapse; border-color:#9a9a9a;\"><tr><td>";
        for (int line = 0; line < kDiscussionLines; ++line)
            out << "<p class=\"space\">&nbsp;</p>";
        out << "</td></tr></table>\n";
    }
    if (!staff.empty()) {
        out << "<h3 class=\"staff\" style=\"" << roleStyle(kRoleKeepWithNext) << "\">"
            << kStaffDiscussionHeading << "</h3>";
        for (const std::string& text : staff)
            out << "<p class=\"staff\">" << escapeHtml(text) << "</p>";
        out << "\n";
    }
    m_body += out.str();
}

void ReportDocument::table(const ReportTable& table)
{
    m_tableNames.push_back(table.name);
    m_body += tableHtml(table);
}

void ReportDocument::figure(const RenderedFigure& figure)
{
    m_figures.push_back(figure);
    const int width = kFigureDisplayWidth;
    const int height = figure.image.width() > 0
                           ? width * figure.image.height() / figure.image.width()
                           : width * kFigureHeight / kFigureWidth;
    std::ostringstream out;
    out << "<p align=\"center\" style=\"" << roleStyle(kRoleKeepWithNext)
        << "\"><img src=\"figure:" << escapeHtml(figure.name) << "\" width=\"" << width
        << "\" height=\"" << height << "\"></p>"
        << "<p class=\"figcaption\" align=\"center\" style=\"" << roleStyle(kRoleKeepWithPrevious)
        << "\"><b>Figure " << m_figures.size() << ":</b> " << escapeHtml(figure.caption)
        << " <i>(figures/" << escapeHtml(figure.name) << ".png, .svg)</i></p>\n";
    m_body += out.str();
}

std::string ReportDocument::contentsHtml() const
{
    // One row per heading, its page number filled in after pagination ("000" holds the width
    // meanwhile so filling it in moves nothing).
    std::ostringstream contents;
    contents << "<h3>Contents</h3><table class=\"contents\" width=\"100%\" cellpadding=\"1\">";
    for (std::size_t k = 0; k < m_headings.size(); ++k) {
        const Heading& h = m_headings[k];
        const std::string text = escapeHtml(h.number) + "&nbsp;&nbsp;" + escapeHtml(h.title);
        contents << "<tr><td>" << (h.part ? "<b>" + text + "</b>" : "&nbsp;&nbsp;&nbsp;" + text)
                 << "</td><td width=\"12%\" align=\"right\"><p align=\"right\" style=\""
                 << roleStyle(kRoleContentsPage + int(k)) << "\">000</p></td></tr>";
    }
    contents << "</table>";
    return contents.str();
}

PrintedLayout ReportDocument::print(const QString& path, const std::string& title,
                                    const std::function<void()>& betweenSteps,
                                    int pagesBefore) const
{
    const auto step = [&betweenSteps] {
        if (betweenSteps)
            betweenSteps();
    };
    // The contents go after the title block's settings, before the first part.
    std::string body = m_body;
    const std::size_t marker = body.find(kContentsMarker);
    body.insert(marker == std::string::npos ? 0 : marker, contentsHtml());

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw InputError(path.toStdString() + ": cannot write (" +
                         file.errorString().toStdString() + ")");
    PrintedLayout result;
    {
        QPdfWriter writer(&file);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
        writer.setResolution(kPdfResolution);
        writer.setTitle(QString::fromStdString(title));
        writer.setCreator(QStringLiteral("AR.Drone Lab Workbench ") +
                          QStringLiteral(ARDRONE_VERSION));
        const double pxPerMm = kPdfResolution / kMmPerInch;
        const QSizeF page(writer.width(), writer.height());

        QTextDocument document;
        setUpDocument(document, writer, body, m_figures);
        const Geometry g(document, page.height(), kMarginTopMm * pxPerMm);
        HeadingBlocks blocks = headingBlocks(document, int(m_headings.size()));
        result.pageBreaksAdded = paginateAndNumber(document, g, blocks, pagesBefore, step);

        result.pages = document.pageCount() + pagesBefore;
        result.pageHeightMm = page.height() / pxPerMm;
        result.bodyTopMm = kMarginTopMm;
        result.bodyHeightMm = result.pageHeightMm - kMarginTopMm - kMarginBottomMm;
        result.keepWholeMm = kSplitTableFraction * result.pageHeightMm;
        result.rowsWithHeader = kRowsWithHeader;
        for (std::size_t k = 0; k < m_headings.size(); ++k) {
            SectionPlacement s;
            s.number = m_headings[k].number;
            s.title = m_headings[k].title;
            s.part = m_headings[k].part;
            s.page = blocks.headings[k].isValid()
                         ? g.pageOf(g.blockTop(blocks.headings[k])) + 1 + pagesBefore
                         : 0;
            s.contentsPage = blocks.pageCells[k].isValid() ? blocks.pageCells[k].text().toInt() : 0;
            result.sections.push_back(s);
        }
        result.tables =
            tablePlacements(document, g, writer, m_tableNames, result.bodyHeightMm, pagesBefore);
        paintPages(document, writer, result, pagesBefore, QString::fromStdString(title), step);
    }
    if (!file.commit())
        throw InputError(path.toStdString() + ": cannot write (" +
                         file.errorString().toStdString() + ")");
    return result;
}

} // namespace ardrone::report
