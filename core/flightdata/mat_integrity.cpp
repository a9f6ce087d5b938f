// The zlib streams of a MAT v5 file's compressed variables, checked whole (mat_file.h): matio
// inflates only the bytes it needs and never reaches the stream's Adler-32 check, so a flipped
// bit would be read as data (heights of 4.4e303 m, runs of zeros).
#include "core/common/error.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/mat_file.h"

#include <zlib.h>

#include <array>
#include <istream>
#include <string>
#include <vector>

namespace ardrone::io::detail {

namespace {

constexpr std::size_t kChunkBytes = 1 << 16;
constexpr std::uint32_t kMiMatrixType = 14;
/// Inflated bytes checked at most: a variable beyond this is refused for its declared size.
constexpr std::uintmax_t kMaxInflatedBytes = kMaxVariableBytes + (64u << 20);

/// Ends the inflate state whatever happens.
struct Inflater {
    z_stream stream{};
    bool ready = false;
    Inflater() { ready = inflateInit(&stream) == Z_OK; }
    ~Inflater()
    {
        if (ready)
            inflateEnd(&stream);
    }
    Inflater(const Inflater&) = delete;
    Inflater& operator=(const Inflater&) = delete;
};

std::uint32_t word(const unsigned char* p, bool bigEndian)
{
    return bigEndian ? (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
                           (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3])
                     : (std::uint32_t(p[3]) << 24) | (std::uint32_t(p[2]) << 16) |
                           (std::uint32_t(p[1]) << 8) | std::uint32_t(p[0]);
}

} // namespace

void checkCompressedVariable(const std::string& path, std::istream& in, std::uintmax_t offset,
                             std::uint32_t bytes, bool bigEndian, int index)
{
    const std::string where = fileLabel(path) + " is damaged: compressed variable " +
                              std::to_string(index) + " (at byte " + std::to_string(offset) + ")";
    Inflater inflater;
    if (!inflater.ready)
        throw InputError(fileLabel(path) + " cannot be checked: zlib does not start");
    in.clear();
    in.seekg(static_cast<std::streamoff>(offset + 8));
    std::vector<unsigned char> input(kChunkBytes), output(kChunkBytes);
    std::array<unsigned char, 8> tag{};
    std::uintmax_t inflated = 0, left = bytes;
    int status = Z_OK;
    while (status != Z_STREAM_END) {
        if (inflater.stream.avail_in == 0) {
            if (left == 0)
                throw InputError(where + " ends before its zlib stream does (truncated)");
            const std::size_t take = left < kChunkBytes ? std::size_t(left) : kChunkBytes;
            in.read(reinterpret_cast<char*>(input.data()), std::streamsize(take));
            if (std::size_t(in.gcount()) != take)
                throw InputError(where + " cannot be read");
            left -= take;
            inflater.stream.next_in = input.data();
            inflater.stream.avail_in = uInt(take);
        }
        inflater.stream.next_out = output.data();
        inflater.stream.avail_out = uInt(output.size());
        status = inflate(&inflater.stream, Z_NO_FLUSH);
        if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR)
            throw InputError(where + " fails zlib's check (" +
                             (inflater.stream.msg ? inflater.stream.msg
                                                  : "zlib error " + std::to_string(status)) +
                             ")");
        const std::size_t got = output.size() - inflater.stream.avail_out;
        for (std::size_t i = 0; i < got && inflated + i < tag.size(); ++i)
            tag[std::size_t(inflated + i)] = output[i];
        inflated += got;
        if (inflated > kMaxInflatedBytes)
            return; // refused for its declared size by the reader (mat_copy.h)
    }
    if (left > 0 || inflater.stream.avail_in > 0)
        throw InputError(where + " has " + std::to_string(left + inflater.stream.avail_in) +
                         " bytes after the end of its zlib stream");
    // Only the type: matio declares a compressed struct a few bytes longer than it writes.
    const std::uint32_t type = word(tag.data(), bigEndian);
    if (inflated < tag.size() || type != kMiMatrixType)
        throw InputError(where + " inflates to " + std::to_string(inflated) +
                         " bytes that are not a variable (element type " + std::to_string(type) +
                         ")");
}

} // namespace ardrone::io::detail
