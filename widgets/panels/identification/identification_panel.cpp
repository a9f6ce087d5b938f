#include "core/common/error.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/ident/flight_data.h"
#include "core/ident/identification.h"
#include "core/model/parameters.h"
#include "core/workspace/workspace_identification.h"
#include "widgets/panels/identification/identification_run.h"

#include "widgets/common/gain_colors.h"
#include "widgets/common/inline_message.h"
#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/identification/identification_results.h"
#include "widgets/panels/identification/identification_runner.h"
#include "widgets/panels/identification/identification_structures.h"
#include "widgets/panels/identification/identification_window.h"
#include "widgets/panels/identification/structure_search_dialog.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/panels/shared/flight_load_bar.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QAbstractItemView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <exception>
#include <functional>
#include <memory>
#include <set>
#include <string>

namespace ardrone::widgets {

namespace {
constexpr int kProgressScale = 1000;        ///< progress bar range
constexpr int kStructureBoxCharacters = 20; ///< the structure box's width in characters

} // namespace

IdentificationPanel::IdentificationPanel(QWidget* parent) : QWidget(parent)
{
    setAcceptDrops(true);
    auto* outer = new QHBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    m_windowPlot = new WindowPickPlot(splitter); // before the controls: the window box draws on it
    m_controlsScroll = sidePanelScrollArea(buildControls(), this);
    styleErrorLabels();
    m_controlsScroll->setMinimumWidth(360);
    m_controlsScroll->setMaximumWidth(420);
    outer->addWidget(m_controlsScroll);

    m_windowPlot->setTitle(tr("Flight and identification window"), tr("drag to pick"));
    m_windowPlot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                                {tr("Height h"), QStringLiteral("m")});
    m_windowPlot->setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
    m_windowPlot->setObjectName(QStringLiteral("identificationWindowPlot"));
    splitter->addWidget(m_windowPlot);

    m_resultTables = new IdentificationResultTables(splitter);
    splitter->addWidget(m_resultTables);
    m_resultPlots = new IdentificationResultPlots(splitter);
    for (QTableWidget* table : {parameterTable(), flightTable(), crossValidationTable()})
        elideCellsWithToolTips(table);
    splitter->addWidget(m_resultPlots);
    // The flight strip gives the tables room: at 1280x720 they show the four flights' rows.
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);
    splitter->setStretchFactor(2, 3);
    outer->addWidget(splitter, 1);

    m_runner = new IdentificationRunner(this);
    connect(m_runner, &IdentificationRunner::progressed, this, &IdentificationPanel::showProgress);
    connect(m_runner, &IdentificationRunner::finished, this, &IdentificationPanel::finishRun);
    connect(m_resultPlots, &IdentificationResultPlots::residualFlightChosen, this,
            [this] { showResiduals(true); });

    FlightLibrary& library = FlightLibrary::instance();
    connect(&library, &FlightLibrary::flightsChanged, this, &IdentificationPanel::refreshFlights);
    connect(&library, &FlightLibrary::windowChanged, this, [this] {
        if (!m_syncing)
            m_window->redraw();
        updateOutOfDate();
    });
    refreshFlights();
    validateStructure();
}

// The runner, a child, cancels a running identification and waits for it.
IdentificationPanel::~IdentificationPanel() = default;

