// Sections 2.10-2.11: the two height control schemes, the root loci of scheme 1 and of the
// kit's loop with its delay.
#include "app/report/report_part.h"

#include "core/common/format.h"
#include "core/height/height_control.h"
#include "core/height/locus_ranges.h"
#include "core/lti/step_info.h"
#include "core/lti/time_response.h"
#include "core/rlocus/delay_locus.h"
#include "core/rlocus/root_locus.h"
#include "core/sim/hover_simulation.h"

#include "app/report/report_plots.h"
#include "app/report/report_text.h"
#include "widgets/common/gain_colors.h"
#include "widgets/plot/plot_widget.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ardrone::report {

namespace {

using Complex = std::complex<double>;
using widgets::MarkerShape;

constexpr double kStepDuration = 5.0;       ///< step responses of 2.10 [s]
constexpr double kStepSampleTime = 0.005;   ///< their sample time [s]
constexpr double kKitLocusGainFactor = 2.0; ///< kit loci to this many times the stability limit
constexpr int kLocusPoints = 300;           ///< gain grid hint of the plotted loci
/// Two step responses closer than this everywhere are one curve [m].
constexpr double kSameCurveTolerance = 1e-3;
/// A Pade locus whose stability limit is this close to the exact one (relative) is drawn on
/// top of it: not drawn.
constexpr double kVisibleLimitError = 0.01;

double maxDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    double largest = a.size() == b.size() ? 0.0 : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        largest = std::max(largest, std::abs(a[i] - b[i]));
    return largest;
}

/// The stability limit as the text and its table print it (one rounding for both).
std::string limitText(double value)
{
    return num(value);
}

/// " --kd KD" when k_d is not the commands' default (m x 5.81998 1/s).
std::string kdOption(const ReportContext& context)
{
    return context.options.kd > 0.0 ? " --kd " + commandNumber(context.kd) : std::string();
}

rlocus::RootLocus locusUpTo(const height::LocusLoop& loop, double kMax)
{
    rlocus::RootLocusOptions options;
    options.kMax = kMax;
    options.pointsHint = kLocusPoints;
    return rlocus::rootLocus(loop.num, loop.den, options);
}

/// Closed-loop roots of `loop` at each gain of Table 1, in its order.
std::vector<std::vector<Complex>> table1Roots(const height::LocusLoop& loop)
{
    std::vector<std::vector<Complex>> roots;
    for (const auto& row : experiment::table1())
        roots.push_back(rlocus::closedLoopRoots(loop.num, loop.den, row.kp));
    return roots;
}

void addAll(std::vector<Complex>& to, const std::vector<std::vector<Complex>>& from)
{
    for (const auto& roots : from)
        to.insert(to.end(), roots.begin(), roots.end());
}

/// The closed-loop poles at the Table 1 gains, each gain in its colour (as on every view).
void addTable1Markers(widgets::RootLocusPlot& plot, const std::vector<std::vector<Complex>>& roots)
{
    const std::vector<experiment::Table1Row>& rows = experiment::table1();
    for (std::size_t i = 0; i < rows.size() && i < roots.size(); ++i)
        plot.addPoints(roots[i], "k_p = " + QString::fromStdString(num(rows[i].kp)),
                       widgets::gainColor(plot.theme(), rows[i].kp), MarkerShape::Diamond, 8.0);
}

