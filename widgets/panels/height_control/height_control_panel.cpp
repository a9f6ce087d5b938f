#include "widgets/panels/height_control/height_control_panel.h"

#include "core/common/error.h"
#include "widgets/common/log_scale_slider.h"
#include "widgets/common/message_colors.h"
#include "widgets/common/number_field.h"
#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/height_control/block_diagram_widget.h"
#include "widgets/panels/height_control/height_control_text.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ardrone::widgets {

namespace {

/// Gain sliders are logarithmic over these gains, this many steps per decade (the boxes take
/// every gain of kGainMinimum..kGainMaximum).
constexpr int kSliderStepsPerDecade = 100;
constexpr double kMinSliderGain = 1e-3;
constexpr double kMaxSliderGain = 1e3;
constexpr double kMinDuration = 0.1;   ///< [s]
constexpr double kMaxDuration = 600.0; ///< [s]
constexpr int kControlsWidth = 390;    ///< [px] of the left column

/// The table's columns (its rows are the chosen and the overlaid scheme).
enum StepColumn {
    RiseColumn,
    OvershootColumn,
    SettlingColumn,
    PeakTimeColumn,
    PeakColumn,
    SteadyColumn,
    ColumnCount
};

/// Step-plot series: the chosen scheme, its marks, the other scheme (when overlaid).
constexpr int kMainSeries = 0;
constexpr int kMarkSeries = 1;
constexpr int kOtherSeries = 2;

QString schemeTitle(int scheme)
{
    return scheme == 1 ? QObject::tr("Scheme 1 (Fig. 2)") : QObject::tr("Scheme 2 (Fig. 3)");
}

} // namespace

HeightControlPanel::HeightControlPanel(QWidget* parent) : QWidget(parent)
{
    m_mass = height::defaultMass();
    m_kp = 1.0;
    m_kd = height::defaultInnerGain(m_mass);
    buildUi();
    syncControls();
    recompute();
}

void HeightControlPanel::buildUi()
{
    auto* outer = new QHBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    outer->addWidget(buildControlsColumn());
    outer->addWidget(buildResultsColumn(), 1);
    connectControls();
}

QWidget* HeightControlPanel::buildControlsColumn()
{
    // Left column: scheme, gains, the closed loop in words and numbers.
    QScrollArea* scroll = sidePanelScrollArea(nullptr, this);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFixedWidth(kControlsWidth);
    auto* controls = new QWidget(scroll);
    auto* controlsLayout = new QVBoxLayout(controls);
    controlsLayout->setContentsMargins(0, 0, 6, 0);
    controlsLayout->addWidget(buildSchemeBox(controls));
    controlsLayout->addWidget(buildGainBox(controls));
    controlsLayout->addWidget(buildLoopBox(controls));
    controlsLayout->addWidget(buildNotesBox(controls));
    controlsLayout->addStretch(1);
    scroll->setWidget(controls);
    return scroll;
}

QGroupBox* HeightControlPanel::buildSchemeBox(QWidget* parent)
{
    auto* schemeBox = new QGroupBox(tr("Scheme"), parent);
    auto* schemeLayout = new QVBoxLayout(schemeBox);
    m_scheme = new QComboBox(schemeBox);
    m_scheme->addItem(tr("Scheme 1 (Fig. 2): cascaded, inner speed loop"),
                      QStringLiteral("scheme1"));
    m_scheme->addItem(tr("Scheme 2 (Fig. 3): PD on the error"), QStringLiteral("scheme2"));
    m_scheme->setToolTip(tr("The height control scheme shown: scheme 1 (Fig. 2) feeds back the "
                            "measured vertical speed ḣ through k_d inside the k_p loop; scheme 2 "
                            "(Fig. 3) applies a PD controller k_p + k_d s to the height error"));
    schemeLayout->addWidget(m_scheme);
    m_compare = new QCheckBox(tr("&Overlay the other scheme at the same gains"), schemeBox);
    m_compare->setToolTip(tr("Also plot the other scheme's step response (dashed) with the same "
                             "numbers k_p, k_d, m, list its step characteristics and the "
                             "differences between the schemes"));
    schemeLayout->addWidget(m_compare);
    return schemeBox;
}

