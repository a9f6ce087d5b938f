// core headers before any Qt header: io::FlightRecord has a member named `signals`, Qt's macro.
#include "core/common/error.h"
#include "core/common/progress.h"
#include "core/height/kit_loop.h"
#include "core/ident/flight_data.h"
#include "core/ident/identification.h"
#include "core/io/flight_file.h"
#include "core/io/flight_window.h"
#include "core/model/parameters.h"
#include "core/rlocus/root_locus.h"

#include "widgets/common/message_colors.h"
#include "widgets/panels/flight_files.h"
#include "widgets/panels/identification_panel.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QFuture>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>

namespace ardrone::widgets {

namespace {
constexpr int kPollMs = 50;             ///< progress bar refresh [ms]
constexpr int kWindowDebounceMs = 200;  ///< typing in the window fields [ms]
constexpr int kProgressScale = 1000;    ///< progress bar range
constexpr int kWindowAlpha = 45;        ///< shading of the window (0..255)
constexpr double kBandHalfHeight = 1e3; ///< m, the window band's half height (clipped by the view)
/// The inner loop's root locus runs to this multiple of the largest flight gain.
constexpr double kLocusGainFactor = 2.0;

const QColor kErrorColor(198, 40, 40);

QTableWidgetItem* cell(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

QString number(double value, int significant = 4)
{
    return std::isfinite(value) ? QString::number(value, 'g', significant) : QStringLiteral("—");
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent)
{
    auto* table = new QTableWidget(0, int(headers.size()), parent);
    table->setHorizontalHeaderLabels(headers);
    table->verticalHeader()->setVisible(false);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setAlternatingRowColors(true);
    return table;
}

} // namespace

/// A plot on which a left drag picks a time interval (pan with the right... the wheel zooms).
class WindowPickPlot : public PlotWidget {
public:
    using Callback = std::function<void(double, double, bool)>;
    explicit WindowPickPlot(QWidget* parent = nullptr) : PlotWidget(parent) {}
    void setCallback(Callback callback) { m_callback = std::move(callback); }
    void setPicking(bool on) { m_picking = on; }

protected:
    bool handleMousePress(QPointF pixel, Qt::MouseButton button) override
    {
        if (!m_picking || button != Qt::LeftButton || !m_callback)
            return false;
        m_start = pixelToCoord(pixel).x();
        return true;
    }
    void handleMouseDrag(QPointF pixel) override
    {
        const double t = pixelToCoord(pixel).x();
        m_callback(std::min(m_start, t), std::max(m_start, t), false);
    }
    void handleMouseRelease(QPointF pixel) override
    {
        const double t = pixelToCoord(pixel).x();
        m_callback(std::min(m_start, t), std::max(m_start, t), true);
    }

private:
    Callback m_callback;
    bool m_picking = true;
    double m_start = 0.0;
};

/// One background run: the request in, the outcome out, progress and cancel shared.
struct IdentificationRun {
    ident::IdentificationRequest request;
    std::vector<QString> paths; ///< one per request flight
    std::atomic<bool> cancel{false};
    std::atomic<int> done{0};
    std::atomic<int> total{0};
    // Written by the worker, read after it finished.
    bool cancelled = false;
    QString error;
    std::optional<ident::IdentificationResult> result;
    QFuture<void> future;
};

IdentificationPanel::IdentificationPanel(QWidget* parent) : QWidget(parent)
{
    setAcceptDrops(true);
    auto* outer = new QHBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(buildControls());
    styleErrorLabels();
    scroll->setMinimumWidth(360);
    scroll->setMaximumWidth(420);
    outer->addWidget(scroll);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    m_windowPlot = new WindowPickPlot(splitter);
    m_windowPlot->setTitle(tr("Flight and identification window (drag to pick)"));
    m_windowPlot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                                {tr("Height h"), QStringLiteral("m")});
    m_windowPlot->setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
    m_windowPlot->setCallback(
        [this](double a, double b, bool finished) { windowDragged(a, b, finished); });
    splitter->addWidget(m_windowPlot);

