#pragma once
/// \file Opening a file the user named, for reading: one rule for every reader of the program.
/// Only a regular file is read (a FIFO would block in open, a device would be read forever, a
/// folder is not "empty"), and never more bytes than the reader's stated limit.
#include <cstdint>
#include <string>

namespace ardrone {

/// What a reader accepts: at most `maxBytes`; `kind` names such files in the limit's message
/// ("flight files", "workspace files").
struct InputFileLimit {
    std::uintmax_t maxBytes = 0;
    const char* kind = "input files";
};

/// "1.5 GB", "300 kB", "12 bytes".
std::string byteSizeText(std::uintmax_t bytes);

/// "file '/path/x.mat'" : the prefix of every message about a file.
std::string fileLabel(const std::string& path);

/// What a file of `mode` (stat's st_mode) is when it is not a regular file: "a folder", "a FIFO
/// (named pipe)", ...; empty for a regular file.
std::string kindOfMode(unsigned mode);

/// What `path` is when it is not a regular file ("a folder", "a FIFO (named pipe)", "a
/// character device", "a block device", "a socket"); empty for a regular file or no file.
std::string nonRegularKind(const std::string& path);

/// Checks that `path` is a readable, non-empty regular file within the limit and returns its
/// size. InputError, `label` first: "<label> does not exist", "<label> is a folder, not a file",
/// "<label> is a FIFO (named pipe), not a regular file (not read)", "<label> cannot be opened:
/// Permission denied", "<label> is empty (0 bytes)", "<label> is 300 MB, larger than the 256 MB
/// limit for flight files (not read)".
std::uintmax_t checkInputFile(const std::string& path, const std::string& label,
                              const InputFileLimit& limit);

/// The whole file, checked as above on the opened descriptor (open does not block on a FIFO
/// swapped in after the check) and read to at most the limit (a file that grows is refused).
std::string readInputFile(const std::string& path, const std::string& label,
                          const InputFileLimit& limit);

} // namespace ardrone
