#pragma once
// Shared by the output probes on half-written and stale files: the report run, a pid that is
// gone, the exact folder a complete report leaves.
#include "probe.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>

#include <signal.h>

namespace probe {

/// The fastest complete report: no flights (an empty --data folder) and no identification.
inline Result runReport(const QString& emptyData, const QString& out, Options options = {},
                        const QStringList& extra = {"--no-ident"})
{
    options.timeoutSeconds = options.timeoutSeconds > 0 ? options.timeoutSeconds : 60.0;
    return run(QStringList{"report", "--data", emptyData, "--out", out} << extra, options);
}

/// The exact contents of a folder holding one complete report: the files its report.json
/// lists and their folders, nothing else. Empty when report.json is missing or damaged.
inline QStringList completeReportContents(const QString& out)
{
    QFile file(QDir(out).filePath("report.json"));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QJsonDocument index = QJsonDocument::fromJson(file.readAll());
    QSet<QString> entries;
    for (const QJsonValue& entry : index.object().value("files").toArray()) {
        const QString path = entry.toObject().value("path").toString();
        entries.insert(path);
        for (int slash = path.indexOf('/'); slash > 0; slash = path.indexOf('/', slash + 1))
            entries.insert(path.left(slash + 1));
    }
    QStringList sorted(entries.begin(), entries.end());
    sorted.sort();
    return sorted;
}

/// A pid no process has (checked), for temporaries "left by a killed run".
inline long deadPid()
{
    for (long pid = 4194000; pid > 300000; pid -= 977)
        if (kill(pid_t(pid), 0) != 0 && errno == ESRCH)
            return pid;
    qFatal("probe: no free pid found");
}

inline void touch(const QString& path, const QByteArray& bytes = "x")
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
        qFatal("probe: cannot write %s", qPrintable(path));
}

} // namespace probe
