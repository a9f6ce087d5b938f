// core headers before any Qt header: io::FlightRecord has a member named `signals`, Qt's macro.
#include "core/common/error.h"
#include "core/experiment/experiment_json.h"
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/model/parameters.h"
#include "core/sim/hover_simulation.h"

#include "widgets/panels/experiments/experiments_panel.h"

#include "widgets/common/gain_colors.h"
#include "widgets/common/inline_message.h"
#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/experiments/experiment_jobs.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QMenu>
#include <QMimeData>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <exception>

namespace ardrone::widgets {

namespace {

/// Delay between the last edit and the re-run [ms] (the nonlinear plant takes a while).
constexpr int kDebounceMs = 250;
constexpr int kControlsWidth = 450; ///< px, the controls column
constexpr double kMaxGain = 100.0;  ///< largest k_p the spin boxes accept [(m/s)/m]
/// Alpha of the identification-window shading (0..255).
constexpr int kWindowAlpha = 16;
/// Background of a custom-experiment cell that does not parse (light red).
const QColor kInvalidCellBackground(255, 205, 210);

/// A cell that does not parse: light red with dark text, readable on both themes (the dark
/// theme's light text on light red was not).
void markInvalid(QTableWidgetItem* item, bool invalid)
{
    item->setBackground(invalid ? QBrush(kInvalidCellBackground) : QBrush());
    item->setForeground(invalid ? QBrush(Qt::black) : QBrush());
}

/// Half height of the window band [m]: far outside any flight, the view clips it.
constexpr double kBandHalfHeight = 1e3;

enum Table1Column { T1Run, T1Kp, T1First, T1Second, T1Flight, T1Count };
enum CustomColumn { CKp, CSteps, CCount };
enum ComparisonColumn {
    CmpExperiment,
    CmpKp,
    CmpSource,
    CmpFit,
    CmpRmse,
    CmpOvershoot,
    CmpSettling,
    CmpSteadyState,
    CmpAgainst,
    CmpCount
};

/// "experiments-table1-kp0.5-2.4": the ticked Table 1 gains, then "-custom-kp1.5" for the
/// custom rows and the plant when it is not the kit ("-scheme1").
QString experimentsExportName(const std::vector<ExperimentJob>& jobs, const QString& plant)
{
    QStringList table1, custom;
    for (const ExperimentJob& job : jobs)
        (job.table1 ? table1 : custom) << QString::number(job.kp);
    QStringList parts = {QStringLiteral("experiments")};
    if (!table1.isEmpty())
        parts << QStringLiteral("table1-kp") + table1.join('-');
    if (!custom.isEmpty())
        parts << QStringLiteral("custom-kp") + custom.join('-');
    if (plant != QLatin1String("kit"))
        parts << plant;
    return ExportDialog::fileNameFromParts(parts);
}

QTableWidgetItem* readOnly(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

/// A theory curve: dotted in the colour of its simulation, out of the legend.
Series theorySeries(const QString& name, const std::vector<double>& time,
                    const std::vector<double>& height, const QColor& color)
{
    Series series;
    series.name = name;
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

ExperimentsPanel::ExperimentsPanel(QWidget* parent) : QWidget(parent)
{
    setAcceptDrops(true);
    auto* outer = new QHBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);

    QScrollArea* scroll = sidePanelScrollArea(buildControls(), this);
    scroll->setFixedWidth(kControlsWidth);
    outer->addWidget(scroll);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    m_plot = new PlotWidget(splitter);
    m_plot->setTitle(tr("Height steps: simulation (solid), theory (dotted), reference (dashed), "
                        "flights (dots), identification windows (shaded)"));
    m_plot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                          {tr("Height h"), QStringLiteral("m")});
    m_plot->setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
    splitter->addWidget(m_plot);

    m_comparison = new QTableWidget(0, CmpCount, splitter);
    m_comparison->setHorizontalHeaderLabels(
        {tr("Experiment"), tr("k_p"), tr("Source"), tr("Fit [%]"), tr("RMSE [m]"),
         tr("Overshoot [%]"), tr("Settling [s]"), tr("SS error [m]"), tr("Compared with")});
    m_comparison->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_comparison->horizontalHeader()->setStretchLastSection(true);
    m_comparison->verticalHeader()->setVisible(false);
    m_comparison->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_comparison->setAlternatingRowColors(true);
    elideCellsWithToolTips(m_comparison);
    m_comparison->setToolTip(
        tr("Metrics of the last step of each experiment (5 % settling band, final value = mean of "
           "the last 2 s). Fit = 100 (1 − ‖y − ŷ‖ / ‖y − mean y‖) on the identification window "
           "against the flight, or against the simulation when no flight is loaded."));
    splitter->addWidget(m_comparison);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    outer->addWidget(splitter, 1);

    m_debounce = new QTimer(this);
    m_debounce->setSingleShot(true);
    m_debounce->setInterval(kDebounceMs);
    connect(m_debounce, &QTimer::timeout, this, &ExperimentsPanel::runAll);

    FlightLibrary& library = FlightLibrary::instance();
    connect(&library, &FlightLibrary::flightsChanged, this, [this] {
        refreshFlightList();
        scheduleRun();
    });
    connect(&library, &FlightLibrary::windowChanged, this, [this] {
        refreshFlightList();
        scheduleRun();
    });
    refreshFlightList();
    runAll();
}

QWidget* ExperimentsPanel::buildControls()
{
    auto* controls = new QWidget;
    auto* layout = new QVBoxLayout(controls);
    layout->setContentsMargins(0, 0, 4, 0);
    layout->addWidget(buildPresetBox(controls));
    layout->addWidget(buildCustomBox(controls));
    layout->addWidget(buildPlantBox(controls));
    m_warnings = new MessageLabel(controls);
    m_warnings->setToolTip(tr("Steps whose command k_p·|step| exceeds the ±1 saturation, and "
                              "input errors"));
    layout->addWidget(m_warnings);
    layout->addWidget(buildFlightBox(controls));
    layout->addStretch();
    return controls;
}

/// Table 1 presets.
QGroupBox* ExperimentsPanel::buildPresetBox(QWidget* parent)
{
    auto* presetBox = new QGroupBox(tr("Table 1 (handout 3.1)"), parent);
    auto* presetLayout = new QVBoxLayout(presetBox);
    const auto& rows = experiment::table1();
    m_table1 = new QTableWidget(int(rows.size()), T1Count, presetBox);
    m_table1->setHorizontalHeaderLabels(
        {tr("Run"), tr("k_p"), tr("Step 5 s [m]"), tr("Step 15 s [m]"), tr("Flight")});
    m_table1->verticalHeader()->setVisible(false);
    m_table1->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table1->horizontalHeader()->setStretchLastSection(true);
    m_table1->setToolTip(tr("The handout's four step experiments: tick the rows to simulate"));
    elideCellsWithToolTips(m_table1);
    for (int r = 0; r < int(rows.size()); ++r) {
        const experiment::Table1Row& row = rows[std::size_t(r)];
        auto* run = new QTableWidgetItem;
        run->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        run->setCheckState(Qt::Checked);
        m_table1->setItem(r, T1Run, run);
        m_table1->setItem(r, T1Kp, readOnly(QString::number(row.kp)));
        m_table1->setItem(r, T1First, readOnly(QString::number(row.firstStep)));
        m_table1->setItem(r, T1Second, readOnly(QStringLiteral("+%1").arg(row.secondStep)));
        QTableWidgetItem* flight = readOnly(QString::fromStdString(row.flightFile));
        flight->setToolTip(flight->text());
        m_table1->setItem(r, T1Flight, flight);
    }
    m_table1->resizeRowsToContents();
    m_table1->setFixedHeight(m_table1->horizontalHeader()->sizeHint().height() +
                             m_table1->rowHeight(0) * int(rows.size()) + 4);
    connect(m_table1, &QTableWidget::itemChanged, this, [this] {
        if (!m_filling)
            edited();
    });
    presetLayout->addWidget(m_table1);
    return presetBox;
}

QGroupBox* ExperimentsPanel::buildCustomBox(QWidget* parent)
{
    auto* customBox = new QGroupBox(tr("Custom steps and gains"), parent);
    auto* customLayout = new QVBoxLayout(customBox);
    m_custom = new QTableWidget(0, CCount, customBox);
    m_custom->setHorizontalHeaderLabels({tr("k_p [(m/s)/m]"), tr("Steps  time:height, … [s:m]")});
    m_custom->verticalHeader()->setVisible(false);
    m_custom->horizontalHeader()->setStretchLastSection(true);
    m_custom->setMinimumHeight(90);
    elideCellsWithToolTips(m_custom);
    m_custom->setToolTip(tr("One experiment per row: the gain k_p and cumulative reference steps "
                            "\"5:1,15:0.25\" (at 5 s up 1 m, at 15 s up another 0.25 m)"));
    connect(m_custom, &QTableWidget::itemChanged, this, [this] {
        if (!m_filling)
            edited();
    });
    customLayout->addWidget(m_custom);
    auto* customButtons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add row"), customBox);
    add->setToolTip(tr("A new experiment (k_p 1, steps 5:1,15:0.5) to edit"));
    connect(add, &QPushButton::clicked, this,
            [this] { addCustomExperiment(1.0, QStringLiteral("5:1,15:0.5")); });
    auto* removeRow = new QPushButton(tr("Remove row"), customBox);
    removeRow->setToolTip(tr("Removes the selected custom experiment"));
    connect(removeRow, &QPushButton::clicked, this, [this] {
        const int row = m_custom->currentRow();
        if (row >= 0) {
            m_custom->removeRow(row);
            edited();
        }
    });
    customButtons->addWidget(add);
    customButtons->addWidget(removeRow);
    customButtons->addStretch();
    customLayout->addLayout(customButtons);
    return customBox;
}

/// The plant behind the controller, its m and k_d, and Run all.
QGroupBox* ExperimentsPanel::buildPlantBox(QWidget* parent)
{
    auto* plantBox = new QGroupBox(tr("Plant behind the controller"), parent);
    auto* plantForm = new QFormLayout(plantBox);
    m_plant = new QComboBox(plantBox);
    m_plant->addItem(tr("Kit model ssH (devkit)"), QStringLiteral("kit"));
    m_plant->addItem(tr("Scheme 1 inner loop (Fig. 2)"), QStringLiteral("scheme1"));
    m_plant->addItem(tr("Scheme 2, PD on 1/(m s²) (Fig. 3)"), QStringLiteral("scheme2"));
    m_plant->addItem(tr("Nonlinear 12-state model"), QStringLiteral("nonlinear"));
    m_plant->setToolTip(tr("The plant simulated behind the kit's sampled controller, rate "
                           "transition, ±1 saturation and 0.26 s transport delay"));
    plantForm->addRow(tr("Plant:"), m_plant);
    const double mass = model::defaultParameters().mass;
    m_mass = new QDoubleSpinBox(plantBox);
    m_mass->setRange(0.01, 100.0);
    m_mass->setDecimals(4);
    m_mass->setValue(mass);
    m_mass->setSuffix(QStringLiteral(" kg"));
    m_mass->setToolTip(tr("Mass m [kg] of schemes 1, 2 and the nonlinear model; follows the "
                          "Model panel, edit it here to try another m"));
    plantForm->addRow(tr("Mass m:"), m_mass);
    m_kd = new QDoubleSpinBox(plantBox);
    m_kd->setRange(0.001, 1000.0);
    m_kd->setDecimals(4);
    m_kd->setValue(sim::matchedScheme1().kdOverMass * mass);
    m_kd->setSuffix(QStringLiteral(" N s/m"));
    m_kd->setToolTip(tr("k_d [N s/m]: inner-loop gain of scheme 1 and the nonlinear model "
                        "(k_d/m = 5.82 1/s matches ssH), derivative gain of scheme 2"));
    plantForm->addRow(tr("k_d:"), m_kd);
    auto updatePlantFields = [this] {
        const bool kit = m_plant->currentData().toString() == QLatin1String("kit");
        m_mass->setEnabled(!kit);
        m_kd->setEnabled(!kit);
    };
    updatePlantFields();
    connect(m_plant, &QComboBox::currentIndexChanged, this, [this, updatePlantFields] {
        updatePlantFields();
        edited();
    });
    connect(m_mass, &QDoubleSpinBox::valueChanged, this, &ExperimentsPanel::edited);
    connect(m_kd, &QDoubleSpinBox::valueChanged, this, &ExperimentsPanel::edited);
    m_runButton = new QPushButton(tr("Run all"), plantBox);
    m_runButton->setToolTip(tr("Simulate every ticked preset and custom row now (F5); edits "
                               "re-run by themselves"));
    m_runButton->setShortcut(QKeySequence(Qt::Key_F5)); // Ctrl+R writes the lab report
    connect(m_runButton, &QPushButton::clicked, this, &ExperimentsPanel::runAll);
    plantForm->addRow(m_runButton);
    return plantBox;
}

QGroupBox* ExperimentsPanel::buildFlightBox(QWidget* parent)
{
    auto* flightBox = new QGroupBox(tr("Real flights (drop .mat files here)"), parent);
    auto* flightLayout = new QVBoxLayout(flightBox);
    auto* flightButtons = new QHBoxLayout;
    auto* open = new QPushButton(tr("Open…"), flightBox);
    open->setToolTip(tr("Overlay recorded flights (.mat or .csv)"));
    connect(open, &QPushButton::clicked, this, &ExperimentsPanel::openFlights);
    m_recentButton = new QToolButton(flightBox);
    m_recentButton->setText(tr("Recent"));
    m_recentButton->setPopupMode(QToolButton::InstantPopup);
    m_recentButton->setToolTip(tr("Flights opened before"));
    auto* recentMenu = new QMenu(m_recentButton);
    m_recentButton->setMenu(recentMenu);
    connect(recentMenu, &QMenu::aboutToShow, this, [this, recentMenu] {
        flightfiles::populateRecentMenu(
            recentMenu, [this](const QString& path) { loadFlightsInBackground({path}); });
    });
    auto* course = new QPushButton(tr("Load the course's four flights"), flightBox);
    course->setToolTip(tr("The Table 1 flights from ../shared/flight-data"));
    connect(course, &QPushButton::clicked, this, [this] {
        const QStringList files = flightfiles::courseFlightFiles();
        if (files.isEmpty())
            loadCourseFlights(); // says that the folder is missing
        else
            loadFlightsInBackground(files);
    });
    flightButtons->addWidget(open);
    flightButtons->addWidget(m_recentButton);
    flightButtons->addWidget(course, 1);
    flightLayout->addLayout(flightButtons);
    // Next to the buttons that load: a failed load is read where it was started.
    m_flightStatus = new MessageLabel(flightBox);
    m_flightStatus->setObjectName(QStringLiteral("flightStatus"));
    flightLayout->addWidget(m_flightStatus);
    m_flightList = new QListWidget(flightBox);
    m_flightList->setMinimumHeight(80);
    m_flightList->setToolTip(tr("Loaded flights with their gain and identification window "
                                "(pick the window in the Identification panel)"));
    flightLayout->addWidget(m_flightList);
    auto* removeFlight = new QPushButton(tr("Remove flight"), flightBox);
    removeFlight->setToolTip(tr("Unloads the selected flight (from every panel)"));
    connect(removeFlight, &QPushButton::clicked, this, [this] {
        if (QListWidgetItem* item = m_flightList->currentItem())
            FlightLibrary::instance().remove(item->data(Qt::UserRole).toString());
    });
    flightLayout->addWidget(removeFlight, 0, Qt::AlignLeft);
    return flightBox;
}

void ExperimentsPanel::setTable1Checked(int row, bool checked)
{
    if (QTableWidgetItem* item = m_table1->item(row, T1Run))
        item->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
}

void ExperimentsPanel::addCustomExperiment(double kp, const QString& steps)
{
    m_filling = true;
    const int row = m_custom->rowCount();
    m_custom->insertRow(row);
    m_custom->setItem(
        row, CKp, new QTableWidgetItem(QString::number(kp, 'g', QLocale::FloatingPointShortest)));
    m_custom->setItem(row, CSteps, new QTableWidgetItem(steps));
    m_filling = false;
    edited();
}

void ExperimentsPanel::setMass(double mass)
{
    if (!(mass > 0.0) || mass == m_mass->value())
        return;
    const QSignalBlocker quiet(m_mass);
    m_mass->setValue(mass);
    scheduleRun();
}

double ExperimentsPanel::mass() const
{
    return m_mass->value();
}

void ExperimentsPanel::setPlant(const QString& name)
{
    const int index = m_plant->findData(name);
    if (index >= 0)
        m_plant->setCurrentIndex(index);
}

bool ExperimentsPanel::loadFlights(const QStringList& paths)
{
    const QStringList errors = FlightLibrary::instance().load(paths);
    showFlightErrors(errors);
    return errors.isEmpty();
}

void ExperimentsPanel::loadFlightsInBackground(const QStringList& paths)
{
    m_flightStatus->setMessages(MessageKind::Plain, {loadingText(paths)});
    FlightLibrary::instance().loadInBackground(
        paths, this, [this](const QStringList& errors) { showFlightErrors(errors); });
}

void ExperimentsPanel::showFlightErrors(const QStringList& errors)
{
    showFlightLoadErrors(m_flightStatus, errors);
}

bool ExperimentsPanel::loadCourseFlights()
{
    const QStringList files = flightfiles::courseFlightFiles();
    if (files.isEmpty()) {
        showFlightErrors({tr("No ../shared/flight-data folder with the four flights next to the "
                             "working directory or the program.")});
        return false;
    }
    return loadFlights(files);
}

QString ExperimentsPanel::warningText() const
{
    return m_warnings->text();
}

QString ExperimentsPanel::flightStatusText() const
{
    return m_flightStatus->plainText();
}

void ExperimentsPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    // The flights' shades are drawn for one theme: draw again in the new one.
    if (event->type() == QEvent::PaletteChange && m_plot->seriesCount() > 0)
        scheduleRun();
}

void ExperimentsPanel::dragEnterEvent(QDragEnterEvent* event)
{
    flightfiles::acceptFlightDrag(event);
}

void ExperimentsPanel::dropEvent(QDropEvent* event)
{
    const QStringList files = flightfiles::takeFlightDrop(event);
    if (files.isEmpty())
        return;
    loadFlightsInBackground(files);
}

void ExperimentsPanel::scheduleRun()
{
    m_debounce->start();
}

void ExperimentsPanel::edited()
{
    scheduleRun();
    if (!m_restoring)
        emit userEdited();
}

io::ExperimentsWorkspace ExperimentsPanel::workspaceState() const
{
    io::ExperimentsWorkspace state;
    state.plant = m_plant->currentData().toString().toStdString();
    for (int r = 0; r < m_table1->rowCount(); ++r)
        state.table1Rows.push_back(m_table1->item(r, T1Run)->checkState() == Qt::Checked);
    for (int r = 0; r < m_custom->rowCount(); ++r) {
        const QTableWidgetItem* kpItem = m_custom->item(r, CKp);
        const QTableWidgetItem* stepsItem = m_custom->item(r, CSteps);
        io::CustomExperimentWorkspace row;
        bool ok = false;
        const double kp = kpItem ? kpItem->text().trimmed().toDouble(&ok) : 0.0;
        row.kp = ok && std::isfinite(kp) ? kp : 0.0;
        row.steps = stepsItem ? stepsItem->text().toStdString() : std::string();
        state.customExperiments.push_back(row);
    }
    state.mass = m_mass->value();
    state.kd = m_kd->value();
    return state;
}

void ExperimentsPanel::restoreWorkspaceState(const io::ExperimentsWorkspace& state)
{
    m_restoring = true;
    const double defaultMass = model::defaultParameters().mass;
    setPlant(QString::fromStdString(state.plant));
    for (int r = 0; r < m_table1->rowCount(); ++r)
        setTable1Checked(r, state.table1Rows.empty() || (std::size_t(r) < state.table1Rows.size() &&
                                                         state.table1Rows[std::size_t(r)]));
    m_filling = true;
    m_custom->setRowCount(0);
    m_filling = false;
    for (const io::CustomExperimentWorkspace& row : state.customExperiments)
        addCustomExperiment(row.kp, QString::fromStdString(row.steps));
    m_mass->setValue(state.mass > 0.0 ? state.mass : defaultMass);
    m_kd->setValue(state.kd > 0.0 ? state.kd : sim::matchedScheme1().kdOverMass * m_mass->value());
    m_restoring = false;
    runAll();
}

void ExperimentsPanel::openFlights()
{
    const QStringList files = flightfiles::askForFlightFiles(this);
    if (!files.isEmpty())
        loadFlightsInBackground(files);
}

void ExperimentsPanel::refreshFlightList()
{
    m_flightList->clear();
    for (const auto& flight : FlightLibrary::instance().flights()) {
        QString text = flight->name;
        if (flight->experimentKnown)
            text += tr("   k_p %1").arg(flight->kp);
        text += tr("   window %1–%2 s")
                    .arg(flight->windowStart, 0, 'f', 2)
                    .arg(flight->windowEnd, 0, 'f', 2);
        auto* item = new QListWidgetItem(text, m_flightList);
        item->setData(Qt::UserRole, flight->path);
        item->setToolTip(flight->path + (flight->notes.isEmpty()
                                             ? QString()
                                             : QStringLiteral("\n") + flight->notes.join('\n')));
    }
}

void ExperimentsPanel::runAll()
{
    m_debounce->stop();
    QStringList warnings;
    QStringList errors;
    std::vector<ExperimentJob> jobs = collectJobs(errors);
    PlantChoice plant;
    try {
        plant = choosePlant(m_plant->currentData().toString(), m_mass->value(), m_kd->value());
    } catch (const std::exception& e) {
        errors << QString::fromStdString(e.what());
        jobs.clear();
    }

    // Simulate, compare, plot.
    m_plot->clearSeries();
    m_plot->clearOverlays();
    m_filling = true;
    m_comparison->setRowCount(0);
    const PlotTheme& theme = m_plot->theme();
    m_runCount = 0;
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
        } catch (const std::exception& e) {
            errors << labelled(job.label, e.what());
        }
    }
    m_filling = false;
    plotFlights();
    m_plot->setExportName(experimentsExportName(jobs, m_plant->currentData().toString()));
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
        bool ok = false;
        const double kp = kpItem->text().trimmed().toDouble(&ok);
        const bool kpValid = ok && std::isfinite(kp) && kp > 0.0 && kp <= kMaxGain;
        markInvalid(kpItem, !kpValid);
        if (!kpValid)
            errors << tr("%1: k_p '%2' must be a number in (0, %3]")
                          .arg(label, kpItem->text())
                          .arg(kMaxGain);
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
        jobs.push_back({label, kp, steps, nullptr});
    }
    m_filling = false;
    for (ExperimentJob& job : jobs)
        job.flight = matchingFlight(job.kp, job.steps);
    return jobs;
}

