// ardrone-lab: the workbench window, or with a COMMAND the same computations headless.
#include "app/cli/commands.h"
#include "app/cli/quiet_output.h"
#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"

#include "core/io/output_file.h"

#include <QApplication>
#include <QTimer>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

bool displayAvailable()
{
    return std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY") ||
           std::getenv("QT_QPA_PLATFORM");
}

/// `ardrone-lab lab.ardrone-lab.json` (a double-click in the file manager) opens the workspace.
bool isWorkspaceArgument(const char* argument)
{
    const std::string text(argument);
    const std::string suffix = ".json";
    return text.size() > suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool argumentsAskForPlatform(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "-platform") == 0)
            return true;
    return false;
}

/// Writes `text` to stdout: exit 0, or 2 with one line when it did not get there.
int printText(const std::string& text)
{
    ardrone::io::FdOutputBuffer buffer(STDOUT_FILENO, false);
    std::ostream out(&buffer);
    out << text;
    const std::string failure = ardrone::cli::outputFailure(out);
    if (failure.empty())
        return 0;
    std::cerr << "ardrone-lab: cannot write to stdout: " << failure << "\n";
    return ardrone::cli::kExitBadInput;
}

} // namespace

int main(int argc, char** argv)
{
    using namespace ardrone::cli;
    const char* workspaceFile = argc > 1 && isWorkspaceArgument(argv[1]) ? argv[1] : nullptr;
    if (argc > 1 && argv[1][0] != '-' && !workspaceFile) {
        const Command* command = findCommand(argv[1]);
        if (!command) {
            std::cerr << "ardrone-lab: unknown command '" << argv[1]
                      << "' (see ardrone-lab --help)\n";
            return kExitBadInput;
        }
        ardrone::cli::quietLibraryOutput();
        // Line by line on a terminal (a live flight's progress), in blocks otherwise.
        ardrone::io::FdOutputBuffer buffer(STDOUT_FILENO, isatty(STDOUT_FILENO) == 1);
        std::ostream out(&buffer);
        return runCommand(*command, std::vector<std::string>(argv + 2, argv + argc), out,
                          std::cerr);
    }
    if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        return printText(programHelp());
    }
    if (argc > 1 && std::strcmp(argv[1], "--version") == 0) {
        return printText(std::string("ardrone-lab ") + ARDRONE_VERSION + "\n");
    }
    if (!displayAvailable() && !argumentsAskForPlatform(argc, argv)) {
        return printText("No display found (DISPLAY is not set): the window cannot open here.\n"
                         "Everything it shows can be computed headless:\n\n" +
                         programHelp());
    }
    QApplication application(argc, argv);
    QApplication::setApplicationName(QStringLiteral("ardrone-lab"));
    QApplication::setOrganizationName(QStringLiteral("ardrone-lab"));
    QApplication::setApplicationDisplayName(QStringLiteral("AR.Drone Lab Workbench"));
    // Wayland and the task bar match the window to packaging/<id>.desktop by this name.
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.ardronelab.Workbench"));
    ardrone::app::MainWindow window;
    window.show();
    if (workspaceFile) {
        const QString path = QString::fromLocal8Bit(workspaceFile);
        // After the event loop starts, so an error dialog has its window.
        QTimer::singleShot(0, &window, [&window, path] { window.workspace()->openFile(path); });
    }
    return QApplication::exec();
}
