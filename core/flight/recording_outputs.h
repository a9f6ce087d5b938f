#pragma once
/// \file The files of a recorded flight and the proof, before take-off, that every one of them
/// can be written: a flight that cannot keep its recording is not flown.
#include <string>
#include <vector>

namespace ardrone::flight {

/// BASE.csv, BASE-navdata.csv, BASE.mat, BASE-ticks.csv, BASE-timing.json.
std::vector<std::string> recordingOutputs(const std::string& base);

/// Each output is absent or a regular file (a folder, a device or a FIFO in the way is refused)
/// and a file can be created in its folder: the same temporary the atomic writer makes is
/// created and removed. InputError naming the first file that cannot be written.
void requireWritableOutputs(const std::string& base);

} // namespace ardrone::flight
