/// ardrone-mat-copy FROM TO [--v73]: copies the MAT file FROM into the MAT v5 (v7.3) file TO in a
/// process of its own, so that matio or HDF5 looping, crashing or exhausting memory on a damaged
/// file cannot take the workbench with it (core/io/mat_file.cpp starts it and kills it after a
/// timeout). Exit 0 on success; 1 with the reason on stderr; 2 on wrong usage.
#include "core/io/mat_copy.h"
#include "core/io/mat_file.h"

#include <signal.h>
#include <sys/prctl.h>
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

} // namespace

int main(int argc, char** argv)
{
    const bool toMat73 = argc == 4 && std::string(argv[3]) == ardrone::io::detail::kMatCopyTo73Flag;
    if (argc != 3 && !toMat73) {
        std::fputs("usage: ardrone-mat-copy FROM TO [--v73]\n", stderr);
        return 2;
    }
    if (!followParent())
        return 1;
    const std::string error = ardrone::io::detail::copyToMat5(argv[1], argv[2], toMat73);
    if (error.empty())
        return 0;
    std::fputs(error.c_str(), stderr);
    return 1;
}
