#pragma once
/// \file Internal helpers of core/io around matio: file pre-checks, an owning handle, and
/// matio's log routed into exception messages (nothing reaches stderr).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct _mat_t;
struct matvar_t;

namespace ardrone::io::detail {

/// "file '/path/x.mat'" : the prefix of every message about a file.
std::string fileLabel(const std::string& path);

/// "1.5 GB", "300 kB", "12 bytes".
std::string byteSizeText(std::uintmax_t bytes);

/// Most top-level variables a flight file may hold (a damaged file can loop matio).
constexpr std::size_t kMaxVariables = 1000;

/// What the first bytes say.
enum class MatKind { Mat4Maybe, Mat5, Mat73 };

/// Checks that `path` is a regular, non-empty file no larger than `maxBytes`, then (for MAT
/// files) the 128-byte header and, for v5, that every top-level variable fits in the file
/// (a truncated copy is named as such). Throws InputError naming the file and the problem.
std::uintmax_t checkRegularFile(const std::string& path, std::uintmax_t maxBytes);
MatKind checkMatFile(const std::string& path);

/// Runs matio with its log captured: installs the log function once, clears the capture.
/// The last messages matio logged (joined by "; "), empty if none.
void clearMatioLog();
std::string matioLog();

/// Dimensions of a variable; number of elements (SIZE_MAX on overflow); bytes of data it
/// declares (structs summed over their fields), from the header alone.
std::vector<std::size_t> dimsOf(const matvar_t* var);
std::size_t elementCount(const matvar_t* var);
std::uintmax_t declaredBytes(matvar_t* var, int depth = 0);

/// matio (on a damaged v5/v4 header) and HDF5 (on a damaged v7.3 file) can loop for minutes
/// or exhaust memory before any size can be checked, so files are read by the helper program
/// ardrone-mat-copy (started with posix_spawn, killed after kMatReadTimeout), which copies the
/// variables into a temporary MAT v5 file; returns that file's path (the caller removes it).
/// Throws InputError naming `path` if the helper is missing, fails, crashes or times out.
constexpr double kMatReadTimeout = 10.0; ///< s
constexpr const char* kMatCopyHelperName = "ardrone-mat-copy";
/// The copies are "<temp folder>/ardrone-mat-<pid>-<hex>.mat"; the helper dies with its parent.
constexpr const char* kMatCopyTempPrefix = "ardrone-mat-";
/// The environment variable that gives the helper its parent's pid (it exits when orphaned).
constexpr const char* kMatCopyParentVariable = "ARDRONE_MAT_COPY_PARENT";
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
