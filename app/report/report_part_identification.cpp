// Section 3.3: the grey-box identification of the closed-loop height dynamics from the Table 1
// flights, its pole-zero map against the root locus of 2.11 and the residuals.
#include "app/report/report_part.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/flight_window.h"
#include "core/ident/greybox_structures.h"
#include "core/ident/identification.h"
#include "core/ident/parameter_equality.h"
#include "core/ident/structure_search.h"
#include "core/rlocus/root_locus.h"

#include "app/report/report_plots.h"
#include "app/report/report_text.h"
#include "widgets/common/gain_colors.h"
#include "widgets/plot/plot_widget.h"

#include <algorithm>

namespace ardrone::report {

namespace {

using Complex = std::complex<double>;
using widgets::MarkerShape;

constexpr double kSquareMetresToMm2 = 1e6;
/// Significant digits of the identified parameters (table and text).
constexpr int kParameterDigits = 4;
/// The inner loop's locus up to this many times the largest Table 1 gain.
constexpr double kInnerLocusGainFactor = 2.0;
constexpr int kLocusPoints = 300; ///< gain grid hint of the plotted locus

std::vector<Complex> dominantRoots(const std::vector<Complex>& roots)
{
    std::vector<Complex> out;
    for (const auto& r : roots)
        if (std::abs(r) < kDominantPoleRadius)
            out.push_back(r);
    return out;
}

/// "--data flight-data/A.mat --data ..." of the identified flights.
std::string dataOptions(const ReportContext& context, const std::vector<ident::FlightData>& data)
{
    std::string options;
    for (const ident::FlightData& f : data)
        options += (options.empty() ? "" : " ") + context.evidence.data(f.name);
    return options;
}

class IdentificationPart : public ReportPart {
public:
    void write(ReportContext& context) const override
    {
        ReportWriter& out = context.out;
        out.section(m_prose, "3.3");
        for (const std::string& problem : context.identificationProblems)
            out.missing(problem);
        IdentificationJobs* jobs = context.identification;
        std::vector<std::string> staff; ///< the workbench's discussion, once there are results
        if (!context.options.identification) {
            out.missing(m_prose.text("3.3 switched off"));
        } else if (!jobs) {
            const bool present = std::any_of(context.flights.begin(), context.flights.end(),
                                             [](const RowFlight& f) { return f.present; });
            out.missing(m_prose.text(present ? "3.3 no readable flights" : "3.3 no flights"));
        } else {
            const ident::IdentificationRequest& request = jobs->request();
            const ident::IdentificationResult& id = jobs->identification(context.progress);
            const std::string data = dataOptions(context, request.flights);
            const std::string structure = data + " --structure " +
                                          context.options.identificationStructure +
                                          context.evidence.identifyMass();
            const std::string identify = context.evidence.plain("identify", structure);
            tables(out, id, ident::structureName(request.structure), identify);
            fits(out, id, request.flights);
            poleZeroMap(out, id);
            residuals(out, id);
            quality(out, id, identify);
            if (const auto& search = jobs->search(context.progress))
                structureSearch(
                    out, request.flights, *search,
                    context.evidence.plain("identify", data +
                                                           " --structure-search "
                                                           "--crossval" +
                                                           context.evidence.identifyMass()));
            if (const auto& equality = jobs->equality(context.progress))
                sameDrone(out, *equality,
                          context.evidence.plain("identify", structure + " --equality"));
            staff = {id.summary};
            for (const std::string& paragraph : m_prose.items("3.3 discussion"))
                staff.push_back(paragraph);
        }
        // The question asks to compare and explain, identified or not.
        out.discussion(staff);
        context.progress.next();
    }

private:
    /// The structure in words, the parameters, the per-flight table and the pole-zero CSV.
    void tables(ReportWriter& out, const ident::IdentificationResult& id,
                const std::string& structureName, const std::string& command) const
    {
        const ProseFields structure = {{"structure", structureName}};
        const bool rateTransition =
            id.greyBox && ident::greyBoxStructure(id.greyBox->model.structure).rateTransition;
        std::string text = m_prose.text(!id.greyBox      ? "3.3 per flight"
                                        : rateTransition ? "3.3 grey box"
                                                         : "3.3 grey box without rate transition",
                                        structure);
        if (id.innerLoop)
            // The parameters' digits (the table's): one number, one rounding.
            text += " " + m_prose.text("3.3 inner loop",
                                       {{"innerLoop", tfText(*id.innerLoop, kParameterDigits)}});
        out.text(text);
        if (id.greyBox) {
            ReportTable p;
            p.name = "ident_parameters";
            p.title = "Identified parameters (± one standard deviation)";
            p.headers = {"Parameter", "Value", "Std", "Unit"};
            for (const auto& np : id.greyBox->params)
                p.rows.push_back(
                    {np.name, num(np.value, kParameterDigits), num(np.std, 2), np.unit});
            p.commands = {command};
            out.table(p);
        }
        ReportTable fl;
        fl.note = "Identified poles with |s| < " + num(kDominantPoleRadius) +
                  " rad/s (the dominant ones); tables/ident_pole_zero.csv lists all. ζ identified "
                  "is that of the slowest-decaying complex pole of all of them (identify --json's "
                  "damping_ratio), which may lie beyond " +
                  num(kDominantPoleRadius) + " rad/s.";
        fl.name = "ident_flights";
        fl.title = "Per flight: fit, closed-loop poles identified and predicted by the delay-free "
                   "root locus";
        fl.headers = {"k_p",
                      "Fit [%]",
                      "Residuals white",
                      "Identified poles [1/s]",
                      "ζ identified (all poles)",
                      "Root-locus poles [1/s]",
                      "ζ root locus"};
        for (const auto& f : id.flights)
            fl.rows.push_back(
                {num(f.kp), num(f.fitPercent, 3), f.residualAnalysis.whiteResiduals ? "yes" : "no",
                 rootsText(dominantRoots(f.closedLoop.poles)), num(f.closedLoop.dampingRatio, 3),
                 rootsText(f.closedLoop.rootLocusPoles),
                 num(f.closedLoop.rootLocusDampingRatio, 3)});
        fl.commands = {command};
        out.table(fl);
        ReportTable pz;
        pz.name = "ident_pole_zero";
        pz.title = "Pole-zero data of the identified closed loops";
        pz.headers = {"k_p", "Kind", "Real [1/s]", "Imaginary [rad/s]"};
        for (const auto& f : id.flights) {
            const auto add = [&](const std::vector<Complex>& roots, const char* kind) {
                for (const auto& r : roots)
                    pz.rows.push_back({num(f.kp), kind, num(r.real()), num(r.imag())});
            };
            add(f.closedLoop.poles, "identified pole");
            add(f.closedLoop.zeros, "zero");
            add(f.closedLoop.rootLocusPoles, "root-locus pole");
        }
        // The CSV holds everything; the PDF shows the per-flight table above instead.
        out.csvOnly(pz);
    }