class HeightControlPart : public ReportPart {
public:
    void write(ReportContext& context) const override
    {
        schemes(context);
        context.progress.next();
        scheme1Loci(context);
        kitLoci(context);
        stabilityLimit(context);
        context.progress.next();
    }

private:
    /// 2.10: closed loops and step responses of both schemes.
    void schemes(ReportContext& context) const
    {
        ReportWriter& out = context.out;
        const double kp = context.kp, kd = context.kd, mass = context.parameters.mass;
        out.section(m_prose, "2.10");
        const height::SchemeComparison cmp = height::compareSchemes(kp, kd, mass);
        out.text(
            m_prose.text("2.10 schemes", {{"kp", num(kp)}, {"kd", num(kd)}, {"mass", num(mass)}}));
        ReportTable t;
        t.name = "schemes_closed_loop";
        t.title = "Closed loops h/h_ref of the two schemes";
        t.headers = {"Scheme",      "Symbolic", "Numeric",       "Poles [1/s]",    "Zeros [1/s]",
                     "ω_n [rad/s]", "ζ",        "Overshoot [%]", "Settling 2% [s]"};
        t.transposed = true;
        for (const height::SchemeFigures* f : {&cmp.scheme1, &cmp.scheme2}) {
            const lti::StepInfo info = lti::stepInfo(f->closedLoop);
            t.rows.push_back({f->name == "scheme1" ? "Scheme 1 (Fig. 2)" : "Scheme 2 (Fig. 3)",
                              f->symbolic.text(), tfText(f->closedLoop), rootsText(f->poles),
                              rootsText(f->zeros),
                              num(f->naturalFrequency) + " = " + f->naturalFrequencyText,
                              num(f->dampingRatio) + " = " + f->dampingRatioText,
                              formatPercent(info.overshootPercent), num(info.settlingTime, 3)});
        }
        const std::string gains = "--kp " + commandNumber(kp) + kdOption(context);
        t.commands = {context.evidence.loop("step", "--loop scheme1 " + gains),
                      context.evidence.loop("step", "--loop scheme2 " + gains)};
        out.table(t);
        const auto step = [&](const lti::TransferFunction& closedLoop) {
            return lti::step(closedLoop, kStepDuration, kStepSampleTime);
        };
        const lti::TimeResponse s1 = step(height::scheme1ClosedLoop(kp, kd, mass));
        const lti::TimeResponse s2 = step(height::scheme2ClosedLoop(kp, kd, mass));
        const lti::TimeResponse s2eq =
            step(height::scheme2ClosedLoop(cmp.equivalentScheme2Kp, kd, mass));
        // With k_d = 1 the gain with scheme 1's poles is k_p itself: one curve, not two on top
        // of each other.
        const bool sameCurve = maxDifference(s2.output, s2eq.output) < kSameCurveTolerance;
        out.figure(
            "schemes_step",
            "Unit step responses of the closed loops of both schemes (k_p = " + num(kp) +
                ", k_d = " + num(kd) + " N s/m)",
            [&](widgets::PlotWidget& plot) {
                plot.setTitle("Height step responses, schemes 1 and 2");
                plot.setAxisLabels({"Time t", "s"}, {"Height h", "m"});
                plot.addSeries(line("Scheme 1", s1.time, s1.output, kBlue));
                plot.addSeries(line(sameCurve
                                        ? QStringLiteral("Scheme 2, same gains (scheme 1's poles)")
                                        : QStringLiteral("Scheme 2, same gains"),
                                    s2.time, s2.output, kOrange));
                if (!sameCurve)
                    plot.addSeries(line(
                        "Scheme 2, k_p = " + QString::fromStdString(num(cmp.equivalentScheme2Kp)) +
                            " (scheme 1's poles)",
                        s2eq.time, s2eq.output, kGreen, Qt::DashLine));
                plot.addHorizontalLine(1.0, kGrey, Qt::DotLine);
                plot.setHomeRange(std::make_pair(0.0, kStepDuration),
                                  valueRange({&s1.output, &s2.output, &s2eq.output}));
                plot.setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
            });
        std::vector<std::string> staff;
        for (const std::string& note : cmp.notes)
            staff.push_back(asSentence(note));
        for (const std::string& paragraph : m_prose.items("2.10 discussion"))
            staff.push_back(paragraph);
        out.discussion(staff);
    }

