// core headers before any Qt header (see flight_files.h).
#include "core/common/progress.h"
#include "widgets/panels/identification/identification_run.h"

#include "widgets/panels/identification/identification_runner.h"

#include <QFuture>
#include <QTimer>
#include <QtConcurrent/QtConcurrent>

#include <atomic>
#include <exception>

namespace ardrone::widgets {

namespace {
constexpr int kPollMs = 50; ///< progress refresh [ms]

/// The panel's flights, every default candidate, ranked by leave-one-flight-out.
ident::StructureSearchRequest searchRequest(const ident::IdentificationRequest& request)
{
    ident::StructureSearchRequest search;
    search.flights = request.flights;
    search.crossValidate = true;
    search.mass = request.mass;
    search.maxDelay = request.maxDelay;
    search.progress = request.progress;
    return search;
}
} // namespace

/// A run with the progress and the cancel request it shares with its worker.
struct IdentificationRunner::Task {
    std::shared_ptr<IdentificationRun> run;
    std::atomic<bool> cancel{false};
    std::atomic<int> done{0};
    std::atomic<int> total{0};
    QFuture<void> future;
};

IdentificationRunner::IdentificationRunner(QObject* parent) : QObject(parent)
{
    m_poll = new QTimer(this);
    m_poll->setInterval(kPollMs);
    connect(m_poll, &QTimer::timeout, this, &IdentificationRunner::poll);
}

IdentificationRunner::~IdentificationRunner()
{
    if (m_task) {
        m_task->cancel = true;
        m_task->future.waitForFinished();
    }
}

bool IdentificationRunner::start(std::shared_ptr<IdentificationRun> run)
{
    if (isRunning())
        return false;
    auto task = std::make_shared<Task>();
    task->run = std::move(run);
    Task* raw = task.get();
    task->run->request.progress = [raw](int done, int total) {
        raw->done = done;
        raw->total = total;
        return !raw->cancel.load();
    };
    m_task = task;
    m_ended = false;
    // The worker holds the task alive; it only writes the run's outcome fields.
    task->future = QtConcurrent::run([task] {
        IdentificationRun& state = *task->run;
        try {
            if (state.searchStructures)
                state.search = ident::searchStructures(searchRequest(state.request));
            else
                state.result = ident::identify(state.request);
        } catch (const Cancelled&) {
            state.cancelled = true;
        } catch (const std::exception& e) {
            state.error = QString::fromStdString(e.what());
        }
    });
    m_poll->start();
    return true;
}

bool IdentificationRunner::isRunning() const
{
    return m_task && m_task->future.isRunning();
}

bool IdentificationRunner::cancel()
{
    if (!isRunning())
        return false;
    m_task->cancel = true;
    return true;
}

const IdentificationRun* IdentificationRunner::finishedRun() const
{
    return m_task && m_ended ? m_task->run.get() : nullptr;
}

void IdentificationRunner::poll()
{
    if (!m_task)
        return;
    const int total = m_task->total.load();
    if (total > 0)
        emit progressed(m_task->done.load(), total);
    if (m_task->future.isFinished()) {
        m_poll->stop();
        m_ended = true;
        emit finished();
    }
}

} // namespace ardrone::widgets
