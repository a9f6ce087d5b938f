// core headers before any Qt header (see flight_files.h).
#include "core/height/kit_loop.h"
#include "core/ident/identification.h"
#include "core/rlocus/root_locus.h"
#include "core/workspace/workspace_identification.h"

#include "widgets/common/gain_colors.h"
#include "widgets/common/inline_message.h"
#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/panels/identification/identification_results.h"
#include "widgets/panels/identification/identification_structures.h"
#include "widgets/panels/shared/locus_curves.h"

#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>

namespace ardrone::widgets {

namespace {
/// [px]: the residual plots (stacked), the tables above them and the flight strip fit a 640 px
/// window (the main window's minimum height: test_live_panel_gui at 1024x640).
constexpr int kResidualPlotMinimumHeight = 85;
/// Below this height [px] of the plots' area the two residual plots stand side by side: stacked,
/// each would keep about 50 px for its data (at 1280x720; 71 px at 1580x980, where they stay
/// stacked and the pole-zero map keeps its width for its labels and legend).
constexpr int kStackedResidualsMinimumHeight = 330;
/// Lines of the summary and warnings shown before they scroll.
constexpr int kNoteLines = 3;
/// The pole-zero map frames each flight's this many slowest poles (a pair and the real pole of
/// the inner loop), with this much room around them.
constexpr std::size_t kDominantPolesPerFlight = 3;
constexpr double kPoleViewMargin = 1.25;
/// The inner loop's root locus runs to this multiple of the largest flight gain.
constexpr double kLocusGainFactor = 2.0;
constexpr double kLocusLineWidth = 1.2; ///< px, the inner-loop locus (dashed, behind the poles)
/// The residual plots' 99 % band lines.
const QColor kBandColor(198, 40, 40);

QTableWidgetItem* cell(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

QString number(double value, int significant = kShownDigits)
{
    return numberText(value, significant);
}

QString fileName(const std::string& path)
{
    return QFileInfo(QString::fromStdString(path)).fileName();
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent)
{
    auto* table = new QTableWidget(0, int(headers.size()), parent);
    table->setHorizontalHeaderLabels(headers);
    table->verticalHeader()->setVisible(false);
    setCompactRows(table); // the four flights (and osc's four parameters) fit at 720 px
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setAlternatingRowColors(true);
    return table;
}

/// One correlation with its band ±`band` and the zero line.
void drawCorrelation(PlotWidget* plot, const std::vector<int>& lags,
                     const std::vector<double>& values, double band, const QString& name, double kp)
{
    plot->clearSeries();
    plot->clearOverlays();
    Series series;
    series.name = name;
    series.x.assign(lags.begin(), lags.end());
    series.y = values;
    series.style = SeriesStyle::LineAndMarkers;
    series.marker = MarkerShape::Circle;
    series.markerSize = 5.0;
    series.color = gainColor(plot->theme(), kp);
    plot->addSeries(series);
    plot->addHorizontalLine(band, kBandColor);
    plot->addHorizontalLine(-band, kBandColor);
    plot->addHorizontalLine(0.0, QColor(), Qt::SolidLine);
    // The view holds the data and both band lines.
    constexpr double kMargin = 1.15;
    double low = -band, high = band;
    for (double v : values) {
        low = std::min(low, v);
        high = std::max(high, v);
    }
    plot->setHomeRange(std::nullopt, std::make_pair(kMargin * low, kMargin * high));
    plot->resetView();
}

} // namespace

ModelOutput modelOutput(const io::IdentificationResultsWorkspace& results, std::size_t index)
{
    ModelOutput out;
    if (index >= results.result.flights.size() || index >= results.inputs.flights.size())
        return out;
    const ident::FlightIdentification& f = results.result.flights[index];
    if (f.greyBox) {
        out.time = f.greyBox->time;
        out.height = f.greyBox->simulated;
    } else if (f.transferFunction) {
        out.height = f.transferFunction->simulated;
        out.time = io::identifiedSampleTimes(results.inputs.flights[index], out.height.size());
    }
    if (out.time.size() != out.height.size())
        return {};
    return out;
}

QString outOfDateMessage(const io::IdentificationInputsWorkspace& computed,
                         const std::vector<std::string>& changes)
{
    QStringList flights;
    for (const io::IdentifiedFlightWorkspace& f : computed.flights)
        flights << fileName(f.path);
    QStringList changed;
    for (const std::string& c : changes)
        changed << QString::fromStdString(c);
    const QString structure = QString::fromStdString(computed.structure);
    return IdentificationResultTables::tr(
               "Out of date: computed with “%1” (%2) on %3%4; since then %5. Press "
               "Identify to recompute.")
        .arg(structureTitle(structure), structure, flights.join(QStringLiteral(", ")),
             computed.crossValidation ? IdentificationResultTables::tr(" with cross-validation")
                                      : QString(),
             changed.join(QStringLiteral("; ")));
}

// ---- tables ----

IdentificationResultTables::IdentificationResultTables(QWidget* parent) : QTabWidget(parent)
{
    auto* resultsPage = new QWidget(this);
    auto* resultsLayout = new QVBoxLayout(resultsPage);
    resultsLayout->setContentsMargins(2, 2, 2, 2);
    m_tables = new QHBoxLayout;
    m_parameters = makeTable(
        {tr("Flight"), tr("Parameter"), tr("Value"), tr("Std dev"), tr("Unit")}, resultsPage);
    m_parameters->setToolTip(tr("Estimated parameters with one standard deviation "
                                "(cov = s² (JᵀJ)⁻¹)"));
    m_flightResults =
        makeTable({tr("Flight"), tr("k_p"), tr("Window [s]"), tr("Fit [%]"), tr("Validation [%]"),
                   tr("ζ ident."), tr("ζ locus"), tr("Residuals")},
                  resultsPage);
    m_flightResults->setToolTip(tr("Fit = 100 (1 − ‖y − ŷ‖/‖y − mean y‖) per flight; ζ of the "
                                   "slowest identified closed-loop pair and of the root-locus "
                                   "prediction at the same k_p"));
    // The file name takes the width the numbers leave (the panel's eliding delegate keeps both
    // ends of a name; its path in the tooltip), so every column stays in view at 1280 px.
    m_flightResults->horizontalHeader()->setStretchLastSection(false);
    m_flightResults->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_flightResults->horizontalHeaderItem(7)->setToolTip(
        tr("Lags outside the 99 % band: of the residuals' autocorrelation (“white” when none) / "
           "of their cross-correlation with the input (“indep.” when none)"));
    m_tables->addWidget(m_parameters, 2);
    m_tables->addWidget(m_flightResults, 3);
    resultsLayout->addLayout(m_tables, 1);
    // The out-of-date banner, the summary and the warnings (ten of them for tf:2,1,delay on four
    // flights) must not squeeze the tables (the k_p 3.2 row went out of view): they scroll in a
    // few lines of their own, the banner first.
    auto* notes = new QWidget;
    auto* notesLayout = new QVBoxLayout(notes);
    notesLayout->setContentsMargins(0, 0, 0, 0);
    m_outOfDate = new MessageLabel(notes);
    m_outOfDate->setObjectName(QStringLiteral("identificationOutOfDate"));
    m_outOfDate->setToolTip(tr("The flights, windows or settings differ from those these results "
                               "were computed from"));
    notesLayout->addWidget(m_outOfDate);
    m_summary = new QLabel(notes);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    notesLayout->addWidget(m_summary);
    m_warnings = new MessageLabel(notes);
    m_warnings->setObjectName(QStringLiteral("identificationWarnings"));
    m_warnings->setToolTip(tr("What makes the fit doubtful, and what to try"));
    notesLayout->addWidget(m_warnings);
    notesLayout->addStretch(1);
    m_warningsArea = new QScrollArea(resultsPage);
    m_warningsArea->setObjectName(QStringLiteral("identificationNotes"));
    m_warningsArea->setWidget(notes);
    m_warningsArea->setWidgetResizable(true);
    m_warningsArea->setFrameShape(QFrame::NoFrame);
    m_warningsArea->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_warningsArea->setMaximumHeight(kNoteLines * fontMetrics().lineSpacing() + 6);
    resultsLayout->addWidget(m_warningsArea);
    resultsLayout->setStretch(resultsLayout->indexOf(m_warningsArea), 0);
    addTab(resultsPage, tr("Results"));
    m_crossValidation = makeTable({tr("Held out"), tr("k_p"), tr("Validation fit [%]"),
                                   tr("Estimation fit [%]"), tr("Parameters")},
                                  this);
    m_crossValidation->setToolTip(tr("Leave one flight out: fitted on the others, predicting "
                                     "the held-out flight (grey-box structures)"));
    auto* crossPage = new QWidget(this);
    auto* crossLayout = new QVBoxLayout(crossPage);
    crossLayout->setContentsMargins(0, 0, 0, 0);
    m_crossValidationHint = new QLabel(
        tr("Tick \u201cLeave-one-flight-out cross-validation\u201d and press Identify: each "
           "flight is then predicted by a model fitted on the other flights (grey-box "
           "structures inner-loop and scheme1)."),
        crossPage);
    m_crossValidationHint->setWordWrap(true);
    crossLayout->addWidget(m_crossValidationHint);
    crossLayout->addWidget(m_crossValidation, 1);
    addTab(crossPage, tr("Cross-validation"));
}

void IdentificationResultTables::showResults(const io::IdentificationResultsWorkspace& results)
{
    const ident::IdentificationResult& result = results.result;
    fillParameters(result);
    fillFlights(results);
    fillCrossValidation(result);
    fillWarnings(result);
    balanceTableWidths();
    m_summary->setText(QString::fromStdString(result.summary));
}

void IdentificationResultTables::balanceTableWidths()
{
    // Stretch in proportion to the columns' widths: at 1280 px the flights' eight columns
    // need about 1.7 times the parameters' four.
    const auto needed = [](const QTableWidget* table) {
        const QHeaderView* header = table->horizontalHeader();
        const QAbstractItemView* view = table; // QTableView hides sizeHintForColumn
        int width = 0;
        for (int column = 0; column < table->columnCount(); ++column)
            if (!header->isSectionHidden(column))
                width += std::max(view->sizeHintForColumn(column), header->sectionSizeHint(column));
        return std::max(1, width);
    };
    m_tables->setStretch(0, needed(m_parameters));
    m_tables->setStretch(1, needed(m_flightResults));
}

void IdentificationResultTables::clear()
{
    for (QTableWidget* table : {m_parameters, m_flightResults, m_crossValidation})
        table->setRowCount(0);
    m_parameters->setMinimumHeight(0);
    m_crossValidationHint->show();
    m_summary->clear();
    m_warnings->setLines({});
    m_outOfDate->setLines({});
}

void IdentificationResultTables::appendSummary(const QString& line)
{
    m_summary->setText(m_summary->text() + QStringLiteral("\n") + line);
}

void IdentificationResultTables::setOutOfDate(const QString& text)
{
    if (text.isEmpty())
        m_outOfDate->setLines({});
    else {
        m_outOfDate->setMessages(MessageKind::Warning, {text});
        m_warningsArea->verticalScrollBar()->setValue(0); // the banner is the first note
    }
}

QString IdentificationResultTables::outOfDateText() const
{
    return m_outOfDate->plainText();
}

QString IdentificationResultTables::warningsText() const
{
    return m_warnings->plainText();
}

QString IdentificationResultTables::summaryText() const
{
    return m_summary->text();
}

void IdentificationResultTables::fillWarnings(const ident::IdentificationResult& result)
{
    // Warnings one a line after the ⚠ marker; the residual notes (true of every structure on
    // real flights) in one plain line naming the flights.
    std::vector<MessageLabel::Line> lines;
    QStringList noted;
    const auto add = [&](const QString& who, const std::vector<ident::FitWarning>& warnings) {
        for (const ident::FitWarning& w : warnings) {
            if (w.severity == ident::kWarningSeverity)
                lines.push_back({MessageKind::Warning,
                                 who.isEmpty()
                                     ? QString::fromStdString(w.message)
                                     : tr("%1: %2").arg(who, QString::fromStdString(w.message))});
            else if (!noted.contains(who))
                noted << who;
        }
    };
    add(QString(), result.warnings);
    for (const ident::FlightIdentification& f : result.flights)
        add(fileName(f.name), f.warnings);
    if (!noted.isEmpty())
        lines.push_back({MessageKind::Plain,
                         tr("Note: the residuals are not white or still follow the input on %1 "
                            "(expected for an output-error fit of a noisy altimeter: compare "
                            "structures by their validation fit; details in the residual plots)")
                             .arg(noted.join(QStringLiteral(", ")))});
    m_warnings->setLines(std::move(lines));
}

void IdentificationResultTables::fillParameters(const ident::IdentificationResult& result)
{
    m_parameters->setRowCount(0);
    auto addParam = [this](const QString& flight, const QString& name, double value, double std,
                           const QString& unit) {
        const int row = m_parameters->rowCount();
        m_parameters->insertRow(row);
        m_parameters->setItem(row, 0, cell(flight));
        m_parameters->setItem(row, 1, cell(name));
        m_parameters->setItem(row, 2, cell(number(value, 5)));
        m_parameters->setItem(row, 3, cell(QStringLiteral("± ") + number(std, 3)));
        m_parameters->setItem(row, 4, cell(unit));
    };
    // A joint fit has one parameter set: the Flight column would say "all (joint)" on every row.
    m_parameters->setColumnHidden(0, result.greyBox.has_value());
    if (result.greyBox) {
        for (const ident::NamedParameter& p : result.greyBox->params)
            addParam(tr("all (joint)"), QString::fromStdString(p.name), p.value, p.std,
                     QString::fromStdString(p.unit));
    }
    for (const ident::FlightIdentification& f : result.flights) {
        if (!f.transferFunction)
            continue;
        const ident::TfFitResult& tf = *f.transferFunction;
        const std::vector<double>& num = tf.model.num.coefficients();
        const std::vector<double>& den = tf.model.den.coefficients();
        const QString name = fileName(f.name);
        for (std::size_t i = 0; i < num.size(); ++i)
            addParam(name, QStringLiteral("b%1 (s^%2)").arg(i).arg(num.size() - 1 - i), num[i],
                     i < tf.numeratorStd.size() ? tf.numeratorStd[i] : NAN, QString());
        for (std::size_t i = 1; i < den.size(); ++i)
            addParam(name, QStringLiteral("a%1 (s^%2)").arg(i).arg(den.size() - 1 - i), den[i],
                     i < tf.denominatorStd.size() ? tf.denominatorStd[i] : NAN, QString());
        if (ident::parseStructure(ident::structureName(result.structure)).estimateDelay)
            addParam(name, tr("delay"), tf.model.delay, tf.delayStd, QStringLiteral("s"));
    }
    // A joint fit's parameters all in view (inner-loop:osc,mode2 has seven; the panel's splitter
    // gives the room), with room for the scroll bar a narrow window adds below them; per-flight
    // fits (up to 28 rows) scroll.
    m_parameters->setMinimumHeight(
        result.greyBox ? rowsHeight(m_parameters, m_parameters->rowCount()) +
                             m_parameters->horizontalScrollBar()->sizeHint().height()
                       : 0);
}

void IdentificationResultTables::fillFlights(const io::IdentificationResultsWorkspace& results)
{
    const ident::IdentificationResult& result = results.result;
    m_flightResults->setRowCount(0);
    for (std::size_t i = 0; i < result.flights.size(); ++i) {
        const ident::FlightIdentification& f = result.flights[i];
        const ModelOutput output = modelOutput(results, i);
        const int row = m_flightResults->rowCount();
        m_flightResults->insertRow(row);
        QTableWidgetItem* name = cell(fileName(f.name));
        name->setToolTip(QString::fromStdString(f.name));
        m_flightResults->setItem(row, 0, name);
        m_flightResults->setItem(row, 1, cell(number(f.kp)));
        // The window as picked (the fields and the Experiments list show the same), its first
        // and last sample (identify --json's "window") in the tooltip.
        QTableWidgetItem* window = cell(QStringLiteral("—"));
        if (i < results.inputs.flights.size()) {
            const io::IdentifiedFlightWorkspace& input = results.inputs.flights[i];
            window->setText(windowText(input.windowStart, input.windowEnd));
            if (!output.time.empty())
                window->setToolTip(tr("Window %1 s as picked; its samples run %2 s (%n samples)",
                                      nullptr, static_cast<int>(output.time.size()))
                                       .arg(windowText(input.windowStart, input.windowEnd),
                                            windowText(output.time.front(), output.time.back())));
        }
        m_flightResults->setItem(row, 2, window);
        m_flightResults->setItem(row, 3, cell(percentText(f.fitPercent)));
        m_flightResults->setItem(
            row, 4, cell(percentText(f.validationFitPercent ? *f.validationFitPercent : NAN)));
        m_flightResults->setItem(row, 5, cell(number(f.closedLoop.dampingRatio, 3)));
        m_flightResults->setItem(row, 6, cell(number(f.closedLoop.rootLocusDampingRatio, 3)));
        const ident::ResidualAnalysis& r = f.residualAnalysis;
        QTableWidgetItem* residuals = cell(tr("%1 / %2").arg(
            r.whiteResiduals ? tr("white") : tr("%1 out").arg(r.autocorrelationOutside),
            r.independentOfInput ? tr("indep.") : tr("%1 out").arg(r.crossCorrelationOutside)));
        residuals->setToolTip(
            tr("Autocorrelation: %1; cross-correlation with the input: %2")
                .arg(r.whiteResiduals
                         ? tr("white (no lag outside the 99 % band)")
                         : tr("%1 lags outside the 99 % band").arg(r.autocorrelationOutside),
                     r.independentOfInput
                         ? tr("independent of the input (no lag outside the band)")
                         : tr("%1 lags outside the band").arg(r.crossCorrelationOutside)));
        m_flightResults->setItem(row, 7, residuals);
    }
}

void IdentificationResultTables::fillCrossValidation(const ident::IdentificationResult& result)
{
    m_crossValidation->setRowCount(0);
    m_crossValidationHint->setVisible(result.crossValidation.empty());
    for (const ident::CrossValidationFold& fold : result.crossValidation) {
        const int row = m_crossValidation->rowCount();
        m_crossValidation->insertRow(row);
        QStringList params;
        for (const ident::NamedParameter& p : fold.params)
            params << QStringLiteral("%1 = %2").arg(QString::fromStdString(p.name),
                                                    number(p.value));
        m_crossValidation->setItem(row, 0, cell(fileName(fold.heldOut)));
        m_crossValidation->setItem(row, 1, cell(number(fold.kp)));
        m_crossValidation->setItem(row, 2, cell(percentText(fold.validationFitPercent)));
        m_crossValidation->setItem(row, 3, cell(percentText(fold.estimationFitPercent)));
        m_crossValidation->setItem(row, 4, cell(params.join(QStringLiteral(", "))));
    }
}

// ---- plots ----

IdentificationResultPlots::IdentificationResultPlots(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* residualRow = new QHBoxLayout;
    residualRow->addWidget(new QLabel(tr("Residuals of:"), this));
    m_residualFlight = new QComboBox(this);
    m_residualFlight->setToolTip(tr("The flight whose residuals and model output are shown"));
    residualRow->addWidget(m_residualFlight, 1);
    layout->addLayout(residualRow);
    // The residual plots stacked on the left, the pole-zero map beside them twice as wide; in a
    // low area the residual plots side by side and the map as wide as one of them.
    m_plotsRow = new QHBoxLayout;
    m_residualPlots = new QVBoxLayout;
    m_autoPlot = new PlotWidget(this);
    m_autoPlot->setTitle(tr("Residual autocorrelation (99 % band)"));
    m_autoPlot->setObjectName(QStringLiteral("residualAutocorrelationPlot"));
    m_autoPlot->setAxisLabels({tr("Lag"), tr("samples")}, {tr("r_ee / r_ee(0)"), QString()});
    m_crossPlot = new PlotWidget(this);
    m_crossPlot->setTitle(tr("Cross-correlation residual–input (99 % band)"));
    m_crossPlot->setObjectName(QStringLiteral("residualCrossCorrelationPlot"));
    m_crossPlot->setAxisLabels({tr("Lag"), tr("samples")}, {tr("r_eu normalized"), QString()});
    m_poleZero = new RootLocusPlot(this);
    m_poleZero->setTitle(tr("Closed-loop poles × vs inner-loop locus ◇"));
    m_poleZero->setObjectName(QStringLiteral("identificationPoleZeroPlot"));
    m_poleZero->setToolTip(tr("× identified closed-loop poles per flight, ○ zeros, ◇ the root "
                              "locus' prediction at the same k_p; the legend button names them"));
    for (PlotWidget* plot : {m_autoPlot, m_crossPlot}) {
        plot->setMinimumHeight(kResidualPlotMinimumHeight);
        m_residualPlots->addWidget(plot, 1);
    }
    m_plotsRow->addLayout(m_residualPlots);
    m_plotsRow->addWidget(m_poleZero);
    arrangeResidualPlots(true);
    m_autoPlot->setLegendVisible(false);
    m_crossPlot->setLegendVisible(false);
    m_poleZero->setLegendVisible(false);
    layout->addLayout(m_plotsRow, 1);
    connect(m_residualFlight, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_syncing)
            emit residualFlightChosen();
    });
}

