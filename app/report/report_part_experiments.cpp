// Sections 3.1-3.2: the step responses of Table 1 simulated and flown, and how theory,
// simulation and experiment compare.
#include "app/report/report_part.h"

#include "core/common/format.h"
#include "core/experiment/flight_comparison.h"
#include "core/height/kit_loop.h"
#include "core/sim/hover_simulation.h"

#include "app/report/report_plots.h"
#include "app/report/report_text.h"
#include "widgets/plot/plot_widget.h"

namespace ardrone::report {

namespace {

/// |s| below which a kit closed-loop pole is a height-dynamics pole; the Pade poles far left
/// are not [rad/s].
constexpr double kKitDominantRadius = 15.0;

/// One Table 1 row simulated (and compared with its flight when there is one).
struct RowResult {
    const RowFlight* flight;
    std::optional<experiment::FlightComparison> comparison;
    sim::HoverResult simulation;
    sim::HoverResult theory;
    experiment::SaturationCheck saturation;
};

RowResult simulateRow(const RowFlight& f)
{
    RowResult r;
    r.flight = &f;
    const std::vector<sim::HoverStep> steps = experiment::table1Steps(f.row);
    r.saturation = experiment::checkSaturation(f.row.kp, steps);
    double duration = experiment::kDefaultDuration;
    if (f.record) {
        r.comparison =
            experiment::compareWithFlight(*f.record, experiment::table1Experiment(f.row));
        r.simulation = r.comparison->simulation;
        duration = f.record->time.back();
    } else {
        r.simulation = sim::simulateHover(experiment::table1Experiment(f.row));
    }
    r.theory = experiment::simulateTheory(f.row.kp, steps, duration);
    return r;
}

void drawRow(widgets::PlotWidget& plot, const RowResult& r)
{
    const RowFlight& f = *r.flight;
    plot.setTitle(QString::fromStdString("Height steps, k_p = " + num(f.row.kp)));
    plot.setAxisLabels({"Time t", "s"}, {"Height h", "m"});
    plot.addSeries(line("Reference", r.simulation.time, r.simulation.heightReference, kGrey,
                        Qt::DashLine, 1.2));
    if (f.record)
        plot.addSeries(
            line("Real flight", f.record->time, f.record->height, kOrange, Qt::SolidLine, 1.4));
    plot.addSeries(line("Simulation (kit model)", r.simulation.time, r.simulation.height, kBlue));
    plot.addSeries(
        line("Theory (no delay)", r.theory.time, r.theory.height, kGreen, Qt::DotLine, 1.6));
    if (r.comparison) {
        plot.addVerticalLine(r.comparison->windowStart, kPurple, Qt::DotLine);
        plot.addVerticalLine(r.comparison->windowEnd, kPurple, Qt::DotLine);
    }
    const double end = r.simulation.time.empty() ? 30.0 : r.simulation.time.back();
    std::vector<const std::vector<double>*> curves = {&r.simulation.height,
                                                      &r.simulation.heightReference};
    if (f.record)
        curves.push_back(&f.record->height);
    plot.setHomeRange(std::make_pair(0.0, end), valueRange(curves));
    plot.setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
}

/// Some flight file is there (read or not).
bool anyPresent(const ReportContext& context)
{
    return std::any_of(context.flights.begin(), context.flights.end(),
                       [](const RowFlight& f) { return f.present; });
}

class ExperimentsPart : public ReportPart {
public:
    void write(ReportContext& context) const override
    {
        const std::vector<RowResult> rows = stepResponses(context);
        context.progress.next();
        consistency(context, rows);
        context.progress.next();
    }

private:
    /// 3.1: the saturation table and a figure per row.
    std::vector<RowResult> stepResponses(ReportContext& context) const
    {
        ReportWriter& out = context.out;
        out.section(m_prose, "3.1");
        const bool anyFlight = std::any_of(context.flights.begin(), context.flights.end(),
                                           [](const RowFlight& f) { return bool(f.record); });
        if (!anyFlight && !anyPresent(context))
            out.missing(m_prose.text("3.1 no flights"));
        for (const RowFlight& f : context.flights)
            if (f.present && !f.record)
                out.missing("k_p = " + num(f.row.kp) + ": " + f.problem +
                            " (the row shows the simulation only)");
        std::vector<RowResult> rows;
        for (const RowFlight& f : context.flights)
            rows.push_back(simulateRow(f));
        ReportTable sat;
        sat.name = "table1_saturation";
        sat.title = "Table 1 and the command each step asks for (limit ±1)";
        sat.headers = {"k_p",          "Step at 5 s [m]", "Step at 15 s [m]",
                       "k_p × step 1", "k_p × step 2",    "Largest unsaturated step [m]",
                       "Flight file"};
        for (const RowResult& r : rows) {
            const auto& s = r.saturation.steps;
            const experiment::Table1Row& row = r.flight->row;
            sat.rows.push_back({num(row.kp), num(row.firstStep), num(row.secondStep),
                                s.size() > 0 ? num(s[0].demand, 3) : "",
                                s.size() > 1 ? num(s[1].demand, 3) : "",
                                num(experiment::largestUnsaturatedStep(row.kp), 3),
                                r.flight->record    ? row.flightFile
                                : r.flight->present ? "unreadable"
                                                    : "missing"});
            sat.commands.push_back(context.evidence.plain(
                "simulate", "--table1 " + std::to_string(&r - rows.data() + 1)));
        }
        out.table(sat);
        out.text(m_prose.text("3.1 saturation"));
        for (const RowResult& r : rows) {
            const RowFlight& f = *r.flight;
            const std::string caption =
                "k_p = " + num(f.row.kp) + ": kit simulation" +
                (f.record ? ", real flight " + f.row.flightFile : std::string(" (no flight)")) +
                " and the delay-free theory (scheme 1 matched to ssH)";
            out.figure("table1_kp_" + fileStem(f.row.kp), caption,
                       [&](widgets::PlotWidget& plot) { drawRow(plot, r); });
        }
        out.discussion(m_prose.items("3.1 discussion"));
        return rows;
    }

