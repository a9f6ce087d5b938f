#include "core/ident/parallel_work.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace ardrone::ident {

namespace {

/// Progress resolution of one task.
constexpr int kTaskResolution = 1000;
/// How often the calling thread reports while it waits for the other threads.
constexpr std::chrono::milliseconds kReportInterval{50};

class Work {
public:
    Work(int count, const std::function<void(int, const ProgressCallback&)>& task,
         const ProgressCallback& progress)
        : m_count(count), m_task(task), m_progress(progress), m_done(std::size_t(count)),
          m_errors(std::size_t(count)), m_caller(std::this_thread::get_id())
    {
        for (auto& d : m_done)
            d = 0;
    }

    /// Takes tasks until none is left.
    void serve()
    {
        for (int i = m_next++; i < m_count; i = m_next++) {
            const ProgressCallback progress = [this, i](int done, int total) {
                const int part = total > 0 ? int(double(kTaskResolution) * done / total) : 0;
                m_done[std::size_t(i)] = std::clamp(part, 0, kTaskResolution - 1);
                report();
                return !m_stop.load();
            };
            try {
                m_task(i, progress);
            } catch (...) { // the others go on: which task fails must not depend on timing
                m_errors[std::size_t(i)] = std::current_exception();
            }
            m_done[std::size_t(i)] = kTaskResolution;
            {
                std::lock_guard<std::mutex> lock(m_mutex);
                ++m_finished;
            }
            m_changed.notify_all();
        }
    }

    /// On the calling thread: reports until every task has finished.
    void waitReporting()
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        while (m_finished < m_count) {
            m_changed.wait_for(lock, kReportInterval);
            lock.unlock();
            report();
            lock.lock();
        }
    }

    /// Cancelled, or the lowest index's exception.
    void rethrow() const
    {
        if (m_cancelled)
            throw Cancelled{};
        for (const std::exception_ptr& e : m_errors)
            if (e)
                std::rethrow_exception(e);
    }

private:
    /// The caller's callback with the summed progress, on the calling thread only.
    void report()
    {
        if (!m_progress || std::this_thread::get_id() != m_caller || m_cancelled)
            return;
        long sum = 0;
        for (const auto& d : m_done)
            sum += d.load();
        const long total = long(m_count) * kTaskResolution;
        if (!m_progress(int(std::min(sum, total - 1)), int(total))) {
            m_cancelled = true;
            m_stop = true;
        }
    }

    const int m_count;
    const std::function<void(int, const ProgressCallback&)>& m_task;
    const ProgressCallback& m_progress;
    std::vector<std::atomic<int>> m_done;
    std::vector<std::exception_ptr> m_errors;
    const std::thread::id m_caller;
    std::atomic<int> m_next{0};
    std::atomic<bool> m_stop{false};
    bool m_cancelled = false; ///< written on the calling thread only
    std::mutex m_mutex;
    std::condition_variable m_changed;
    int m_finished = 0; ///< under m_mutex
};

} // namespace

int workerThreads(int requested, int tasks)
{
    const int machine = std::max(1, int(std::thread::hardware_concurrency()));
    const int wanted = requested > 0 ? requested : machine;
    return std::max(1, std::min(wanted, tasks));
}

void runInParallel(int count, int threads,
                   const std::function<void(int index, const ProgressCallback& progress)>& task,
                   const ProgressCallback& progress)
{
    if (count <= 0)
        return;
    Work work(count, task, progress);
    std::vector<std::thread> helpers;
    const int total = workerThreads(threads, count);
    for (int t = 1; t < total; ++t)
        helpers.emplace_back([&work] { work.serve(); });
    work.serve();
    work.waitReporting();
    for (std::thread& helper : helpers)
        helper.join();
    work.rethrow();
}

} // namespace ardrone::ident
