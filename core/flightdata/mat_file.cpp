#include "core/flightdata/mat_file.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/flight_file.h"
#include "core/io/output_file.h"

#include <matio.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <poll.h>
#include <random>
#include <spawn.h>
#include <sys/wait.h>
#include <system_error>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace ardrone::io::detail {

namespace {

constexpr std::size_t kMatHeaderBytes = 128; ///< text 116, subsystem 8, version 2, endian 2
constexpr std::size_t kMat73HdfOffset = 512; ///< HDF5 superblock after the MAT header
constexpr std::uint32_t kMiMatrix = 14;      ///< MAT5 element types
constexpr std::uint32_t kMiCompressed = 15;
constexpr std::uint16_t kMat5Version = 0x0100;
constexpr std::uint16_t kMat73Version = 0x0200;
constexpr std::uintmax_t kStructCellBytes = 4096; ///< charged per struct element x field
constexpr int kMaxDeclaredDepth = 16;             ///< struct nesting summed by declaredBytes
constexpr std::size_t kMaxLogChars = 600;         ///< keep exception messages one readable line
const std::array<unsigned char, 8> kHdf5Signature = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

std::recursive_mutex& matioMutex()
{
    static std::recursive_mutex mutex;
    return mutex;
}

std::string& logBuffer()
{
    static std::string buffer;
    return buffer;
}

/// matio's log hook: keep warnings and errors for the exception message, drop the rest.
void captureLog(int level, char* message)
{
    if (!message)
        return;
    if (!(level & (MATIO_LOG_LEVEL_CRITICAL | MATIO_LOG_LEVEL_ERROR | MATIO_LOG_LEVEL_WARNING)))
        return;
    std::string text(message);
    // HDF5's error stack arrives as "HDF5 error #003 in f() file: ... major: ... minor: why":
    // keep only the reason.
    if (text.rfind("HDF5 error", 0) == 0) {
        const auto minor = text.find("minor: ");
        if (minor == std::string::npos)
            return;
        text = text.substr(minor + 7);
    }
    for (char& c : text)
        if (c == '\n' || c == '\r')
            c = ' ';
    std::string& buffer = logBuffer();
    if (buffer.find(text) != std::string::npos)
        return;
    if (buffer.size() >= kMaxLogChars)
        return;
    if (!buffer.empty())
        buffer += "; ";
    buffer += text;
    if (buffer.size() > kMaxLogChars)
        buffer = buffer.substr(0, kMaxLogChars) + "...";
}

void installLogOnce()
{
    static std::once_flag once;
    std::call_once(once, [] { Mat_LogInitFunc("ardrone-lab", &captureLog); });
}

std::uint16_t read16(const unsigned char* p, bool bigEndian)
{
    return bigEndian ? std::uint16_t((p[0] << 8) | p[1]) : std::uint16_t((p[1] << 8) | p[0]);
}

std::uint32_t read32(const unsigned char* p, bool bigEndian)
{
    if (bigEndian)
        return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
               (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
    return (std::uint32_t(p[3]) << 24) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[1]) << 8) |
           std::uint32_t(p[0]);
}

constexpr std::size_t kMat4HeaderBytes = 20; ///< type, rows, cols, imagf, name length
constexpr std::uint32_t kMaxMat4NameLength = 4096;

