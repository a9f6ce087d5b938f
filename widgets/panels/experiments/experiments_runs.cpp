// The Experiments panel's runs: every ticked preset and custom row simulated on the chosen
// plant, compared with its flight (or the theory), plotted with the flights and their windows,
// and the comparison table and the messages filled.
#include "core/common/error.h"
#include "core/experiment/experiment_json.h"
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/sim/hover_simulation.h"

#include "widgets/panels/experiments/experiments_panel.h"

#include "widgets/common/gain_colors.h"
#include "widgets/common/inline_message.h"
#include "widgets/common/number_field.h"
#include "widgets/common/number_text.h"
#include "widgets/panels/experiments/experiment_jobs.h"
#include "widgets/panels/experiments/experiments_tables.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget.h"

#include <QComboBox>
#include <QTableWidget>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

namespace ardrone::widgets {

using namespace experiments;

namespace {

/// The simulation's line over the flight's dots [px]; the flights' dots and line.
constexpr double kSimulationLineWidth = 2.0;
constexpr double kFlightDotSize = 3.0;
constexpr double kFlightLineWidth = 0.6;
/// Alpha of the identification-window shading (0..255).
constexpr int kWindowAlpha = 16;
/// Half height of the window band [m]: far outside any flight, the view clips it.
constexpr double kBandHalfHeight = 1e3;

/// "experiments-table1-kp0.5-2.4": the Table 1 gains shown, then "-custom-kp1.5" for the
/// custom rows and the plant when it is not the kit ("-scheme1").
QString experimentsExportName(const std::vector<ExperimentsPanel::ShownJob>& jobs,
                              const QStringList& hidden, const QString& plant)
{
    QStringList table1, custom;
    for (const ExperimentsPanel::ShownJob& job : jobs)
        if (!hidden.contains(job.entry))
            (job.table1 ? table1 : custom) << numberText(job.kp);
    QStringList parts = {QStringLiteral("experiments")};
    if (!table1.isEmpty())
        parts << QStringLiteral("table1-kp") + table1.join('-');
    if (!custom.isEmpty())
        parts << QStringLiteral("custom-kp") + custom.join('-');
    if (plant != QLatin1String("kit"))
        parts << plant;
    return ExportDialog::fileNameFromParts(parts);
}

/// A theory curve: dotted in the colour of its simulation, out of the legend.
Series theorySeries(const QString& name, const std::vector<double>& time,
                    const std::vector<double>& height, const QColor& color, const QString& entry)
{
    Series series;
    series.name = name;
    series.legendEntry = entry;
    series.x = time;
    series.y = height;
    series.color = color;
    series.penStyle = Qt::DotLine;
    series.lineWidth = 1.4;
    series.inLegend = false;
    return series;
}

QString labelled(const QString& label, const std::string& message)
{
    return label + QStringLiteral(": ") + QString::fromStdString(message);
}

} // namespace

void ExperimentsPanel::runAll()
{
    m_debounce->stop();
    QStringList warnings;
    QStringList errors;
    std::vector<ExperimentJob> jobs = collectJobs(errors);
    PlantChoice plant;
    try {
        plant = choosePlant(m_plant->currentData().toString(), m_mass->number(), m_kd->number());
    } catch (const std::exception& e) {
        errors << QString::fromStdString(e.what());
        jobs.clear();
    }

    // Simulate, compare, plot: the flights first, so that the simulations' lines are drawn over
    // their dots.
    m_plot->clearSeries();
    m_plot->clearOverlays();
    plotFlights();
    m_filling = true;
    m_comparison->setRowCount(0);
    const PlotTheme& theme = m_plot->theme();
    m_runCount = 0;
    m_shownJobs.clear();
    for (const ExperimentJob& job : jobs) {
        const QColor color = gainColor(theme, job.kp);
        const sim::HoverExperiment exp = experimentFor(job, plant);
        const experiment::SaturationCheck saturation =
            experiment::checkSaturation(job.kp, job.steps, exp.saturation);
        for (const std::string& w : saturation.warnings)
            warnings << labelled(job.label, w);
        try {
            simulateJob(job, exp, color, warnings);
            ++m_runCount;
            m_shownJobs.push_back(
                {simulationEntry(job, QString::fromStdString(sim::plantKindName(exp.plant.kind))),
                 job.kp, job.table1});
        } catch (const std::exception& e) {
            errors << labelled(job.label, e.what());
        }
    }
    m_filling = false;
    updateExportName();
    m_plot->resetView();
    showMessages(warnings, errors);
}

std::vector<ExperimentJob> ExperimentsPanel::collectJobs(QStringList& errors)
{
    std::vector<ExperimentJob> jobs;
    const auto& rows = experiment::table1();
    for (int r = 0; r < int(rows.size()); ++r) {
        if (m_table1->item(r, T1Run)->checkState() != Qt::Checked)
            continue;
        ExperimentJob job;
        job.label = tr("Table 1 row %1").arg(r + 1);
        job.shortLabel = tr("Row %1").arg(r + 1);
        job.kp = rows[std::size_t(r)].kp;
        job.steps = experiment::table1Steps(rows[std::size_t(r)]);
        job.table1 = true;
        jobs.push_back(job);
    }
    m_filling = true;
    for (int r = 0; r < m_custom->rowCount(); ++r) {
        QTableWidgetItem* kpItem = m_custom->item(r, CKp);
        QTableWidgetItem* stepsItem = m_custom->item(r, CSteps);
        if (!kpItem || !stepsItem)
            continue;
        const QString label = tr("Custom %1").arg(r + 1);
        const std::optional<double> typed = parseNumber(kpItem->text(), locale());
        const double kp = typed.value_or(0.0);
        const bool kpValid = typed && kp > 0.0 && kp <= kMaxCustomGain;
        markInvalid(kpItem, !kpValid);
        if (!kpValid)
            errors << tr("%1: k_p '%2' must be a number in (0, %3]")
                          .arg(label, kpItem->text())
                          .arg(kMaxCustomGain);
        std::vector<sim::HoverStep> steps;
        bool stepsValid = true;
        try {
            steps = experiment::parseSteps(stepsItem->text().trimmed().toStdString(),
                                           label.toStdString() + " steps");
            if (steps.empty())
                throw InputError(label.toStdString() + " steps: no step given");
        } catch (const std::exception& e) {
            stepsValid = false;
            errors << QString::fromStdString(e.what());
        }
        markInvalid(stepsItem, !stepsValid);
        if (!kpValid || !stepsValid)
            continue;
        jobs.push_back({label, kp, steps, nullptr, false, label});
    }
    m_filling = false;
    for (ExperimentJob& job : jobs)
        job.flight = matchingFlight(job.kp, job.steps);
    return jobs;
}

void ExperimentsPanel::simulateJob(const ExperimentJob& job, const sim::HoverExperiment& exp,
                                   const QColor& color, QStringList& warnings)
{
    const QString entry =
        simulationEntry(job, QString::fromStdString(sim::plantKindName(exp.plant.kind)));
    sim::HoverResult simulation;
    if (job.flight) {
        experiment::ComparisonOptions options;
        options.window = std::make_pair(job.flight->windowStart, job.flight->windowEnd);
        const experiment::FlightComparison cmp =
            experiment::compareWithFlight(*job.flight->record, exp, options);
        simulation = cmp.simulation;
        // Every row's metrics over the flight's window: loading a flight moves them there.
        const QString window = windowText(cmp.windowStart, cmp.windowEnd);
        addComparisonRow(job, tr("Simulation"), cmp.fitPercent, cmp.rmse, cmp.simulationMetrics,
                         window, tr("flight"));
        addComparisonRow(job, tr("Experiment"), NAN, NAN, cmp.flightMetrics, window,
                         job.flight->name);
        addComparisonRow(job, tr("Theory"), cmp.theoryFitPercent, cmp.theoryRmse, cmp.theoryMetrics,
                         window, tr("flight"));
        for (const std::string& w : cmp.warnings)
            warnings << labelled(job.label, w);
        m_plot->addSeries(theorySeries(tr("Theory k_p %1 (window)").arg(job.kp), cmp.time,
                                       cmp.theoryHeight, color, entry));
    } else {
        simulation = sim::simulateHover(exp);
        // `ardrone-lab simulate --json`'s metrics and "theory", from the same function.
        const experiment::TheoryComparison theory = experiment::compareWithTheory(simulation, exp);
        // The last step's metrics: from that step to the end of the simulation.
        const QString window = windowText(theory.simulationMetrics.back().stepTime,
                                          simulation.time.empty() ? 0.0 : simulation.time.back());
        addComparisonRow(job, tr("Simulation"), NAN, NAN, theory.simulationMetrics.back(), window,
                         tr("(no flight)"));
        addComparisonRow(job, tr("Theory"), theory.fitPercent, theory.rmse,
                         theory.theoryMetrics.back(), window, tr("simulation"));
        m_plot->addSeries(theorySeries(tr("Theory k_p %1").arg(job.kp), theory.theory.time,
                                       theory.theory.height, color, entry));
    }
    for (const std::string& w : simulation.warnings)
        warnings << labelled(job.label, w);
    Series reference;
    reference.name = tr("h_ref k_p %1").arg(job.kp);
    reference.x = simulation.time;
    reference.y = simulation.heightReference;
    reference.color = color;
    reference.penStyle = Qt::DashLine;
    reference.lineWidth = 1.0;
    reference.inLegend = false;
    reference.legendEntry = entry;
    m_plot->addSeries(reference);
    Series height;
    height.name = entry;
    height.x = simulation.time;
    height.y = simulation.height;
    height.color = color;
    height.lineWidth = kSimulationLineWidth;
    m_plot->addSeries(height);
}

void ExperimentsPanel::addComparisonRow(const ExperimentJob& job, const QString& source, double fit,
                                        double rmse, const experiment::ResponseMetrics& metrics,
                                        const QString& window, const QString& against)
{
    const int row = m_comparison->rowCount();
    m_comparison->insertRow(row);
    m_comparison->setItem(row, CmpExperiment, readOnly(job.label));
    m_comparison->setItem(row, CmpKp, readOnly(numberText(job.kp)));
    m_comparison->setItem(row, CmpSource, readOnly(source));
    m_comparison->setItem(row, CmpFit, readOnly(percentText(fit)));
    m_comparison->setItem(row, CmpRmse, readOnly(fixedText(rmse, 4)));
    m_comparison->setItem(row, CmpOvershoot, readOnly(percentText(metrics.overshootPercent)));
    m_comparison->setItem(row, CmpSettling, readOnly(fixedText(metrics.settlingTime, 2)));
    m_comparison->setItem(row, CmpSteadyState, readOnly(fixedText(metrics.steadyStateError, 4)));
    m_comparison->setItem(row, CmpWindow, readOnly(window));
    m_comparison->setItem(row, CmpAgainst, readOnly(against));
}

QString ExperimentsPanel::simulationEntry(const ExperimentJob& job, const QString& plantName)
{
    return tr("%1, k_p %2 (%3)").arg(job.shortLabel, numberText(job.kp), plantName);
}

void ExperimentsPanel::plotFlights()
{
    // Every loaded flight with its identification window, in its gain's colour (the colour of
    // its simulation); the window hides with its flight.
    const PlotTheme& theme = m_plot->theme();
    bool labelled = false;
    const auto& flights = FlightLibrary::instance().flights();
    for (const auto& flight : flights) {
        const QColor color =
            flightGainColor(theme, flight->experimentKnown, flight->kp, flight->path);
        // "Flight k_p 2.4" (short: the legend stays beside or below a small plot), the file's
        // name when the gain is unknown or another flight has it too.
        const bool uniqueGain =
            flight->experimentKnown &&
            std::count_if(flights.begin(), flights.end(), [&](const auto& other) {
                return other->experimentKnown && other->kp == flight->kp;
            }) == 1;
        Series series;
        series.name = uniqueGain ? tr("Flight k_p %1").arg(numberText(flight->kp))
                                 : tr("Flight %1").arg(flight->name);
        series.x = flight->time;
        series.y = flight->height;
        series.style = SeriesStyle::LineAndMarkers;
        series.marker = MarkerShape::Dot;
        series.markerSize = kFlightDotSize;
        series.lineWidth = kFlightLineWidth;
        series.color = color.darker(kFlightShadePercent);
        m_plot->addSeries(series);
        m_plot->setOverlayOwner(series.name);
        QColor fill = color;
        fill.setAlpha(kWindowAlpha);
        m_plot->addRegion(
            {flight->windowStart, flight->windowEnd, flight->windowEnd, flight->windowStart},
            {-kBandHalfHeight, -kBandHalfHeight, kBandHalfHeight, kBandHalfHeight}, fill);
        m_plot->addVerticalLine(flight->windowStart, color, Qt::DotLine);
        m_plot->addVerticalLine(flight->windowEnd, color, Qt::DotLine);
        // The band's name once, on the first flight shown.
        if (!labelled && !m_plot->hiddenEntries().contains(series.name)) {
            m_plot->addText(QPointF(0.5 * (flight->windowStart + flight->windowEnd), 0.1),
                            tr("identification window"));
            labelled = true;
        }
        m_plot->setOverlayOwner(QString());
    }
}

void ExperimentsPanel::updateExportName()
{
    m_plot->setExportName(experimentsExportName(m_shownJobs, m_plot->hiddenEntries(),
                                                m_plant->currentData().toString()));
}

void ExperimentsPanel::showMessages(QStringList warnings, const QStringList& errors)
{
    warnings.removeDuplicates();
    std::vector<MessageLabel::Line> lines;
    for (const QString& e : errors)
        lines.push_back({MessageKind::Error, e});
    for (const QString& w : warnings)
        lines.push_back({MessageKind::Warning, w});
    if (lines.empty() && m_runCount > 0)
        lines.push_back({MessageKind::Ok, tr("No step saturates the ±1 command.")});
    m_warnings->setLines(std::move(lines));
}

} // namespace ardrone::widgets
