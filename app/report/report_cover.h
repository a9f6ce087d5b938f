#pragma once
/// \file The course's cover page in front of the report (`report --cover FILE.pdf`): the first
/// page of the given PDF, copied with qpdf (Debian libqpdf-dev) as it is, text and all.
#include <string>

namespace ardrone::report {

/// Largest cover file read [bytes] (a cover page is tens of kB).
constexpr long long kMaxCoverBytes = 64LL * 1024 * 1024;

/// InputError naming `path` ("--cover FILE") unless it is a readable PDF file of at most
/// kMaxCoverBytes with at least one page.
void checkCover(const std::string& path);

/// Writes `to`: the first page of `cover`, then every page of `body`. InputError naming the file
/// that cannot be read or written.
void prependCover(const std::string& cover, const std::string& body, const std::string& to);

} // namespace ardrone::report