QGroupBox* HeightControlPanel::buildGainBox(QWidget* parent)
{
    auto* gainBox = new QGroupBox(tr("Gains and plant"), parent);
    auto* gainForm = new QFormLayout(gainBox);
    auto gainRow = [&](NumberSpinBox*& spin, LogScaleSlider*& slider, const QString& label,
                       const QString& quantity) {
        spin = new NumberSpinBox(gainBox);
        spin->setQuantityName(quantity);
        spin->setDomain(kGainMinimum, kGainMaximum);
        spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
        spin->setMinimumWidth(130);
        slider = new LogScaleSlider(kSliderStepsPerDecade, gainBox);
        slider->setValueRange(kMinSliderGain, kMaxSliderGain);
        auto* row = new QWidget(gainBox);
        auto* rowLayout = new QHBoxLayout(row);
        rowLayout->setContentsMargins(0, 0, 0, 0);
        rowLayout->addWidget(slider, 1);
        rowLayout->addWidget(spin);
        auto* name = new QLabel(label, gainBox);
        name->setBuddy(spin);
        gainForm->addRow(name, row);
        gainForm->addRow(spin->messageLabel());
    };
    gainRow(m_kpSpin, m_kpSlider, tr("k_&p:"), tr("k_p"));
    m_unitNote = new QLabel(gainBox);
    m_unitNote->setObjectName(QStringLiteral("kpUnitNote"));
    m_unitNote->setWordWrap(true);
    m_unitNote->setVisible(false);
    gainForm->addRow(m_unitNote);
    gainRow(m_kdSpin, m_kdSlider, tr("k_&d:"), tr("k_d"));
    m_kdSpin->setSuffix(QStringLiteral(" N s/m"));
    m_kdSpin->setToolTip(tr("Derivative gain k_d [N s/m]: scheme 1's inner speed-loop gain "
                            "(inner bandwidth k_d/m), scheme 2's derivative gain. Follows the "
                            "mass (m · 5.82 1/s) until you change it; the Root locus panel uses "
                            "the same k_d"));
    m_kdSlider->setToolTip(tr("k_d [N s/m] on a logarithmic scale from 0.001 to 1000 (arrow "
                              "keys: fine, Page Up/Down: coarse)"));
    // Typing order: k_p, k_d, plot length; the sliders after them (Tab never lands on a slider
    // between two boxes, where typed digits would be lost).
    QWidget::setTabOrder(m_kpSpin, m_kdSpin);
    m_massLabel = new QLabel(gainBox);
    m_massLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_massLabel->setToolTip(tr("Mass m [kg] of the plant 1/(m s) · 1/s, taken from the Model "
                               "panel (change it there)"));
    gainForm->addRow(tr("m:"), m_massLabel);
    auto* durationRow = new QWidget(gainBox);
    auto* durationLayout = new QHBoxLayout(durationRow);
    durationLayout->setContentsMargins(0, 0, 0, 0);
    m_duration = new NumberSpinBox(durationRow);
    m_duration->setQuantityName(tr("Plot length"));
    m_duration->setDomain(kMinDuration, kMaxDuration);
    m_duration->setNumber(5.0);
    m_duration->setSuffix(QStringLiteral(" s"));
    m_duration->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    m_duration->setToolTip(tr("Length of the plotted step response [s] (the step "
                              "characteristics do not depend on it)"));
    m_fitDuration = new QPushButton(tr("&Fit"), durationRow);
    m_fitDuration->setToolTip(tr("Set the plot length to 1.5 times the 2 % settling time "
                                 "(rounded), so the whole transient is visible"));
    durationLayout->addWidget(m_duration, 1);
    durationLayout->addWidget(m_fitDuration);
    auto* durationName = new QLabel(tr("Plo&t length:"), gainBox);
    durationName->setBuddy(m_duration);
    gainForm->addRow(durationName, durationRow);
    gainForm->addRow(m_duration->messageLabel());
    QWidget::setTabOrder(m_kdSpin, m_duration);
    QWidget::setTabOrder(m_duration, m_fitDuration);
    QWidget::setTabOrder(m_fitDuration, m_kpSlider);
    QWidget::setTabOrder(m_kpSlider, m_kdSlider);
    m_error = new QLabel(gainBox);
    m_error->setWordWrap(true);
    styleErrorLabel();
    m_error->setVisible(false);
    gainForm->addRow(m_error);
    return gainBox;
}

