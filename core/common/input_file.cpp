#include "core/common/input_file.h"

#include "core/common/error.h"
#include "core/common/format.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ardrone {

namespace {

/// The checks of checkInputFile on a stat result; returns the size.
std::uintmax_t checkStatus(const struct stat& status, const std::string& label,
                           const InputFileLimit& limit)
{
    const std::string kind = kindOfMode(status.st_mode);
    if (kind == "a folder")
        throw InputError(label + " is a folder, not a file");
    if (!kind.empty())
        throw InputError(label + " is " + kind + ", not a regular file (not read)");
    const auto size = static_cast<std::uintmax_t>(status.st_size);
    if (size == 0)
        throw InputError(label + " is empty (0 bytes)");
    if (size > limit.maxBytes)
        throw InputError(label + " is " + byteSizeText(size) + ", larger than the " +
                         byteSizeText(limit.maxBytes) + " limit for " + limit.kind + " (not read)");
    return size;
}

[[noreturn]] void refuseOpen(const std::string& label, int error)
{
    if (error == ENOENT || error == ENOTDIR)
        throw InputError(label + " does not exist");
    throw InputError(label + " cannot be opened: " + std::strerror(error));
}

/// Closes a descriptor on every exit path.
struct Descriptor {
    int fd = -1;
    ~Descriptor()
    {
        if (fd >= 0)
            close(fd);
    }
};

} // namespace

std::string kindOfMode(unsigned mode)
{
    if (S_ISREG(mode))
        return {};
    if (S_ISDIR(mode))
        return "a folder";
    if (S_ISFIFO(mode))
        return "a FIFO (named pipe)";
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISSOCK(mode))
        return "a socket";
    return "not a regular file";
}

std::string byteSizeText(std::uintmax_t bytes)
{
    const double value = static_cast<double>(bytes);
    if (bytes >= 1000ull * 1000 * 1000)
        return formatNumber(value / 1e9, 3) + " GB";
    if (bytes >= 1000ull * 1000)
        return formatNumber(value / 1e6, 3) + " MB";
    if (bytes >= 1000ull)
        return formatNumber(value / 1e3, 3) + " kB";
    return std::to_string(bytes) + " bytes";
}

std::string nonRegularKind(const std::string& path)
{
    struct stat status {};
    if (stat(path.c_str(), &status) != 0)
        return {};
    return kindOfMode(status.st_mode);
}

std::uintmax_t checkInputFile(const std::string& path, const std::string& label,
                              const InputFileLimit& limit)
{
    if (path.empty())
        throw InputError("no file name given");
    struct stat status {};
    if (stat(path.c_str(), &status) != 0)
        refuseOpen(label, errno);
    const std::uintmax_t size = checkStatus(status, label, limit);
    if (access(path.c_str(), R_OK) != 0)
        refuseOpen(label, errno);
    return size;
}

std::string readInputFile(const std::string& path, const std::string& label,
                          const InputFileLimit& limit)
{
    checkInputFile(path, label, limit);
    // O_NONBLOCK: a FIFO put in place after the check does not block the open.
    Descriptor file;
    file.fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (file.fd < 0)
        refuseOpen(label, errno);
    struct stat status {};
    if (fstat(file.fd, &status) != 0)
        refuseOpen(label, errno);
    const std::uintmax_t size = checkStatus(status, label, limit);
    // One byte beyond the stated size: does the file end where stat said?
    std::string text(static_cast<std::size_t>(size) + 1, '\0');
    std::size_t got = 0;
    while (true) {
        if (got == text.size()) {
            if (text.size() > limit.maxBytes)
                throw InputError(label + " grew beyond the " + byteSizeText(limit.maxBytes) +
                                 " limit for " + limit.kind + " while being read (not read)");
            text.resize(static_cast<std::size_t>(
                std::min<std::uintmax_t>(2 * text.size(), limit.maxBytes + 1)));
        }
        const ssize_t n = read(file.fd, text.data() + got, text.size() - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw InputError(label + " cannot be read: " + std::strerror(errno));
        if (n == 0)
            break;
        got += static_cast<std::size_t>(n);
    }
    text.resize(got);
    if (text.empty())
        throw InputError(label + " is empty (0 bytes)");
    return text;
}

std::string fileLabel(const std::string& path)
{
    return "file '" + path + "'";
}

} // namespace ardrone
