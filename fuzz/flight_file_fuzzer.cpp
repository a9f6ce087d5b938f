// libFuzzer target for the flight-file loaders: the input bytes become a file on disk (matio
// reads files only), then listMatVariables, both readFlightFile overloads and readFlightCsv run
// on it. InputError is the expected answer to bad bytes; anything else (a crash, a sanitizer
// report, another exception) is a finding.
#include "core/common/error.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

const std::string& scratchPath()
{
    static const std::string path =
        "/tmp/ardrone-fuzz-flight-" + std::to_string(static_cast<long>(getpid())) + ".mat";
    return path;
}

template <typename F> void expectInputErrorOnly(F&& f)
{
    try {
        f();
    } catch (const ardrone::InputError&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    {
        std::ofstream out(scratchPath(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    using namespace ardrone::io;
    expectInputErrorOnly([] { (void)listMatVariables(scratchPath()); });
    expectInputErrorOnly([] {
        const FlightRecord record = readFlightFile(scratchPath());
        (void)detectFlightWindow(record);
    });
    expectInputErrorOnly([] {
        SignalSelection selection;
        selection.time = parseSignalRef("t");
        selection.height = parseSignalRef("data:2");
        (void)readFlightFile(scratchPath(), selection);
    });
    expectInputErrorOnly([] {
        SignalSelection selection;
        selection.height = parseSignalRef("states.signals.values:9");
        selection.sampleTime = 0.065;
        (void)readFlightFile(scratchPath(), selection);
    });
    expectInputErrorOnly([] {
        const FlightRecord record = readFlightCsv(scratchPath());
        (void)detectFlightWindow(record);
    });
    std::remove(scratchPath().c_str());
    return 0;
}
