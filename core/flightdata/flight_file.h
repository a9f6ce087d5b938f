#pragma once
/// \file Flight-data files: the lab's MAT files (Simulink "Structure With Time"), other MAT
/// layouts picked by the user, and CSV export. Every problem is an InputError naming the file.
#include <Eigen/Dense>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace ardrone::io {

/// Largest MAT or CSV file the loaders open [bytes]: checked before anything is read, so a
/// huge or sparse file is refused at once. An hour of the lab's 10 columns at 200 Hz is ~58 MB.
constexpr std::uintmax_t kMaxFlightFileBytes = 256ull * 1024 * 1024;

/// Most samples (rows) of a flight: 2.8 h at the lab's 200 Hz. Checked from a MAT file's
/// declared dimensions before any data are read (a 14 MB compressed file can declare 6 million)
/// and while a CSV is read, so that memory stays bounded (see readFlightFile).
constexpr std::size_t kMaxFlightSamples = 2000000;

/// Largest variable the loaders read into memory [bytes of doubles], checked from the
/// declared dimensions before the data (a compressed file can declare far more than it holds):
/// kMaxFlightSamples x 16 columns.
constexpr std::uintmax_t kMaxVariableBytes = 256ull * 1024 * 1024;

/// Most signal columns of a CSV flight (the lab layout has 9, a live navdata log 6).
constexpr std::size_t kMaxCsvSignals = 1000;

/// What a flight can be: beyond these a file is damaged or in another unit, and is refused
/// (checkPlausibleFlight) rather than read as a flight of 4.4e303 m.
constexpr double kMaxFlightHeight = 1000.0;      ///< |h| [m]
constexpr double kMaxFlightTime = 1e6;           ///< |t| [s] (11.6 days)
constexpr double kMaxFlightSampleInterval = 1.0; ///< median interval [s] (the lab's is 0.065 s)
constexpr double kMaxLabSignalValue = 1e4;       ///< |phi|..|y_e| of the lab layout [rad, m/s, m]

/// Column names and units of the lab layout (states.signals.values, N x 9).
const std::vector<std::string>& labSignalNames();
const std::vector<std::string>& labSignalUnits();
/// 0-based column of the height h [m] in the lab layout.
constexpr int kLabHeightColumn = 8;
/// The Simulink block that wrote the lab's files (states.blockName).
constexpr const char* kLabBlockName = "ARDroneHover/Visualization of Drone states/To Workspace";

/// One recorded (or simulated) flight.
struct FlightRecord {
    std::string sourcePath;
    std::vector<double> time;   ///< s, strictly increasing
    std::vector<double> height; ///< m, one per time
    /// N x 9 in the lab layout (phi theta psi [rad], u v w [m/s], x_e y_e h [m]) or N x k.
    /// Named `channels`, not `signals`, which is a Qt macro.
    Eigen::MatrixXd channels;
    std::vector<std::string> signalNames; ///< one per column of channels
    std::vector<std::string> signalUnits; ///< one per column ("rad", "m/s", "m", "" unknown)
    int heightColumn = -1;                ///< 0-based column of channels that is `height`, or -1
    std::vector<std::string> warnings;    ///< non-fatal findings (non-uniform sampling, ...)
    std::string layout;                   ///< what the loader recognized, one line
};

/// Where to find time and height in a MAT file of another layout.
/// A path names a variable or a struct field: "t", "data", "states.time", "log.signals.values".
struct SignalRef {
    std::string path;
    int column = 0; ///< 1-based column of a matrix (MATLAB style); 0 = the variable is a vector
};
struct SignalSelection {
    SignalRef time;          ///< empty path: time = k * sampleTime
    SignalRef height;        ///< required
    double sampleTime = 0.0; ///< s, only used when time.path is empty
    std::string signalsPath; ///< optional N x k matrix kept as signals (default: height's)
};

/// "states.time:1" -> {path "states.time", column 1}; "t" -> {"t", 0}.
SignalRef parseSignalRef(const std::string& text);