/// Header of one MAT v4 matrix if it is plausible in the given byte order.
struct Mat4Header {
    std::uint64_t dataBytes = 0;
    std::uint32_t nameLength = 0;
};
bool parseMat4Header(const unsigned char* p, bool bigEndian, Mat4Header& header)
{
    const std::uint32_t type = read32(p, bigEndian);
    const std::uint32_t machine = type / 1000, zero = (type / 100) % 10,
                        precision = (type / 10) % 10, matrixType = type % 10;
    const std::uint32_t rows = read32(p + 4, bigEndian), cols = read32(p + 8, bigEndian);
    const std::uint32_t imagf = read32(p + 12, bigEndian);
    header.nameLength = read32(p + 16, bigEndian);
    if (machine > 4 || zero != 0 || precision > 5 || matrixType > 2 || imagf > 1 ||
        header.nameLength < 1 || header.nameLength > kMaxMat4NameLength)
        return false;
    static const std::uint64_t elementBytes[6] = {8, 4, 4, 2, 2, 1};
    // rows, cols < 2^32 and element <= 8 bytes, twice for complex: no 64-bit overflow.
    header.dataBytes =
        std::uint64_t(rows) * std::uint64_t(cols) * elementBytes[precision] * (imagf ? 2 : 1);
    return true;
}

} // namespace

std::uintmax_t checkFlightFile(const std::string& path)
{
    return checkInputFile(path, fileLabel(path), {kMaxFlightFileBytes, "flight files"});
}

/// A MAT v4 file is a sequence of matrices, each a 20-byte header, a name and its data: walk
/// them so that a cut-off or implausible file is refused before matio sees it.
MatKind checkMat4(const std::string& path, std::ifstream& in, std::uintmax_t size)
{
    const std::string notMat = " is not a MAT file (no MATLAB 5/7 header and not a MAT v4 matrix)";
    std::uintmax_t offset = 0;
    std::size_t index = 0;
    while (offset < size) {
        std::array<unsigned char, kMat4HeaderBytes> bytes{};
        in.clear();
        in.seekg(static_cast<std::streamoff>(offset));
        in.read(reinterpret_cast<char*>(bytes.data()), bytes.size());
        const bool complete = static_cast<std::size_t>(in.gcount()) == bytes.size();
        Mat4Header header;
        const bool plausible = complete && (parseMat4Header(bytes.data(), false, header) ||
                                            parseMat4Header(bytes.data(), true, header));
        if (!plausible) {
            if (index == 0)
                throw InputError(fileLabel(path) + notMat);
            throw InputError(fileLabel(path) + " is a MAT v4 file that is " +
                             (complete ? "damaged" : "truncated") + " after matrix " +
                             std::to_string(index) + " (byte " + std::to_string(offset) + ")");
        }
        const std::uintmax_t next =
            offset + kMat4HeaderBytes + header.nameLength + header.dataBytes;
        if (next > size)
            throw InputError(fileLabel(path) + " is " +
                             (index == 0 ? "not a MAT file or a truncated MAT v4 file"
                                         : "a truncated MAT v4 file") +
                             ": matrix " + std::to_string(index + 1) + " declares " +
                             std::to_string(header.dataBytes) +
                             " bytes of data but the file "
                             "ends at byte " +
                             std::to_string(size));
        offset = next;
        if (++index > kMaxVariables)
            throw InputError(fileLabel(path) + " holds more than " + std::to_string(kMaxVariables) +
                             " variables (damaged?)");
    }
    return MatKind::Mat4Maybe;
}

