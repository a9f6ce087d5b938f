/// ardrone-mat-copy FROM TO: copies the MAT file FROM into the MAT v5 file TO in a process of its
/// own, so that matio or HDF5 looping, crashing or exhausting memory on a damaged file cannot
/// take the workbench with it (core/io/mat_file.cpp starts it and kills it after a timeout).
/// Exit 0 on success; 1 (damaged) or 3 (above a limit) with the reason as the last line of stderr,
/// after "ardrone-mat-copy: "; 2 on wrong usage.
#include "core/io/mat_copy.h"
#include "core/io/mat_file.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fputs("usage: ardrone-mat-copy FROM TO\n", stderr);
        return 2;
    }
    using namespace ardrone::io::detail;
    silenceHdf5ErrorStack();
    const MatCopyResult result = copyToMat5(argv[1], argv[2]);
    if (result.error.empty())
        return 0;
    std::fprintf(stderr, "\n%s%s\n", kMatCopyMessagePrefix, result.error.c_str());
    return result.aboveLimit ? kMatCopyAboveLimit : 1;
}
