#include "app/cli/quiet_output.h"

#include "core/flightdata/mat_file.h"

#include <QtGlobal>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace ardrone::cli {

namespace {

void dropRoutineMessages(QtMsgType type, const QMessageLogContext&, const QString& text)
{
    if (type != QtCriticalMsg && type != QtFatalMsg)
        return;
    std::string line = text.toStdString();
    for (char& c : line)
        if (c == '\n' || c == '\r')
            c = ' ';
    std::fprintf(stderr, "ardrone-lab: %s\n", line.c_str());
    if (type == QtFatalMsg)
        std::abort();
}

} // namespace

void quietLibraryOutput()
{
    io::detail::silenceHdf5ErrorStack();
    const char* keep = std::getenv("ARDRONE_QT_MESSAGES");
    if (keep && std::strcmp(keep, "1") == 0)
        return;
    qInstallMessageHandler(&dropRoutineMessages);
}

} // namespace ardrone::cli