QWidget* IdentificationPanel::buildControls()
{
    auto* controls = new QWidget;
    auto* layout = new QVBoxLayout(controls);
    layout->setContentsMargins(0, 0, 4, 0);

    auto* flightBox = new QGroupBox(tr("Flights (drop .mat files here)"), controls);
    auto* flightLayout = new QVBoxLayout(flightBox);
    m_flights = new QListWidget(flightBox);
    m_flights->setMinimumHeight(90);
    connect(m_flights, &QListWidget::itemChanged, this, [this] {
        if (!m_syncing)
            edited();
    });
    m_flights->setToolTip(tr("Ticked flights are identified together (grey-box: one plant for "
                             "all gains; transfer function: one model per flight)"));
    flightLayout->addWidget(m_flights);
    m_flightLoad = new FlightLoadBar(false, flightBox);
    flightLayout->addWidget(m_flightLoad);
    layout->addWidget(flightBox);

    auto* modelBox = new QGroupBox(tr("Model structure"), controls);
    auto* modelForm = new QFormLayout(modelBox);
    m_structure = new QComboBox(modelBox);
    m_structure->setObjectName(QStringLiteral("identificationStructure"));
    m_structure->setEditable(true);
    for (const QString& text : offeredStructures()) {
        m_structure->addItem(structureTitle(text), text);
        m_structure->setItemData(m_structure->count() - 1, text, Qt::ToolTipRole);
    }
    // The titles are long: the box keeps the side panel's width, its list shows them whole.
    m_structure->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_structure->setMinimumContentsLength(kStructureBoxCharacters);
    m_structure->view()->setMinimumWidth(m_structure->view()->sizeHintForColumn(0));
    m_structure->setToolTip(
        tr("Pick one, or type tf:NP,NZ[,delay] (closed-loop transfer function h_ref → h with NP "
           "poles, NZ zeros and a delay, as tfest), scheme1 (Fig. 2's inner loop a/(s(s+a)) "
           "behind the real controller) or inner-loop[:zero][,limit|,lag2] (the drone's "
           "vertical-speed loop K(s/z+1)/(s(τs+1)), grey box)"));
    modelForm->addRow(tr("Structure:"), m_structure);
    m_structureError = new QLabel(modelBox);
    m_structureError->setWordWrap(true);
    modelForm->addRow(m_structureError);
    m_crossValidate = new QCheckBox(tr("Leave-one-flight-out cross-validation"), modelBox);
    m_crossValidate->setToolTip(tr("Grey-box structures with two or more flights: refit without "
                                   "each flight and predict it"));
    modelForm->addRow(m_crossValidate);
    connect(m_structure, &QComboBox::editTextChanged, this, [this] {
        validateStructure();
        edited();
    });
    connect(m_crossValidate, &QCheckBox::toggled, this, &IdentificationPanel::edited);
    layout->addWidget(modelBox);

    m_window = new IdentificationWindowBox(m_windowPlot, controls);
    connect(m_window, &IdentificationWindowBox::flightChosen, this, &IdentificationPanel::edited);
    connect(m_window, &IdentificationWindowBox::windowPicked, this, &IdentificationPanel::edited);
    layout->addWidget(m_window);

    auto* runBox = new QGroupBox(tr("Run"), controls);
    auto* runLayout = new QVBoxLayout(runBox);
    auto* runButtons = new QHBoxLayout;
    m_run = new QPushButton(tr("Identify"), runBox);
    m_run->setToolTip(tr("Fit the structure to the ticked flights in the background"));
    m_cancel = new QPushButton(tr("Cancel"), runBox);
    m_cancel->setToolTip(tr("Stop the running identification"));
    m_cancel->setEnabled(false);
    connect(m_run, &QPushButton::clicked, this, [this] { run(); });
    m_search = new QPushButton(tr("Search structures…"), runBox);
    m_search->setObjectName(QStringLiteral("searchStructures"));
    m_search->setToolTip(tr("Fit every candidate structure to the ticked flights (two or more), "
                            "rank them by leave-one-flight-out fit and AICc, propose one"));
    connect(m_search, &QPushButton::clicked, this, [this] { run(true); });
    connect(m_cancel, &QPushButton::clicked, this, &IdentificationPanel::cancel);
    runButtons->addWidget(m_run, 1);
    runButtons->addWidget(m_cancel);
    runLayout->addLayout(runButtons);
    runLayout->addWidget(m_search);
    m_progress = new QProgressBar(runBox);
    m_progress->setRange(0, kProgressScale);
    m_progress->setValue(0);
    m_progress->setToolTip(tr("Progress of the running identification (optimizer iterations)"));
    runLayout->addWidget(m_progress);
    m_status = new MessageLabel(runBox);
    runLayout->addWidget(m_status);
    layout->addWidget(runBox);
    layout->addStretch();
    return controls;
}

PlotWidget* IdentificationPanel::windowPlot() const
{
    return m_windowPlot;
}

QTableWidget* IdentificationPanel::parameterTable() const
{
    return m_resultTables->parameterTable();
}

QTableWidget* IdentificationPanel::flightTable() const
{
    return m_resultTables->flightTable();
}

QTableWidget* IdentificationPanel::crossValidationTable() const
{
    return m_resultTables->crossValidationTable();
}

PlotWidget* IdentificationPanel::autocorrelationPlot() const
{
    return m_resultPlots->autocorrelationPlot();
}

PlotWidget* IdentificationPanel::crossCorrelationPlot() const
{
    return m_resultPlots->crossCorrelationPlot();
}

RootLocusPlot* IdentificationPanel::poleZeroPlot() const
{
    return m_resultPlots->poleZeroPlot();
}

