#pragma once
/// \file The one rule for every file the program writes: it appears whole or not at all.
/// The bytes go to a temporary ".<name>.tmp-<pid>-<8 hex>" in the target's folder, are checked,
/// fsync'ed and renamed over the target; the temporary is removed on every exit path, and the
/// next writer of the same target removes the ones whose process is gone (a kill -9). A target
/// that exists and is not a regular file (a folder, a device, a FIFO) is refused, never
/// replaced. Errors are InputError naming the file and the system's reason, one line:
/// "cannot write file 'x.csv': No space left on device".
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>

namespace ardrone::io {

/// A stream buffer writing to a file descriptor, in 64 KiB blocks or line by line (a live
/// command's output shows at once). The first failed write is kept (error()); later output is
/// dropped.
class FdOutputBuffer : public std::streambuf {
public:
    FdOutputBuffer(int fd, bool lineBuffered) : m_fd(fd), m_lineBuffered(lineBuffered)
    {
        setp(m_buffer, m_buffer + sizeof m_buffer);
    }
    ~FdOutputBuffer() override { sync(); }
    FdOutputBuffer(const FdOutputBuffer&) = delete;
    FdOutputBuffer& operator=(const FdOutputBuffer&) = delete;
    /// errno of the first failed write (0: none).
    int error() const { return m_error; }

protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* text, std::streamsize count) override;
    int sync() override;

private:
    bool drain();
    int m_fd;
    bool m_lineBuffered;
    int m_error = 0;
    char m_buffer[65536];
};

/// Refuses (InputError naming it) a `path` that exists and is not a regular file; returns the
/// path to write: `path`, or the file a symbolic link names (the link stays).
std::string replaceablePath(const std::string& path);

/// One output file in the making (see the file comment).
class AtomicFile {
public:
    /// Checks the target, removes its stale temporaries and creates the temporary.
    explicit AtomicFile(const std::string& target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// The temporary, for a library that writes by name (matio): it then owns the contents.
    const std::string& tempPath() const { return m_temp; }
    /// Buffered output into the temporary; errors surface in commit().
    std::ostream& stream() { return m_stream; }
    void write(std::string_view bytes)
    {
        m_stream.write(bytes.data(), std::streamsize(bytes.size()));
    }
    /// Flushes, checks every write, fsyncs and renames over the target (InputError on failure;
    /// the target is then untouched).
    void commit();

private:
    std::string m_label; ///< "file '<target>'"
    std::string m_target;
    std::string m_temp;
    int m_fd = -1;
    FdOutputBuffer* m_buffer = nullptr;
    std::ostream m_stream{nullptr};
    bool m_committed = false;
};

/// `text` as the whole new content of `path` (AtomicFile).
void writeFileAtomically(const std::string& path, std::string_view text);

/// "<pid>-<8 random hex>": the tail of every temporary name, so that a later run can tell
/// whether its writer is still alive.
std::string temporarySuffix();
/// True when no process `pid` exists (kill(pid, 0) says ESRCH).
bool processIsGone(long pid);
/// Removes the entries of `folder` named `prefix` + "<pid>-..." whose process is gone (files
/// and folders, recursively). Returns how many were removed.
int removeStaleTemporaries(const std::string& folder, const std::string& prefix);

/// An exclusive lock on `folder` (flock on "<folder>/.<name>.lock", released when the process
/// ends, even by kill -9). Throws InputError when another process holds it.
class FolderLock {
public:
    FolderLock(const std::string& folder, const std::string& name, const std::string& what);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    std::string m_path;
    int m_fd = -1;
};

/// Why a library (matio, HDF5) that does not report errno failed to write `writtenPath`:
/// "No space left on device" (its file system is full), "File too large" (the process's file
/// size limit is reached) or "the library could not write it".
std::string writeFailureReason(const std::string& writtenPath);

} // namespace ardrone::io
