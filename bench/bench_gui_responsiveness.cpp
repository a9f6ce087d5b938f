// GUI responsiveness (issue 6), offscreen: (a) a k_p change on the kit loop with Pade(3) until
// the root-locus, step-response and pole-zero plots are replotted and painted (target < 16 ms,
// one frame at 60 Hz); (b) opening the main window until its first paint (target < 1 s).
#include "app/gui/main_window.h"
#include "bench/gui_bench_main.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QTabWidget>
#include <qcustomplot.h>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <memory>

namespace {

using namespace ardrone;

constexpr int kPanelWidth = 1400; ///< [px], the lab screens' usual window size
constexpr int kPanelHeight = 850; ///< [px]
/// Gains the "slider" visits: log-spaced over [kGainLow, kGainHigh], like a drag.
constexpr double kGainLow = 0.3;
constexpr double kGainHigh = 5.0;
constexpr int kGainSteps = 64;
/// Safety bound on event-loop passes while waiting for a replot / paint.
constexpr int kMaxEventPasses = 1000;

/// Counts replots of the three plots of the panel.
struct ReplotCounter {
    std::array<int, 3> counts{};
    bool allReplotted() const { return counts[0] > 0 && counts[1] > 0 && counts[2] > 0; }
    void reset() { counts = {}; }
};

void gainSliderKitPade3(benchmark::State& state)
{
    widgets::RootLocusPanel panel;
    panel.setLoop(QStringLiteral("kit"));
    panel.setPadeOrder(3);
    panel.resize(kPanelWidth, kPanelHeight);
    panel.show();
    for (int i = 0; i < 20; ++i)
        QApplication::processEvents();

    ReplotCounter counter;
    const std::array<QCustomPlot*, 3> plots = {panel.locusPlot()->customPlot(),
                                               panel.stepPlot()->customPlot(),
                                               panel.poleZeroPlot()->customPlot()};
    for (std::size_t i = 0; i < plots.size(); ++i)
        QObject::connect(plots[i], &QCustomPlot::afterReplot,
                         [&counter, i] { ++counter.counts[i]; });

    int step = 0;
    int passes = 0;
    std::array<int, 3> replots{};
    for (auto _ : state) {
        const double t = double(step % kGainSteps) / (kGainSteps - 1);
        const int direction = (step / kGainSteps) % 2; // sweep up, then down
        const double kp = kGainLow * std::pow(kGainHigh / kGainLow, direction ? 1.0 - t : t);
        ++step;
        counter.reset();
        panel.setKp(kp);
        // The plots replot on their queued (0 ms timer) replot, then paint.
        int pass = 0;
        while (!counter.allReplotted() && pass < kMaxEventPasses) {
            QApplication::processEvents();
            ++pass;
        }
        QApplication::processEvents(); // the paint events the replots posted
        passes += pass;
        for (std::size_t i = 0; i < replots.size(); ++i)
            replots[i] += counter.counts[i];
        if (!counter.allReplotted()) {
            state.SkipWithError("a plot did not replot");
            break;
        }
    }
    state.counters["event_passes"] =
        benchmark::Counter(double(passes), benchmark::Counter::kAvgIterations);
    const char* names[] = {"replots_locus", "replots_step", "replots_pz"};
    for (std::size_t i = 0; i < replots.size(); ++i)
        state.counters[names[i]] =
            benchmark::Counter(double(replots[i]), benchmark::Counter::kAvgIterations);
}
BENCHMARK(gainSliderKitPade3)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5);

/// The parts of a gain move, for profiling: the panel's work in setKp (core calls, series
/// updates; the queued replots are drained untimed) and one immediate replot of each plot.
void gainSliderPanelWorkOnly(benchmark::State& state)
{
    widgets::RootLocusPanel panel;
    panel.resize(kPanelWidth, kPanelHeight);
    panel.show();
    for (int i = 0; i < 20; ++i)
        QApplication::processEvents();
    int step = 0;
    for (auto _ : state) {
        const double t = double(step++ % kGainSteps) / (kGainSteps - 1);
        panel.setKp(kGainLow * std::pow(kGainHigh / kGainLow, t));
        state.PauseTiming();
        QApplication::processEvents();
        state.ResumeTiming();
    }
}
BENCHMARK(gainSliderPanelWorkOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5);

void replotOnePlot(benchmark::State& state)
{
    widgets::RootLocusPanel panel;
    panel.resize(kPanelWidth, kPanelHeight);
    panel.show();
    for (int i = 0; i < 20; ++i)
        QApplication::processEvents();
    const std::array<QCustomPlot*, 3> plots = {panel.locusPlot()->customPlot(),
                                               panel.stepPlot()->customPlot(),
                                               panel.poleZeroPlot()->customPlot()};
    QCustomPlot* plot = plots[static_cast<std::size_t>(state.range(0))];
    for (auto _ : state)
        plot->replot(QCustomPlot::rpImmediateRefresh);
}
// 0: root locus, 1: step response, 2: pole-zero map.
BENCHMARK(replotOnePlot)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5);

/// Waits for the first paint of a window.
class PaintWatcher : public QObject {
public:
    explicit PaintWatcher(QWidget* window) : m_window(window) {}
    bool painted = false;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::Paint) {
            auto* widget = qobject_cast<QWidget*>(watched);
            if (widget && widget->window() == m_window)
                painted = true;
        }
        return QObject::eventFilter(watched, event);
    }

private:
    QWidget* m_window;
};

void openMainWindow(benchmark::State& state)
{
    for (auto _ : state) {
        auto window = std::make_unique<app::MainWindow>();
        PaintWatcher watcher(window.get());
        qApp->installEventFilter(&watcher);
        window->show();
        int pass = 0;
        while (!watcher.painted && pass < kMaxEventPasses) {
            QApplication::processEvents();
            ++pass;
        }
        QApplication::processEvents();
        qApp->removeEventFilter(&watcher);
        if (!watcher.painted) {
            state.SkipWithError("the window never painted");
            break;
        }
        state.PauseTiming();
        window.reset();
        QApplication::processEvents();
        state.ResumeTiming();
    }
}
BENCHMARK(openMainWindow)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5);

} // namespace

int main(int argc, char** argv)
{
    return ardrone::bench::runOffscreenBenchmarks(argc, argv);
}