MatKind checkMatFile(const std::string& path)
{
    const std::uintmax_t size = checkFlightFile(path);
    std::ifstream in(path, std::ios::binary);
    std::array<unsigned char, kMatHeaderBytes> header{};
    in.read(reinterpret_cast<char*>(header.data()), header.size());
    const auto got = static_cast<std::size_t>(in.gcount());

    if (got >= kHdf5Signature.size() &&
        std::memcmp(header.data(), kHdf5Signature.data(), kHdf5Signature.size()) == 0)
        throw InputError(fileLabel(path) +
                         " is a plain HDF5 file, not a MAT file (no MAT v7.3 header)");
    const bool mat5Text = got >= 10 && std::memcmp(header.data(), "MATLAB 5.0", 10) == 0;
    const bool littleEndian = got == kMatHeaderBytes && header[126] == 'I' && header[127] == 'M';
    const bool bigEndian = got == kMatHeaderBytes && header[126] == 'M' && header[127] == 'I';
    if (!littleEndian && !bigEndian) {
        if (mat5Text)
            throw InputError(fileLabel(path) + " is truncated: the 128-byte MAT-file header is " +
                             (got < kMatHeaderBytes
                                  ? "cut off after " + std::to_string(got) + " bytes"
                                  : "damaged (no endian indicator)"));
        return checkMat4(path, in, size);
    }
    const std::uint16_t version = read16(header.data() + 124, bigEndian);
    if (version == kMat73Version) {
        std::array<unsigned char, 8> signature{};
        in.clear();
        in.seekg(static_cast<std::streamoff>(kMat73HdfOffset));
        in.read(reinterpret_cast<char*>(signature.data()), signature.size());
        if (static_cast<std::size_t>(in.gcount()) != signature.size() ||
            signature != kHdf5Signature)
            throw InputError(fileLabel(path) +
                             " is a MAT v7.3 file that is truncated or damaged (no HDF5 data "
                             "at byte 512)");
        return MatKind::Mat73;
    }
    if (version != kMat5Version) {
        char text[8];
        std::snprintf(text, sizeof text, "%04x", unsigned(version));
        throw InputError(fileLabel(path) + " has an unknown MAT-file version 0x" + text +
                         " in its header");
    }

    // Walk the top-level elements: each declares its size; a cut-off copy ends inside one.
    std::uintmax_t offset = kMatHeaderBytes;
    int index = 0;
    while (offset < size) {
        if (size - offset < 8) {
            throw InputError(fileLabel(path) + " is truncated: " + std::to_string(size - offset) +
                             " stray bytes after variable " + std::to_string(index));
        }
        std::array<unsigned char, 8> tag{};
        in.clear();
        in.seekg(static_cast<std::streamoff>(offset));
        in.read(reinterpret_cast<char*>(tag.data()), tag.size());
        if (static_cast<std::size_t>(in.gcount()) != tag.size())
            throw InputError(fileLabel(path) + " cannot be read at byte " + std::to_string(offset));
        const std::uint32_t type = read32(tag.data(), bigEndian);
        const std::uint32_t bytes = read32(tag.data() + 4, bigEndian);
        if (++index > static_cast<int>(kMaxVariables))
            throw InputError(fileLabel(path) + " holds more than " + std::to_string(kMaxVariables) +
                             " variables (damaged?)");
        if ((type >> 16) != 0) { // small element: 4 bytes of data in the tag itself
            offset += 8;
            continue;
        }
        if (type == 0 && bytes == 0)
            break; // zero padding at the end: leave it to matio
        if (type != kMiMatrix && type != kMiCompressed)
            throw InputError(fileLabel(path) + " is damaged: element " + std::to_string(index) +
                             " at byte " + std::to_string(offset) + " has type " +
                             std::to_string(type) + ", not a variable");
        std::uintmax_t next = offset + 8 + bytes;
        if (type == kMiMatrix && next % 8 != 0)
            next += 8 - next % 8;
        if (offset + 8 + bytes > size)
            throw InputError(fileLabel(path) + " is truncated: variable " + std::to_string(index) +
                             " declares " + std::to_string(bytes) + " bytes at byte " +
                             std::to_string(offset) + " but the file ends at byte " +
                             std::to_string(size));
        if (type == kMiCompressed)
            checkCompressedVariable(path, in, offset, bytes, bigEndian, index);
        offset = next;
    }
    return MatKind::Mat5;
}

std::vector<std::size_t> dimsOf(const matvar_t* var)
{
    std::vector<std::size_t> dims;
    if (var->dims && var->rank > 0 && var->rank < 64)
        dims.assign(var->dims, var->dims + var->rank);
    return dims;
}

/// Number of elements, or SIZE_MAX on overflow.
std::size_t elementCount(const matvar_t* var)
{
    std::size_t count = 1;
    for (const std::size_t d : dimsOf(var)) {
        if (d != 0 && count > std::numeric_limits<std::size_t>::max() / d)
            return std::numeric_limits<std::size_t>::max();
        count *= d;
    }
    return dimsOf(var).empty() ? 0 : count;
}