    auto* tabs = new QTabWidget(splitter);
    auto* resultsPage = new QWidget(tabs);
    auto* resultsLayout = new QVBoxLayout(resultsPage);
    resultsLayout->setContentsMargins(2, 2, 2, 2);
    auto* tables = new QHBoxLayout;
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
    tables->addWidget(m_parameters, 2);
    tables->addWidget(m_flightResults, 3);
    resultsLayout->addLayout(tables);
    m_summary = new QLabel(resultsPage);
    m_summary->setWordWrap(true);
    resultsLayout->addWidget(m_summary);
    tabs->addTab(resultsPage, tr("Results"));
    m_crossValidation = makeTable({tr("Held out"), tr("k_p"), tr("Validation fit [%]"),
                                   tr("Estimation fit [%]"), tr("Parameters")},
                                  tabs);
    m_crossValidation->setToolTip(tr("Leave one flight out: fitted on the others, predicting "
                                     "the held-out flight (grey-box structures)"));
    auto* crossPage = new QWidget(tabs);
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
    tabs->addTab(crossPage, tr("Cross-validation"));
    splitter->addWidget(tabs);

    auto* bottom = new QWidget(splitter);
    auto* bottomLayout = new QVBoxLayout(bottom);
    bottomLayout->setContentsMargins(0, 0, 0, 0);
    auto* residualRow = new QHBoxLayout;
    residualRow->addWidget(new QLabel(tr("Residuals of:"), bottom));
    m_residualFlight = new QComboBox(bottom);
    m_residualFlight->setToolTip(tr("The flight whose residuals and model output are shown"));
    residualRow->addWidget(m_residualFlight, 1);
    bottomLayout->addLayout(residualRow);
    auto* plots = new QHBoxLayout;
    m_autoPlot = new PlotWidget(bottom);
    m_autoPlot->setTitle(tr("Residual autocorrelation (99 % band)"));
    m_autoPlot->setAxisLabels({tr("Lag"), tr("samples")}, {tr("r_ee / r_ee(0)"), QString()});
    m_crossPlot = new PlotWidget(bottom);
    m_crossPlot->setTitle(tr("Cross-correlation residual–input (99 % band)"));
    m_crossPlot->setAxisLabels({tr("Lag"), tr("samples")}, {tr("r_eu normalized"), QString()});
    m_poleZero = new RootLocusPlot(bottom);
    m_poleZero->setTitle(tr("Closed-loop poles × vs inner-loop locus ◇"));
    m_poleZero->setToolTip(tr("× identified closed-loop poles per flight, ○ zeros, ◇ the root "
                              "locus' prediction at the same k_p; the legend button names them"));
    for (PlotWidget* plot : {static_cast<PlotWidget*>(m_autoPlot), m_crossPlot,
                             static_cast<PlotWidget*>(m_poleZero)}) {
        plot->setMinimumHeight(220);
        plots->addWidget(plot, 1);
    }
    m_autoPlot->setLegendVisible(false);
    m_crossPlot->setLegendVisible(false);
    m_poleZero->setLegendVisible(false);
    bottomLayout->addLayout(plots, 1);
    splitter->addWidget(bottom);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    splitter->setStretchFactor(2, 3);
    outer->addWidget(splitter, 1);

    m_poll = new QTimer(this);
    m_poll->setInterval(kPollMs);
    connect(m_poll, &QTimer::timeout, this, &IdentificationPanel::pollProgress);
    m_windowDebounce = new QTimer(this);
    m_windowDebounce->setSingleShot(true);
    m_windowDebounce->setInterval(kWindowDebounceMs);
    connect(m_windowDebounce, &QTimer::timeout, this, &IdentificationPanel::windowSpinEdited);
    connect(m_residualFlight, &QComboBox::currentIndexChanged, this,
            &IdentificationPanel::showResiduals);

