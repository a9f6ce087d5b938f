#pragma once
/// \file The copy that the helper program ardrone-mat-copy runs (core/tools/mat_copy_main.cpp):
/// every top-level variable of a MAT file (v4, v5 or v7.3) into a new MAT v5 file, with the
/// declared sizes checked before any data are read.
#include <string>

namespace ardrone::io::detail {

/// Copies `from` into the MAT v5 (or, `toMat73`, v7.3) file `to`; returns an error text without
/// the file name (empty: success), e.g. "variable 'x' declares 800 MB of data, above the 537 MB
/// limit (not read)". A v7.3 copy is read back: HDF5 does not report every failed write.
std::string copyToMat5(const std::string& from, const std::string& to, bool toMat73 = false);

} // namespace ardrone::io::detail