/// Estimated bytes of data in a variable read with ReadInfo (structs summed over fields).
std::uintmax_t declaredBytes(matvar_t* var, int depth)
{
    const std::size_t count = elementCount(var);
    if (count == std::numeric_limits<std::size_t>::max())
        return std::numeric_limits<std::uintmax_t>::max();
    if (var->class_type == MAT_C_STRUCT && depth < kMaxDeclaredDepth) {
        const unsigned fieldCount = Mat_VarGetNumberOfFields(var);
        const std::size_t total_fields = std::size_t(fieldCount) * count;
        if (count >
            std::numeric_limits<std::uintmax_t>::max() / kStructCellBytes / (fieldCount + 1))
            return std::numeric_limits<std::uintmax_t>::max();
        // Every element x field is a matio variable of its own: count its bookkeeping too.
        std::uintmax_t total = std::uintmax_t(count) * (fieldCount + 1) * kStructCellBytes;
        matvar_t** fields = static_cast<matvar_t**>(var->data);
        if (!fields)
            return 0;
        const std::size_t available = var->nbytes / sizeof(matvar_t*);
        for (std::size_t i = 0; i < total_fields && i < available; ++i)
            if (fields[i]) {
                const std::uintmax_t b = declaredBytes(fields[i], depth + 1);
                if (b > std::numeric_limits<std::uintmax_t>::max() - total)
                    return std::numeric_limits<std::uintmax_t>::max();
                total += b;
            }
        return total;
    }
    const std::size_t elementBytes = std::max<std::size_t>(1, Mat_SizeOfClass(var->class_type));
    if (count > std::numeric_limits<std::uintmax_t>::max() / elementBytes)
        return std::numeric_limits<std::uintmax_t>::max();
    return std::uintmax_t(count) * elementBytes;
}

std::size_t declaredSamples(matvar_t* var, int depth)
{
    std::size_t samples = 0;
    for (const std::size_t d : dimsOf(var))
        samples = std::max(samples, d);
    if (var->class_type != MAT_C_STRUCT || depth >= kMaxDeclaredDepth || !var->data)
        return samples;
    const std::size_t fields = std::size_t(Mat_VarGetNumberOfFields(var)) * elementCount(var);
    const std::size_t available = var->nbytes / sizeof(matvar_t*);
    matvar_t** children = static_cast<matvar_t**>(var->data);
    for (std::size_t i = 0; i < fields && i < available; ++i)
        if (children[i])
            samples = std::max(samples, declaredSamples(children[i], depth + 1));
    return samples;
}

void silenceHdf5ErrorStack()
{
    // Looked up at run time: HDF5 is matio's dependency, not the program's. H5E_DEFAULT is 0.
    using SetAuto = int (*)(std::int64_t, void*, void*);
    if (void* symbol = dlsym(RTLD_DEFAULT, "H5Eset_auto2"))
        reinterpret_cast<SetAuto>(symbol)(0, nullptr, nullptr);
}

namespace {

constexpr int kHelperPollMs = 20; ///< longest wait for the helper's output between timeout checks

/// posix_spawn (no fork of this possibly multi-threaded process) of `helper FROM TO` with its
/// stderr on a pipe; returns the child's pid and the pipe's read end (or throws InputError).
pid_t spawnCopyHelper(const std::string& helper, const std::string& from, const std::string& to,
                      int& stderrRead, bool toMat73 = false)
{
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        throw InputError(fileLabel(from) + " cannot be read: no pipe for the MAT reader helper");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
    // The helper starts with default signal handlers and nothing blocked, whatever this
    // process (Qt, a test runner) installed.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none, all;
    sigemptyset(&none);
    sigfillset(&all);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &all);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::string program = helper, source = from, target = to;
    std::string flag = kMatCopyTo73Flag;
    char* argv[] = {program.data(), source.data(), target.data(), toMat73 ? flag.data() : nullptr,
                    nullptr};
    std::vector<std::string> environment = {std::string(kMatCopyParentVariable) + "=" +
                                            std::to_string(getpid())};
    for (char** entry = environ; *entry; ++entry)
        environment.emplace_back(*entry);
    std::vector<char*> envp;
    for (std::string& entry : environment)
        envp.push_back(entry.data());
    envp.push_back(nullptr);
    pid_t child = -1;
    const int failed =
        posix_spawn(&child, helper.c_str(), &actions, &attributes, argv, envp.data());
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (failed != 0) {
        close(fds[0]);
        throw InputError(fileLabel(from) + " cannot be read: the MAT reader helper '" + helper +
                         "' cannot start (" + std::strerror(failed) + ")");
    }
    stderrRead = fds[0];
    return child;
}