    FlightLibrary& library = FlightLibrary::instance();
    connect(&library, &FlightLibrary::flightsChanged, this, &IdentificationPanel::refreshFlights);
    connect(&library, &FlightLibrary::windowChanged, this, [this] {
        if (!m_syncing)
            redrawWindowPlot();
    });
    refreshFlights();
    validateStructure();
}

IdentificationPanel::~IdentificationPanel()
{
    if (m_runState) {
        m_runState->cancel = true;
        m_runState->future.waitForFinished();
    }
}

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
    auto* flightButtons = new QHBoxLayout;
    auto* open = new QPushButton(tr("Open…"), flightBox);
    open->setToolTip(tr("Load flights (.mat or .csv)"));
    connect(open, &QPushButton::clicked, this, [this] {
        const QStringList files = flightfiles::askForFlightFiles(this);
        const QStringList errors = FlightLibrary::instance().load(files);
        m_status->setText(errors.join('\n'));
    });
    auto* course = new QPushButton(tr("Course's four flights"), flightBox);
    course->setToolTip(tr("The Table 1 flights from ../shared/flight-data"));
    connect(course, &QPushButton::clicked, this, [this] {
        const QStringList files = flightfiles::courseFlightFiles();
        m_status->setText(files.isEmpty() ? tr("No ../shared/flight-data folder found.")
                                          : FlightLibrary::instance().load(files).join('\n'));
    });
    flightButtons->addWidget(open);
    flightButtons->addWidget(course, 1);
    flightLayout->addLayout(flightButtons);
    layout->addWidget(flightBox);

    auto* modelBox = new QGroupBox(tr("Model structure"), controls);
    auto* modelForm = new QFormLayout(modelBox);
    m_structure = new QComboBox(modelBox);
    m_structure->setEditable(true);
    m_structure->addItems({QStringLiteral("inner-loop"), QStringLiteral("inner-loop:zero"),
                           QStringLiteral("inner-loop:limit"),
                           QStringLiteral("inner-loop:zero,limit"), QStringLiteral("scheme1"),
                           QStringLiteral("tf:2,0"), QStringLiteral("tf:2,0,delay"),
                           QStringLiteral("tf:2,1,delay"), QStringLiteral("tf:3,1,delay")});
    m_structure->setToolTip(
        tr("tf:NP,NZ[,delay]: closed-loop transfer function h_ref → h with NP poles, NZ zeros "
           "(and a delay); scheme1: Fig. 2's inner loop a/(s(s+a)) behind the real controller; "
           "inner-loop: K(s/z+1)/(s(τs+1)) with optional zero and speed limit"));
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

    auto* windowBox = new QGroupBox(tr("Identification window"), controls);
    auto* windowForm = new QFormLayout(windowBox);
    m_windowFlight = new QComboBox(windowBox);
    m_windowFlight->setToolTip(tr("The flight shown on the plot; drag on the plot to pick its "
                                  "window"));
    windowForm->addRow(tr("Flight:"), m_windowFlight);
    auto makeTime = [windowBox](const QString& tip) {
        auto* box = new QDoubleSpinBox(windowBox);
        box->setRange(0.0, 1e5);
        box->setDecimals(3);
        box->setSingleStep(0.065);
        box->setSuffix(QStringLiteral(" s"));
        box->setToolTip(tip);
        return box;
    };
    m_windowStart = makeTime(tr("Start of the window [s] (the clean second step: 14.8 s)"));
    m_windowEnd = makeTime(tr("End of the window [s], before the landing descent"));
    windowForm->addRow(tr("Start:"), m_windowStart);
    windowForm->addRow(tr("End:"), m_windowEnd);
    auto* detect = new QPushButton(tr("Detected window"), windowBox);
    detect->setToolTip(tr("Back to the window proposed from take-off and landing detection"));
    connect(detect, &QPushButton::clicked, this, [this] {
        QString error;
        const auto fresh = loadFlightFile(m_windowFlight->currentData().toString(), &error);
        if (fresh)
            pickWindow(fresh->windowStart, fresh->windowEnd);
    });
    windowForm->addRow(detect);
    m_windowError = new QLabel(windowBox);
    m_windowError->setWordWrap(true);
    windowForm->addRow(m_windowError);
    connect(m_windowFlight, &QComboBox::currentIndexChanged, this, [this] {
        redrawWindowPlot();
        if (!m_syncing)
            edited();
    });
    connect(m_windowStart, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!m_syncing)
            m_windowDebounce->start();
    });
    connect(m_windowEnd, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!m_syncing)
            m_windowDebounce->start();
    });
    layout->addWidget(windowBox);

    auto* runBox = new QGroupBox(tr("Run"), controls);
    auto* runLayout = new QVBoxLayout(runBox);
    auto* runButtons = new QHBoxLayout;
    m_run = new QPushButton(tr("Identify"), runBox);
    m_run->setToolTip(tr("Fit the structure to the ticked flights in the background"));
    m_cancel = new QPushButton(tr("Cancel"), runBox);
    m_cancel->setToolTip(tr("Stop the running identification"));
    m_cancel->setEnabled(false);
    connect(m_run, &QPushButton::clicked, this, &IdentificationPanel::run);
    connect(m_cancel, &QPushButton::clicked, this, &IdentificationPanel::cancel);
    runButtons->addWidget(m_run, 1);
    runButtons->addWidget(m_cancel);
    runLayout->addLayout(runButtons);
    m_progress = new QProgressBar(runBox);
    m_progress->setRange(0, kProgressScale);
    m_progress->setValue(0);
    m_progress->setToolTip(tr("Progress of the running identification (optimizer iterations)"));
    runLayout->addWidget(m_progress);
    m_status = new QLabel(runBox);
    m_status->setWordWrap(true);
    runLayout->addWidget(m_status);
    layout->addWidget(runBox);
    layout->addStretch();
    return controls;
}