/// One variable or struct field of a MAT file.
struct MatVariableInfo {
    std::string name;      ///< full path: "states.signals.values"
    std::string className; ///< "double", "struct", "char", "cell", "single", "int32", ...
    std::vector<std::size_t> dimensions;
    bool isComplex = false;
    std::vector<MatVariableInfo> fields; ///< for a 1x1 struct, its fields (recursively)
};

/// "647x9".
std::string dimensionsText(const std::vector<std::size_t>& dimensions);

/// "MAT v5", "MAT v7.3 (HDF5)" or "MAT v4" from the file's first bytes (checks as the loaders).
std::string matFormatName(const std::string& path);

/// The variables of a MAT file (v4, v5/v7 or v7.3) without reading their data.
std::vector<MatVariableInfo> listMatVariables(const std::string& path);

/// The lab's layout: a struct (preferably `states`) with `time` (N x 1) and `signals.values`
/// (N x 9, height in column 9). Throws InputError naming the file and the problem; a file above
/// kMaxFlightSamples or kMaxVariableBytes is refused unread, naming the limit. Peak memory is
/// about 4 times the flight's data (8 bytes x N x (columns + 2)) on top of the program.
FlightRecord readFlightFile(const std::string& path);

/// Any layout: time and height where `selection` says. Throws InputError naming the file,
/// the variable and the problem.
FlightRecord readFlightFile(const std::string& path, const SignalSelection& selection);

/// Checks time (N >= 2, finite, strictly increasing), height and signals (finite, N rows);
/// throws InputError "<what>: <problem>" naming the first bad row. Used by the loaders.
void validateFlightRecord(const FlightRecord& record, const std::string& what);

/// The limits above, for a record that passed validateFlightRecord: every height within
/// kMaxFlightHeight, every time within kMaxFlightTime, the median sample interval at most
/// kMaxFlightSampleInterval, and every signal in rad, m/s or m (the lab layout's units) within
/// kMaxLabSignalValue. InputError "<what>: height sample 12 (t = 3.2 s) is 4.4e+303 m, beyond
/// the 1000 m a flight can reach (a damaged file, or a height in another unit?)". Every reader
/// applies it.
void checkPlausibleFlight(const FlightRecord& record, const std::string& what);

/// Median sample interval [s] (0 for fewer than 2 samples).
double sampleInterval(const FlightRecord& record);
/// True when every interval is within 1e-6 relative of the median.
bool isUniformlySampled(const FlightRecord& record);

enum class MatVersion { Mat5, Mat73 };
struct MatWriteOptions {
    MatVersion version = MatVersion::Mat5;
    bool compress = true; ///< zlib (MATLAB's -v7); ignored for v7.3
    std::string variableName = "states";
    std::string blockName = kLabBlockName;
};

/// Writes the Simulink layout (states.time, states.signals.values/.dimensions/.label,
/// states.blockName); readable by readFlightFile, MATLAB and Octave. Atomic: a temporary file
/// in the same folder, renamed over `path` when complete. If `record.channels` is empty the
/// height alone becomes a 1-column signals matrix.
void writeFlightFile(const std::string& path, const FlightRecord& record,
                     const MatWriteOptions& options = {});

/// A CSV column's header: "h [m]", or the bare name when the unit is empty.
std::string csvColumnHeader(const std::string& name, const std::string& unit);

/// CSV (core/io/csv_writer.h): a header row with units ("time [s],phi [rad],...,h [m]"), one row
/// per sample, numbers in shortest round-trip form.
void writeFlightCsv(std::ostream& out, const FlightRecord& record);
/// Same, to a file (atomic as writeFlightFile).
void writeFlightCsv(const std::string& path, const FlightRecord& record);

/// Reads a CSV written by writeFlightCsv or RecordingWriter: the first column is the time
/// ("time" or "t"), the one column named "h", "height" or "altitude" (any case) is the height;
/// two such columns are refused naming both. Units in the header ("h [cm]", "time [ms]", "phi
/// [deg]") are converted to s, m, rad and m/s with a warning, and a unit of another quantity is
/// refused naming the column. At most kMaxCsvSignals columns; memory follows the rows read. A
/// truncated last line (a crash while writing) is dropped with a warning.
FlightRecord readFlightCsv(const std::string& path);

} // namespace ardrone::io
