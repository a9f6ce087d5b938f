#pragma once
/// \file Internal helpers of core/flightdata around matio: file pre-checks, an owning handle, and
/// matio's log routed into exception messages (nothing reaches stderr).
#include "core/common/input_file.h"

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

struct _mat_t;
struct matvar_t;

namespace ardrone::io::detail {

using ardrone::byteSizeText;
using ardrone::fileLabel;

/// Most top-level variables a flight file may hold (a damaged file can loop matio).
constexpr std::size_t kMaxVariables = 1000;

/// What the first bytes say.
enum class MatKind { Mat4Maybe, Mat5, Mat73 };
/// "MAT v4", "MAT v5", "MAT v7.3 (HDF5)".
std::string matKindName(MatKind kind);

/// The rule for opening flight files (core/common/input_file.h): a regular, non-empty file
/// within kMaxFlightFileBytes; returns its size. InputError "file '<path>' ...".
std::uintmax_t checkFlightFile(const std::string& path);
/// checkFlightFile, then the 128-byte MAT header and, for v5, that every top-level variable fits
/// in the file (a truncated copy is named as such) and every compressed one passes
/// checkCompressedVariable. Throws InputError naming the file.
MatKind checkMatFile(const std::string& path);

/// A compressed variable (miCOMPRESSED, `bytes` after its 8-byte tag at `offset`) holds one zlib
/// stream: it must inflate whole with its Adler-32 check intact, to one miMATRIX element, with
/// nothing after it. InputError "file 'x.mat' is damaged: compressed variable 1 (at byte 128)
/// fails zlib's check (incorrect data check)". Called by checkMatFile; memory stays at 128 kB.
void checkCompressedVariable(const std::string& path, std::istream& in, std::uintmax_t offset,
                             std::uint32_t bytes, bool bigEndian, int index);

/// Runs matio with its log captured: installs the log function once, clears the capture.
/// The last messages matio logged (joined by "; "), empty if none.
void clearMatioLog();
std::string matioLog();

/// Dimensions of a variable; number of elements (SIZE_MAX on overflow); bytes of data it
/// declares (structs summed over their fields), from the header alone.
std::vector<std::size_t> dimsOf(const matvar_t* var);
std::size_t elementCount(const matvar_t* var);
std::uintmax_t declaredBytes(matvar_t* var, int depth = 0);
/// The largest dimension of any array in the variable (structs walked): its samples.
std::size_t declaredSamples(matvar_t* var, int depth = 0);

/// HDF5 (matio's v7.3 back end) prints its error stack to stderr; this turns that off (the
/// reason reaches the message through matio's log). Called at the start of each program.
void silenceHdf5ErrorStack();

/// matio (on a damaged v5/v4 header) and HDF5 (on a damaged v7.3 file) can loop for minutes
/// or exhaust memory before any size can be checked, so files are read by the helper program
/// ardrone-mat-copy (started with posix_spawn; it stops itself after kMatReadCpuSeconds of
/// processing and is killed after kMatReadTimeout of wall time), which copies the variables into
/// a temporary MAT v5 file; returns that file's path (the caller removes it).
/// Throws InputError naming `path` if the helper is missing, fails, crashes or times out.
constexpr unsigned kMatReadCpuSeconds = 10; ///< s of processor time: more means a damaged file
constexpr double kMatReadTimeout = 60.0;    ///< s of wall time: a helper blocked for good
constexpr const char* kMatCopyHelperName = "ardrone-mat-copy";
/// The copies are "<temp folder>/ardrone-mat-<pid>-<hex>.mat"; the helper dies with its parent.
constexpr const char* kMatCopyTempPrefix = "ardrone-mat-";
/// The environment variable that gives the helper its parent's pid (it exits when orphaned).
constexpr const char* kMatCopyParentVariable = "ARDRONE_MAT_COPY_PARENT";
/// The helper's exit code for a file that is intact but above a stated limit, and the prefix
/// of its one-line message on stderr (HDF5 may have printed lines before it).
constexpr int kMatCopyAboveLimit = 3;
constexpr const char* kMatCopyMessagePrefix = "ardrone-mat-copy: ";
std::string copyToMat5InHelper(const std::string& path, MatKind kind);
/// Converts the MAT v5 file `mat5` into the MAT v7.3 file `to` in the helper (HDF5 never runs
/// in this process: a failed HDF5 write leaves its library state for its exit handler to crash
/// on). Returns an error text without the file names (empty: success).
constexpr const char* kMatCopyTo73Flag = "--v73";
std::string writeMat73InHelper(const std::string& mat5, const std::string& to);
/// $ARDRONE_MAT_COPY if set, else ardrone-mat-copy beside the running program (/proc/self/exe).
std::string matCopyHelperPath();

struct MatCloser {
    void operator()(_mat_t* mat) const;
};
struct VarFreer {
    void operator()(matvar_t* var) const;
};
using MatHandle = std::unique_ptr<_mat_t, MatCloser>;
using VarHandle = std::unique_ptr<matvar_t, VarFreer>;

/// Opens read-only; throws InputError (with matio's own reason) when matio refuses.
MatHandle openMatForReading(const std::string& path);

/// Holds the process-wide lock that serializes matio use (its log hook is global).
class MatioLock {
public:
    MatioLock();
    ~MatioLock();
    MatioLock(const MatioLock&) = delete;
    MatioLock& operator=(const MatioLock&) = delete;
};

} // namespace ardrone::io::detail
