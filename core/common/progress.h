#pragma once
#include <functional>
#include <stdexcept>

namespace ardrone {

/// Progress report for long work: called with (done, total); return false to cancel.
using ProgressCallback = std::function<bool(int done, int total)>;

/// Thrown by long computations when the progress callback asked to stop. A std::exception, so
/// a catch-all (std::exception) handler sees it too.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

} // namespace ardrone
