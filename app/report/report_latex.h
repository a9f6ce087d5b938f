#pragma once
/// \file The editable report: report.tex, the same elements as report.pdf written as LaTeX that
/// Debian's texlive-latex-recommended compiles unchanged with pdflatex (article, inputenc,
/// geometry, graphicx, longtable, array, booktabs, xcolor, float, hyperref; pdfpages for the
/// cover). Figures are referenced from figures/ as PNG, tables are longtables, the questions are
/// quoted and each discussion space is a `\discussion{}` for the students to fill in.
///
/// Text is escaped for LaTeX; the Greek letters and symbols the workbench writes become math
/// (λ -> $\lambda$), an exponent after a caret a superscript (s^2 -> s\textsuperscript{2}), Latin
/// letters with accents stay UTF-8 (inputenc), and any other character
/// is written as its code point "[U+XXXX]" so the file always compiles.
#include "app/report/report_sink.h"

#include <string>
#include <vector>

namespace ardrone::report {

/// `text` as LaTeX text: special characters escaped, symbols as above.
std::string escapeLatex(const std::string& text);

class LatexDocument : public ReportSink {
public:
    /// `cover`: a file name next to report.tex whose first page goes first ("" for none).
    explicit LatexDocument(std::string cover = {}) : m_cover(std::move(cover)) {}

    void titleBlock(const TitleBlock& block) override;
    void section(const std::string& number, const std::string& title,
                 const std::string& quote) override;
    void paragraph(const std::string& text) override;
    void subheading(const std::string& text) override;
    void bullets(const std::vector<std::string>& items) override;
    void missing(const std::string& why) override;
    void table(const ReportTable& table) override;
    void figure(const RenderedFigure& figure) override;
    void discussion(const std::vector<std::string>& staff, bool space) override;

    /// The whole file: preamble, title block, contents, body.
    std::string text() const;

private:
    std::string m_cover;
    std::string m_title;
    std::string m_titleBlock;
    std::string m_body;
    std::string m_part; ///< the part heading written last ("2 Modeling")
};

} // namespace ardrone::report
