#include "core/flight/recording_outputs.h"

#include "core/io/output_file.h"

namespace ardrone::flight {

std::vector<std::string> recordingOutputs(const std::string& base)
{
    return {base + ".csv", base + "-navdata.csv", base + ".mat", base + "-ticks.csv",
            base + "-timing.json"};
}

void requireWritableOutputs(const std::string& base)
{
    for (const std::string& path : recordingOutputs(base)) {
        const io::AtomicFile probe(path); // checks the target, creates the temporary
    }                                     // and removes it again, uncommitted
}

} // namespace ardrone::flight
