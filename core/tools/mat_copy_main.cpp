/// ardrone-mat-copy FROM TO: copies the MAT file FROM into the MAT v5 file TO in a process of its
/// own, so that matio or HDF5 looping, crashing or exhausting memory on a damaged file cannot
/// take the workbench with it (core/io/mat_file.cpp starts it and kills it after a timeout).
/// Exit 0 on success; 1 with the reason on stderr; 2 on wrong usage.
#include "core/io/mat_copy.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fputs("usage: ardrone-mat-copy FROM TO\n", stderr);
        return 2;
    }
    const std::string error = ardrone::io::detail::copyToMat5(argv[1], argv[2]);
    if (error.empty())
        return 0;
    std::fputs(error.c_str(), stderr);
    return 1;
}
