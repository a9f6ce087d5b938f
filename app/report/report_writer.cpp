#include "app/report/report_writer.h"

#include "app/report/report_output.h"
#include "app/report/report_text.h"
#include "core/common/error.h"

#include <QDir>

#include <algorithm>

namespace ardrone::report {

void writeText(const QString& path, const std::string& text)
{
    io::writeFileAtomically(path.toStdString(), text);
}

Staging::Staging(const QString& outDir)
    : m_outDir(outDir), m_lock(outDir.toStdString(), "report", "--out " + outDir.toStdString()),
      m_path(QDir(outDir).filePath(QString::fromStdString(kStagingPrefix + io::temporarySuffix())))
{
    recoverStagings(outDir.toStdString());
    checkReportTargets(outDir.toStdString());
    if (!QDir().mkpath(m_path + "/figures") || !QDir().mkpath(m_path + "/tables"))
        throw InputError("--out " + outDir.toStdString() + ": cannot create files there");
}

Staging::~Staging()
{
    QDir(m_path).removeRecursively();
}

void Staging::commit() const
{
    commitStaging(m_path.toStdString(), m_outDir.toStdString());
}

QString Staging::file(const std::string& relative) const
{
    return QDir(m_path).filePath(QString::fromStdString(relative));
}

void Progress::next()
{
    ++m_done;
    poll();
}

void Progress::poll() const
{
    if (m_callback && !m_callback(std::min(m_done, m_total), m_total))
        throw Cancelled{};
}

ReportWriter::ReportWriter(const Staging& staging, ReportResult& result, const Progress& progress,
                           bool withDiscussion, const std::string& cover)
    : m_staging(staging), m_renderer(staging.path() + "/figures"), m_result(result),
      m_progress(progress), m_withDiscussion(withDiscussion), m_latex(cover)
{
}

template <typename Element> void ReportWriter::toBoth(const Element& element)
{
    element(static_cast<ReportSink&>(m_document));
    element(static_cast<ReportSink&>(m_latex));
}

void ReportWriter::titleBlock(const TitleBlock& block)
{
    toBoth([&](ReportSink& sink) { sink.titleBlock(block); });
}

void ReportWriter::section(const Prose& prose, const std::string& number)
{
    m_section = number;
    const std::string title = prose.text(number + " title");
    const std::string question = prose.text(number + " question");
    toBoth([&](ReportSink& sink) { sink.section(number, title, question); });
}

void ReportWriter::text(const std::string& paragraph)
{
    toBoth([&](ReportSink& sink) { sink.paragraph(paragraph); });
}

void ReportWriter::subheading(const std::string& text)
{
    toBoth([&](ReportSink& sink) { sink.subheading(text); });
}

void ReportWriter::bullets(const std::vector<std::string>& items)
{
    toBoth([&](ReportSink& sink) { sink.bullets(items); });
}

void ReportWriter::missing(const std::string& why)
{
    m_result.missingData.push_back(m_section + ": " + why);
    toBoth([&](ReportSink& sink) { sink.missing(why); });
}

void ReportWriter::csvOnly(const ReportTable& table)
{
    const std::string relative = "tables/" + table.name + ".csv";
    writeText(m_staging.file(relative), tableCsv(table));
    m_result.files.push_back({relative, "csv", table.title, m_section});
    ++m_result.tables;
}

void ReportWriter::table(const ReportTable& table)
{
    csvOnly(table);
    m_result.evidence.push_back({table.name, table.commands});
    toBoth([&](ReportSink& sink) { sink.table(table); });
    m_progress.poll();
}

void ReportWriter::figure(const std::string& name, const std::string& caption,
                          const std::function<void(widgets::PlotWidget&)>& draw, int height)
{
    added(m_renderer.render(name, caption, draw, height));
}

void ReportWriter::sPlaneFigure(const std::string& name, const std::string& caption,
                                const std::function<void(widgets::RootLocusPlot&)>& draw)
{
    added(m_renderer.renderSPlane(name, caption, draw));
}

void ReportWriter::discussion(const std::vector<std::string>& staff)
{
    m_discussed.push_back(m_section);
    const std::vector<std::string> shown = m_withDiscussion ? staff : std::vector<std::string>{};
    toBoth([&](ReportSink& sink) { sink.discussion(shown, true); });
}

void ReportWriter::staffNote(const std::vector<std::string>& staff)
{
    if (m_withDiscussion && !staff.empty())
        toBoth([&](ReportSink& sink) { sink.discussion(staff, false); });
}

void ReportWriter::added(const RenderedFigure& figure)
{
    m_result.files.push_back({"figures/" + figure.name + ".png", "png", figure.caption, m_section});
    m_result.files.push_back({"figures/" + figure.name + ".svg", "svg", figure.caption, m_section});
    ++m_result.figures;
    toBoth([&](ReportSink& sink) { sink.figure(figure); });
    m_progress.poll();
}

} // namespace ardrone::report
