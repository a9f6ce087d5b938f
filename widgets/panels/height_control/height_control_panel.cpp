#include "widgets/panels/height_control/height_control_panel.h"

#include "core/common/error.h"
#include "widgets/common/log_scale_slider.h"
#include "widgets/common/message_colors.h"
#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/height_control/block_diagram_widget.h"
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

/// Gain sliders are logarithmic from kMinGain to kMaxGain, this many steps per decade.
constexpr int kSliderStepsPerDecade = 100;
constexpr double kMinGain = 1e-3;
constexpr double kMaxGain = 1e3;
/// Spin boxes accept 0 so that a zero gain can be typed and refused inline.
constexpr double kMaxSpin = 1e4;
constexpr int kGainDecimals = 4;
constexpr double kMinDuration = 0.1;   ///< [s]
constexpr double kMaxDuration = 600.0; ///< [s]
constexpr int kControlsWidth = 390;    ///< [px] of the left column
/// Significant digits of the numbers shown.
constexpr int kDigits = 4;
/// Plot labels start this fraction of the window right of their point.
constexpr double kLabelGap = 0.012;
/// A mark further right than this fraction of the window gets its label on its left.
constexpr double kLabelFlip = 0.7;
/// The step plot's y range: kHeadroom times the highest peak, down to -kFloor times that;
/// the overshoot label sits kLabelLift of it above the peak.
constexpr double kHeadroom = 1.15;
constexpr double kFloor = 0.04;
constexpr double kLabelLift = 0.01;

QString number(double value)
{
    if (std::isnan(value))
        return QStringLiteral("—");
    return QString::number(value, 'g', kDigits);
}

QString complexText(std::complex<double> z)
{
    if (std::abs(z.imag()) < 1e-12 * std::max(1.0, std::abs(z.real())))
        return number(z.real());
    return QStringLiteral("%1 %2 %3j")
        .arg(number(z.real()), z.imag() < 0 ? QStringLiteral("−") : QStringLiteral("+"),
             number(std::abs(z.imag())));
}

