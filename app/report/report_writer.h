#pragma once
/// \file Where the report's parts write: the PDF being composed, the figure and table files in
/// the staging folder and the index's list of files; and the progress steps.
#include "app/report/report_builder.h"
#include "app/report/report_document.h"
#include "app/report/report_figures.h" // also declares the plot widgets
#include "app/report/report_latex.h"
#include "app/report/report_table.h"
#include "core/io/output_file.h"

#include <QString>

#include <functional>
#include <string>
#include <vector>

namespace ardrone::report {

class Prose;

/// Writes `text` to `path` as a whole; InputError naming the file on failure.
void writeText(const QString& path, const std::string& text);

/// The report's way into outDir (app/report/report_output.h): takes the folder's lock (a second
/// run into it is refused), finishes or removes what killed runs left, checks that nothing is in
/// the way and creates the staging folder (with figures/ and tables/). The destructor removes
/// the staging folder with whatever is left in it and releases the lock.
class Staging {
public:
    explicit Staging(const QString& outDir);
    ~Staging();
    Staging(const Staging&) = delete;
    Staging& operator=(const Staging&) = delete;
    const QString& path() const { return m_path; }
    QString file(const std::string& relative) const;
    /// Replaces the report in outDir by the staged one (its report.json written last).
    void commit() const;

private:
    QString m_outDir;
    io::FolderLock m_lock;
    QString m_path;
};

/// Steps the progress callback through the sections; throws Cancelled on request.
class Progress {
public:
    Progress(const ProgressCallback& callback, int total) : m_callback(callback), m_total(total) {}
    void next();
    /// Reports the same step again: the caller's window repaints and sees a Cancel click
    /// between two figures, not only between two sections.
    void poll() const;

private:
    const ProgressCallback& m_callback;
    int m_total;
    int m_done = 0;
};

/// The state while the report is composed: every element goes to the PDF and to report.tex,
/// every table also to its CSV, every figure to its PNG and SVG, each listed in the result under
/// the current section.
class ReportWriter {
public:
    /// `withDiscussion`: the workbench's own discussion follows each discussion space (teaching
    /// staff); `cover`: the cover's file name for report.tex ("" for none).
    ReportWriter(const Staging& staging, ReportResult& result, const Progress& progress,
                 bool withDiscussion, const std::string& cover);

    const ReportDocument& document() const { return m_document; }
    const LatexDocument& latex() const { return m_latex; }

    void titleBlock(const TitleBlock& block);
    /// Section `number` with its title and question from `prose` ("<number> title",
    /// "<number> question").
    void section(const Prose& prose, const std::string& number);
    void text(const std::string& paragraph);
    void subheading(const std::string& text);
    void bullets(const std::vector<std::string>& items);
    /// A "data missing" note in the documents and in the result's missingData.
    void missing(const std::string& why);
    void table(const ReportTable& table);
    /// Only the CSV (the documents show the data another way).
    void csvOnly(const ReportTable& table);
    void figure(const std::string& name, const std::string& caption,
                const std::function<void(widgets::PlotWidget&)>& draw, int height = kFigureHeight);
    void sPlaneFigure(const std::string& name, const std::string& caption,
                      const std::function<void(widgets::RootLocusPlot&)>& draw);
    /// The space for the students' discussion of the current section; `staff` (the workbench's
    /// discussion) follows it only in a report for teaching staff.
    void discussion(const std::vector<std::string>& staff);
    /// The workbench's answer to a question that does not ask to discuss, only in a report for
    /// teaching staff (no space).
    void staffNote(const std::vector<std::string>& staff);
    /// The sections given a discussion space so far, in order ("2.3", ...).
    const std::vector<std::string>& discussedSections() const { return m_discussed; }

private:
    template <typename Element> void toBoth(const Element& element);
    void added(const RenderedFigure& figure);
    const Staging& m_staging;
    FigureRenderer m_renderer;
    ReportResult& m_result;
    const Progress& m_progress;
    bool m_withDiscussion;
    ReportDocument m_document;
    LatexDocument m_latex;
    std::string m_section;
    std::vector<std::string> m_discussed;
};

} // namespace ardrone::report
