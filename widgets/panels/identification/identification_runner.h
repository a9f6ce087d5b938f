#pragma once
/// \file The Identification panel's run controller: one identification at a time in the
/// background (QtConcurrent), its progress polled for the progress bar and cancelled through the
/// request's progress callback.
#include <QObject>

#include <memory>

class QTimer;

namespace ardrone::widgets {

struct IdentificationRun;

class IdentificationRunner : public QObject {
    Q_OBJECT
public:
    explicit IdentificationRunner(QObject* parent = nullptr);
    /// Cancels a running identification and waits for it.
    ~IdentificationRunner() override;

    /// Identifies `run->request` in the background; false (nothing started) while one runs.
    bool start(std::shared_ptr<IdentificationRun> run);
    bool isRunning() const;
    /// Asks the running identification to stop; false when none runs.
    bool cancel();
    /// The last run once it ended (its outcome filled), null while one runs or before the first.
    const IdentificationRun* finishedRun() const;

signals:
    /// At every poll of a running identification once its size is known: `done` of `total`.
    void progressed(int done, int total);
    /// The run ended (finished, failed or cancelled): finishedRun() holds the outcome.
    void finished();

private:
    struct Task;
    void poll();

    std::shared_ptr<Task> m_task; ///< the running or last run
    bool m_ended = false;         ///< finished() was emitted for m_task
    QTimer* m_poll = nullptr;
};

} // namespace ardrone::widgets