/// Plain core text ("k_p k_d / (m s^2 + ...)", "sqrt(k_p / m)") as rich text: subscripts,
/// superscripts, a proper minus and the square root sign.
QString richMath(const std::string& plain)
{
    QString text = QString::fromStdString(plain).toHtmlEscaped();
    text.replace(QStringLiteral("h_ref"), QStringLiteral("h<sub>ref</sub>"));
    text.replace(QStringLiteral("k_p"), QStringLiteral("<i>k</i><sub>p</sub>"));
    text.replace(QStringLiteral("k_d"), QStringLiteral("<i>k</i><sub>d</sub>"));
    text.replace(QStringLiteral("sqrt"), QStringLiteral("√"));
    for (int power = 9; power >= 2; --power)
        text.replace(QStringLiteral("^%1").arg(power), QStringLiteral("<sup>%1</sup>").arg(power));
    text.replace(QStringLiteral(" - "), QStringLiteral(" − "));
    return text;
}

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
    auto gainRow = [&](QDoubleSpinBox*& spin, LogScaleSlider*& slider, const QString& label) {
        spin = new QDoubleSpinBox(gainBox);
        spin->setRange(0.0, kMaxSpin);
        spin->setDecimals(kGainDecimals);
        spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
        spin->setAccelerated(true);
        spin->setMinimumWidth(130);
        slider = new LogScaleSlider(kSliderStepsPerDecade, gainBox);
        slider->setValueRange(kMinGain, kMaxGain);
        auto* row = new QWidget(gainBox);
        auto* rowLayout = new QHBoxLayout(row);
        rowLayout->setContentsMargins(0, 0, 0, 0);
        rowLayout->addWidget(slider, 1);
        rowLayout->addWidget(spin);
        auto* name = new QLabel(label, gainBox);
        name->setBuddy(spin);
        gainForm->addRow(name, row);
    };
    gainRow(m_kpSpin, m_kpSlider, tr("k_&p:"));
    gainRow(m_kdSpin, m_kdSlider, tr("k_&d:"));
    m_kdSpin->setSuffix(QStringLiteral(" N s/m"));
    m_kdSpin->setToolTip(tr("Derivative gain k_d [N s/m]: scheme 1's inner speed-loop gain "
                            "(inner bandwidth k_d/m), scheme 2's derivative gain. Must be > 0; "
                            "follows the mass (m · 5.82 1/s) until you change it"));
    m_kdSlider->setToolTip(tr("k_d [N s/m] on a logarithmic scale from 0.001 to 1000 (arrow "
                              "keys: fine, Page Up/Down: coarse)"));
    m_massLabel = new QLabel(gainBox);
    m_massLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_massLabel->setToolTip(tr("Mass m [kg] of the plant 1/(m s) · 1/s, taken from the Model "
                               "panel (change it there)"));
    gainForm->addRow(tr("m:"), m_massLabel);
    auto* durationRow = new QWidget(gainBox);
    auto* durationLayout = new QHBoxLayout(durationRow);
    durationLayout->setContentsMargins(0, 0, 0, 0);
    m_duration = new QDoubleSpinBox(durationRow);
    m_duration->setRange(kMinDuration, kMaxDuration);
    m_duration->setDecimals(2);
    m_duration->setValue(5.0);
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
    m_notesBox = new QGroupBox(tr("Scheme 1 vs scheme 2"), parent);
    auto* notesLayout = new QVBoxLayout(m_notesBox);
    m_notes = new QLabel(m_notesBox);
    m_notes->setWordWrap(true);
    m_notes->setTextFormat(Qt::RichText);
    m_notes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_notes->setToolTip(tr("Where the two schemes differ at the current gains"));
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
        recompute();
        emit userEdited();
    });
    connect(m_compare, &QCheckBox::toggled, this, [this] {
        if (m_syncing)
            return;
        recompute();
        emit userEdited();
    });
    connect(m_duration, &QDoubleSpinBox::valueChanged, this, [this] {
        if (m_syncing)
            return;
        recompute();
        emit userEdited();
    });
    connect(m_fitDuration, &QPushButton::clicked, this, [this] {
        const double fitted = height::suggestedStepDuration(m_response);
        if (std::abs(fitted - m_duration->value()) > 0.0)
            m_duration->setValue(std::clamp(fitted, kMinDuration, kMaxDuration));
    });
    connect(m_kpSpin, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (m_syncing)
            return;
        editGains(value, m_kd, false);
    });
    connect(m_kdSpin, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (m_syncing)
            return;
        editGains(m_kp, value, true);
    });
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
    if (tryGains(kp, kd)) {
        if (kdEdited)
            m_kdFollowsMass = false;
        syncControls();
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
    }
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
    {
        const QSignalBlocker blocker(m_duration);
        m_duration->setValue(std::clamp(duration, kMinDuration, kMaxDuration));
    }
    recompute();
}

double HeightControlPanel::stepDuration() const
{
    return m_duration->value();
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
    state.stepDuration = m_duration->value();
    return state;
}

void HeightControlPanel::restoreWorkspaceState(const io::HeightControlWorkspace& state)
{
    {
        const QSignalBlocker schemeBlocker(m_scheme);
        const QSignalBlocker compareBlocker(m_compare);
        const QSignalBlocker durationBlocker(m_duration);
        m_scheme->setCurrentIndex(state.scheme == "scheme2" ? 1 : 0);
        m_compare->setChecked(state.compareSchemes);
        m_duration->setValue(std::clamp(state.stepDuration, kMinDuration, kMaxDuration));
    }
    const bool followMass = !(state.kd > 0.0);
    const double kd = followMass ? height::defaultInnerGain(m_mass) : state.kd;
    if (tryGains(state.kp, kd))
        m_kdFollowsMass = followMass;
    syncControls();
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
    // Not the spin box being typed into (a rewrite would move its cursor).
    if (m_kpSpin->value() != m_kp)
        m_kpSpin->setValue(m_kp);
    if (m_kdSpin->value() != m_kd)
        m_kdSpin->setValue(m_kd);
    m_kpSlider->setLogValue(m_kp);
    m_kdSlider->setLogValue(m_kd);
    m_massLabel->setText(tr("%1 kg  (from the Model panel)").arg(number(m_mass)));
    m_syncing = false;
}