PlotWidget* IdentificationPanel::windowPlot() const
{
    return m_windowPlot;
}

void IdentificationPanel::setStructure(const QString& text)
{
    m_structure->setEditText(text);
    validateStructure();
}

void IdentificationPanel::setCrossValidation(bool on)
{
    m_crossValidate->setChecked(on);
}

void IdentificationPanel::setFlightChecked(const QString& path, bool checked)
{
    for (int i = 0; i < m_flights->count(); ++i)
        if (m_flights->item(i)->data(Qt::UserRole).toString() == path)
            m_flights->item(i)->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
}

void IdentificationPanel::setWindowFlight(const QString& path)
{
    const int index = m_windowFlight->findData(path);
    if (index >= 0)
        m_windowFlight->setCurrentIndex(index);
}

bool IdentificationPanel::isRunning() const
{
    return m_runState && m_runState->future.isRunning();
}

QString IdentificationPanel::statusText() const
{
    return m_status->text();
}

void IdentificationPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        styleErrorLabels();
}

void IdentificationPanel::styleErrorLabels()
{
    const QString style = QStringLiteral("color: %1").arg(errorTextColor(palette()).name());
    m_structureError->setStyleSheet(style);
    m_windowError->setStyleSheet(style);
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
    m_status->setText(FlightLibrary::instance().load(files).join('\n'));
}

void IdentificationPanel::refreshFlights()
{
    QStringList unticked;
    for (int i = 0; i < m_flights->count(); ++i)
        if (m_flights->item(i)->checkState() != Qt::Checked)
            unticked << m_flights->item(i)->data(Qt::UserRole).toString();
    const QString shown = m_windowFlight->currentData().toString();
    m_syncing = true;
    m_flights->clear();
    m_windowFlight->clear();
    for (const auto& flight : FlightLibrary::instance().flights()) {
        QString text = flight->name;
        if (flight->experimentKnown)
            text += tr("  (k_p %1)").arg(flight->kp);
        else
            text += tr("  (gain unknown: name it height_step_<kp>_<step>.mat)");
        auto* item = new QListWidgetItem(text, m_flights);
        item->setData(Qt::UserRole, flight->path);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(unticked.contains(flight->path) || !flight->experimentKnown
                                ? Qt::Unchecked
                                : Qt::Checked);
        item->setToolTip(flight->path);
        m_windowFlight->addItem(flight->name, flight->path);
    }
    const int index = m_windowFlight->findData(shown);
    m_windowFlight->setCurrentIndex(index >= 0 ? index : 0);
    m_syncing = false;
    redrawWindowPlot();
}