    /// 2.11: the loci of scheme 1 in k_p and in k_d and their special points.
    void scheme1Loci(ReportContext& context) const
    {
        ReportWriter& out = context.out;
        const double kp = context.kp, kd = context.kd, mass = context.parameters.mass;
        out.section(m_prose, "2.11");
        const height::LocusLoop loop = height::scheme1LocusInKp(kd, mass);
        const rlocus::RootLocus locus = locusUpTo(loop, height::kScheme1LocusMaxKp);
        const height::AnalyticBreakaway br = height::scheme1Breakaway(kd, mass);
        // The text quotes the table's numbers: the locus' own breakaway and poles.
        const double breakaway =
            locus.breakaways.empty() ? br.point : locus.breakaways.front().point.real();
        const double breakawayGain =
            locus.breakaways.empty() ? br.gain : locus.breakaways.front().k;
        out.text(m_prose.text("2.11 locus in k_p", {{"characteristic", loop.characteristic},
                                                    {"lagPole", num(-kd / mass)},
                                                    {"breakaway", num(breakaway)},
                                                    {"breakawayGain", num(breakawayGain)},
                                                    {"centroid", num(locus.asymptotes.centroid)}}));
        const std::vector<std::vector<Complex>> gainRoots = table1Roots(loop);
        std::vector<Complex> extent = locus.poles;
        extent.push_back(locus.breakaways.empty() ? Complex(br.point, 0.0)
                                                  : locus.breakaways.front().point);
        addAll(extent, gainRoots);
        out.sPlaneFigure(
            "rlocus_scheme1_kp",
            "Root locus of scheme 1 in k_p (0..." + num(height::kScheme1LocusMaxKp) +
                ", k_d = " + num(kd) + " N s/m); markers: closed-loop poles at the Table 1 gains",
            [&](widgets::RootLocusPlot& plot) {
                setUpSPlane(plot, "Scheme 1: root locus in k_p", extent);
                plot.addBranches(curvesOf(locus.branches), "Locus", kBlue);
                plot.addPoles(locus.poles, "Open-loop poles", kRed);
                std::vector<Complex> breakaways;
                for (const auto& b : locus.breakaways)
                    breakaways.push_back(b.point);
                plot.addPoints(breakaways, "Breakaway", kPurple, MarkerShape::Square, 9.0);
                addTable1Markers(plot, gainRoots);
            });

        const height::LocusLoop inKd = height::scheme1LocusInKd(kp, mass);
        const double kdMax = height::kScheme1LocusMaxKdFactor * mass;
        const rlocus::RootLocus locusKd = locusUpTo(inKd, kdMax);
        std::vector<Complex> extentKd = locusKd.poles;
        extentKd.insert(extentKd.end(), locusKd.zeros.begin(), locusKd.zeros.end());
        for (const auto& b : locusKd.breakaways)
            extentKd.push_back(b.point);
        out.sPlaneFigure("rlocus_scheme1_kd",
                         "Root locus of scheme 1 in k_d (0..." + num(kdMax) +
                             " N s/m, k_p = " + num(kp) +
                             "): the circle around the zero -k_p and the break-in at -2 k_p",
                         [&](widgets::RootLocusPlot& plot) {
                             setUpSPlane(plot, "Scheme 1: root locus in k_d", extentKd);
                             plot.addBranches(curvesOf(locusKd.branches), "Locus", kBlue);
                             plot.addPoles(locusKd.poles, "Open-loop poles", kRed);
                             plot.addZeros(locusKd.zeros, "Zero", kRed);
                         });

        ReportTable pts;
        pts.name = "rlocus_scheme1_points";
        pts.title = "Special points of the scheme-1 loci";
        pts.headers = {"Locus", "Kind", "Point [1/s]", "Gain"};
        pts.rows.push_back({"in k_p", "open-loop poles", rootsText(locus.poles), "k_p = 0"});
        for (const auto& b : locus.breakaways)
            pts.rows.push_back(
                {"in k_p", rlocus::kindName(b.kind), complexText(b.point), "k_p = " + num(b.k)});
        std::string angles;
        for (double angle : locus.asymptotes.anglesDeg)
            angles += (angles.empty() ? "" : ", ") + num(angle);
        pts.rows.push_back(
            {"in k_p", "asymptote centroid", num(locus.asymptotes.centroid),
             std::to_string(locus.asymptotes.count) + " asymptotes at " + angles + " deg"});
        for (const auto& b : locusKd.breakaways)
            pts.rows.push_back(
                {"in k_d", rlocus::kindName(b.kind), complexText(b.point), "k_d = " + num(b.k)});
        pts.commands = {
            context.evidence.loop("rlocus", "--loop scheme1" + kdOption(context)),
            context.evidence.loop("rlocus", "--loop scheme1 --gain kd --kp " + commandNumber(kp))};
        out.table(pts);
    }

