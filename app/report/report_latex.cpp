#include "app/report/report_latex.h"

#include <QRegularExpression>
#include <QString>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>

namespace ardrone::report {

namespace {

/// Text width of the A4 page with the preamble's 20 mm margins [mm].
constexpr double kTextWidthMm = 170.0;
/// Width of one character of the tables' text, with the column padding [mm] (\small roman;
/// \scriptsize for compact tables). Estimates: a column wider than its text only wastes room.
constexpr double kCharWidthMm = 1.75, kCompactCharWidthMm = 1.35;
constexpr double kColumnPaddingMm = 2.5;
/// A column narrower than this is never wrapped [characters].
constexpr std::size_t kMinWrapChars = 10;
/// Tables up to this many rows are kept on one page (a tabular); longer ones are longtables.
constexpr std::size_t kWholeTableRows = 24;

/// The characters the workbench writes that LaTeX's default (OT1) fonts lack, in LaTeX.
const std::map<char32_t, const char*>& symbols()
{
    static const std::map<char32_t, const char*> table = {
        {U'α', "$\\alpha$"},   {U'δ', "$\\delta$"},
        {U'ε', "$\\epsilon$"}, {U'ζ', "$\\zeta$"},
        {U'θ', "$\\theta$"},   {U'λ', "$\\lambda$"},
        {U'μ', "$\\mu$"},      {U'µ', "$\\mu$"},
        {U'π', "$\\pi$"},      {U'σ', "$\\sigma$"},
        {U'τ', "$\\tau$"},     {U'φ', "$\\phi$"},
        {U'ψ', "$\\psi$"},     {U'ω', "$\\omega$"},
        {U'Φ', "$\\Phi$"},     {U'Θ', "$\\Theta$"},
        {U'Ψ', "$\\Psi$"},     {U'Ω', "$\\Omega$"},
        {U'±', "$\\pm$"},      {U'×', "$\\times$"},
        {U'√', "$\\surd$"},    {U'≈', "$\\approx$"},
        {U'≠', "$\\neq$"},     {U'≤', "$\\leq$"},
        {U'≥', "$\\geq$"},     {U'→', "$\\rightarrow$"},
        {U'∞', "$\\infty$"},   {U'²', "$^2$"},
        {U'³', "$^3$"},        {U'°', "$^\\circ$"},
        {U'ŷ', "$\\hat{y}$"},  {U'“', "``"},
        {U'”', "''"},          {U'‘', "`"},
        {U'’', "'"},           {U'—', "---"},
        {U'–', "--"},          {U'…', "\\ldots{}"},
        {U'⋯', "$\\cdots$"},   {U'·', "$\\cdot$"},
        {U'\u200b', ""},       {U'\u00a0', "~"},
    };
    return table;
}

/// Latin letters with accents, which inputenc's utf8 turns into accented OT1 letters.
bool isLatinLetter(char32_t c)
{
    return (c >= 0xC0 && c <= 0x17F && c != 0xD7 && c != 0xF7);
}

/// A plain number ("-0.4091", "6.75e-06", "nan"): right-aligned in its column.
bool isNumber(const std::string& text)
{
    static const QRegularExpression number(QStringLiteral(
        "^[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?$|^(nan|NaN|inf|-inf)$"));
    return number.match(QString::fromStdString(text)).hasMatch();
}

std::string fontSize(const ReportTable& table)
{
    return table.compact ? "\\scriptsize" : "\\small";
}

/// Column types: short columns as they are (numbers right-aligned), the long text columns
/// wrapped in paragraph columns sharing the width the short ones leave: the widest columns are
/// wrapped until the others fit and the wrapped ones can hold their longest word.
std::string columnSpec(const DisplayedTable& shown, bool compact)
{
    const std::size_t columns = shown.headers.size();
    std::vector<double> widest(columns, 0.0), longestWord(columns, 0.0);
    std::vector<bool> numeric(columns, true);
    const auto measure = [&](std::size_t c, const std::string& text) {
        const QString cell = QString::fromStdString(text);
        widest[c] = std::max(widest[c], double(cell.size()));
        for (const QString& word : cell.split(' ', Qt::SkipEmptyParts))
            longestWord[c] = std::max(longestWord[c], double(word.size()));
    };
    for (std::size_t c = 0; c < columns; ++c)
        measure(c, shown.headers[c]);
    for (const auto& cells : shown.rows)
        for (std::size_t c = 0; c < columns && c < cells.size(); ++c) {
            measure(c, cells[c]);
            if (!cells[c].empty() && !isNumber(cells[c]))
                numeric[c] = false;
        }
    const double charMm = compact ? kCompactCharWidthMm : kCharWidthMm;
    const auto mm = [&](double chars) { return chars * charMm + kColumnPaddingMm; };
    std::vector<bool> wrapped(columns, false);
    double fixed = 0.0, wrappedMin = 0.0;
    for (std::size_t c = 0; c < columns; ++c)
        fixed += mm(widest[c]);
    while (fixed + wrappedMin > kTextWidthMm) {
        std::size_t next = columns;
        for (std::size_t c = 0; c < columns; ++c)
            if (!wrapped[c] && widest[c] > double(kMinWrapChars) &&
                (next == columns || widest[c] > widest[next]))
                next = c;
        if (next == columns)
            break; // nothing left to wrap: the table is as narrow as it gets
        wrapped[next] = true;
        fixed -= mm(widest[next]);
        wrappedMin += mm(longestWord[next]);
    }
    // The room left goes to the wrapped columns beyond their longest word, by their width.
    const double spare = std::max(kTextWidthMm - fixed - wrappedMin, 0.0);
    double extra = 0.0;
    for (std::size_t c = 0; c < columns; ++c)
        if (wrapped[c])
            extra += widest[c] - longestWord[c];
    std::string spec;
    for (std::size_t c = 0; c < columns; ++c) {
        if (!wrapped[c]) {
            spec += c > 0 && numeric[c] ? "r" : "l";
            continue;
        }
        const double share = extra > 0.0 ? (widest[c] - longestWord[c]) / extra : 0.0;
        char buffer[96];
        std::snprintf(buffer, sizeof buffer, ">{\\%s\\arraybackslash}p{%.1fmm}",
                      c > 0 && numeric[c] ? "raggedleft" : "raggedright",
                      mm(longestWord[c]) - kColumnPaddingMm + spare * share);
        spec += buffer;
    }
    return spec;
}

std::string row(const std::vector<std::string>& cells, bool boldFirst)
{
    std::string out;
    for (std::size_t c = 0; c < cells.size(); ++c) {
        if (c > 0)
            out += " & ";
        const std::string cell = escapeLatex(cells[c]);
        out += c == 0 && boldFirst && !cell.empty() ? "\\textbf{" + cell + "}" : cell;
    }
    return out + " \\\\\n";
}

constexpr const char* kPreamble = R"(\documentclass[a4paper,10pt]{article}
% The lab report of the AR.Drone Lab Workbench: the workbench's results, question by question,
% with a \discussion{} under each question that asks to discuss: write your own words there.
% Compiles with pdflatex (Debian: texlive-latex-recommended) next to figures/.
\usepackage[utf8]{inputenc}
\usepackage[a4paper,margin=20mm]{geometry}
\usepackage{graphicx}
\usepackage{longtable}
\usepackage{array}
\usepackage{booktabs}
\usepackage{xcolor}
\usepackage{float}
\usepackage{pdfpages}
\usepackage[hidelinks]{hyperref}
\setlength{\parindent}{0pt}
\setlength{\parskip}{4pt}
\setlength{\LTpre}{4pt}
\setlength{\LTpost}{2pt}
\newcommand{\question}[1]{\begin{quote}\itshape Question: ``#1''\end{quote}\nopagebreak}
\newcommand{\tablecaption}[1]{\textbf{Table:} #1}
\newcommand{\tablenote}[1]{{\footnotesize #1\par}}
\newcommand{\evidence}[1]{{\raggedright\scriptsize\color{darkgray}Reproduced by:\\#1\par}\smallskip}
\newcommand{\command}[1]{\texttt{#1}\\}
\newcommand{\missing}[1]{{\color{red!60!black}\textbf{Data missing: #1}\par}}
% The space for your discussion: replace {} by {your text}. Empty, it is a framed space.
\newcommand{\discussion}[1]{\par\medskip\textbf{\color{blue!40!black}Discussion (your own words)}\par
  \nopagebreak\if\relax\detokenize{#1}\relax
  \noindent\fbox{\parbox{\dimexpr\linewidth-2\fboxsep-2\fboxrule\relax}{\strut\vspace*{5\baselineskip}}}%
  \else#1\fi\par\medskip}
\newcommand{\staffdiscussion}[1]{\par\textbf{\color{orange!50!black}Workbench's discussion (for
  teaching staff)}\par{\color{orange!30!black}#1}\par}
)";

/// The exponent after a caret at `at`: "(...)" to its closing parenthesis, else a run of
/// letters, digits, '.', '+' and '-' ("2" of s^2, "-1" of L^-1, "T" of R^T); empty if none.
std::u32string exponentAt(const std::u32string& text, std::size_t at)
{
    std::size_t end = at;
    if (at < text.size() && text[at] == U'(') {
        int depth = 0;
        for (; end < text.size(); ++end) {
            depth += text[end] == U'(' ? 1 : text[end] == U')' ? -1 : 0;
            if (depth == 0)
                return text.substr(at, end + 1 - at);
        }
        return {};
    }
    while (end < text.size() && text[end] < 0x80 &&
           (std::isalnum(int(text[end])) || text[end] == U'.' || text[end] == U'+' ||
            (text[end] == U'-' && end == at)))
        ++end;
    return text.substr(at, end - at);
}

} // namespace

std::string escapeLatex(const std::string& text)
{
    std::string out;
    const std::u32string wide = QString::fromStdString(text).toStdU32String();
    for (std::size_t i = 0; i < wide.size(); ++i) {
        const char32_t c = wide[i];
        switch (c) {
        case U'\\':
            out += "\\textbackslash{}";
            continue;
        case U'{':
        case U'}':
        case U'$':
        case U'&':
        case U'#':
        case U'%':
        case U'_':
            out += '\\';
            out += char(c);
            continue;
        case U'^': {
            // s^2 as s², L^-1 as L⁻¹: OT1 fonts have no caret (\^{} prints an accent).
            const std::u32string exponent = exponentAt(wide, i + 1);
            if (exponent.empty()) {
                out += "\\textasciicircum{}";
                continue;
            }
            // e^(-s tau): the raised exponent needs no parentheses.
            const bool grouped = exponent.front() == U'(';
            const std::u32string raised =
                grouped ? exponent.substr(1, exponent.size() - 2) : exponent;
            out += "\\textsuperscript{" +
                   escapeLatex(QString::fromStdU32String(raised).toStdString()) + "}";
            i += exponent.size();
            continue;
        }
        case U'~':
            out += "\\textasciitilde{}";
            continue;
        case U'<':
            out += "\\textless{}";
            continue;
        case U'>':
            out += "\\textgreater{}";
            continue;
        case U'|':
            out += "\\textbar{}";
            continue;
        case U'\n':
            out += ' ';
            continue;
        default:
            break;
        }
        if (c < 0x80) {
            out += char(c);
        } else if (const auto found = symbols().find(c); found != symbols().end()) {
            out += found->second;
        } else if (isLatinLetter(c)) {
            out += QString::fromStdU32String(std::u32string(1, c)).toStdString();
        } else {
            char buffer[24];
            std::snprintf(buffer, sizeof buffer, "[U+%04X]", unsigned(c));
            out += buffer;
        }
    }
    return out;
}

void LatexDocument::titleBlock(const TitleBlock& block)
{
    m_title = block.title;
    std::ostringstream out;
    out << "\\begin{center}\n{\\large " << escapeLatex(block.course) << "}\\\\[6pt]\n"
        << "{\\LARGE\\bfseries " << escapeLatex(block.title) << "}\\\\[6pt]\n"
        << "{\\large Laboratory report}\\\\[4pt]\n";
    if (!block.authors.empty())
        out << "{\\large " << escapeLatex(block.authors) << "}\\\\[4pt]\n";
    out << escapeLatex(block.date) << "\\\\[2pt]\n{\\footnotesize\\color{darkgray}Generated by the "
        << escapeLatex(block.generator) << "}\n\\end{center}\n"
        << "\\subsection*{Data and settings}\n\\begin{itemize}\n";
    for (const std::string& line : block.settings)
        out << "\\item " << escapeLatex(line) << "\n";
    out << "\\end{itemize}\n";
    m_titleBlock = out.str();
}

void LatexDocument::section(const std::string& number, const std::string& title,
                            const std::string& quote)
{
    const std::string part = partHeading(number);
    if (!part.empty() && part != m_part) {
        m_body += "\\section*{" + escapeLatex(part) + "}\n\\addcontentsline{toc}{section}{" +
                  escapeLatex(part) + "}\n";
        m_part = part;
    }
    const std::string heading = escapeLatex(number + "  " + title);
    m_body += "\\subsection*{" + heading + "}\n\\addcontentsline{toc}{subsection}{" + heading +
              "}\n\\question{" + escapeLatex(quote) + "}\n";
}

void LatexDocument::paragraph(const std::string& text)
{
    m_body += escapeLatex(text) + "\n\n";
}

void LatexDocument::subheading(const std::string& text)
{
    m_body += "\\subsubsection*{" + escapeLatex(text) + "}\n";
}

void LatexDocument::bullets(const std::vector<std::string>& items)
{
    if (items.empty())
        return;
    m_body += "\\begin{itemize}\n";
    for (const std::string& item : items)
        m_body += "\\item " + escapeLatex(item) + "\n";
    m_body += "\\end{itemize}\n";
}

void LatexDocument::missing(const std::string& why)
{
    m_body += "\\missing{" + escapeLatex(why) + "}\n";
}

void LatexDocument::table(const ReportTable& table)
{
    const DisplayedTable shown = displayedTable(table);
    std::string evidence;
    if (!table.note.empty())
        evidence += "\\tablenote{" + escapeLatex(table.note) + "}\n";
    if (!table.commands.empty()) {
        evidence += "\\evidence{";
        for (const std::string& command : table.commands)
            evidence += "\\command{" + escapeLatex(command) + "}";
        evidence += "}\n";
    }
    std::ostringstream out;
    const std::string spec = columnSpec(shown, table.compact);
    const std::string size =
        fontSize(table) + (table.compact ? "\\setlength{\\tabcolsep}{3pt}" : "");
    const std::string head = "\\toprule\n" + row(shown.headers, false) + "\\midrule\n";
    std::string body;
    for (const auto& cells : shown.rows)
        body += row(cells, true);
    if (shown.rows.size() <= kWholeTableRows) {
        // A short table stays on one page with its caption and evidence.
        out << "\\par\\noindent\\begin{minipage}{\\linewidth}\n\\tablecaption{"
            << escapeLatex(table.title) << "}\\par\n{" << size << "\n\\begin{tabular}{" << spec
            << "}\n"
            << head << body << "\\bottomrule\n\\end{tabular}\\par}\n"
            << evidence << "\\end{minipage}\\par\\medskip\n";
    } else {
        // A long one runs over pages, its header on each.
        out << "\\tablecaption{" << escapeLatex(table.title) << "}\\par\\nopagebreak\n{" << size
            << "\n\\begin{longtable}[l]{" << spec << "}\n"
            << head << "\\endhead\n"
            << body << "\\bottomrule\n\\end{longtable}}\n"
            << evidence << "\\medskip\n";
    }
    m_body += out.str() + "\n";
}

void LatexDocument::figure(const RenderedFigure& figure)
{
    m_body += "\\begin{figure}[H]\n\\centering\n\\includegraphics[width=0.8\\linewidth]{figures/" +
              figure.name + ".png}\n\\caption{" + escapeLatex(figure.caption) +
              " \\textit{(figures/" + escapeLatex(figure.name) + ".png, .svg)}}\n\\end{figure}\n";
}

void LatexDocument::discussion(const std::vector<std::string>& staff, bool space)
{
    if (space)
        m_body += "\\discussion{}\n";
    if (staff.empty())
        return;
    std::string text;
    for (const std::string& paragraph : staff)
        text += (text.empty() ? "" : "\\par ") + escapeLatex(paragraph);
    m_body += "\\staffdiscussion{" + text + "}\n";
}

std::string LatexDocument::text() const
{
    std::string out = kPreamble;
    out += "\\hypersetup{pdftitle={" + escapeLatex(m_title) + "}}\n\\begin{document}\n";
    if (!m_cover.empty())
        out += "\\includepdf[pages=1]{" + m_cover + "}\n\\setcounter{page}{2}\n";
    out += m_titleBlock + "\\tableofcontents\n" + m_body + "\\end{document}\n";
    return out;
}

} // namespace ardrone::report
