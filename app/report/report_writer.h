#pragma once
/// \file Where the report's parts write: the PDF being composed, the figure and table files in
/// the staging folder and the index's list of files; and the progress steps.
#include "app/report/report_builder.h"
#include "app/report/report_document.h"
#include "app/report/report_figures.h" // also declares the plot widgets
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

/// The state while the report is composed: every table goes to the PDF and to its CSV, every
/// figure to the PDF and to its PNG and SVG, each listed in the result under the current section.
class ReportWriter {
public:
    ReportWriter(const Staging& staging, ReportResult& result, const Progress& progress);

    ReportDocument& document() { return m_document; }

    /// Section `number` with its title and question from `prose` ("<number> title",
    /// "<number> question").
    void section(const Prose& prose, const std::string& number);
    void text(const std::string& paragraph) { m_document.paragraph(paragraph); }
    void subheading(const std::string& text) { m_document.subheading(text); }
    void bullets(const std::vector<std::string>& items) { m_document.bullets(items); }
    /// A "data missing" note in the PDF and in the result's missingData.
    void missing(const std::string& why);
    void table(const ReportTable& table);
    /// Only the CSV (the PDF shows the data another way).
    void csvOnly(const ReportTable& table);
    void figure(const std::string& name, const std::string& caption,
                const std::function<void(widgets::PlotWidget&)>& draw, int height = kFigureHeight);
    void sPlaneFigure(const std::string& name, const std::string& caption,
                      const std::function<void(widgets::RootLocusPlot&)>& draw);

private:
    void added(const RenderedFigure& figure);
    const Staging& m_staging;
    FigureRenderer m_renderer;
    ReportResult& m_result;
    const Progress& m_progress;
    ReportDocument m_document;
    std::string m_section;
};

} // namespace ardrone::report