    /// The identified model against each flight.
    static void fits(ReportWriter& out, const ident::IdentificationResult& id,
                     const std::vector<ident::FlightData>& data)
    {
        for (std::size_t i = 0; i < id.flights.size(); ++i) {
            const ident::FlightIdentification& f = id.flights[i];
            std::vector<double> t, measured, simulated;
            if (f.greyBox) {
                t = f.greyBox->time;
                measured = f.greyBox->measured;
                simulated = f.greyBox->simulated;
            } else if (f.transferFunction) {
                t = data[i].time;
                measured = data[i].height;
                simulated = f.transferFunction->simulated;
            }
            if (t.empty())
                continue;
            out.figure(
                "ident_fit_kp_" + fileStem(f.kp),
                "Identified model against the flight, k_p = " + num(f.kp) + " (fit " +
                    num(f.fitPercent, 3) + " %)",
                [&](widgets::PlotWidget& plot) {
                    plot.setTitle(QString::fromStdString("Identification, k_p = " + num(f.kp)));
                    plot.setAxisLabels({"Time t", "s"}, {"Height h", "m"});
                    plot.addSeries(line("Real flight", t, measured, kOrange, Qt::SolidLine, 1.4));
                    plot.addSeries(line("Identified model", t, simulated, kBlue));
                    plot.setHomeRange(std::make_pair(t.front(), t.back()),
                                      valueRange({&measured, &simulated}));
                    plot.setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
                },
                kFigureHeight * 3 / 4);
        }
    }