void IdentificationResultPlots::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    arrangeResidualPlots(height() >= kStackedResidualsMinimumHeight);
}

void IdentificationResultPlots::arrangeResidualPlots(bool stacked)
{
    m_residualPlots->setDirection(stacked ? QBoxLayout::TopToBottom : QBoxLayout::LeftToRight);
    m_plotsRow->setStretch(0, stacked ? 1 : 2);
    m_plotsRow->setStretch(1, stacked ? 2 : 1);
    m_poleZero->setMinimumHeight(stacked ? 2 * kResidualPlotMinimumHeight
                                         : kResidualPlotMinimumHeight);
}

void IdentificationResultPlots::clear()
{
    for (PlotWidget* plot : {m_autoPlot, m_crossPlot}) {
        plot->clearSeries();
        plot->clearOverlays();
        plot->replot();
    }
    m_poleZero->clearLocus();
    m_poleZero->replot();
    m_syncing = true;
    m_residualFlight->clear();
    m_syncing = false;
}

QString IdentificationResultPlots::showResult(const ident::IdentificationResult& result)
{
    const QString locusError = drawPoleZeroMap(result);
    m_syncing = true;
    const QString previous = m_residualFlight->currentText();
    m_residualFlight->clear();
    for (const ident::FlightIdentification& f : result.flights)
        m_residualFlight->addItem(fileName(f.name));
    const int index = m_residualFlight->findText(previous);
    m_residualFlight->setCurrentIndex(index >= 0 ? index : 0);
    m_syncing = false;
    return locusError;
}