    /// 2.11: the kit's loop k_p H(s) e^(-s tau), its delay as a Pade approximant and exact.
    void kitLoci(ReportContext& context) const
    {
        ReportWriter& out = context.out;
        const height::KitLoopAnalysis& kit = context.kit;
        const int padeOrder = context.options.padeOrder;
        out.subheading(m_prose.text("2.11 kit heading"));
        out.text(m_prose.text("2.11 kit loop", {{"plant", tfText(kit.plant)},
                                                {"delay", num(kit.delay)},
                                                {"limit", limitText(kit.exactLimit.k)},
                                                {"omega", limitText(kit.exactLimit.omega)}}));
        ReportTable plant;
        plant.name = "kit_loop";
        plant.title = "The kit's loop k_p H(s) e^(-s tau)";
        plant.headers = {"Quantity", "Value"};
        plant.rows = {
            {"H(s)", tfText(kit.plant)},
            {"poles of H [1/s]", rootsText(kit.plant.poles())},
            {"zeros of H [1/s]", rootsText(kit.plant.zeros())},
            {"delay tau [s]", num(kit.delay)},
            {"controller period Ts of the simulation [s]", num(sim::kKitControllerPeriod)},
            {"loop delay of the simulation, tau + Ts [s]", num(sim::kKitLoopDelay)}};
        plant.note = "The simulation (3.1, 3.2) samples the P controller every Ts and hands its "
                     "output to the plant one period later (the rate transition). H's pole next "
                     "to 0 is the kit's identified ssH as given (its A's off-diagonal product): "
                     "an integrator to within the kit's numbers, drawn at the origin.";
        plant.commands = {context.evidence.plain("rlocus", "--loop kit"),
                          context.evidence.plain("simulate", "--table1 1")};
        out.table(plant);
        const double kMax = kKitLocusGainFactor * (kit.exactLimit.found ? kit.exactLimit.k : 5.0);
        const height::LocusLoop pade = height::kitLocus(height::kKitDelay, padeOrder);
        const rlocus::RootLocus padeLocus = locusUpTo(pade, kMax);
        const rlocus::RootLocus freeLocus = locusUpTo(height::kitLocus(0.0, padeOrder), kMax);
        const std::vector<std::vector<Complex>> gainRoots = table1Roots(pade);
        std::vector<Complex> extent = padeLocus.poles;
        addAll(extent, gainRoots); // every marked pole in view: no label at the edge
        extent.insert(extent.end(), padeLocus.zeros.begin(), padeLocus.zeros.end());
        for (const auto& cr : padeLocus.crossings)
            extent.push_back(cr.root);
        const QString padeName = QString::fromStdString("Pade(" + std::to_string(padeOrder) + ")");
        out.sPlaneFigure("rlocus_kit_pade",
                         "Root locus of the kit loop k_p H(s) with the delay as " +
                             padeName.toStdString() + " (k_p 0..." + num(kMax) +
                             "), beside the delay-free locus; markers: Table 1 gains",
                         [&](widgets::RootLocusPlot& plot) {
                             setUpSPlane(plot, "Kit loop, delay as " + padeName, extent);
                             plot.addBranches(curvesOf(freeLocus.branches), "Without delay", kGrey,
                                              Qt::DashLine, 1.2);
                             plot.addBranches(curvesOf(padeLocus.branches), padeName, kBlue);
                             plot.addPoles(padeLocus.poles, "Open-loop poles", kRed);
                             plot.addZeros(padeLocus.zeros, "Open-loop zeros", kRed);
                             addTable1Markers(plot, gainRoots);
                         });

        rlocus::DelayLocusOptions options;
        options.kMax = kMax;
        options.pointsHint = kLocusPoints;
        options.padeOrders = {padeOrder};
        const rlocus::DelayLocus exact =
            rlocus::delayRootLocus(kit.plant.num, kit.plant.den, height::kKitDelay, options);
        std::vector<Complex> exactExtent = kit.plant.poles();
        for (const auto& b : exact.branches)
            for (const auto& p : b.points)
                if (std::abs(p.root) < 0.5 * exact.regionRadius)
                    exactExtent.push_back(p.root);
        std::vector<Complex> crossings;
        for (const auto& cr : exact.crossings) {
            crossings.push_back(cr.root);
            crossings.push_back(std::conj(cr.root));
        }
        // A Pade locus on top of the exact one would be a legend entry for a hidden curve: it is
        // drawn only where it differs visibly (its stability limit off by a per cent or more).
        std::optional<double> padeError;
        for (const auto& p : kit.padeLimits)
            if (p.order == padeOrder && p.found)
                padeError = p.relativeError;
        const bool padeVisible = padeError && std::abs(*padeError) >= kVisibleLimitError;
        const std::string against =
            padeVisible ? " against " + padeName.toStdString()
                        : "; " + padeName.toStdString() + " lies on it at this scale" +
                              (padeError ? " (its stability limit within " +
                                               num(100.0 * std::abs(*padeError), 3) + " %)"
                                         : std::string());
        out.sPlaneFigure(
            "rlocus_kit_exact",
            "Root locus of the kit loop with the exact delay e^(-" + num(height::kKitDelay) +
                " s) (dominant roots, |s| < " + num(exact.regionRadius, 3) + " rad/s)" + against,
            [&](widgets::RootLocusPlot& plot) {
                setUpSPlane(plot, "Kit loop, exact delay", exactExtent);
                if (padeVisible && !exact.pade.empty())
                    plot.addBranches(curvesOf(exact.pade.front().locus.branches), padeName, kOrange,
                                     Qt::DashLine, 1.2);
                plot.addBranches(curvesOf(exact.branches), "Exact delay", kBlue);
                plot.addPoles(kit.plant.poles(), "Open-loop poles", kRed);
                plot.addPoints(crossings, "Stability limit", kPurple, MarkerShape::Square, 9.0);
            });
    }