void IdentificationPanel::setStructure(const QString& text)
{
    showStructure(m_structure, text);
    validateStructure();
}

QString IdentificationPanel::structure() const
{
    return shownStructure(m_structure);
}

void IdentificationPanel::setCrossValidation(bool on)
{
    m_crossValidate->setChecked(on);
}

void IdentificationPanel::setFlightChecked(const QString& path, bool checked)
{
    const QString key = flightKey(path);
    for (int i = 0; i < m_flights->count(); ++i)
        if (m_flights->item(i)->data(Qt::UserRole).toString() == key)
            m_flights->item(i)->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
}

void IdentificationPanel::setWindowFlight(const QString& path)
{
    m_window->setFlightPath(path);
}

bool IdentificationPanel::isRunning() const
{
    return m_runner->isRunning();
}

QString IdentificationPanel::statusText() const
{
    return m_status->plainText();
}

QString IdentificationPanel::flightStatusText() const
{
    return m_flightLoad->statusText();
}

void IdentificationPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        styleErrorLabels();
}

void IdentificationPanel::styleErrorLabels()
{
    m_structureError->setStyleSheet(errorStyleSheet(palette()));
}

void IdentificationPanel::dragEnterEvent(QDragEnterEvent* event)
{
    flightfiles::acceptFlightDrag(event);
}

void IdentificationPanel::dropEvent(QDropEvent* event)
{
    const QStringList files = flightfiles::takeFlightDrop(event);
    if (files.isEmpty())
        return;
    loadFlightsInBackground(files);
}

void IdentificationPanel::loadFlightsInBackground(const QStringList& paths)
{
    m_flightLoad->loadInBackground(paths);
}

void IdentificationPanel::refreshFlights()
{
    QStringList unticked;
    for (int i = 0; i < m_flights->count(); ++i)
        if (m_flights->item(i)->checkState() != Qt::Checked)
            unticked << m_flights->item(i)->data(Qt::UserRole).toString();
    m_syncing = true;
    m_flights->clear();
    for (const auto& flight : FlightLibrary::instance().flights()) {
        QString text = flight->name;
        if (flight->experimentKnown)
            text += tr("  (k_p %1)").arg(numberText(flight->kp));
        else
            text += tr("  (gain unknown: name it height_step_<kp>_<step>.mat)");
        auto* item = new QListWidgetItem(text, m_flights);
        item->setData(Qt::UserRole, flight->path);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(unticked.contains(flight->path) || !flight->experimentKnown
                                ? Qt::Unchecked
                                : Qt::Checked);
        item->setToolTip(flight->path);
    }
    m_syncing = false;
    m_window->refreshFlights();
    updateOutOfDate();
}

void IdentificationPanel::validateStructure()
{
    try {
        const ident::StructureSpec spec = ident::parseStructure(structure().toStdString());
        m_structureError->clear();
        m_structureError->hide();
        m_crossValidate->setEnabled(spec.kind != ident::StructureKind::TransferFunction);
        m_run->setEnabled(!isRunning());
    } catch (const std::exception& e) {
        m_structureError->setText(QString::fromStdString(e.what()));
        m_structureError->show();
        m_run->setEnabled(false);
    }
}

void IdentificationPanel::edited()
{
    updateOutOfDate();
    if (!m_restoring)
        emit userEdited();
}

io::IdentificationWorkspace IdentificationPanel::workspaceState() const
{
    io::IdentificationWorkspace state;
    state.structure = structure().toStdString();
    state.crossValidation = m_crossValidate->isChecked();
    for (int i = 0; i < m_flights->count(); ++i)
        if (m_flights->item(i)->checkState() != Qt::Checked)
            state.uncheckedFlights.push_back(
                m_flights->item(i)->data(Qt::UserRole).toString().toStdString());
    state.windowFlight = m_window->flightPath().toStdString();
    return state;
}

void IdentificationPanel::restoreWorkspaceState(const io::IdentificationWorkspace& state)
{
    m_restoring = true;
    setStructure(QString::fromStdString(state.structure));
    setCrossValidation(state.crossValidation);
    // The saved paths in the library's spelling (a folder opened through a link names the same
    // flights).
    QStringList unchecked;
    for (const std::string& path : state.uncheckedFlights)
        unchecked << flightKey(QString::fromStdString(path));
    for (int i = 0; i < m_flights->count(); ++i)
        m_flights->item(i)->setCheckState(
            unchecked.contains(m_flights->item(i)->data(Qt::UserRole).toString()) ? Qt::Unchecked
                                                                                  : Qt::Checked);
    if (!state.windowFlight.empty())
        setWindowFlight(QString::fromStdString(state.windowFlight));
    m_restoring = false;
    m_window->redraw();
    updateOutOfDate();
}