QGroupBox* HeightControlPanel::buildLoopBox(QWidget* parent)
{
    auto* loopBox = new QGroupBox(tr("Closed loop h / h_ref"), parent);
    auto* loopLayout = new QVBoxLayout(loopBox);
    m_tfText = new QLabel(loopBox);
    m_tfText->setWordWrap(true);
    m_tfText->setTextFormat(Qt::RichText);
    m_tfText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_tfText->setToolTip(tr("Closed-loop transfer function h/h_ref of the chosen scheme in "
                            "symbols and at the current gains"));
    loopLayout->addWidget(m_tfText);
    m_figures = new QLabel(loopBox);
    m_figures->setWordWrap(true);
    m_figures->setTextFormat(Qt::RichText);
    m_figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_figures->setToolTip(tr("Closed-loop poles [rad/s], natural frequency w_n [rad/s], damping "
                             "ratio ζ [-] and (scheme 2) the zero −k_p/k_d [rad/s]"));
    loopLayout->addWidget(m_figures);
    return loopBox;
}

QGroupBox* HeightControlPanel::buildNotesBox(QWidget* parent)
{
    m_notesBox = new QGroupBox(tr("Scheme 1 vs scheme 2 (for teaching staff)"), parent);
    m_notesBox->setVisible(false); // View > Workbench's discussion, with the overlay
    auto* notesLayout = new QVBoxLayout(m_notesBox);
    m_notes = new QLabel(m_notesBox);
    m_notes->setWordWrap(true);
    m_notes->setTextFormat(Qt::RichText);
    m_notes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_notes->setToolTip(tr("The workbench's own discussion of where the two schemes differ at "
                           "the current gains, for teaching staff"));
    notesLayout->addWidget(m_notes);
    return m_notesBox;
}

QWidget* HeightControlPanel::buildResultsColumn()
{
    // Right: diagram, step plot, step characteristics.
    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    m_diagram = new BlockDiagramWidget(right);
    m_diagram->setToolTip(
        tr("Block diagram of the chosen scheme with the current k_p, k_d and "
           "m in its blocks (handout Fig. 2 / Fig. 3); right-click to export it"));
    rightLayout->addWidget(m_diagram);

    m_stepPlot = new PlotWidget(right);
    m_stepPlot->setTitle(tr("Closed-loop step response, h_ref = 1 m"));
    m_stepPlot->setObjectName(QStringLiteral("heightStepPlot"));
    m_stepPlot->setAxisLabels({tr("Time t"), QStringLiteral("s")}, {tr("Height h"), "m"});
    m_stepPlot->setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
    m_stepPlot->setMinimumHeight(240);
    rightLayout->addWidget(m_stepPlot, 1);

    rightLayout->addWidget(buildStepTable(right));
    return right;
}

