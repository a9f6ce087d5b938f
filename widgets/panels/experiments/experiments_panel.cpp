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
#include "widgets/common/number_field.h"
#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/experiments/experiment_jobs.h"
#include "widgets/panels/experiments/experiments_tables.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/panels/shared/flight_load_bar.h"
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

using namespace experiments;

namespace {

/// Delay between the last edit and the re-run [ms] (the nonlinear plant takes a while).
constexpr int kDebounceMs = 250;
constexpr int kControlsWidth = 450; ///< px, the controls column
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
    m_plot->setTitle(tr("Height steps: simulation (solid), theory (dotted), flights (dots)"));
    m_plot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                          {tr("Height h"), QStringLiteral("m")});
    m_plot->setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_plot->setObjectName(QStringLiteral("experimentsPlot"));
    // A subset shown is a figure of its own: its name, and the window labelled on a flight shown.
    connect(m_plot, &PlotWidget::hiddenEntriesChanged, this, [this] {
        updateExportName();
        scheduleRun();
    });
    splitter->addWidget(m_plot);

    m_comparison = new QTableWidget(0, CmpCount, splitter);
    m_comparison->setHorizontalHeaderLabels(
        // Two-line headers: every column fits beside the plot at 1280 px.
        {tr("Experiment"), tr("k_p"), tr("Source"), tr("Fit\n[%]"), tr("RMSE\n[m]"),
         tr("Overshoot\n[%]"),
         // The band says which settling time: Height control's is the 2 % one.
         tr("Settling\n%1 % band [s]")
             .arg(numberText(100.0 * experiment::kDefaultSettlingThreshold)),
         tr("SS error\n[m]"), tr("Metrics\nover [s]"), tr("Compared\nwith")});
    m_comparison->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_comparison->horizontalHeader()->setStretchLastSection(true);
    m_comparison->verticalHeader()->setVisible(false);
    setCompactRows(m_comparison);
    m_comparison->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_comparison->setAlternatingRowColors(true);
    elideCellsWithToolTips(m_comparison);
    m_comparison->setToolTip(
        tr("Metrics of the last step of each experiment (5 % settling band, final value = mean of "
           "the last 2 s). Fit = 100 (1 − ‖y − ŷ‖ / ‖y − mean y‖) on the identification window "
           "against the flight, or against the simulation when no flight is loaded."));
    splitter->addWidget(m_comparison);
    // The figure first: the table scrolls (a 640 px window still shows the plot readable).
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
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
    m_mass = new NumberSpinBox(plantBox);
    m_mass->setQuantityName(tr("Mass m"));
    m_mass->setDomain(0.01, 100.0);
    m_mass->setNumber(mass);
    m_mass->setSuffix(QStringLiteral(" kg"));
    m_mass->setToolTip(tr("Mass m [kg] of schemes 1, 2 and the nonlinear model; follows the "
                          "Model panel, edit it here to try another m"));
    plantForm->addRow(tr("Mass m:"), m_mass);
    plantForm->addRow(m_mass->messageLabel());
    m_kd = new NumberSpinBox(plantBox);
    m_kd->setQuantityName(tr("k_d"));
    m_kd->setDomain(kGainMinimum, kGainMaximum);
    m_kd->setNumber(sim::matchedScheme1().kdOverMass * mass);
    m_kd->setSuffix(QStringLiteral(" N s/m"));
    m_kd->setToolTip(tr("k_d [N s/m]: inner-loop gain of scheme 1 and the nonlinear model "
                        "(k_d/m = 5.82 1/s matches ssH), derivative gain of scheme 2"));
    plantForm->addRow(tr("k_d:"), m_kd);
    plantForm->addRow(m_kd->messageLabel());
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
    connect(m_mass, &NumberSpinBox::numberCommitted, this, &ExperimentsPanel::edited);
    connect(m_kd, &NumberSpinBox::numberCommitted, this, &ExperimentsPanel::edited);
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
    m_flightLoad = new FlightLoadBar(true, flightBox);
    flightLayout->addWidget(m_flightLoad);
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
    if (!(mass > 0.0) || mass == m_mass->number())
        return;
    m_mass->setNumber(mass);
    scheduleRun();
}

double ExperimentsPanel::mass() const
{
    return m_mass->number();
}

void ExperimentsPanel::setPlant(const QString& name)
{
    const int index = m_plant->findData(name);
    if (index >= 0)
        m_plant->setCurrentIndex(index);
}

bool ExperimentsPanel::loadFlights(const QStringList& paths)
{
    return m_flightLoad->loadNow(paths);
}

void ExperimentsPanel::loadFlightsInBackground(const QStringList& paths)
{
    m_flightLoad->loadInBackground(paths);
}

bool ExperimentsPanel::loadCourseFlights()
{
    return m_flightLoad->loadCourseFlightsNow();
}

void ExperimentsPanel::loadCourseFlightsInBackground()
{
    m_flightLoad->loadCourseFlights();
}

QString ExperimentsPanel::warningText() const
{
    return m_warnings->text();
}

QString ExperimentsPanel::flightStatusText() const
{
    return m_flightLoad->statusText();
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
        row.kp = kpItem ? parseNumber(kpItem->text(), locale()).value_or(0.0) : 0.0;
        row.steps = stepsItem ? stepsItem->text().toStdString() : std::string();
        state.customExperiments.push_back(row);
    }
    state.mass = m_mass->number();
    state.kd = m_kd->number();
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
    m_mass->setNumber(state.mass > 0.0 ? state.mass : defaultMass);
    m_kd->setNumber(state.kd > 0.0 ? state.kd
                                   : sim::matchedScheme1().kdOverMass * m_mass->number());
    m_restoring = false;
    runAll();
}

void ExperimentsPanel::refreshFlightList()
{
    m_flightList->clear();
    for (const auto& flight : FlightLibrary::instance().flights()) {
        QString text = flight->name;
        if (flight->experimentKnown)
            text += tr("   k_p %1").arg(flight->kp);
        text += tr("   window %1 s").arg(windowText(flight->windowStart, flight->windowEnd));
        auto* item = new QListWidgetItem(text, m_flightList);
        item->setData(Qt::UserRole, flight->path);
        item->setToolTip(flight->path + (flight->notes.isEmpty()
                                             ? QString()
                                             : QStringLiteral("\n") + flight->notes.join('\n')));
    }
}

} // namespace ardrone::widgets
