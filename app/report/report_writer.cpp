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

ReportWriter::ReportWriter(const Staging& staging, ReportResult& result, const Progress& progress)
    : m_staging(staging), m_renderer(staging.path() + "/figures"), m_result(result),
      m_progress(progress)
{
}

void ReportWriter::section(const Prose& prose, const std::string& number)
{
    m_section = number;
    m_document.section(number, prose.text(number + " title"), prose.text(number + " question"));
}

void ReportWriter::missing(const std::string& why)
{
    m_result.missingData.push_back(m_section + ": " + why);
    m_document.missing(why);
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
    m_document.table(table);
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

void ReportWriter::added(const RenderedFigure& figure)
{
    m_result.files.push_back({"figures/" + figure.name + ".png", "png", figure.caption, m_section});
    m_result.files.push_back({"figures/" + figure.name + ".svg", "svg", figure.caption, m_section});
    ++m_result.figures;
    m_document.figure(figure);
    m_progress.poll();
}

} // namespace ardrone::report
