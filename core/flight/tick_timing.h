#pragma once
/// \file Timing of a periodic task scheduled on absolute deadlines t_k = t_0 + k T: every run
/// records its planned and actual time, and the summary gives what a lab needs to trust a
/// flight (median, p99 and maximum lateness, late runs, skipped periods, longest gap).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ardrone::flight {

/// A run more than this late counts as late [s].
constexpr double kLateTickThreshold = 0.010;

struct TickTimingSummary {
    std::size_t ticks = 0;     ///< runs recorded
    double medianLateMs = 0.0; ///< median of actual - planned [ms]
    double p99LateMs = 0.0;    ///< 99th percentile [ms]
    double maxLateMs = 0.0;    ///< maximum [ms]
    std::size_t lateTicks = 0; ///< runs more than kLateTickThreshold late
    std::size_t skipped = 0;   ///< periods that passed without a run (the loop was held up)
    double longestGapMs = 0.0; ///< longest time between two consecutive runs [ms]
};

/// Absolute-deadline schedule with its timing record.
class TickSchedule {
public:
    /// Starts at `start` [s] with period `period` [s]; the first run is due at `start`.
    void start(double start, double period);
    void stop() { m_running = false; }
    bool running() const { return m_running; }
    /// The next planned time [s] (meaningless when not running).
    double nextDeadline() const { return m_start + double(m_next) * m_period; }
    /// True when a run is due at `now`; then records the run (planned = the earliest overdue
    /// deadline, actual = now), skips the periods already passed and returns the index of the
    /// latest due period in `index`.
    bool takeDue(double now, long& index);
    /// An extra run outside the schedule (an emergency datagram): only the gap figure.
    void noteUnscheduledRun(double now);

    /// Timing of the runs planned at or after `from` [s] (the whole record by default).
    TickTimingSummary summary(double from = -1e300) const;
    /// (planned, actual) of every scheduled run [s].
    const std::vector<double>& planned() const { return m_planned; }
    const std::vector<double>& actual() const { return m_actual; }

private:
    double m_start = 0.0;
    double m_period = 1.0;
    long m_next = 0;
    bool m_running = false;
    std::vector<double> m_planned;
    std::vector<double> m_actual;
    std::vector<long> m_skippedBefore; ///< periods skipped just before each scheduled run
    std::vector<double> m_runs;        ///< every run, scheduled or not [s]
};

} // namespace ardrone::flight
