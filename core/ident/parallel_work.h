#pragma once
/// \file Independent fits run side by side (the structure search's candidates, the
/// cross-validation's folds) on std::thread, with one progress and one cancel for all of them.
/// Each task writes only its own result, so the outcome is the same whatever the thread count.
/// The caller's progress callback is only ever called on the calling thread (it may repaint a
/// window), with the tasks' progress summed.
#include "core/common/progress.h"

#include <functional>

namespace ardrone::ident {

/// Threads to use for `tasks` tasks when `requested` are asked for (0: the machine's cores).
int workerThreads(int requested, int tasks);

/// Runs task(i, progress_i) for i = 0 .. count - 1 on workerThreads(threads, count) threads
/// (the calling thread is one of them). progress_i(done, total) records task i's progress and
/// returns false once `progress` has returned false (a task that fails does not stop the
/// others). Afterwards rethrows Cancelled if `progress` cancelled, else the exception of the
/// lowest index that threw (the same one whatever the thread count).
void runInParallel(int count, int threads,
                   const std::function<void(int index, const ProgressCallback& progress)>& task,
                   const ProgressCallback& progress);

} // namespace ardrone::ident