void ExperimentsPanel::simulateJob(const ExperimentJob& job, const sim::HoverExperiment& exp,
                                   const QColor& color, QStringList& warnings)
{
    sim::HoverResult simulation;
    if (job.flight) {
        experiment::ComparisonOptions options;
        options.window = std::make_pair(job.flight->windowStart, job.flight->windowEnd);
        const experiment::FlightComparison cmp =
            experiment::compareWithFlight(*job.flight->record, exp, options);
        simulation = cmp.simulation;
        addComparisonRow(job, tr("Simulation"), cmp.fitPercent, cmp.rmse, cmp.simulationMetrics,
                         tr("flight"));
        addComparisonRow(job, tr("Experiment"), NAN, NAN, cmp.flightMetrics, job.flight->name);
        addComparisonRow(job, tr("Theory"), cmp.theoryFitPercent, cmp.theoryRmse, cmp.theoryMetrics,
                         tr("flight"));
        for (const std::string& w : cmp.warnings)
            warnings << labelled(job.label, w);
        m_plot->addSeries(theorySeries(tr("Theory k_p %1 (window)").arg(job.kp), cmp.time,
                                       cmp.theoryHeight, color));
    } else {
        simulation = sim::simulateHover(exp);
        const sim::HoverResult theory =
            experiment::simulateTheory(job.kp, job.steps, exp.duration, exp.plantStep);
        const auto simMetrics = experiment::simulationStepMetrics(simulation, exp);
        const auto theoryMetrics = experiment::simulationStepMetrics(theory, exp);
        const std::vector<double> theoryOnSim =
            experiment::interpolateLinear(theory.time, theory.height, simulation.time);
        addComparisonRow(job, tr("Simulation"), NAN, NAN, simMetrics.back(), tr("(no flight)"));
        addComparisonRow(job, tr("Theory"), experiment::fitPercent(simulation.height, theoryOnSim),
                         experiment::rootMeanSquareError(simulation.height, theoryOnSim),
                         theoryMetrics.back(), tr("simulation"));
        m_plot->addSeries(
            theorySeries(tr("Theory k_p %1").arg(job.kp), theory.time, theory.height, color));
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
    m_plot->addSeries(reference);
    Series height;
    height.name = tr("%1, k_p %2 (%3)")
                      .arg(job.label)
                      .arg(job.kp)
                      .arg(QString::fromStdString(sim::plantKindName(exp.plant.kind)));
    height.x = simulation.time;
    height.y = simulation.height;
    height.color = color;
    m_plot->addSeries(height);
}

void ExperimentsPanel::addComparisonRow(const ExperimentJob& job, const QString& source, double fit,
                                        double rmse, const experiment::ResponseMetrics& metrics,
                                        const QString& against)
{
    const int row = m_comparison->rowCount();
    m_comparison->insertRow(row);
    m_comparison->setItem(row, CmpExperiment, readOnly(job.label));
    m_comparison->setItem(row, CmpKp, readOnly(QString::number(job.kp)));
    m_comparison->setItem(row, CmpSource, readOnly(source));
    m_comparison->setItem(row, CmpFit, readOnly(percentText(fit)));
    m_comparison->setItem(row, CmpRmse, readOnly(fixedText(rmse, 4)));
    m_comparison->setItem(row, CmpOvershoot, readOnly(percentText(metrics.overshootPercent)));
    m_comparison->setItem(row, CmpSettling, readOnly(fixedText(metrics.settlingTime, 2)));
    m_comparison->setItem(row, CmpSteadyState, readOnly(fixedText(metrics.steadyStateError, 4)));
    m_comparison->setItem(row, CmpAgainst, readOnly(against));
}

void ExperimentsPanel::plotFlights()
{
    // Every loaded flight with its identification window, in its gain's colour (the colour of
    // its simulation).
    const PlotTheme& theme = m_plot->theme();
    for (const auto& flight : FlightLibrary::instance().flights()) {
        const QColor color =
            flightGainColor(theme, flight->experimentKnown, flight->kp, flight->path);
        Series series;
        series.name = tr("Flight %1").arg(flight->name);
        series.x = flight->time;
        series.y = flight->height;
        series.style = SeriesStyle::LineAndMarkers;
        series.marker = MarkerShape::Dot;
        series.markerSize = 4.0;
        series.lineWidth = 0.8;
        series.color = color.darker(kFlightShadePercent);
        m_plot->addSeries(series);
        QColor fill = color;
        fill.setAlpha(kWindowAlpha);
        m_plot->addRegion(
            {flight->windowStart, flight->windowEnd, flight->windowEnd, flight->windowStart},
            {-kBandHalfHeight, -kBandHalfHeight, kBandHalfHeight, kBandHalfHeight}, fill);
        m_plot->addVerticalLine(flight->windowStart, color, Qt::DotLine);
        m_plot->addVerticalLine(flight->windowEnd, color, Qt::DotLine);
    }
    if (!FlightLibrary::instance().flights().empty()) {
        const auto& first = FlightLibrary::instance().flights().front();
        m_plot->addText(QPointF(0.5 * (first->windowStart + first->windowEnd), 0.1),
                        tr("identification window"));
    }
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
