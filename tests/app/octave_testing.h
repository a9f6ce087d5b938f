#pragma once
/// \file Helpers of the tests that run the exported MATLAB/Octave script in GNU Octave: where
/// Octave is (its absence fails under CI=true and skips elsewhere) and one run of a script.
#include "testutils.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QtTest>

namespace testoctave {

constexpr int kTimeoutMs = 300000; ///< a run takes seconds; a hang fails

/// Fails (under CI) or skips the calling test when Octave is missing.
#define ARDRONE_REQUIRE_OCTAVE()                                                                   \
    do {                                                                                           \
        if (QStandardPaths::findExecutable("octave").isEmpty()) {                                  \
            const char* why = "octave is not on PATH (packaging/install-deps.sh --with-octave)";   \
            if (testutils::runningInCi())                                                          \
                QFAIL(why);                                                                        \
            QSKIP(why);                                                                            \
        }                                                                                          \
    } while (false)

struct Run {
    bool finished = false;  ///< within kTimeoutMs
    bool succeeded = false; ///< finished with exit code 0
    QString output;         ///< stdout and stderr
};

/// Runs `script` (a .m file in `dir`) with the package control, from `dir`.
inline Run runScript(const QString& dir, const QString& script)
{
    QProcess process;
    process.setWorkingDirectory(dir);
    process.setProcessChannelMode(QProcess::MergedChannels);
    QElapsedTimer timer;
    timer.start();
    process.start(QStandardPaths::findExecutable("octave"),
                  {"--no-gui", "--quiet", "--no-init-file", "--eval",
                   "pkg load control; run('" + script + "')"});
    Run run;
    if (!process.waitForStarted())
        return run;
    run.finished = process.waitForFinished(kTimeoutMs);
    if (!run.finished)
        process.kill();
    run.output = QString::fromUtf8(process.readAll());
    run.succeeded =
        run.finished && process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0;
    qInfo("octave ran %s in %.1f s", qPrintable(script), double(timer.elapsed()) / 1000.0);
    return run;
}

} // namespace testoctave