bool IdentificationPanel::pickWindow(double start, double end)
{
    return m_window->pickWindow(start, end);
}

io::IdentificationInputsWorkspace IdentificationPanel::currentInputs() const
{
    io::IdentificationInputsWorkspace inputs;
    inputs.structure = structure().toStdString();
    try {
        const ident::StructureSpec spec = ident::parseStructure(inputs.structure);
        inputs.structure = ident::structureName(spec);
        inputs.crossValidation =
            spec.kind != ident::StructureKind::TransferFunction && m_crossValidate->isChecked();
    } catch (const InputError&) {
        inputs.crossValidation = m_crossValidate->isChecked();
    }
    inputs.mass = model::defaultParameters().mass;
    for (int i = 0; i < m_flights->count(); ++i) {
        if (m_flights->item(i)->checkState() != Qt::Checked)
            continue;
        const auto flight =
            FlightLibrary::instance().find(m_flights->item(i)->data(Qt::UserRole).toString());
        if (!flight || !flight->experimentKnown)
            continue;
        io::IdentifiedFlightWorkspace f;
        f.path = flight->path.toStdString();
        f.windowStart = flight->windowStart;
        f.windowEnd = flight->windowEnd;
        inputs.flights.push_back(f);
    }
    return inputs;
}

void IdentificationPanel::run(bool searchStructures)
{
    if (isRunning())
        return;
    auto state = std::make_shared<IdentificationRun>();
    auto pending = std::make_shared<io::IdentificationResultsWorkspace>();
    try {
        pending->inputs = currentInputs();
        io::IdentificationInputsWorkspace& inputs = pending->inputs;
        state->request.structure = ident::parseStructure(inputs.structure);
        state->request.crossValidate = inputs.crossValidation;
        state->request.mass = inputs.mass;
        state->request.maxDelay = inputs.maxDelay;
        for (io::IdentifiedFlightWorkspace& f : inputs.flights) {
            const QString path = QString::fromStdString(f.path);
            const auto flight = FlightLibrary::instance().find(path);
            state->request.flights.push_back(ident::prepareFlight(
                *flight->record, flight->kp, flight->steps, f.windowStart, f.windowEnd));
            f.firstSample = state->request.flights.back().time.front();
            f.sampleTime = state->request.flights.back().sampleTime;
            state->paths.push_back(path);
        }
        if (state->request.flights.empty())
            throw InputError("tick at least one flight with a known gain");
        if ((state->request.crossValidate || searchStructures) && state->request.flights.size() < 2)
            throw InputError(searchStructures ? "the structure search needs two or more flights"
                                              : "cross-validation needs two or more flights");
        state->searchStructures = searchStructures;
    } catch (const std::exception& e) {
        m_status->setMessages(MessageKind::Error, {QString::fromStdString(e.what())});
        return;
    }
    const int flights = int(state->request.flights.size());
    m_cancelled = false;
    m_progress->setValue(0);
    m_status->setMessages(MessageKind::Plain, {tr("Identifying %n flight(s)…", nullptr, flights)});
    m_run->setEnabled(false);
    m_search->setEnabled(false);
    m_cancel->setEnabled(true);
    // The progress, Cancel and the status in view: on a small screen the column scrolls, and a
    // search with no visible progress looks like a hang. Once the column is laid out again with
    // the new status (a queued call, after the layout's own).
    QTimer::singleShot(0, m_controlsScroll,
                       [this] { m_controlsScroll->ensureWidgetVisible(m_status); });
    if (!searchStructures)
        m_pending = std::move(pending);
    m_runner->start(std::move(state));
}

void IdentificationPanel::cancel()
{
    if (m_runner->cancel())
        m_status->setMessages(MessageKind::Plain, {tr("Cancelling…")});
}

void IdentificationPanel::showProgress(int done, int total)
{
    m_progress->setValue(int(double(kProgressScale) * done / total));
}

