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
#include <utility>
#include <vector>

namespace {

bool isSet(const char* variable)
{
    const char* value = std::getenv(variable);
    return value && *value;
}

bool displayAvailable()
{
    return isSet("DISPLAY") || isSet("WAYLAND_DISPLAY") || isSet("QT_QPA_PLATFORM");
}

/// The display the window was to open on, for the message when it cannot.
std::string displayName()
{
    for (const char* variable : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        if (isSet(variable))
            return std::getenv(variable);
    return "(none)";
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

/// Qt's messages while the QApplication starts: kept back, and replayed once it has started.
/// A fatal one is a platform plugin that could not start (a display that is gone): Qt would
/// abort, so the program says which display and exits 2 instead (with the help text when the
/// window was asked for without a file).
struct StartupMessages {
    QtMessageHandler previous = nullptr;
    std::vector<std::pair<QtMsgType, QString>> kept;
    bool helpOnFailure = false;
};
StartupMessages startupMessages;

void keepStartupMessage(QtMsgType type, const QMessageLogContext&, const QString& message)
{
    if (type != QtFatalMsg) {
        startupMessages.kept.emplace_back(type, message);
        return;
    }
    QString reason = message.section(QLatin1Char('\n'), 0, 0);
    for (const auto& [keptType, text] : startupMessages.kept)
        if (text.contains(QLatin1String("display"), Qt::CaseInsensitive)) {
            reason = text;
            break;
        }
    reason.replace(QLatin1Char('\n'), QLatin1Char(' '))
        .replace(QLatin1Char('\r'), QLatin1Char(' '));
    std::cerr << "ardrone-lab: cannot open the display " << displayName()
              << " (Qt: " << reason.trimmed().toStdString()
              << "); the commands run without a display (ardrone-lab --help)\n";
    if (startupMessages.helpOnFailure)
        printText(ardrone::cli::programHelp());
    std::_Exit(ardrone::cli::kExitBadInput);
}

/// Arguments that neither Qt nor the program took (QApplication removes its own, e.g.
/// -platform, -style): refused rather than ignored.
std::vector<std::string> leftOverArguments(int argc, char** argv, bool workspace)
{
    std::vector<std::string> left;
    for (int i = workspace ? 2 : 1; i < argc; ++i)
        left.emplace_back(argv[i]);
    return left;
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
        // Commands never need a display: what they draw (the report's figures) is drawn
        // offscreen, whatever DISPLAY or WAYLAND_DISPLAY say.
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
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
    startupMessages.helpOnFailure = !workspaceFile && argc == 1;
    startupMessages.previous = qInstallMessageHandler(keepStartupMessage);
    QApplication application(argc, argv);
    qInstallMessageHandler(startupMessages.previous);
    if (const std::vector<std::string> left =
            leftOverArguments(argc, argv, workspaceFile != nullptr);
        !left.empty()) {
        std::cerr << "ardrone-lab: unknown option or argument '" << left.front()
                  << "' (see ardrone-lab --help)\n";
        return kExitBadInput;
    }
    for (const auto& [type, message] : startupMessages.kept)
        QMessageLogger().warning("%s", qPrintable(message));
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