QTableWidget* HeightControlPanel::buildStepTable(QWidget* parent)
{
    m_stepTable = new QTableWidget(2, ColumnCount, parent);
    m_stepTable->setHorizontalHeaderLabels({tr("Rise time\n10–90 % [s]"), tr("Overshoot\n[%]"),
                                            tr("Settling time\n2 % band [s]"), tr("Peak time\n[s]"),
                                            tr("Peak\nh [m]"), tr("Steady state\nh [m]")});
    m_stepTable->setVerticalHeaderLabels({schemeTitle(1), schemeTitle(2)});
    m_stepTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    elideCellsWithToolTips(m_stepTable);
    m_stepTable->setSelectionMode(QAbstractItemView::ContiguousSelection);
    m_stepTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_stepTable->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_stepTable->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 10);
    m_stepTable->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_stepTable->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_stepTable->setToolTip(tr("Step characteristics of the unit step h_ref = 1 m: rise time "
                               "10–90 % [s], overshoot [%], settling time into the 2 % band of "
                               "the final value [s], peak time [s], peak and steady-state "
                               "height [m]"));
    for (int row = 0; row < 2; ++row)
        for (int column = 0; column < ColumnCount; ++column) {
            auto* item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignCenter);
            m_stepTable->setItem(row, column, item);
        }
    return m_stepTable;
}

void HeightControlPanel::connectControls()
{
    connect(m_scheme, &QComboBox::currentIndexChanged, this, [this] {
        if (m_syncing)
            return;
        syncControls();
        showUnitNote();
        recompute();
        emit userEdited();
    });
    connect(m_compare, &QCheckBox::toggled, this, [this] {
        if (m_syncing)
            return;
        recompute();
        emit userEdited();
    });
    connect(m_duration, &NumberSpinBox::numberCommitted, this, [this] {
        recompute();
        emit userEdited();
    });
    connect(m_fitDuration, &QPushButton::clicked, this, [this] {
        const double fitted =
            std::clamp(height::suggestedStepDuration(m_response), kMinDuration, kMaxDuration);
        if (fitted == m_duration->number())
            return;
        m_duration->setNumber(fitted);
        recompute();
        emit userEdited();
    });
    connect(m_kpSpin, &NumberSpinBox::numberCommitted, this,
            [this](double value) { editGains(value, m_kd, false); });
    connect(m_kdSpin, &NumberSpinBox::numberCommitted, this,
            [this](double value) { editGains(m_kp, value, true); });
    connect(m_kpSlider, &LogScaleSlider::valueChanged, this, [this](int position) {
        if (m_syncing)
            return;
        editGains(m_kpSlider->valueAt(position), m_kd, false);
    });
    connect(m_kdSlider, &LogScaleSlider::valueChanged, this, [this](int position) {
        if (m_syncing)
            return;
        editGains(m_kp, m_kdSlider->valueAt(position), true);
    });
}

double HeightControlPanel::kp() const
{
    return m_kp;
}

double HeightControlPanel::kd() const
{
    return m_kd;
}

QString HeightControlPanel::scheme() const
{
    return m_scheme->currentData().toString();
}

int HeightControlPanel::schemeNumber() const
{
    return m_scheme->currentIndex() == 1 ? 2 : 1;
}

void HeightControlPanel::editGains(double kp, double kd, bool kdEdited)
{
    m_unitNote->setVisible(false);
    if (tryGains(kp, kd)) {
        if (kdEdited)
            m_kdFollowsMass = false;
        syncControls();
        tellKdSetting();
    }
    emit userEdited();
}

bool HeightControlPanel::tryGains(double kp, double kd)
{
    const double previousKp = m_kp;
    const double previousKd = m_kd;
    m_kp = kp;
    m_kd = kd;
    if (recompute())
        return true;
    m_kp = previousKp;
    m_kd = previousKd;
    return false;
}

void HeightControlPanel::setKp(double kp)
{
    if (tryGains(kp, m_kd))
        syncControls();
}

void HeightControlPanel::setKd(double kd)
{
    if (tryGains(m_kp, kd)) {
        m_kdFollowsMass = false;
        syncControls();
        tellKdSetting();
    }
}

