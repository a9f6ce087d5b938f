#pragma once
/// \file A crash-safe recorder for live flights: samples are appended to a CSV that is flushed
/// at least once a second (a crash loses at most the last second); finalize() turns the CSV
/// into the lab's MAT layout.
#include "core/flightdata/flight_file.h"

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

namespace ardrone::io {

/// Longest time a sample may sit unflushed in the CSV [s].
constexpr double kRecordingFlushInterval = 1.0;

class RecordingWriter {
public:
    /// Creates (truncates) `csvPath` and writes the header. `signalNames`/`signalUnits` name
    /// the columns after time; `heightColumn` is the 0-based one among them that is h [m].
    /// Defaults: the lab layout (phi theta psi u v w x_e y_e h). Throws InputError if the file
    /// cannot be created.
    explicit RecordingWriter(std::string csvPath,
                             std::vector<std::string> signalNames = labSignalNames(),
                             std::vector<std::string> signalUnits = labSignalUnits(),
                             int heightColumn = kLabHeightColumn);
    ~RecordingWriter();
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;

    /// Appends one sample (time [s], one value per signal). Throws InputError for a wrong
    /// count, a non-finite value or a time not after the previous one. Flushes when the last
    /// flush is kRecordingFlushInterval or more ago.
    void append(double time, const std::vector<double>& values);
    /// Writes everything buffered to the disk now.
    void flush();
    std::size_t sampleCount() const { return m_samples; }
    const std::string& csvPath() const { return m_csvPath; }

    /// Closes the CSV and writes the lab's MAT layout to `matPath` (the CSV stays as a
    /// backup); returns the recorded flight. Throws InputError if fewer than 2 samples.
    FlightRecord finalize(const std::string& matPath, const MatWriteOptions& options = {});

private:
    std::string m_csvPath;
    std::size_t m_columns = 0;
    int m_heightColumn = 0;
    std::ofstream m_out;
    std::size_t m_samples = 0;
    double m_lastTime = 0.0;
    std::chrono::steady_clock::time_point m_lastFlush;
    bool m_finalized = false;
};

/// Reads back a recording's CSV after a crash (a cut-off last line is dropped with a warning).
FlightRecord recoverRecording(const std::string& csvPath);

} // namespace ardrone::io