    /// 2.11: where the kit loop becomes unstable, exactly and with each Pade order.
    void stabilityLimit(ReportContext& context) const
    {
        const height::KitLoopAnalysis& kit = context.kit;
        ReportTable lim;
        lim.name = "kit_stability_limit";
        lim.title = "Stability limit of the kit loop (first imaginary-axis crossing)";
        lim.headers = {"Delay model", "k_p limit", "ω [rad/s]", "Error vs exact [%]"};
        lim.rows.push_back({"exact e^(-s tau)",
                            kit.exactLimit.found ? limitText(kit.exactLimit.k) : "none",
                            kit.exactLimit.found ? limitText(kit.exactLimit.omega) : "", "0"});
        for (const auto& p : kit.padeLimits)
            lim.rows.push_back({"Pade(" + std::to_string(p.order) + ")",
                                p.found ? num(p.k) : "none", p.found ? num(p.omega) : "",
                                p.found ? num(100.0 * p.relativeError, 3) : ""});
        lim.note = "Without the delay: breakaway at s = " + num(kit.breakawayPoint) +
                   " 1/s for k_p = " + num(kit.breakawayGain) + ", no crossing.";
        lim.commands = {
            context.evidence.plain("rlocus", "--loop kit --pade exact --compare 1,2,3,4,5"),
            context.evidence.plain("rlocus", "--loop kit --delay 0")};
        context.out.table(lim);
        std::vector<std::string> staff = m_prose.items("2.11 discussion");
        context.out.discussion(staff);
    }

    Prose m_prose{":/report/height_control.md"};
};

} // namespace

std::unique_ptr<ReportPart> heightControlPart()
{
    return std::make_unique<HeightControlPart>();
}

} // namespace ardrone::report