void HeightControlPanel::setKdSetting(double kd)
{
    if (kd == kdSetting())
        return;
    if (kd > 0.0) {
        setKd(kd);
        return;
    }
    if (tryGains(m_kp, height::defaultInnerGain(m_mass))) {
        m_kdFollowsMass = true;
        syncControls();
        tellKdSetting();
    }
}

void HeightControlPanel::tellKdSetting()
{
    if (kdSetting() == m_toldKdSetting)
        return;
    m_toldKdSetting = kdSetting();
    emit kdSettingChanged(m_toldKdSetting);
}

void HeightControlPanel::showUnitNote()
{
    const bool first = schemeNumber() == 1;
    m_unitNote->setText(
        first ? tr("Scheme 1: k_p = %1 is now the outer loop's gain in 1/s (the speed reference "
                   "is k_p (h_ref − h)); the number is kept.")
                    .arg(numberText(m_kp))
              : tr("Scheme 2: k_p = %1 is now the PD controller's gain in N/m (the thrust is "
                   "k_p e + k_d ė); the number is kept.")
                    .arg(numberText(m_kp)));
    m_unitNote->setVisible(true);
}

QString HeightControlPanel::unitNoteText() const
{
    return m_unitNote->isHidden() ? QString() : m_unitNote->text();
}

void HeightControlPanel::setScheme(const QString& name)
{
    {
        const QSignalBlocker blocker(m_scheme);
        m_scheme->setCurrentIndex(name == QLatin1String("scheme2") ? 1 : 0);
    }
    syncControls();
    recompute();
}

void HeightControlPanel::setCompareSchemes(bool on)
{
    {
        const QSignalBlocker blocker(m_compare);
        m_compare->setChecked(on);
    }
    recompute();
}

bool HeightControlPanel::compareSchemes() const
{
    return m_compare->isChecked();
}

void HeightControlPanel::setStepDuration(double duration)
{
    m_duration->setNumber(std::clamp(duration, kMinDuration, kMaxDuration));
    recompute();
}

double HeightControlPanel::stepDuration() const
{
    return m_duration->number();
}

void HeightControlPanel::setMass(double mass)
{
    const double previousMass = m_mass;
    const double previousKd = m_kd;
    m_mass = mass;
    if (m_kdFollowsMass && std::isfinite(mass) && mass > 0.0)
        m_kd = height::defaultInnerGain(mass);
    if (recompute()) {
        syncControls();
        return;
    }
    m_mass = previousMass;
    m_kd = previousKd;
}

io::HeightControlWorkspace HeightControlPanel::workspaceState() const
{
    io::HeightControlWorkspace state;
    state.scheme = scheme().toStdString();
    state.kp = m_kp;
    state.kd = m_kdFollowsMass ? 0.0 : m_kd;
    state.compareSchemes = m_compare->isChecked();
    state.stepDuration = m_duration->number();
    return state;
}

void HeightControlPanel::restoreWorkspaceState(const io::HeightControlWorkspace& state)
{
    {
        const QSignalBlocker schemeBlocker(m_scheme);
        const QSignalBlocker compareBlocker(m_compare);
        m_scheme->setCurrentIndex(state.scheme == "scheme2" ? 1 : 0);
        m_compare->setChecked(state.compareSchemes);
        m_duration->setNumber(std::clamp(state.stepDuration, kMinDuration, kMaxDuration));
    }
    const bool followMass = !(state.kd > 0.0);
    const double kd = followMass ? height::defaultInnerGain(m_mass) : state.kd;
    if (tryGains(state.kp, kd))
        m_kdFollowsMass = followMass;
    m_unitNote->setVisible(false);
    syncControls();
    tellKdSetting();
}

QString HeightControlPanel::transferFunctionText() const
{
    return QStringLiteral("h/h_ref = %1 = %2")
        .arg(QString::fromStdString(m_response.figures.symbolic.text()),
             QString::fromStdString(m_response.numericText));
}