    /// Pole-zero map against the root locus of the identified delay-free inner loop.
    static void poleZeroMap(ReportWriter& out, const ident::IdentificationResult& id)
    {
        std::optional<rlocus::RootLocus> innerLocus;
        if (id.innerLoop) {
            rlocus::RootLocusOptions options;
            options.kMax = kInnerLocusGainFactor * experiment::table1().back().kp;
            options.pointsHint = kLocusPoints;
            innerLocus = rlocus::rootLocus(id.innerLoop->num, id.innerLoop->den, options);
        }
        std::vector<Complex> extent;
        for (const auto& f : id.flights) {
            for (const auto& p : dominantRoots(f.closedLoop.poles))
                extent.push_back(p);
            extent.insert(extent.end(), f.closedLoop.rootLocusPoles.begin(),
                          f.closedLoop.rootLocusPoles.end());
        }
        const std::vector<Complex> zeros = id.flights.empty()
                                               ? std::vector<Complex>{}
                                               : dominantRoots(id.flights.front().closedLoop.zeros);
        out.sPlaneFigure(
            "ident_pole_zero",
            "Pole-zero map of the identified closed loops (crosses, one colour per k_p) and the "
            "poles the delay-free root locus predicts (diamonds); the identified poles with |s| "
            "< " +
                num(kDominantPoleRadius) + " rad/s, tables/ident_pole_zero.csv lists all",
            [&](widgets::RootLocusPlot& plot) {
                setUpSPlane(plot, "Identified closed loops against the root locus", extent);
                if (innerLocus)
                    plot.addBranches(curvesOf(innerLocus->branches), "Root locus (no delay)", kGrey,
                                     Qt::DashLine, 1.2);
                for (std::size_t i = 0; i < id.flights.size(); ++i) {
                    const auto& f = id.flights[i];
                    const QString k = QString::fromStdString(num(f.kp));
                    const std::vector<Complex> dominant = dominantRoots(f.closedLoop.poles);
                    if (!dominant.empty())
                        plot.addPoles(dominant, "Identified, k_p = " + k,
                                      widgets::gainColor(plot.theme(), f.kp));
                    plot.addPoints(f.closedLoop.rootLocusPoles, "Root locus, k_p = " + k,
                                   widgets::gainColor(plot.theme(), f.kp), MarkerShape::Diamond,
                                   8.0);
                }
                plot.addZeros(zeros, "Zeros", kBrown);
            });
    }

