/// ardrone-mat-copy FROM TO [--v73]: copies the MAT file FROM into the MAT v5 (v7.3) file TO in a
/// process of its own, so that matio or HDF5 looping, crashing or exhausting memory on a damaged
/// file cannot take the workbench with it (core/flightdata/mat_file.cpp starts it and kills it
/// after a timeout). Exit 0 on success; 1 (damaged) or 3 (above a limit) with the reason as the
/// last line of stderr, after "ardrone-mat-copy: "; 2 on wrong usage.
#include "core/flightdata/mat_copy.h"
#include "core/flightdata/mat_file.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

/// Dies with the program that started it (a kill -9 of it must not leave a copy being written).
bool followParent()
{
    const char* parent = std::getenv(ardrone::io::detail::kMatCopyParentVariable);
    if (!parent)
        return true;
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    return std::strtol(parent, nullptr, 10) == long(getppid()); // gone before the prctl
}

/// Processing time, not wall time, decides "damaged": a busy machine only slows a good file.
void limitProcessingTime()
{
    const rlim_t seconds = ardrone::io::detail::kMatReadCpuSeconds;
    const rlimit limit{seconds, seconds + 1}; // SIGXCPU at the soft limit, SIGKILL at the hard
    setrlimit(RLIMIT_CPU, &limit);
}

} // namespace

int main(int argc, char** argv)
{
    using namespace ardrone::io::detail;
    const bool toMat73 = argc == 4 && std::string(argv[3]) == kMatCopyTo73Flag;
    if (argc != 3 && !toMat73) {
        std::fputs("usage: ardrone-mat-copy FROM TO [--v73]\n", stderr);
        return 2;
    }
    if (!followParent())
        return 1;
    limitProcessingTime();
    silenceHdf5ErrorStack();
    const MatCopyResult result = copyToMat5(argv[1], argv[2], toMat73);
    if (result.error.empty())
        return 0;
    std::fprintf(stderr, "\n%s%s\n", kMatCopyMessagePrefix, result.error.c_str());
    return result.aboveLimit ? kMatCopyAboveLimit : 1;
}