int IdentificationResultPlots::residualFlight() const
{
    return m_residualFlight->currentIndex();
}

void IdentificationResultPlots::setResidualFlight(int index)
{
    m_syncing = true;
    m_residualFlight->setCurrentIndex(index);
    m_syncing = false;
}

void IdentificationResultPlots::showResiduals(const ident::ResidualAnalysis& r, double kp)
{
    drawCorrelation(m_autoPlot, r.autoLags, r.autocorrelation, r.autocorrelationBand,
                    tr("autocorrelation"), kp);
    drawCorrelation(m_crossPlot, r.crossLags, r.crossCorrelation, r.crossCorrelationBand,
                    tr("cross-correlation"), kp);
}

QString IdentificationResultPlots::drawPoleZeroMap(const ident::IdentificationResult& result)
{
    // Each flight's closed loop against the inner loop's locus in k_p.
    QString locusError;
    m_poleZero->clearLocus();
    const lti::TransferFunction inner =
        result.innerLoop ? *result.innerLoop : height::kitHeightTransferFunction();
    double maxKp = 0.0;
    for (const ident::FlightIdentification& f : result.flights)
        maxKp = std::max(maxKp, f.kp);
    try {
        rlocus::RootLocusOptions options;
        options.kMax = std::max(1.0, kLocusGainFactor * maxKp);
        const rlocus::RootLocus locus = rlocus::rootLocus(inner.num, inner.den, options);
        // In the overlay grey: the series colours belong to the gains.
        m_poleZero->addBranches(locusCurves(locus.branches),
                                result.innerLoop ? tr("Locus of the identified inner loop")
                                                 : tr("Locus of the kit's ssH"),
                                m_poleZero->theme().overlay, Qt::DashLine, kLocusLineWidth);
        m_poleZero->addPoles(locus.poles, tr("Inner-loop poles"));
        if (!locus.zeros.empty())
            m_poleZero->addZeros(locus.zeros, tr("Inner-loop zeros"));
    } catch (const std::exception& e) {
        locusError = QString::fromStdString(e.what());
    }
    const PlotTheme& theme = m_poleZero->theme();
    for (std::size_t i = 0; i < result.flights.size(); ++i) {
        const ident::FlightIdentification& f = result.flights[i];
        const QColor color = gainColor(theme, f.kp);
        m_poleZero->addPoles(f.closedLoop.poles, tr("k_p %1 identified").arg(f.kp), color);
        if (!f.closedLoop.zeros.empty())
            m_poleZero->addZeros(f.closedLoop.zeros, tr("k_p %1 zeros").arg(f.kp), color);
        m_poleZero->addPoints(f.closedLoop.rootLocusPoles, tr("k_p %1 on the locus").arg(f.kp),
                              color);
    }
    // The view frames the poles that shape the responses (each flight's slowest ones and the
    // locus' prediction); the fast ones of the delay's approximation are marked at its edge.
    std::vector<std::complex<double>> dominant;
    for (const ident::FlightIdentification& f : result.flights) {
        std::vector<std::complex<double>> poles = f.closedLoop.poles;
        std::sort(poles.begin(), poles.end(),
                  [](const auto& a, const auto& b) { return std::abs(a) < std::abs(b); });
        poles.resize(std::min<std::size_t>(poles.size(), kDominantPolesPerFlight));
        dominant.insert(dominant.end(), poles.begin(), poles.end());
        dominant.insert(dominant.end(), f.closedLoop.rootLocusPoles.begin(),
                        f.closedLoop.rootLocusPoles.end());
    }
    double reach = 1.0, imaginary = 0.0;
    for (const auto& z : dominant) {
        reach = std::max(reach, std::abs(z));
        imaginary = std::max(imaginary, std::abs(z.imag()));
    }
    // Every dominant pole inside, a lightly damped pair too (|Im| close to |s|).
    const double height = kPoleViewMargin * std::max(0.7 * reach, imaginary);
    reach *= kPoleViewMargin;
    m_poleZero->setHomeRange(std::make_pair(-reach, 0.35 * reach), std::make_pair(-height, height));
    m_poleZero->resetView();
    return locusError;
}

} // namespace ardrone::widgets
