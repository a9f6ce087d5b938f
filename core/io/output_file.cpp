#include "core/io/output_file.h"

#include "core/common/error.h"
#include "core/common/input_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

namespace ardrone::io {

namespace fs = std::filesystem;

namespace {

/// The pid at the start of `tail` ("1234-89abcdef..."), or 0.
long leadingPid(const std::string& tail)
{
    char* end = nullptr;
    const long pid = std::strtol(tail.c_str(), &end, 10);
    return end != tail.c_str() && *end == '-' && pid > 0 ? pid : 0;
}

} // namespace

std::string writeFailureReason(const std::string& writtenPath)
{
    struct statvfs disk {};
    const std::string folder = fs::path(writtenPath).parent_path().string();
    if (::statvfs(folder.empty() ? "." : folder.c_str(), &disk) == 0 && disk.f_bavail == 0)
        return std::strerror(ENOSPC);
    struct rlimit limit {};
    struct stat info {};
    if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        ::stat(writtenPath.c_str(), &info) == 0 &&
        rlim_t(info.st_size) + (1u << 20) >= limit.rlim_cur)
        return std::strerror(EFBIG);
    return "the library could not write it (disk full?)";
}

bool FdOutputBuffer::drain()
{
    const char* at = pbase();
    while (at < pptr() && m_error == 0) {
        const ssize_t wrote = ::write(m_fd, at, std::size_t(pptr() - at));
        if (wrote < 0 && errno == EINTR)
            continue;
        if (wrote <= 0)
            m_error = wrote < 0 ? errno : EIO;
        else
            at += wrote;
    }
    setp(m_buffer, m_buffer + sizeof m_buffer);
    return m_error == 0;
}

FdOutputBuffer::int_type FdOutputBuffer::overflow(int_type c)
{
    if (!drain())
        return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(c);
        pbump(1);
        if (c == '\n' && m_lineBuffered)
            drain();
    }
    return m_error == 0 ? traits_type::not_eof(c) : traits_type::eof();
}

std::streamsize FdOutputBuffer::xsputn(const char* text, std::streamsize count)
{
    std::streamsize done = 0;
    while (done < count && m_error == 0) {
        const std::streamsize room = epptr() - pptr();
        const std::streamsize part = std::min(room, count - done);
        std::memcpy(pptr(), text + done, std::size_t(part));
        pbump(int(part));
        done += part;
        if (pptr() == epptr())
            drain();
    }
    // Line buffered: what ends in a newline leaves now.
    if (m_lineBuffered && m_error == 0 && count > 0 && std::memchr(text, '\n', std::size_t(count)))
        drain();
    return m_error == 0 ? count : 0;
}

int FdOutputBuffer::sync()
{
    return drain() ? 0 : -1;
}

std::string replaceablePath(const std::string& path)
{
    if (path.empty())
        throw InputError("cannot write a file with an empty name");
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        return path; // new (a dangling link is replaced by the file)
    if (!S_ISREG(info.st_mode))
        throw InputError("cannot write " + fileLabel(path) + ": it is " + kindOfMode(info.st_mode) +
                         ", not a regular file (it is not replaced)");
    std::error_code ec;
    if (fs::is_symlink(path, ec)) {
        const fs::path resolved = fs::canonical(path, ec);
        if (!ec)
            return resolved.string();
    }
    return path;
}

std::string temporarySuffix()
{
    std::random_device device;
    char suffix[40];
    std::snprintf(suffix, sizeof suffix, "%ld-%08x", static_cast<long>(getpid()),
                  static_cast<unsigned>(device()));
    return suffix;
}

bool processIsGone(long pid)
{
    return pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
}

int removeStaleTemporaries(const std::string& folder, const std::string& prefix)
{
    std::error_code ec;
    int removed = 0;
    for (fs::directory_iterator it(folder.empty() ? "." : folder, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.compare(0, prefix.size(), prefix) != 0)
            continue;
        if (!processIsGone(leadingPid(name.substr(prefix.size()))))
            continue;
        std::error_code removeError;
        if (fs::remove_all(it->path(), removeError) > 0)
            ++removed;
    }
    return removed;
}

AtomicFile::AtomicFile(const std::string& target)
    : m_label(fileLabel(target)), m_target(replaceablePath(target))
{
    const fs::path path(m_target);
    const std::string folder = path.parent_path().string();
    const std::string prefix = "." + path.filename().string() + ".tmp-";
    removeStaleTemporaries(folder, prefix);
    m_temp = (path.parent_path() / (prefix + temporarySuffix())).string();
    m_fd = ::open(m_temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (m_fd < 0)
        throw InputError("cannot write " + m_label + ": no file can be created in its folder (" +
                         std::strerror(errno) + ")");
    m_buffer = new FdOutputBuffer(m_fd, false);
    m_stream.rdbuf(m_buffer);
}

AtomicFile::~AtomicFile()
{
    delete m_buffer;
    if (m_fd >= 0)
        ::close(m_fd);
    if (!m_committed)
        ::unlink(m_temp.c_str());
}

void AtomicFile::commit()
{
    m_stream.flush();
    int error = m_buffer->error();
    // A library that wrote by name replaced the contents; this descriptor still names the file.
    const int fd = ::open(m_temp.c_str(), O_RDONLY | O_CLOEXEC);
    if (error == 0 && (fd < 0 || ::fsync(fd) != 0))
        error = errno;
    if (fd >= 0)
        ::close(fd);
    if (error == 0 && ::close(m_fd) != 0)
        error = errno;
    m_fd = -1;
    if (error == 0 && ::rename(m_temp.c_str(), m_target.c_str()) != 0)
        error = errno;
    if (error != 0)
        throw InputError("cannot write " + m_label + ": " + std::strerror(error));
    m_committed = true;
}

void writeFileAtomically(const std::string& path, std::string_view text)
{
    AtomicFile file(path);
    file.write(text);
    file.commit();
}

FolderLock::FolderLock(const std::string& folder, const std::string& name, const std::string& what)
    : m_path((fs::path(folder) / ("." + name + ".lock")).string())
{
    // The file may be unlinked by the holder between open and flock: retry until the locked
    // file is the one the name points to.
    for (int attempt = 0; attempt < 100; ++attempt) {
        m_fd = ::open(m_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (m_fd < 0)
            throw InputError(what + ": cannot create files there (" + std::strerror(errno) + ")");
        if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
            char pid[32] = {};
            const ssize_t got = ::pread(m_fd, pid, sizeof pid - 1, 0);
            ::close(m_fd);
            m_fd = -1;
            throw InputError(what + ": another run is writing there" +
                             (got > 0 ? " (pid " + std::string(pid, std::size_t(got)) + ")" : "") +
                             "; wait for it or choose another folder");
        }
        struct stat held {
        }, named{};
        if (::fstat(m_fd, &held) == 0 && ::stat(m_path.c_str(), &named) == 0 &&
            held.st_ino == named.st_ino && held.st_dev == named.st_dev)
            break;
        ::close(m_fd);
        m_fd = -1;
    }
    if (m_fd < 0)
        throw InputError(what + ": its lock file " + m_path + " keeps changing");
    const std::string pid = std::to_string(getpid());
    if (::ftruncate(m_fd, 0) != 0 || ::pwrite(m_fd, pid.data(), pid.size(), 0) < 0) {
        // The pid is only informative.
    }
}

FolderLock::~FolderLock()
{
    if (m_fd < 0)
        return;
    ::unlink(m_path.c_str());
    ::close(m_fd);
}

} // namespace ardrone::io
