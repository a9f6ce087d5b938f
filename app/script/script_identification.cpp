// TEMPORARY STUB (lead's worktree only; replaced by the helper's file at merge).
#include "app/script/script_identification.h"

namespace ardrone::script {

void writeIdentification(ScriptText& out, const IdentificationExport& input)
{
    out.section("3.3", "Identification");
    out.comment("identification: not exported yet (" + std::to_string(input.flights.size()) +
                " flights, structure " + input.structure + ")");
    for (const IdentificationFlight& f : input.flights)
        out.comment(f.relativePath + " window " + std::to_string(f.windowStart) + ":" +
                    std::to_string(f.windowEnd));
}

const std::vector<FunctionFile>& identificationFunctionFiles()
{
    static const std::vector<FunctionFile> none;
    return none;
}

} // namespace ardrone::script