    /// How far each model can be trusted: MATLAB's criteria, then every warning in words (the
    /// residual notes only counted: they hold for every structure on these flights).
    static void quality(ReportWriter& out, const ident::IdentificationResult& id,
                        const std::string& command)
    {
        ReportTable q;
        q.name = "ident_quality";
        q.title = "Model quality per flight (MATLAB's definitions: AIC = N ln MSE + 2 n_p + "
                  "N (ln 2π + 1))";
        q.headers = {"k_p",  "N",   "n_p",      "MSE [mm²]", "FPE [mm²]",
                     "AICc", "BIC", "Warnings", "Notes"};
        std::vector<std::string> items;
        const auto collect = [&items](const std::string& who,
                                      const std::vector<ident::FitWarning>& warnings) {
            int notes = 0;
            for (const ident::FitWarning& w : warnings) {
                if (w.severity == ident::kWarningSeverity)
                    items.push_back(who + ": " + w.message + " [" + w.code + "]");
                else
                    ++notes;
            }
            return notes;
        };
        collect("Joint model", id.warnings);
        for (const auto& f : id.flights) {
            const std::size_t before = items.size();
            const int notes = collect("k_p = " + num(f.kp), f.warnings);
            const ident::FitQuality& fq = f.quality;
            q.rows.push_back({num(f.kp), std::to_string(fq.samples),
                              std::to_string(fq.freeParameters),
                              num(fq.mse * kSquareMetresToMm2, 3),
                              num(fq.fpe * kSquareMetresToMm2, 3), num(fq.aicc, 5), num(fq.bic, 5),
                              std::to_string(items.size() - before), std::to_string(notes)});
        }
        if (id.greyBox && !id.flights.empty()) {
            int shared = 0;
            for (const auto& np : id.greyBox->params)
                shared += np.name == "kd" ? 0 : 1;
            q.note = "n_p = " + std::to_string(id.flights.front().quality.freeParameters) +
                     ": the joint model's " + std::to_string(shared) +
                     " parameters and this flight's own initial height h0. The structure search's "
                     "k counts the joint parameters only (" +
                     std::to_string(shared) + " for " + ident::structureName(id.structure) + ").";
        }
        q.commands = {command};
        out.table(q);
        if (items.empty())
            out.text("No warning: no pole or zero outside the data's band, no near cancellation, "
                     "every parameter determined within its own size.");
        else
            out.bullets(items);
    }

    /// Every candidate structure, ranked by leave-one-flight-out fit, and the held-out table
    /// (gain-independent structures x flights).
    static void structureSearch(ReportWriter& out, const std::vector<ident::FlightData>& data,
                                const ident::StructureSearchResult& search,
                                const std::string& command)
    {
        out.subheading("Choosing a structure");
        ReportTable ranking;
        ranking.name = "ident_structure_search";
        ranking.title = "Candidate structures ranked by leave-one-flight-out fit (per-flight "
                        "transfer functions cannot predict another gain's flight: ranked by AICc "
                        "only)";
        ranking.headers = {"Structure",        "In words", "k",       "Fit [%]",
                           "Held-out fit [%]", "AICc",     "Warnings"};
        ReportTable heldOut;
        heldOut.name = "ident_held_out";
        heldOut.title = "Held-out flights: each predicted by the structure fitted to the other "
                        "three [%]";
        heldOut.headers = {"Structure"};
        for (const ident::FlightData& f : data)
            heldOut.headers.push_back("k_p = " + num(f.kp));
        for (const ident::SearchCandidate& c : search.candidates) {
            if (!c.failure.empty()) {
                ranking.rows.push_back({c.name, c.description, "", "", "", "", c.failure});
                continue;
            }
            ranking.rows.push_back(
                {c.name, c.description, std::to_string(c.freeParameters),
                 formatPercent(c.estimationFitPercent),
                 c.crossValidationFit ? formatPercent(*c.crossValidationFit) : "—", num(c.aicc, 6),
                 std::to_string(c.warnings.size())});
            if (c.crossValidationFits.size() == data.size()) {
                std::vector<std::string> row = {c.name};
                for (double fit : c.crossValidationFits)
                    row.push_back(formatPercent(fit));
                heldOut.rows.push_back(row);
            }
        }
        ranking.commands = {command};
        heldOut.commands = {command};
        out.table(ranking);
        out.text(search.proposal);
        out.table(heldOut);
    }