    /// 3.2: the comparison with the flights and the theory against the kit loop.
    void consistency(ReportContext& context, const std::vector<RowResult>& rows) const
    {
        ReportWriter& out = context.out;
        out.section(m_prose, "3.2");
        ReportTable cmp;
        cmp.name = "comparison";
        cmp.title = "Simulation and theory against the real flights, second step (window in s)";
        cmp.headers = {"k_p",
                       "Window [s]",
                       "Fit sim [%]",
                       "RMSE sim [m]",
                       "Fit theory [%]",
                       "RMSE theory [m]",
                       "Overshoot flight [%]",
                       "Overshoot sim [%]",
                       "Overshoot theory [%]",
                       "Settling flight [s]",
                       "Settling sim [s]",
                       "Settling theory [s]"};
        cmp.transposed = true;
        for (const RowResult& r : rows) {
            if (!r.comparison)
                continue;
            const experiment::FlightComparison& m = *r.comparison;
            cmp.rows.push_back(
                {num(r.flight->row.kp), num(m.windowStart, 3) + "-" + num(m.windowEnd, 3),
                 formatPercent(m.fitPercent), num(m.rmse, 3), formatPercent(m.theoryFitPercent),
                 num(m.theoryRmse, 3), formatPercent(m.flightMetrics.overshootPercent),
                 formatPercent(m.simulationMetrics.overshootPercent),
                 formatPercent(m.theoryMetrics.overshootPercent),
                 num(m.flightMetrics.settlingTime, 3), num(m.simulationMetrics.settlingTime, 3),
                 num(m.theoryMetrics.settlingTime, 3)});
            cmp.commands.push_back(
                context.evidence.plain("compare", context.evidence.data(r.flight->row.flightFile)));
        }
        if (!cmp.rows.empty()) {
            cmp.note = "Fit = 100 (1 - |y - ŷ| / |y - mean y|) as MATLAB compare; settling band "
                       "±5 % of the step; NaN = does not settle inside the window.";
            out.table(cmp);
        } else {
            out.missing(
                m_prose.text(anyPresent(context) ? "3.2 no readable flights" : "3.2 no flights"));
        }
        const int padeOrder = context.options.padeOrder;
        ReportTable theory;
        theory.name = "theory_vs_kit";
        theory.title =
            "Prediction of Fig. 2 (scheme 1 matched to the kit, no delay) and the kit loop";
        theory.headers = {"k_p", "ω_n [rad/s]", "ζ", "Overshoot theory [%]",
                          "Kit closed-loop poles, Pade(" + std::to_string(padeOrder) + ") [1/s]"};
        for (const RowResult& r : rows) {
            const double kp = r.flight->row.kp;
            const experiment::TheoryModel t = experiment::theoryModel(kp);
            const lti::TransferFunction closed =
                height::kitClosedLoop(kp, height::kKitDelay, padeOrder);
            std::vector<std::complex<double>> dominant;
            for (const auto& p : closed.poles())
                if (std::abs(p) < kKitDominantRadius)
                    dominant.push_back(p);
            theory.rows.push_back({num(kp), num(t.naturalFrequency), num(t.dampingRatio),
                                   formatPercent(t.overshootPercent), rootsText(dominant)});
            theory.commands.push_back(
                context.evidence.plain("step", "--loop kit --kp " + commandNumber(kp) +
                                                   (padeOrder == height::kDefaultPadeOrder
                                                        ? std::string()
                                                        : " --pade " + std::to_string(padeOrder))));
        }
        for (const RowResult& r : rows)
            if (r.flight->record)
                theory.commands.push_back(context.evidence.plain(
                    "compare", context.evidence.data(r.flight->row.flightFile)));
        theory.note =
            "Poles with |s| < " + num(kKitDominantRadius) + " rad/s shown (the dominant ones).";
        out.table(theory);
        out.text(m_prose.text("3.2 consistency", {{"delay", num(context.kit.delay)},
                                                  {"limit", num(context.kit.exactLimit.k)},
                                                  {"period", num(sim::kKitControllerPeriod)},
                                                  {"loopDelay", num(sim::kKitLoopDelay)}}));
        out.discussion(m_prose.items("3.2 discussion"));
    }

    Prose m_prose{":/report/experiments.md"};
};

} // namespace

std::unique_ptr<ReportPart> experimentsPart()
{
    return std::make_unique<ExperimentsPart>();
}

} // namespace ardrone::report