void IdentificationPanel::validateStructure()
{
    try {
        const ident::StructureSpec spec =
            ident::parseStructure(m_structure->currentText().trimmed().toStdString());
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

void IdentificationPanel::redrawWindowPlot()
{
    if (m_syncing)
        return;
    m_windowPlot->clearSeries();
    m_windowPlot->clearOverlays();
    const auto flight = FlightLibrary::instance().find(m_windowFlight->currentData().toString());
    if (!flight) {
        m_windowPlot->replot();
        return;
    }
    m_syncing = true;
    m_windowStart->setValue(flight->windowStart);
    m_windowEnd->setValue(flight->windowEnd);
    m_syncing = false;
    Series measured;
    measured.name = tr("Flight %1").arg(flight->name);
    measured.x = flight->time;
    measured.y = flight->height;
    measured.style = SeriesStyle::LineAndMarkers;
    measured.marker = MarkerShape::Dot;
    measured.markerSize = 4.0;
    measured.lineWidth = 0.8;
    m_windowPlot->addSeries(measured);
    // The model output over this flight's window, if the last run identified it.
    if (m_runState && m_runState->result) {
        const auto& paths = m_runState->paths;
        for (std::size_t i = 0; i < paths.size(); ++i) {
            if (paths[i] != flight->path || i >= m_runState->result->flights.size())
                continue;
            const ident::FlightIdentification& f = m_runState->result->flights[i];
            Series model;
            model.name = tr("Model (fit %1 %)").arg(f.fitPercent, 0, 'f', 1);
            model.lineWidth = 2.2;
            if (f.transferFunction) {
                model.x = m_runState->request.flights[i].time;
                model.y = f.transferFunction->simulated;
            } else if (f.greyBox) {
                model.x = f.greyBox->time;
                model.y = f.greyBox->simulated;
            }
            if (model.x.size() == model.y.size() && !model.x.empty())
                m_windowPlot->addSeries(model);
        }
    }
    QColor fill = m_windowPlot->theme().seriesColor(1);
    fill.setAlpha(kWindowAlpha);
    m_windowPlot->addRegion(
        {flight->windowStart, flight->windowEnd, flight->windowEnd, flight->windowStart},
        {-kBandHalfHeight, -kBandHalfHeight, kBandHalfHeight, kBandHalfHeight}, fill);
    m_windowPlot->addVerticalLine(flight->windowStart);
    m_windowPlot->addVerticalLine(flight->windowEnd);
    m_windowPlot->resetView();
}

void IdentificationPanel::windowDragged(double t0, double t1, bool finished)
{
    m_syncing = true;
    m_windowStart->setValue(t0);
    m_windowEnd->setValue(t1);
    m_syncing = false;
    if (finished && pickWindow(t0, t1))
        edited();
}

void IdentificationPanel::windowSpinEdited()
{
    if (pickWindow(m_windowStart->value(), m_windowEnd->value()))
        edited();
}

void IdentificationPanel::edited()
{
    if (!m_restoring)
        emit userEdited();
}

io::IdentificationWorkspace IdentificationPanel::workspaceState() const
{
    io::IdentificationWorkspace state;
    state.structure = m_structure->currentText().toStdString();
    state.crossValidation = m_crossValidate->isChecked();
    for (int i = 0; i < m_flights->count(); ++i)
        if (m_flights->item(i)->checkState() != Qt::Checked)
            state.uncheckedFlights.push_back(
                m_flights->item(i)->data(Qt::UserRole).toString().toStdString());
    state.windowFlight = m_windowFlight->currentData().toString().toStdString();
    return state;
}

void IdentificationPanel::restoreWorkspaceState(const io::IdentificationWorkspace& state)
{
    m_restoring = true;
    setStructure(QString::fromStdString(state.structure));
    setCrossValidation(state.crossValidation);
    for (int i = 0; i < m_flights->count(); ++i) {
        const std::string path = m_flights->item(i)->data(Qt::UserRole).toString().toStdString();
        const bool unchecked =
            std::find(state.uncheckedFlights.begin(), state.uncheckedFlights.end(), path) !=
            state.uncheckedFlights.end();
        m_flights->item(i)->setCheckState(unchecked ? Qt::Unchecked : Qt::Checked);
    }
    if (!state.windowFlight.empty())
        setWindowFlight(QString::fromStdString(state.windowFlight));
    m_restoring = false;
    redrawWindowPlot();
}

bool IdentificationPanel::pickWindow(double start, double end)
{
    const QString path = m_windowFlight->currentData().toString();
    const auto flight = FlightLibrary::instance().find(path);
    if (!flight)
        return false;
    try {
        const io::FlightWindow detected = io::detectFlightWindow(
            *flight->record, flight->steps.empty() ? 15.0 : flight->steps.back().time);
        const io::FlightWindow window =
            io::overrideIdentificationWindow(*flight->record, detected, start, end);
        m_windowError->clear();
        FlightLibrary::instance().setWindow(path, window.identificationStart,
                                            window.identificationEnd);
        redrawWindowPlot();
        return true;
    } catch (const std::exception& e) {
        m_windowError->setText(QString::fromStdString(e.what()));
        return false;
    }
}

void IdentificationPanel::run()
{
    if (isRunning())
        return;
    auto state = std::make_shared<IdentificationRun>();
    try {
        state->request.structure =
            ident::parseStructure(m_structure->currentText().trimmed().toStdString());
        state->request.crossValidate = m_crossValidate->isEnabled() && m_crossValidate->isChecked();
        state->request.mass = model::defaultParameters().mass;
        for (int i = 0; i < m_flights->count(); ++i) {
            if (m_flights->item(i)->checkState() != Qt::Checked)
                continue;
            const auto flight =
                FlightLibrary::instance().find(m_flights->item(i)->data(Qt::UserRole).toString());
            if (!flight || !flight->experimentKnown)
                continue;
            state->request.flights.push_back(
                ident::prepareFlight(*flight->record, flight->kp, flight->steps,
                                     flight->windowStart, flight->windowEnd));
            state->paths.push_back(flight->path);
        }
        if (state->request.flights.empty())
            throw InputError("tick at least one flight with a known gain");
        if (state->request.crossValidate && state->request.flights.size() < 2)
            throw InputError("cross-validation needs two or more flights");
    } catch (const std::exception& e) {
        m_status->setText(QStringLiteral("<span style='color:#c62828'>%1</span>")
                              .arg(QString::fromStdString(e.what()).toHtmlEscaped()));
        return;
    }
    IdentificationRun* raw = state.get();
    state->request.progress = [raw](int done, int total) {
        raw->done = done;
        raw->total = total;
        return !raw->cancel.load();
    };
    m_cancelled = false;
    m_runState = state;
    m_progress->setValue(0);
    m_status->setText(tr("Identifying %n flight(s)…", nullptr, int(state->request.flights.size())));
    m_run->setEnabled(false);
    m_cancel->setEnabled(true);
    // The worker holds the state alive; it only writes the state's outcome fields.
    state->future = QtConcurrent::run([state] {
        try {
            state->result = ident::identify(state->request);
        } catch (const Cancelled&) {
            state->cancelled = true;
        } catch (const std::exception& e) {
            state->error = QString::fromStdString(e.what());
        }
    });
    m_poll->start();
}

void IdentificationPanel::cancel()
{
    if (m_runState && isRunning()) {
        m_runState->cancel = true;
        m_status->setText(tr("Cancelling…"));
    }
}

void IdentificationPanel::pollProgress()
{
    if (!m_runState)
        return;
    const int total = m_runState->total.load();
    if (total > 0)
        m_progress->setValue(int(double(kProgressScale) * m_runState->done.load() / total));
    if (m_runState->future.isFinished())
        finishRun();
}

void IdentificationPanel::finishRun()
{
    m_poll->stop();
    m_cancel->setEnabled(false);
    validateStructure();
    m_run->setEnabled(m_structureError->text().isEmpty());
    if (m_runState->cancelled) {
        m_cancelled = true;
        m_status->setText(tr("Identification cancelled."));
    } else if (!m_runState->error.isEmpty()) {
        m_status->setText(QStringLiteral("<span style='color:#c62828'>%1</span>")
                              .arg(m_runState->error.toHtmlEscaped()));
    } else if (m_runState->result) {
        m_progress->setValue(kProgressScale);
        m_status->setText(
            tr("Done: %1 on %n flight(s).", nullptr, int(m_runState->result->flights.size()))
                .arg(QString::fromStdString(ident::structureName(m_runState->result->structure))));
        showResults();
    }
    emit runFinished();
}

void IdentificationPanel::showResults()
{
    const ident::IdentificationResult& result = *m_runState->result;
    const auto& flights = m_runState->request.flights;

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
        const QString name = QFileInfo(QString::fromStdString(f.name)).fileName();
        for (std::size_t i = 0; i < num.size(); ++i)
            addParam(name, QStringLiteral("b%1 (s^%2)").arg(i).arg(num.size() - 1 - i), num[i],
                     i < tf.numeratorStd.size() ? tf.numeratorStd[i] : NAN, QString());
        for (std::size_t i = 1; i < den.size(); ++i)
            addParam(name, QStringLiteral("a%1 (s^%2)").arg(i).arg(den.size() - 1 - i), den[i],
                     i < tf.denominatorStd.size() ? tf.denominatorStd[i] : NAN, QString());
        if (ident::parseStructure(ident::structureName(result.structure)).estimateDelay)
            addParam(name, tr("delay"), tf.model.delay, tf.delayStd, QStringLiteral("s"));
    }

    m_flightResults->setRowCount(0);
    for (std::size_t i = 0; i < result.flights.size(); ++i) {
        const ident::FlightIdentification& f = result.flights[i];
        const int row = m_flightResults->rowCount();
        m_flightResults->insertRow(row);
        m_flightResults->setItem(row, 0,
                                 cell(QFileInfo(QString::fromStdString(f.name)).fileName()));
        m_flightResults->setItem(row, 1, cell(number(f.kp)));
        m_flightResults->setItem(row, 2,
                                 cell(QStringLiteral("%1–%2")
                                          .arg(flights[i].time.front(), 0, 'f', 2)
                                          .arg(flights[i].time.back(), 0, 'f', 2)));
        m_flightResults->setItem(row, 3, cell(QString::number(f.fitPercent, 'f', 1)));
        m_flightResults->setItem(row, 4,
                                 cell(f.validationFitPercent
                                          ? QString::number(*f.validationFitPercent, 'f', 1)
                                          : QStringLiteral("—")));
        m_flightResults->setItem(row, 5, cell(number(f.closedLoop.dampingRatio, 3)));
        m_flightResults->setItem(row, 6, cell(number(f.closedLoop.rootLocusDampingRatio, 3)));
        const ident::ResidualAnalysis& r = f.residualAnalysis;
        m_flightResults->setItem(
            row, 7,
            cell(tr("%1, %2")
                     .arg(r.whiteResiduals ? tr("white")
                                           : tr("%1 lags out").arg(r.autocorrelationOutside))
                     .arg(r.independentOfInput
                              ? tr("indep. of input")
                              : tr("%1 cross lags out").arg(r.crossCorrelationOutside))));
    }

    m_crossValidation->setRowCount(0);
    m_crossValidationHint->setVisible(result.crossValidation.empty());
    for (const ident::CrossValidationFold& fold : result.crossValidation) {
        const int row = m_crossValidation->rowCount();
        m_crossValidation->insertRow(row);
        QStringList params;
        for (const ident::NamedParameter& p : fold.params)
            params << QStringLiteral("%1 = %2").arg(QString::fromStdString(p.name),
                                                    number(p.value));
        m_crossValidation->setItem(
            row, 0, cell(QFileInfo(QString::fromStdString(fold.heldOut)).fileName()));
        m_crossValidation->setItem(row, 1, cell(number(fold.kp)));
        m_crossValidation->setItem(row, 2,
                                   cell(QString::number(fold.validationFitPercent, 'f', 1)));
        m_crossValidation->setItem(row, 3,
                                   cell(QString::number(fold.estimationFitPercent, 'f', 1)));
        m_crossValidation->setItem(row, 4, cell(params.join(QStringLiteral(", "))));
    }
    m_summary->setText(QString::fromStdString(result.summary));

    // Pole-zero map: each flight's closed loop against the inner loop's locus in k_p.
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
        std::vector<RootLocusPlot::Curve> curves;
        for (const rlocus::Branch& branch : locus.branches) {
            RootLocusPlot::Curve curve;
            for (const rlocus::LocusPoint& p : branch.points) {
                curve.re.push_back(p.root.real());
                curve.im.push_back(p.root.imag());
            }
            curves.push_back(std::move(curve));
        }
        m_poleZero->addBranches(curves, result.innerLoop ? tr("Locus of the identified inner loop")
                                                         : tr("Locus of the kit's ssH"));
        m_poleZero->addPoles(locus.poles, tr("Inner-loop poles"));
        if (!locus.zeros.empty())
            m_poleZero->addZeros(locus.zeros, tr("Inner-loop zeros"));
    } catch (const std::exception& e) {
        m_summary->setText(m_summary->text() + QStringLiteral("\n") +
                           QString::fromStdString(e.what()));
    }
    const PlotTheme& theme = m_poleZero->theme();
    for (std::size_t i = 0; i < result.flights.size(); ++i) {
        const ident::FlightIdentification& f = result.flights[i];
        const QColor color = theme.seriesColor(int(i) + 2);
        m_poleZero->addPoles(f.closedLoop.poles, tr("k_p %1 identified").arg(f.kp), color);
        if (!f.closedLoop.zeros.empty())
            m_poleZero->addZeros(f.closedLoop.zeros, tr("k_p %1 zeros").arg(f.kp), color);
        m_poleZero->addPoints(f.closedLoop.rootLocusPoles, tr("k_p %1 on the locus").arg(f.kp),
                              color);
    }
    m_poleZero->resetView();

    m_syncing = true;
    const QString previous = m_residualFlight->currentText();
    m_residualFlight->clear();
    for (const ident::FlightIdentification& f : result.flights)
        m_residualFlight->addItem(QFileInfo(QString::fromStdString(f.name)).fileName());
    const int index = m_residualFlight->findText(previous);
    m_residualFlight->setCurrentIndex(index >= 0 ? index : 0);
    m_syncing = false;
    showResiduals();
    redrawWindowPlot();
}

