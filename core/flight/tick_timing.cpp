#include "core/flight/tick_timing.h"

#include <algorithm>
#include <cmath>

namespace ardrone::flight {

namespace {
/// Deadlines within this of `now` count as due (floating-point grid) [s].
constexpr double kDueEpsilon = 1e-9;

/// Nearest-rank percentile of sorted values, p in [0, 1].
double percentile(const std::vector<double>& sorted, double p)
{
    if (sorted.empty())
        return 0.0;
    const auto rank = std::size_t(std::ceil(p * double(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}
} // namespace

void TickSchedule::start(double start, double period)
{
    m_start = start;
    m_period = period;
    m_next = 0;
    m_running = true;
    m_planned.clear();
    m_actual.clear();
    m_skippedBefore.clear();
    m_runs.clear();
}

void TickSchedule::noteUnscheduledRun(double now)
{
    m_runs.push_back(now);
}

bool TickSchedule::takeDue(double now, long& index)
{
    if (!m_running || nextDeadline() > now + kDueEpsilon)
        return false;
    const double planned = nextDeadline();
    const long latest = long(std::floor((now - m_start) / m_period + kDueEpsilon));
    m_skippedBefore.push_back(std::max(0L, latest - m_next));
    m_planned.push_back(planned);
    m_actual.push_back(now);
    noteUnscheduledRun(now);
    index = latest;
    m_next = latest + 1;
    return true;
}

TickTimingSummary TickSchedule::summary(double from) const
{
    TickTimingSummary summary;
    std::vector<double> late;
    for (std::size_t i = 0; i < m_planned.size(); ++i) {
        if (m_planned[i] < from)
            continue;
        late.push_back(std::max(0.0, m_actual[i] - m_planned[i]) * 1000.0);
        summary.skipped += std::size_t(m_skippedBefore[i]);
    }
    summary.ticks = late.size();
    const auto first = std::lower_bound(m_runs.begin(), m_runs.end(), from);
    for (auto run = first; run != m_runs.end() && std::next(run) != m_runs.end(); ++run)
        summary.longestGapMs = std::max(summary.longestGapMs, (*std::next(run) - *run) * 1000.0);
    summary.lateTicks = std::size_t(std::count_if(
        late.begin(), late.end(), [](double ms) { return ms > kLateTickThreshold * 1000.0; }));
    std::sort(late.begin(), late.end());
    summary.medianLateMs = percentile(late, 0.5);
    summary.p99LateMs = percentile(late, 0.99);
    summary.maxLateMs = late.empty() ? 0.0 : late.back();
    return summary;
}

} // namespace ardrone::flight