/// Appends what `fd` has to read now (without waiting); false at its end or on an error.
bool readAvailable(int fd, std::string& text, int waitMs)
{
    pollfd readable{fd, POLLIN, 0};
    while (poll(&readable, 1, waitMs) > 0) {
        char buffer[512];
        const ssize_t got = read(fd, buffer, sizeof buffer);
        if (got == 0 || (got < 0 && errno != EINTR))
            return false;
        if (got > 0)
            text.append(buffer, static_cast<std::size_t>(got));
        waitMs = 0;
    }
    return true;
}

/// Collects the helper's stderr until it exits; false (child killed and reaped) when it runs
/// longer than kMatReadTimeout.
bool waitForHelper(pid_t child, int stderrRead, int& status, std::string& message)
{
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kMatReadTimeout);
    bool open = true;
    while (true) {
        if (open)
            open = readAvailable(stderrRead, message, kHelperPollMs);
        else
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        const pid_t done = waitpid(child, &status, WNOHANG);
        if (done == child) {
            if (open)
                readAvailable(stderrRead, message, 0);
            return true;
        }
        if (done < 0 && errno != EINTR) {
            status = -1;
            return true;
        }
        if (std::chrono::steady_clock::now() > deadline) {
            kill(child, SIGKILL);
            while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
            }
            return false;
        }
    }
}

} // namespace

std::string matCopyHelperPath()
{
    const char* overridden = std::getenv("ARDRONE_MAT_COPY");
    if (overridden && *overridden)
        return overridden;
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec)
        return kMatCopyHelperName;
    return (self.parent_path() / kMatCopyHelperName).string();
}

std::string matKindName(MatKind kind)
{
    switch (kind) {
    case MatKind::Mat4Maybe:
        return "MAT v4";
    case MatKind::Mat5:
        return "MAT v5";
    case MatKind::Mat73:
        return "MAT v7.3 (HDF5)";
    }
    return "MAT";
}

namespace {

/// The helper's own line (after kMatCopyMessagePrefix), without what HDF5 printed before it.
std::string helperMessage(const std::string& text)
{
    const auto at = text.rfind(kMatCopyMessagePrefix);
    std::string message = at == std::string::npos
                              ? std::string()
                              : text.substr(at + std::strlen(kMatCopyMessagePrefix));
    message = message.substr(0, message.find_first_of("\r\n"));
    return message;
}

} // namespace