bool HeightControlPanel::recompute()
{
    height::SchemeResponseConfig config;
    config.scheme = schemeNumber();
    config.kp = m_kp;
    config.kd = m_kd;
    config.mass = m_mass;
    config.duration = m_duration->value();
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
        {QStringLiteral("height-step-scheme%1").arg(scheme), "kp" + number(r.config.kp),
         "kd" + number(r.config.kd), r.config.withOther ? QStringLiteral("both") : QString()}));

    const QString kpUnit = first ? QStringLiteral("1/s") : QStringLiteral("N/m");
    // Two stacked fractions: symbols, then numbers. The fraction bar is the numerator cell's
    // bottom border, in the text colour of the palette.
    const QString bar = palette().color(QPalette::WindowText).name();
    const auto fraction = [&bar](const QString& lead, const QString& num, const QString& den) {
        return QStringLiteral("<tr><td rowspan='2' valign='middle' align='right' "
                              "style='padding-right:4px'>%1</td><td align='center' "
                              "style='border-bottom:1px solid %2'>%3</td></tr>"
                              "<tr><td align='center'>%4</td></tr>")
            .arg(lead, bar, num, den);
    };
    m_tfText->setText(
        QStringLiteral("<table cellspacing='0' cellpadding='1'>") +
        fraction(QStringLiteral("h/h<sub>ref</sub> ="), richMath(r.figures.symbolic.num),
                 richMath(r.figures.symbolic.den)) +
        QStringLiteral("<tr><td colspan='2' style='font-size:4px'>&nbsp;</td></tr>") +
        fraction(QStringLiteral("="), richMath(r.figures.closedLoop.num.toString()),
                 richMath(r.figures.closedLoop.den.toString())) +
        QStringLiteral("</table><p style='margin-top:6px'>k<sub>p</sub> = %1 %2, "
                       "k<sub>d</sub> = %3 N s/m, m = %4 kg</p>")
            .arg(number(r.config.kp), kpUnit, number(r.config.kd), number(r.config.mass)));

    QStringList poles;
    for (const std::complex<double>& p : r.figures.poles)
        poles << complexText(p);
    QString figures =
        QStringLiteral("<table cellspacing='2'>"
                       "<tr><td>Poles:</td><td>%1 rad/s</td></tr>"
                       "<tr><td>ω<sub>n</sub> = %2</td><td>= %3 rad/s</td></tr>"
                       "<tr><td>ζ = %4</td><td>= %5</td></tr>")
            .arg(poles.join(QStringLiteral(", ")), richMath(r.figures.naturalFrequencyText),
                 number(r.figures.naturalFrequency), richMath(r.figures.dampingRatioText),
                 number(r.figures.dampingRatio));
    if (!first)
        figures += QStringLiteral("<tr><td>Zero −k<sub>p</sub>/k<sub>d</sub></td>"
                                  "<td>= %1 rad/s</td></tr>")
                       .arg(number(r.zero));
    figures += QStringLiteral("<tr><td>Pole-pair overshoot</td><td>= %1 %</td></tr>")
                   .arg(percentText(r.figures.polePairOvershootPercent));
    if (first)
        figures += QStringLiteral("<tr><td>Inner bandwidth k<sub>d</sub>/m</td>"
                                  "<td>= %1 rad/s</td></tr>")
                       .arg(number(r.comparison.innerLoopBandwidth));
    figures +=
        QStringLiteral("<tr><td>Critical k<sub>p</sub> (ζ = 1)</td><td>= %1 %2</td></tr>")
            .arg(number(first ? r.comparison.scheme1CriticalKp : r.comparison.scheme2CriticalKp),
                 kpUnit);
    figures += QStringLiteral("</table>");
    m_figures->setText(figures);

    QString notes = QStringLiteral("<ul style='margin-left:-20px'>");
    for (const std::string& note : r.comparison.notes)
        notes += QStringLiteral("<li>%1</li>").arg(richMath(note));
    notes += QStringLiteral("</ul>");
    m_notes->setText(notes);
    m_notesBox->setVisible(r.config.withOther);

    // Table: row 0 the chosen scheme, row 1 the overlay.
    const auto fillRow = [this](int row, const lti::StepInfo& info) {
        m_stepTable->item(row, RiseColumn)->setText(number(info.riseTime));
        m_stepTable->item(row, OvershootColumn)->setText(percentText(info.overshootPercent));
        m_stepTable->item(row, SettlingColumn)->setText(number(info.settlingTime));
        // A monotone response has no peak: its maximum is only the end of the window.
        const bool peaks = info.overshootPercent > 0.0;
        QTableWidgetItem* peakTime = m_stepTable->item(row, PeakTimeColumn);
        peakTime->setText(peaks ? number(info.peakTime) : tr("— (monotone)"));
        peakTime->setToolTip(peaks ? QString()
                                   : tr("No overshoot: h approaches its final value from below, "
                                        "so there is no peak time"));
        m_stepTable->item(row, PeakColumn)->setText(number(info.peak));
        m_stepTable->item(row, SteadyColumn)->setText(number(info.steadyState));
    };
    m_stepTable->setVerticalHeaderLabels(
        {schemeTitle(scheme), schemeTitle(first ? 2 : 1) + tr(", same gains")});
    fillRow(0, r.step.info);
    if (r.config.withOther)
        fillRow(1, r.otherStep.info);
    m_stepTable->setRowHidden(1, !r.config.withOther);
    const int rows = r.config.withOther ? 2 : 1;
    m_stepTable->setFixedHeight(m_stepTable->horizontalHeader()->sizeHint().height() +
                                rows * m_stepTable->verticalHeader()->defaultSectionSize() +
                                2 * m_stepTable->frameWidth());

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
    const height::SchemeResponse& r = m_response;
    const lti::StepInfo& info = r.step.info;
    const double window = r.config.duration;
    m_stepPlot->clearOverlays();
    std::vector<double> x, y;
    const auto inWindow = [window](double t) { return std::isfinite(t) && t <= window; };
    // Room above the highest peak shown for the labels [m].
    double highest = 1.0;
    for (const lti::StepInfo* shown : {&info, &r.otherStep.info})
        if (std::isfinite(shown->peak) && (shown == &info || r.config.withOther))
            highest = std::max(highest, shown->peak);
    const double top = kHeadroom * highest;
    const double t10 = r.step.riseLowTime;
    const double t90 = r.step.riseHighTime;
    if (std::isfinite(t10) && std::isfinite(t90)) {
        x.insert(x.end(), {t10, t90});
        y.insert(y.end(), {r.step.riseLowLevel, r.step.riseHighLevel});
        m_stepPlot->addSegment({t10, r.step.riseLowLevel}, {t90, r.step.riseLowLevel}, {},
                               Qt::DotLine);
        m_stepPlot->addText({t90 + kLabelGap * window, r.step.riseLowLevel},
                            tr("rise t_r = %1 s").arg(number(info.riseTime)),
                            Qt::AlignLeft | Qt::AlignVCenter);
    }
    if (inWindow(info.peakTime) && info.overshootPercent > 0.0) {
        x.push_back(info.peakTime);
        y.push_back(info.peak);
        // Above the peak and the 2 % band, so no line crosses the text.
        const double above = std::max(info.peak, info.steadyState * (1.0 + height::kSettlingBand));
        m_stepPlot->addText({info.peakTime + kLabelGap * window, above + kLabelLift * top},
                            tr("overshoot %1 %, peak t_p = %2 s")
                                .arg(percentText(info.overshootPercent), number(info.peakTime)),
                            Qt::AlignLeft | Qt::AlignBottom);
    }
    const double yf = info.steadyState;
    if (std::isfinite(yf)) {
        m_stepPlot->addHorizontalLine(yf, {}, Qt::DashLine);
        m_stepPlot->addHorizontalLine(yf * (1.0 + height::kSettlingBand), {}, Qt::DotLine);
        m_stepPlot->addHorizontalLine(yf * (1.0 - height::kSettlingBand), {}, Qt::DotLine);
    }
    if (inWindow(info.settlingTime)) {
        x.push_back(info.settlingTime);
        y.push_back(r.step.settlingValue);
        m_stepPlot->addVerticalLine(info.settlingTime, {}, Qt::DotLine);
        // Right of the line, or left of it near the end of the window.
        const bool leftOfLine = info.settlingTime > kLabelFlip * window;
        m_stepPlot->addText({info.settlingTime + (leftOfLine ? -kLabelGap : kLabelGap) * window,
                             yf * (1.0 - 2.0 * height::kSettlingBand)},
                            tr("settled (2 %) t_s = %1 s").arg(number(info.settlingTime)),
                            (leftOfLine ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop);
    } else if (std::isfinite(info.settlingTime) && std::isfinite(yf))
        m_stepPlot->addText({(1.0 - kLabelGap) * window, yf * (1.0 - 2.0 * height::kSettlingBand)},
                            tr("settles (2 %) at t_s = %1 s, beyond the plot: press Fit")
                                .arg(number(info.settlingTime)),
                            Qt::AlignRight | Qt::AlignTop);
    m_stepPlot->setSeriesData(kMarkSeries, x, y);
    m_stepPlot->setHomeRange(std::make_pair(0.0, window), std::make_pair(-kFloor * top, top));
    m_stepPlot->resetView();
}

} // namespace ardrone::widgets
