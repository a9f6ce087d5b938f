#pragma once
// Helpers of the input probes (issue 13): odd files made at test time in a QTemporaryDir
// (FIFOs, sockets, symlinks, sparse and big files), never in the repository.
#include "probe.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace probe_inputs {

/// Peak memory a refused input may cost the child [KiB]: the program itself is about 80 MB.
constexpr long kRefusedPeakKb = 300 * 1024;

inline std::string writeText(const QTemporaryDir& dir, const QString& name, const std::string& text)
{
    const std::string path = dir.filePath(name).toStdString();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file)
        qFatal("cannot write %s", path.c_str());
    std::fwrite(text.data(), 1, text.size(), file);
    std::fclose(file);
    return path;
}

inline std::string makeFifo(const QTemporaryDir& dir, const QString& name)
{
    const std::string path = dir.filePath(name).toStdString();
    if (mkfifo(path.c_str(), 0600) != 0)
        qFatal("mkfifo %s", path.c_str());
    return path;
}

/// A bound UNIX socket (left open for the test's lifetime; the descriptor is leaked on purpose).
inline std::string makeSocket(const QTemporaryDir& dir, const QString& name)
{
    const std::string path = dir.filePath(name).toStdString();
    const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "%s", path.c_str());
    if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0)
        qFatal("socket %s", path.c_str());
    return path;
}

inline std::string makeSymlink(const QTemporaryDir& dir, const QString& name,
                               const std::string& target)
{
    const std::string path = dir.filePath(name).toStdString();
    if (symlink(target.c_str(), path.c_str()) != 0)
        qFatal("symlink %s", path.c_str());
    return path;
}

/// A sparse file of `bytes` (no disk used).
inline std::string makeSparse(const QTemporaryDir& dir, const QString& name, qint64 bytes)
{
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::WriteOnly) || !file.resize(bytes))
        qFatal("sparse file");
    return file.fileName().toStdString();
}

/// Runs `make` in a forked child and waits for it: the memory a big file takes to write stays
/// out of this process, whose peak the spawned probes would otherwise inherit in their rusage.
inline void inChildProcess(const std::function<void()>& make)
{
    const pid_t child = fork();
    if (child == 0) {
        // Never back into QTest: its watchdog thread does not exist in the child.
        try {
            make();
        } catch (const std::exception& error) {
            std::fprintf(stderr, "probe_inputs: %s\n", error.what());
            _exit(1);
        }
        _exit(0);
    }
    int status = 0;
    if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0)
        qFatal("probe_inputs: the child writing a test file failed");
}

/// The result of an in-process call run with a wall-time limit: the InputError's text, or
/// "ok"; nullopt when it did not finish in time (the thread is left behind, the test fails).
inline std::optional<std::string> within(double seconds, std::function<std::string()> call)
{
    auto promise = std::make_shared<std::promise<std::string>>();
    std::future<std::string> future = promise->get_future();
    std::thread([promise, call = std::move(call)] {
        try {
            promise->set_value(call());
        } catch (const std::exception& error) {
            promise->set_value(error.what());
        }
    }).detach();
    if (future.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready)
        return std::nullopt;
    return future.get();
}

} // namespace probe_inputs

/// The in-process call ended within `seconds` with a message on one line containing `part`.
#define WITHIN_EXPECT(seconds, call, part)                                                         \
    do {                                                                                           \
        const std::optional<std::string> message_ = probe_inputs::within(seconds, call);           \
        QVERIFY2(message_.has_value(), "did not finish within the time limit (a hang)");           \
        QVERIFY2(message_->find('\n') == std::string::npos,                                        \
                 qPrintable(QString::fromStdString("not one line: " + *message_)));                \
        QVERIFY2(message_->find(part) != std::string::npos,                                        \
                 qPrintable(QStringLiteral("'%1' not in: %2")                                      \
                                .arg(QString::fromUtf8(part))                                      \
                                .arg(QString::fromStdString(*message_))));                         \
    } while (false)