std::string copyToMat5InHelper(const std::string& path, MatKind kind)
{
    const std::string what = fileLabel(path) + " is a " + matKindName(kind) + " file";
    namespace fs = std::filesystem;
    const std::string helper = matCopyHelperPath();
    if (access(helper.c_str(), X_OK) != 0)
        throw InputError(fileLabel(path) + " cannot be read: the MAT reader helper '" + helper +
                         "' is missing (install it beside the program, or name it in "
                         "ARDRONE_MAT_COPY)");
    // "ardrone-mat-<pid>-<hex>.mat": a killed run's copy is removed by the next run.
    std::error_code ec;
    const fs::path folder = fs::temp_directory_path(ec);
    removeStaleTemporaries(folder.string(), kMatCopyTempPrefix);
    const std::string temp = (folder / (kMatCopyTempPrefix + temporarySuffix() + ".mat")).string();
    int stderrRead = -1;
    const pid_t child = spawnCopyHelper(helper, path, temp, stderrRead);
    int status = 0;
    std::string output;
    const bool finished = waitForHelper(child, stderrRead, status, output);
    close(stderrRead);
    if (finished && status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return temp;
    fs::remove(temp, ec);
    if (!finished)
        throw InputError(what + " that could not be read within " + formatNumber(kMatReadTimeout) +
                         " s: it is damaged");
    // The copy, not the file, hit the file size limit: not a damaged file.
    if (status >= 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ)
        throw InputError(fileLabel(path) + " cannot be read: its temporary copy in " +
                         folder.string() + " cannot be written (" + std::strerror(EFBIG) + ")");
    if (status >= 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
        throw InputError(what + " that needed more than " + std::to_string(kMatReadCpuSeconds) +
                         " s of processing to read: it is damaged");
    if (status >= 0 && WIFSIGNALED(status))
        throw InputError(what + " that crashed the " + (kind == MatKind::Mat73 ? "HDF5" : "MAT") +
                         " reader (signal " + std::to_string(WTERMSIG(status)) +
                         "): it is damaged");
    const std::string message = helperMessage(output);
    if (message.empty()) // not ardrone-mat-copy's own words: the helper, not the file, failed
        throw InputError(fileLabel(path) + " cannot be read: the MAT reader helper '" + helper +
                         "' failed" +
                         (status >= 0 && WIFEXITED(status)
                              ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                              : std::string()) +
                         " without saying why (is it ardrone-mat-copy? see ARDRONE_MAT_COPY)");
    if (status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == kMatCopyAboveLimit)
        throw InputError(fileLabel(path) + " is an intact " + matKindName(kind) + " file, but " +
                         message);
    throw InputError(what + ": " + message);
}

std::string writeMat73InHelper(const std::string& mat5, const std::string& to)
{
    const std::string helper = matCopyHelperPath();
    if (access(helper.c_str(), X_OK) != 0)
        return "the MAT helper '" + helper + "' is missing";
    int stderrRead = -1;
    const pid_t child = spawnCopyHelper(helper, mat5, to, stderrRead, true);
    int status = 0;
    std::string message;
    const bool finished = waitForHelper(child, stderrRead, status, message);
    close(stderrRead);
    if (finished && status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return {};
    if (!finished)
        return "the HDF5 writer did not finish within " + formatNumber(kMatReadTimeout) + " s";
    if (status >= 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ)
        return std::strerror(EFBIG);
    if (status >= 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
        return "the HDF5 writer needed more than " + std::to_string(kMatReadCpuSeconds) +
               " s of processing";
    if (status >= 0 && WIFSIGNALED(status))
        return "the HDF5 writer crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
    message = helperMessage(message);
    return message.empty() ? std::string("the HDF5 writer failed") : message;
}

void clearMatioLog()
{
    installLogOnce();
    logBuffer().clear();
}

std::string matioLog()
{
    return logBuffer();
}

void MatCloser::operator()(_mat_t* mat) const
{
    if (mat)
        Mat_Close(mat);
}

void VarFreer::operator()(matvar_t* var) const
{
    if (var)
        Mat_VarFree(var);
}

MatHandle openMatForReading(const std::string& path)
{
    clearMatioLog();
    MatHandle mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
    if (!mat) {
        const std::string why = matioLog();
        throw InputError(fileLabel(path) + " cannot be read as a MAT file" +
                         (why.empty() ? std::string() : " (matio: " + why + ")"));
    }
    return mat;
}

MatioLock::MatioLock()
{
    matioMutex().lock();
}

MatioLock::~MatioLock()
{
    matioMutex().unlock();
}

} // namespace ardrone::io::detail