QString HeightControlPanel::stepInfoText() const
{
    QStringList lines;
    for (int column = 0; column < ColumnCount; ++column) {
        QString line = m_stepTable->horizontalHeaderItem(column)->text().replace(QLatin1Char('\n'),
                                                                                 QLatin1Char(' ')) +
                       QStringLiteral(": ") + m_stepTable->item(0, column)->text();
        if (!m_stepTable->isRowHidden(1))
            line += QStringLiteral(" | ") + m_stepTable->item(1, column)->text();
        lines << line;
    }
    return lines.join(QLatin1Char('\n'));
}

QString HeightControlPanel::figuresText() const
{
    return m_figures->text();
}

QString HeightControlPanel::notesText() const
{
    return m_notesBox->isHidden() ? QString() : m_notes->text();
}

void HeightControlPanel::setDiscussionVisible(bool visible)
{
    m_discussionVisible = visible;
    showNotesWhereAsked();
}

void HeightControlPanel::showNotesWhereAsked()
{
    // The notes compare the schemes: beside the other scheme's overlay, for teaching staff.
    m_notesBox->setVisible(m_discussionVisible && m_response.config.withOther);
}

QString HeightControlPanel::errorText() const
{
    return m_error->isHidden() ? QString() : m_error->text();
}

void HeightControlPanel::syncControls()
{
    m_syncing = true;
    const bool first = schemeNumber() == 1;
    // setSuffix() rewrites the text: only on a change of scheme, never while the user types.
    const QString suffix = first ? QStringLiteral(" 1/s") : QStringLiteral(" N/m");
    if (m_kpSpin->suffix() != suffix)
        m_kpSpin->setSuffix(suffix);
    m_kpSpin->setToolTip(
        first ? tr("Outer proportional gain k_p [1/s] of scheme 1: the speed reference is "
                   "k_p (h_ref − h). Must be > 0")
              : tr("Proportional gain k_p [N/m] of scheme 2's PD controller k_p + k_d s. Must "
                   "be > 0"));
    m_kpSlider->setToolTip(tr("k_p [%1] on a logarithmic scale from 0.001 to 1000 (arrow keys: "
                              "fine, Page Up/Down: coarse)")
                               .arg(first ? QStringLiteral("1/s") : QStringLiteral("N/m")));
    // The boxes show the gains exactly (committed values only: never mid-typing).
    if (m_kpSpin->number() != m_kp)
        m_kpSpin->setNumber(m_kp);
    if (m_kdSpin->number() != m_kd)
        m_kdSpin->setNumber(m_kd);
    m_kpSlider->setLogValue(m_kp);
    m_kdSlider->setLogValue(m_kd);
    m_massLabel->setText(tr("%1 kg  (from the Model panel)").arg(numberText(m_mass)));
    m_syncing = false;
}

bool HeightControlPanel::recompute()
{
    height::SchemeResponseConfig config;
    config.scheme = schemeNumber();
    config.kp = m_kp;
    config.kd = m_kd;
    config.mass = m_mass;
    config.duration = m_duration->number();
    config.withOther = m_compare->isChecked();
    try {
        // 0 means "default" in the core config; here a zero typed by the user is an error.
        height::validateGain(m_mass, "m");
        height::validateGain(m_kp, "k_p");
        height::validateGain(m_kd, "k_d");
        m_response = height::schemeResponse(config);
    } catch (const std::exception& error) {
        m_error->setText(tr("⚠ %1 — the last valid result is still shown.")
                             .arg(QString::fromUtf8(error.what())));
        m_error->setVisible(true);
        return false;
    }
    m_error->clear();
    m_error->setVisible(false);
    showResponse();
    return true;
}

