#pragma once
// The robustness probes' harness: runs `ardrone-lab ARGS...` as a child process (posix_spawn)
// with a wall-time limit (killed beyond it: a hang is a failure, not a slow test), captures
// stdout and stderr, and reports the exit code and the child's peak memory (wait4's rusage).
#include <QDir>
#include <QDirIterator>
#include <QString>
#include <QStringList>
#include <QTest>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

extern char** environ;

namespace probe {

struct Result {
    int exitCode = -1;     ///< -1 when killed by a signal
    int signal = 0;        ///< the signal that ended it (0: none)
    bool timedOut = false; ///< killed at the wall-time limit
    std::string out;
    std::string err;
    long peakRssKb = 0; ///< maxrss of the child [KiB]
};

struct Options {
    double timeoutSeconds = 20.0;
    std::string workingDirectory;         ///< empty: the test's
    std::string stdoutPath;               ///< non-empty: stdout goes to this file (e.g. /dev/full)
    std::vector<std::string> environment; ///< NAME=VALUE entries (replace inherited ones)
    /// > 0: the child's file size limit (RLIMIT_FSIZE) with SIGXFSZ ignored, so a write beyond
    /// it fails with EFBIG as on a full disk (no root needed). 0: no limit.
    long long fileSizeLimitBytes = 0;
};

/// Sets RLIMIT_FSIZE (soft) and ignores SIGXFSZ in this process while the child is spawned;
/// the child inherits both (an ignored signal stays ignored across exec).
class FileSizeLimitForChild {
public:
    explicit FileSizeLimitForChild(long long bytes) : m_active(bytes > 0)
    {
        if (!m_active)
            return;
        getrlimit(RLIMIT_FSIZE, &m_saved);
        rlimit limited = m_saved;
        limited.rlim_cur = rlim_t(bytes);
        if (setrlimit(RLIMIT_FSIZE, &limited) != 0)
            qFatal("probe: cannot set the file size limit");
        m_savedHandler = signal(SIGXFSZ, SIG_IGN);
    }
    ~FileSizeLimitForChild()
    {
        if (!m_active)
            return;
        setrlimit(RLIMIT_FSIZE, &m_saved);
        signal(SIGXFSZ, m_savedHandler);
    }
    FileSizeLimitForChild(const FileSizeLimitForChild&) = delete;
    FileSizeLimitForChild& operator=(const FileSizeLimitForChild&) = delete;

private:
    bool m_active;
    rlimit m_saved{};
    void (*m_savedHandler)(int) = SIG_DFL;
};

/// The program under test (set by CMake).
inline std::string program()
{
    return ARDRONE_CLI_EXECUTABLE;
}

/// `arguments` as bytes (a file name that is not UTF-8 stays what it is).
inline Result runBytes(const std::vector<std::string>& arguments, const Options& options = {})
{
    std::vector<std::string> args = {program()};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& argument : args)
        argv.push_back(argument.data());
    argv.push_back(nullptr);
    std::vector<std::string> env = options.environment; // these replace the inherited ones
    for (char** entry = environ; *entry; ++entry) {
        const std::string inherited(*entry);
        const std::string name = inherited.substr(0, inherited.find('=') + 1);
        bool replaced = false;
        for (const std::string& given : options.environment)
            replaced = replaced || given.compare(0, name.size(), name) == 0;
        if (!replaced)
            env.push_back(inherited);
    }
    std::vector<char*> envp;
    for (std::string& entry : env)
        envp.push_back(entry.data());
    envp.push_back(nullptr);

