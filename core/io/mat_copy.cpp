#include "core/io/mat_copy.h"

#include "core/io/flight_file.h"
#include "core/io/mat_file.h"

#include <matio.h>

#include <vector>

namespace ardrone::io::detail {

std::string copyToMat5(const std::string& from, const std::string& to)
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
        if (declaredBytes(info.get()) > kMaxVariableBytes)
            return "variable '" + std::string(info->name ? info->name : "?") + "' declares " +
                   byteSizeText(declaredBytes(info.get())) + " of data, above the " +
                   byteSizeText(kMaxVariableBytes) + " limit (not read)";
        names.push_back(info->name ? info->name : "");
    }
    if (names.size() > kMaxVariables)
        return "it holds more than " + std::to_string(kMaxVariables) + " variables (damaged?)";
    if (names.empty() && !matioLog().empty())
        return "it cannot be read, it is truncated or damaged (matio: " + matioLog() + ")";
    MatHandle out(Mat_CreateVer(to.c_str(), nullptr, MAT_FT_MAT5));
    if (!out)
        return "no temporary file can be created for it";
    for (const std::string& name : names) {
        VarHandle var(Mat_VarRead(in.get(), name.c_str()));
        if (!var)
            return "variable '" + name + "' cannot be read; the file is truncated or damaged" +
                   (matioLog().empty() ? "" : " (matio: " + matioLog() + ")");
        if (Mat_VarWrite(out.get(), var.get(), MAT_COMPRESSION_NONE) != 0)
            return "variable '" + name + "' cannot be copied (disk full?)";
    }
    return {};
}

} // namespace ardrone::io::detail