    /// One inner loop for all gains? Per-flight fits against the joint one.
    static void sameDrone(ReportWriter& out, const ident::EqualityResult& r,
                          const std::string& command)
    {
        ReportTable t;
        t.name = "ident_equality";
        t.title = "Inner-loop parameters fitted to each flight alone (95 % intervals) and jointly";
        t.headers = {"Parameter"};
        for (double kp : r.kps)
            t.headers.push_back("k_p = " + num(kp));
        t.headers.insert(t.headers.end(), {"Joint", "p (equal)"});
        for (const ident::ParameterSpread& p : r.parameters) {
            std::vector<std::string> row = {p.name + (p.unit.empty() ? "" : " [" + p.unit + "]")};
            for (std::size_t i = 0; i < p.values.size(); ++i)
                row.push_back(!(p.stds[i] <= std::abs(p.values[i]))
                                  ? num(p.values[i], 3) + " (this flight alone does not "
                                                          "determine it)"
                                  : num(p.values[i], 3) + " [" + num(p.intervals[i].first, 3) +
                                        ", " + num(p.intervals[i].second, 3) + "]");
            row.push_back(num(p.joint, 3) + " ± " + num(p.jointStd, 2));
            row.push_back(num(p.pValue, 2));
            t.rows.push_back(row);
        }
        t.commands = {command};
        out.table(t);
        // The test over all parameters, so the sentence below quotes a table.
        ReportTable test;
        test.name = "ident_equality_test";
        test.title = "Wald test of equal parameters over all flights";
        test.headers = {"W", "Degrees of freedom", "p", "Equal parameters"};
        test.rows = {{ident::equalityStatisticText(r), std::to_string(r.degreesOfFreedom),
                      ident::equalityPValueText(r), r.equal ? "not rejected" : "rejected"}};
        test.commands = {command};
        out.table(test);
        out.text(r.summary);
    }

    /// Residual whiteness.
    static void residuals(ReportWriter& out, const ident::IdentificationResult& id)
    {
        out.figure(
            "ident_residuals", "Autocorrelation of the residuals per flight with the 99 % band",
            [&](widgets::PlotWidget& plot) {
                plot.setTitle("Residual autocorrelation");
                plot.setAxisLabels({"Lag", "samples"}, {"Autocorrelation", ""});
                double band = 0.0;
                for (std::size_t i = 0; i < id.flights.size(); ++i) {
                    const auto& ra = id.flights[i].residualAnalysis;
                    std::vector<double> lags(ra.autoLags.begin(), ra.autoLags.end());
                    plot.addSeries(line("k_p = " + QString::fromStdString(num(id.flights[i].kp)),
                                        lags, ra.autocorrelation,
                                        widgets::gainColor(plot.theme(), id.flights[i].kp)));
                    band = std::max(band, ra.autocorrelationBand);
                }
                plot.addHorizontalLine(band, kGrey, Qt::DashLine);
                plot.addHorizontalLine(-band, kGrey, Qt::DashLine);
                plot.setHomeRange(std::nullopt, std::make_pair(-1.05, 1.05));
            },
            kFigureHeight * 3 / 4);
    }

    Prose m_prose{":/report/identification.md"};
};

} // namespace

std::vector<ident::FlightData> identificationFlights(const std::vector<RowFlight>& flights,
                                                     std::vector<std::string>& problems)
{
    std::vector<ident::FlightData> data;
    for (const RowFlight& f : flights) {
        if (!f.record)
            continue;
        try {
            const io::FlightWindow w = io::detectFlightWindow(*f.record);
            data.push_back(ident::prepareFlight(*f.record, f.row.kp, experiment::table1Steps(f.row),
                                                w.identificationStart, w.identificationEnd));
            data.back().name = f.row.flightFile;
        } catch (const InputError& error) {
            problems.push_back(f.shown + ": " + error.what());
        }
    }
    return data;
}

std::unique_ptr<ReportPart> identificationPart()
{
    return std::make_unique<IdentificationPart>();
}

} // namespace ardrone::report