    int outPipe[2], errPipe[2];
    if (pipe(outPipe) != 0 || pipe(errPipe) != 0)
        qFatal("probe: no pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    if (options.stdoutPath.empty())
        posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
    else
        posix_spawn_file_actions_addopen(&actions, 1, options.stdoutPath.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
    posix_spawn_file_actions_addclose(&actions, outPipe[0]);
    posix_spawn_file_actions_addclose(&actions, errPipe[0]);
    std::string cwd = options.workingDirectory;
    std::string oldCwd;
    if (!cwd.empty()) {
        char buffer[4096];
        oldCwd = getcwd(buffer, sizeof buffer) ? buffer : "";
        if (chdir(cwd.c_str()) != 0)
            qFatal("probe: cannot enter %s", cwd.c_str());
    }
    pid_t child = 0;
    int spawned = 0;
    {
        const FileSizeLimitForChild limit(options.fileSizeLimitBytes);
        spawned = posix_spawn(&child, args[0].c_str(), &actions, nullptr, argv.data(), envp.data());
    }
    if (!oldCwd.empty() && chdir(oldCwd.c_str()) != 0)
        qFatal("probe: cannot return to %s", oldCwd.c_str());
    posix_spawn_file_actions_destroy(&actions);
    close(outPipe[1]);
    close(errPipe[1]);
    if (spawned != 0)
        qFatal("probe: cannot start %s", args[0].c_str());

    Result result;
    const auto start = std::chrono::steady_clock::now();
    pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
    int open = 2;
    char buffer[65536];
    while (open > 0) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsed > options.timeoutSeconds) {
            result.timedOut = true;
            kill(child, SIGKILL);
            break;
        }
        if (poll(fds, 2, 50) <= 0)
            continue;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP)))
                continue;
            const ssize_t got = read(fds[i].fd, buffer, sizeof buffer);
            if (got <= 0) {
                close(fds[i].fd);
                fds[i].fd = -1;
                --open;
            } else if ((i == 0 ? result.out : result.err).size() < (1u << 24)) {
                (i == 0 ? result.out : result.err).append(buffer, std::size_t(got));
            }
        }
    }
    for (const pollfd& fd : fds)
        if (fd.fd >= 0)
            close(fd.fd);
    int status = 0;
    rusage usage{};
    while (true) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const pid_t done = wait4(child, &status, WNOHANG, &usage);
        if (done == child)
            break;
        if (elapsed > options.timeoutSeconds && !result.timedOut) {
            result.timedOut = true;
            kill(child, SIGKILL);
        }
        usleep(2000);
    }
    result.peakRssKb = usage.ru_maxrss;
    if (WIFEXITED(status))
        result.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status))
        result.signal = WTERMSIG(status);
    return result;
}

inline Result run(const QStringList& arguments, const Options& options = {})
{
    std::vector<std::string> bytes;
    for (const QString& argument : arguments)
        bytes.push_back(argument.toStdString());
    return runBytes(bytes, options);
}

/// run() killed after `seconds` of wall time.
inline Result runWithin(double seconds, const QStringList& arguments)
{
    Options options;
    options.timeoutSeconds = seconds;
    return run(arguments, options);
}

/// Every entry below `folder` (files and folders, hidden ones too) as sorted relative paths,
/// folders with a trailing '/': the exact contents a probe expects after a run.
inline QStringList folderContents(const QString& folder)
{
    QStringList entries;
    QDirIterator it(folder, QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
        it.next();
        const QString relative = QDir(folder).relativeFilePath(it.filePath());
        entries << (it.fileInfo().isDir() && !it.fileInfo().isSymLink() ? relative + "/"
                                                                        : relative);
    }
    entries.sort();
    return entries;
}

/// stderr holds exactly one line (ends in one '\n').
inline bool oneLine(const std::string& text)
{
    return !text.empty() && text.find('\n') == text.size() - 1;
}

} // namespace probe

/// The run ended by itself with `code` and one line on stderr containing `part`.
#define PROBE_EXPECT(result, code, part)                                                           \
    do {                                                                                           \
        const probe::Result& probeResult_ = (result);                                              \
        QVERIFY2(!probeResult_.timedOut, "killed at the wall-time limit (a hang)");                \
        QVERIFY2(probeResult_.signal == 0,                                                         \
                 qPrintable(QStringLiteral("killed by signal %1: %2")                              \
                                .arg(probeResult_.signal)                                          \
                                .arg(QString::fromStdString(probeResult_.err))));                  \
        QVERIFY2(probeResult_.exitCode == (code),                                                  \
                 qPrintable(QStringLiteral("exit %1, expected %2; stderr: %3")                     \
                                .arg(probeResult_.exitCode)                                        \
                                .arg(code)                                                         \
                                .arg(QString::fromStdString(probeResult_.err))));                  \
        if ((code) != 0) {                                                                         \
            QVERIFY2(probe::oneLine(probeResult_.err),                                             \
                     qPrintable(QStringLiteral("not one line: ") +                                 \
                                QString::fromStdString(probeResult_.err)));                        \
            QVERIFY2(probeResult_.err.find(part) != std::string::npos,                             \
                     qPrintable(QStringLiteral("'%1' not in: %2")                                  \
                                    .arg(QString::fromUtf8(part))                                  \
                                    .arg(QString::fromStdString(probeResult_.err))));              \
        }                                                                                          \
    } while (false)