void HeightControlPanel::showResponse()
{
    const height::SchemeResponse& r = m_response;
    const int scheme = r.config.scheme;
    const bool first = scheme == 1;
    m_diagram->setScheme(scheme);
    m_diagram->setValues(r.config.kp, r.config.kd, r.config.mass);
    m_stepPlot->setExportName(ExportDialog::fileNameFromParts(
        {QStringLiteral("height-step-scheme%1").arg(scheme), "kp" + numberText(r.config.kp),
         "kd" + numberText(r.config.kd), r.config.withOther ? QStringLiteral("both") : QString()}));

    m_tfText->setText(closedLoopHtml(r, palette().color(QPalette::WindowText)));
    m_figures->setText(schemeFiguresHtml(r));
    m_notes->setText(comparisonNotesHtml(r));
    showNotesWhereAsked();

    // Table: row 0 the chosen scheme, row 1 the overlay.
    const auto fillRow = [this](int row, const lti::StepInfo& info) {
        m_stepTable->item(row, RiseColumn)->setText(numberText(info.riseTime));
        m_stepTable->item(row, OvershootColumn)->setText(percentText(info.overshootPercent));
        m_stepTable->item(row, SettlingColumn)->setText(numberText(info.settlingTime));
        // A monotone response has no peak: its maximum is only the end of the window.
        const bool peaks = info.overshootPercent > 0.0;
        QTableWidgetItem* peakTime = m_stepTable->item(row, PeakTimeColumn);
        peakTime->setText(peaks ? numberText(info.peakTime) : tr("— (monotone)"));
        peakTime->setToolTip(peaks ? QString()
                                   : tr("No overshoot: h approaches its final value from below, "
                                        "so there is no peak time"));
        m_stepTable->item(row, PeakColumn)->setText(numberText(info.peak));
        m_stepTable->item(row, SteadyColumn)->setText(numberText(info.steadyState));
    };
    m_stepTable->setVerticalHeaderLabels(
        {schemeTitle(scheme), schemeTitle(first ? 2 : 1) + tr(", same gains")});
    fillRow(0, r.step.info);
    if (r.config.withOther)
        fillRow(1, r.otherStep.info);
    m_stepTable->setRowHidden(1, !r.config.withOther);
    const int rows = r.config.withOther ? 2 : 1;
    m_stepTable->setFixedHeight(rowsHeight(m_stepTable, rows));

    // Plot: new series only when the scheme or the overlay changed (names, legend).
    if (scheme != m_seriesScheme || r.config.withOther != m_seriesWithOther)
        rebuildSeries(scheme, r.config.withOther);
    m_stepPlot->setSeriesData(kMainSeries, r.step.time, r.step.output);
    if (r.config.withOther)
        m_stepPlot->setSeriesData(kOtherSeries, r.otherStep.time, r.otherStep.output);
    drawMarks();
}

void HeightControlPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        styleErrorLabel();
    if (event->type() == QEvent::PaletteChange && !m_response.step.time.empty())
        showResponse(); // the fraction bars take the text colour
}

void HeightControlPanel::styleErrorLabel()
{
    m_error->setStyleSheet(QStringLiteral("QLabel { color: %1; font-weight: bold; }")
                               .arg(errorTextColor(palette()).name()));
}

void HeightControlPanel::rebuildSeries(int scheme, bool withOther)
{
    m_stepPlot->clearSeries();
    Series main;
    main.name = schemeTitle(scheme);
    main.lineWidth = 2.2;
    m_stepPlot->addSeries(main);
    Series marks;
    marks.name = tr("10 % / 90 % rise, peak, 2 % settling");
    marks.style = SeriesStyle::Markers;
    marks.marker = MarkerShape::Diamond;
    marks.markerSize = 9.0;
    marks.exported = false;
    m_stepPlot->addSeries(marks);
    if (withOther) {
        Series other;
        other.name = schemeTitle(scheme == 1 ? 2 : 1) + tr(", same gains");
        other.penStyle = Qt::DashLine;
        m_stepPlot->addSeries(other);
    }
    m_seriesScheme = scheme;
    m_seriesWithOther = withOther;
}

void HeightControlPanel::drawMarks()
{
    drawStepMarks(*m_stepPlot, m_response, kMarkSeries);
}

} // namespace ardrone::widgets
