#pragma once
/// \file The copy that the helper program ardrone-mat-copy runs (core/tools/mat_copy_main.cpp):
/// every top-level variable of a MAT file (v4, v5 or v7.3) into a new MAT v5 file, with the
/// declared sizes checked before any data are read.
#include <string>

namespace ardrone::io::detail {

struct MatCopyResult {
    /// Without the file name, empty on success: "variable 'x' declares 800 MB of data, above
    /// the 268 MB limit per variable (not read)".
    std::string error;
    bool aboveLimit = false; ///< the file is readable but declares more than a stated limit
};

/// Copies `from` into the MAT v5 (or, `toMat73`, v7.3) file `to`, refusing a variable above
/// kMaxVariableBytes or kMaxFlightSamples before its data are read. A v7.3 copy is read back:
/// HDF5 does not report every failed write.
MatCopyResult copyToMat5(const std::string& from, const std::string& to, bool toMat73 = false);

} // namespace ardrone::io::detail