void IdentificationPanel::finishRun()
{
    const IdentificationRun& run = *m_runner->finishedRun();
    m_cancel->setEnabled(false);
    validateStructure();
    m_run->setEnabled(m_structureError->text().isEmpty());
    m_search->setEnabled(true);
    std::shared_ptr<io::IdentificationResultsWorkspace> pending = std::move(m_pending);
    if (run.cancelled) {
        m_cancelled = true;
        m_status->setMessages(MessageKind::Plain, {tr("Identification cancelled.")});
    } else if (!run.error.isEmpty()) {
        m_status->setMessages(MessageKind::Error, {run.error});
    } else if (run.search) {
        m_progress->setValue(kProgressScale);
        m_status->setMessages(MessageKind::Plain, {QString::fromStdString(run.search->proposal)});
        const QString chosen = chooseStructure(*run.search, this);
        if (!chosen.isEmpty() && chosen != structure()) {
            setStructure(chosen);
            emit userEdited();
        }
    } else if (run.result && pending) {
        m_progress->setValue(kProgressScale);
        m_status->setMessages(
            MessageKind::Plain,
            {tr("Done: %1 on %n flight(s).", nullptr, int(run.result->flights.size()))
                 .arg(QString::fromStdString(ident::structureName(run.result->structure)))});
        pending->result = *run.result;
        m_results = std::move(pending);
        showResults();
        emit resultsChanged();
    }
    emit runFinished();
}

void IdentificationPanel::restoreResults(
    std::shared_ptr<const io::IdentificationResultsWorkspace> results)
{
    if (results == m_results) {
        updateOutOfDate();
        return;
    }
    m_results = std::move(results);
    if (!m_results) {
        m_resultTables->clear();
        m_resultPlots->clear();
        m_window->setResults(nullptr);
        return;
    }
    showResults();
}

void IdentificationPanel::showResults()
{
    poleZeroPlot()->setExportName(ExportDialog::fileNameFromParts(
        {QStringLiteral("identification-poles"),
         QString::fromStdString(ident::structureName(m_results->result.structure))}));
    m_resultTables->showResults(*m_results);
    const QString locusError = m_resultPlots->showResult(m_results->result);
    if (!locusError.isEmpty())
        m_resultTables->appendSummary(locusError);
    // The flight shown stays (a new result is no edit of the shown flight): its residuals first.
    const std::string shown = m_window->flightPath().toStdString();
    for (std::size_t i = 0; i < m_results->inputs.flights.size(); ++i)
        if (m_results->inputs.flights[i].path == shown)
            m_resultPlots->setResidualFlight(int(i));
    showResiduals(false);
    m_window->setResults(m_results);
    updateOutOfDate();
}

void IdentificationPanel::showResiduals(bool followOnWindowPlot)
{
    if (!m_results)
        return;
    const int index = m_resultPlots->residualFlight();
    const auto& flights = m_results->result.flights;
    if (index < 0 || index >= int(flights.size()))
        return;
    m_resultPlots->showResiduals(flights[std::size_t(index)].residualAnalysis,
                                 flights[std::size_t(index)].kp);
    const QString kp = QStringLiteral("kp%1").arg(flights[std::size_t(index)].kp);
    autocorrelationPlot()->setExportName(
        ExportDialog::fileNameFromParts({QStringLiteral("residual-autocorrelation"), kp}));
    crossCorrelationPlot()->setExportName(
        ExportDialog::fileNameFromParts({QStringLiteral("residual-input-correlation"), kp}));
    QComboBox* flight = m_window->flightBox();
    const int shown = flight->findData(
        QString::fromStdString(m_results->inputs.flights[std::size_t(index)].path));
    if (followOnWindowPlot && shown >= 0 && shown != flight->currentIndex())
        flight->setCurrentIndex(shown); // as the user choosing it: the plot follows
}

void IdentificationPanel::updateOutOfDate()
{
    if (!m_results) {
        m_resultTables->setOutOfDate({});
        return;
    }
    std::set<std::string> loaded;
    for (const auto& flight : FlightLibrary::instance().flights())
        loaded.insert(flight->path.toStdString());
    const std::vector<std::string> changes =
        io::identificationInputChanges(m_results->inputs, currentInputs(), loaded);
    m_resultTables->setOutOfDate(changes.empty() ? QString()
                                                 : outOfDateMessage(m_results->inputs, changes));
}

QString IdentificationPanel::outOfDateText() const
{
    return m_resultTables->outOfDateText();
}

QString IdentificationPanel::warningsText() const
{
    return m_resultTables->warningsText();
}

QString IdentificationPanel::summaryText() const
{
    return m_resultTables->summaryText();
}

} // namespace ardrone::widgets