void IdentificationPanel::showResiduals()
{
    if (m_syncing || !m_runState || !m_runState->result)
        return;
    const int index = m_residualFlight->currentIndex();
    const auto& flights = m_runState->result->flights;
    if (index < 0 || index >= int(flights.size()))
        return;
    const ident::ResidualAnalysis& r = flights[std::size_t(index)].residualAnalysis;
    auto draw = [](PlotWidget* plot, const std::vector<int>& lags,
                   const std::vector<double>& values, double band, const QString& name) {
        plot->clearSeries();
        plot->clearOverlays();
        Series series;
        series.name = name;
        series.x.assign(lags.begin(), lags.end());
        series.y = values;
        series.style = SeriesStyle::LineAndMarkers;
        series.marker = MarkerShape::Circle;
        series.markerSize = 5.0;
        plot->addSeries(series);
        plot->addHorizontalLine(band, QColor(198, 40, 40));
        plot->addHorizontalLine(-band, QColor(198, 40, 40));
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
    };
    draw(m_autoPlot, r.autoLags, r.autocorrelation, r.autocorrelationBand, tr("autocorrelation"));
    draw(m_crossPlot, r.crossLags, r.crossCorrelation, r.crossCorrelationBand,
         tr("cross-correlation"));
    const int shown = m_windowFlight->findData(m_runState->paths[std::size_t(index)]);
    if (shown >= 0 && shown != m_windowFlight->currentIndex())
        m_windowFlight->setCurrentIndex(shown);
}

} // namespace ardrone::widgets
