#include "core/flightdata/recording_writer.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/mat_file.h"
#include "core/io/csv_writer.h"
#include "core/io/output_file.h"

#include <cmath>

namespace ardrone::io {

using detail::fileLabel;

RecordingWriter::RecordingWriter(std::string csvPath, std::vector<std::string> signalNames,
                                 std::vector<std::string> signalUnits, int heightColumn)
    : m_csvPath(std::move(csvPath)), m_columns(signalNames.size()), m_heightColumn(heightColumn)
{
    if (signalNames.empty())
        throw InputError("a recording needs at least one signal");
    if (signalUnits.size() != signalNames.size())
        throw InputError("a recording needs one unit per signal (" +
                         std::to_string(signalNames.size()) + " names, " +
                         std::to_string(signalUnits.size()) + " units)");
    if (heightColumn < 0 || static_cast<std::size_t>(heightColumn) >= signalNames.size())
        throw InputError("the height column " + std::to_string(heightColumn) +
                         " is not one of the " + std::to_string(signalNames.size()) + " signals");
    if (signalNames[static_cast<std::size_t>(heightColumn)] != "h" &&
        signalNames[static_cast<std::size_t>(heightColumn)] != "height")
        throw InputError("the height signal must be named 'h' (got '" +
                         signalNames[static_cast<std::size_t>(heightColumn)] +
                         "') so the CSV can be read back");
    // Appended as it is flown (crash-safe, not atomic), but never over a device or a folder.
    m_out.open(replaceablePath(m_csvPath), std::ios::binary | std::ios::trunc);
    if (!m_out)
        throw InputError("cannot create the recording " + fileLabel(m_csvPath));
    CsvWriter header;
    header.text("time [s]");
    for (std::size_t j = 0; j < signalNames.size(); ++j)
        header.text(csvColumnHeader(signalNames[j], signalUnits[j]));
    header.endRow();
    header.writeTo(m_out);
    m_out.flush();
    m_lastFlush = std::chrono::steady_clock::now();
}

RecordingWriter::~RecordingWriter()
{
    if (m_out.is_open())
        m_out.flush();
}

void RecordingWriter::append(double time, const std::vector<double>& values)
{
    if (m_finalized)
        throw InputError("the recording " + fileLabel(m_csvPath) + " is already finalized");
    if (values.size() != m_columns)
        throw InputError("recording sample at t = " + formatNumber(time) + " s has " +
                         std::to_string(values.size()) + " values; " + std::to_string(m_columns) +
                         " signals expected");
    if (!std::isfinite(time))
        throw InputError("recording sample " + std::to_string(m_samples + 1) +
                         ": the time is not finite");
    if (m_samples > 0 && !(time > m_lastTime))
        throw InputError("recording sample at t = " + formatNumber(time, 10) +
                         " s is not after the previous one (" + formatNumber(m_lastTime, 10) +
                         " s)");
    for (std::size_t j = 0; j < values.size(); ++j)
        if (!std::isfinite(values[j]))
            throw InputError("recording sample at t = " + formatNumber(time) + " s: signal " +
                             std::to_string(j + 1) + " is " + formatNumber(values[j]));
    CsvWriter line;
    line.number(time);
    for (const double v : values)
        line.number(v);
    line.endRow();
    line.writeTo(m_out);
    ++m_samples;
    m_lastTime = time;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - m_lastFlush).count() >= kRecordingFlushInterval)
        flush();
}

void RecordingWriter::flush()
{
    m_out.flush();
    m_lastFlush = std::chrono::steady_clock::now();
    if (!m_out)
        throw InputError("cannot write the recording " + fileLabel(m_csvPath) + " (disk full?)");
}

FlightRecord RecordingWriter::finalize(const std::string& matPath, const MatWriteOptions& options)
{
    if (m_finalized)
        throw InputError("the recording " + fileLabel(m_csvPath) + " is already finalized");
    flush();
    m_out.close();
    m_finalized = true;
    FlightRecord record = readFlightCsv(m_csvPath);
    record.heightColumn = m_heightColumn;
    writeFlightFile(matPath, record, options);
    record.sourcePath = matPath;
    return record;
}

FlightRecord recoverRecording(const std::string& csvPath)
{
    return readFlightCsv(csvPath);
}

} // namespace ardrone::io
