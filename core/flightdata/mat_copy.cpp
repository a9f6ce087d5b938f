#include "core/flightdata/mat_copy.h"

#include "core/flightdata/flight_file.h"
#include "core/flightdata/mat_file.h"

#include <matio.h>

#include <vector>

namespace ardrone::io::detail {

namespace {

/// Why `info` may not be read, or empty.
std::string limitProblem(matvar_t* info)
{
    const std::string name = info->name ? info->name : "?";
    const std::uintmax_t bytes = declaredBytes(info);
    if (bytes > kMaxVariableBytes)
        return "variable '" + name + "' declares " + byteSizeText(bytes) + " of data, above the " +
               byteSizeText(kMaxVariableBytes) + " limit per variable (not read)";
    const std::size_t samples = declaredSamples(info);
    if (samples > kMaxFlightSamples)
        return "variable '" + name + "' declares " + std::to_string(samples) +
               " samples, above the limit of " + std::to_string(kMaxFlightSamples) +
               " samples per flight (not read)";
    return {};
}

/// Every variable of the written `to` reads back (a v7.3 file cut short by a full disk).
std::string readBack(const std::string& to, const std::vector<std::string>& names)
{
    MatHandle written(Mat_Open(to.c_str(), MAT_ACC_RDONLY));
    if (!written)
        return "the written file cannot be opened again (disk full?)";
    for (const std::string& name : names)
        if (!VarHandle(Mat_VarRead(written.get(), name.c_str())))
            return "variable '" + name + "' does not read back (disk full?)";
    return {};
}

std::string copyVariables(const std::string& from, const std::string& to, bool toMat73,
                          bool& aboveLimit)
{
    clearMatioLog();
    MatHandle in(Mat_Open(from.c_str(), MAT_ACC_RDONLY));
    if (!in)
        return "matio cannot open it" + (matioLog().empty() ? "" : ": " + matioLog());
    std::vector<std::string> names;
    while (names.size() <= kMaxVariables) {
        VarHandle info(Mat_VarReadNextInfo(in.get()));
        if (!info)
            break;
        const std::string problem = limitProblem(info.get());
        if (!problem.empty()) {
            aboveLimit = true;
            return problem;
        }
        names.push_back(info->name ? info->name : "");
    }
    if (names.size() > kMaxVariables)
        return "it holds more than " + std::to_string(kMaxVariables) + " variables (damaged?)";
    if (names.empty() && !matioLog().empty())
        return "it cannot be read, it is truncated or damaged (matio: " + matioLog() + ")";
    MatHandle out(Mat_CreateVer(to.c_str(), nullptr, toMat73 ? MAT_FT_MAT73 : MAT_FT_MAT5));
    if (!out)
        return toMat73 ? "matio cannot create it" : "no temporary file can be created for it";
    for (const std::string& name : names) {
        VarHandle var(Mat_VarRead(in.get(), name.c_str()));
        if (!var)
            return "variable '" + name + "' cannot be read; the file is truncated or damaged" +
                   (matioLog().empty() ? "" : " (matio: " + matioLog() + ")");
        if (Mat_VarWrite(out.get(), var.get(), MAT_COMPRESSION_NONE) != 0)
            return "variable '" + name + "' cannot be copied (disk full?)";
    }
    if (Mat_Close(out.release()) != 0)
        return "it cannot be closed (disk full?)";
    return toMat73 ? readBack(to, names) : std::string();
}

} // namespace

MatCopyResult copyToMat5(const std::string& from, const std::string& to, bool toMat73)
{
    MatCopyResult result;
    result.error = copyVariables(from, to, toMat73, result.aboveLimit);
    return result;
}

} // namespace ardrone::io::detail
