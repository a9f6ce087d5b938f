#include "widgets/panels/root_locus/root_locus_panel.h"

#include "core/lti/step_info.h"
#include "core/lti/time_response.h"
#include "core/rlocus/delay_locus.h"
#include "widgets/common/gain_colors.h"
#include "widgets/common/log_scale_slider.h"
#include "widgets/common/message_colors.h"
#include "widgets/common/number_text.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/root_locus/pole_zero_map_box.h"
#include "widgets/panels/shared/locus_curves.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ardrone::widgets {

namespace {
/// The k_p slider is logarithmic: this many steps per decade.
constexpr int kSliderStepsPerDecade = 200;
constexpr double kMinKp = 1e-3;
constexpr double kMaxKp = 1e5;
/// Step-response window: this many time constants of the slowest closed-loop pole [s].
constexpr double kStepTimeConstants = 8.0;
constexpr double kMinStepDuration = 2.0;  ///< [s]
constexpr double kMaxStepDuration = 60.0; ///< [s]
constexpr int kStepSamples = 1500;
/// The default locus view spans this many times the dominant points' distance from 0.
constexpr double kViewMargin = 1.6;
constexpr int kMaxPadeOrder = 10;

QString complexText(std::complex<double> z)
{
    if (std::abs(z.imag()) < 1e-12 * std::max(1.0, std::abs(z.real())))
        return QString::number(z.real(), 'g', 4);
    return QStringLiteral("%1 %2 %3j")
        .arg(z.real(), 0, 'g', 4)
        .arg(z.imag() < 0 ? QStringLiteral("−") : QStringLiteral("+"))
        .arg(std::abs(z.imag()), 0, 'g', 4);
}

} // namespace

RootLocusPanel::RootLocusPanel(QWidget* parent) : QWidget(parent)
{
    auto* outer = new QHBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    QScrollArea* scroll = sidePanelScrollArea(nullptr, this);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMaximumWidth(380);
    scroll->setWidget(buildControls(scroll));
    outer->addWidget(scroll);
    outer->addWidget(buildPlots(this), 1);
    m_poleZero->setPlot(m_poleZeroPlot);
    nameControls();
    connectControls();

    m_quiet = true;
    setLoop(QStringLiteral("kit"));
    rebuildLocus();
    m_quiet = false;
}

QWidget* RootLocusPanel::buildControls(QWidget* parent)
{
    auto* controls = new QWidget(parent);
    auto* layout = new QVBoxLayout(controls);
    layout->setContentsMargins(0, 0, 6, 0);
    layout->addWidget(buildLoopBox(controls));
    layout->addWidget(buildGainBox(controls));
    layout->addWidget(buildRequirementsBox(controls));
    m_poleZero = new PoleZeroMapBox(controls);
    layout->addWidget(m_poleZero);
    m_loopText = new QLabel(controls);
    m_loopText->setWordWrap(true);
    m_loopText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_loopText);
    m_readout = new QLabel(controls);
    // Plain text without word wrap, lines broken by hand: a rich-text label re-parses and lays
    // out its HTML on every gain move, which cost as much as replotting two plots.
    m_readout->setWordWrap(false);
    m_readout->setTextFormat(Qt::PlainText);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_readout);
    layout->addStretch(1);
    return controls;
}

QGroupBox* RootLocusPanel::buildLoopBox(QWidget* parent)
{
    auto* loopBox = new QGroupBox(tr("Loop"), parent);
    auto* loopForm = new QFormLayout(loopBox);
    m_loop = new QComboBox(loopBox);
    m_loop->addItem(tr("Scheme 1 (Fig. 2), vary k_p"), QStringLiteral("scheme1"));
    m_loop->addItem(tr("Scheme 2 (Fig. 3), vary k_p"), QStringLiteral("scheme2"));
    m_loop->addItem(tr("Kit: k_p H(s) e^(−sτ)"), QStringLiteral("kit"));
    m_loop->setToolTip(tr("The height loop whose root locus in k_p is drawn: scheme 1 (Fig. 2, "
                          "cascaded), scheme 2 (Fig. 3, PD) or the kit's identified model ssH "
                          "with the communication delay"));
    loopForm->addRow(tr("&Loop:"), m_loop);
    m_kd = new QDoubleSpinBox(loopBox);
    m_kd->setRange(0.0, 1e3);
    m_kd->setDecimals(5);
    m_kd->setSingleStep(0.05);
    m_kd->setSpecialValueText(tr("default (m · 5.82)"));
    m_kd->setValue(0.0);
    m_kd->setSuffix(QStringLiteral(" N s/m"));
    m_kd->setToolTip(tr("Fixed inner gain (scheme 1) or derivative gain (scheme 2) k_d [N s/m] "
                        "while k_p varies; 0 = the default m · 5.81998 N s/m"));
    loopForm->addRow(tr("k_&d:"), m_kd);
    m_mass = new QDoubleSpinBox(loopBox);
    m_mass->setRange(1e-3, 100.0);
    m_mass->setDecimals(4);
    m_mass->setValue(height::defaultMass());
    m_mass->setSuffix(QStringLiteral(" kg"));
    m_mass->setToolTip(tr("Mass m [kg] of the schemes' plant 1/(m s²); follows the Model panel"));
    loopForm->addRow(tr("&m:"), m_mass);
    m_delay = new QDoubleSpinBox(loopBox);
    m_delay->setRange(0.0, 2.0);
    m_delay->setDecimals(4);
    m_delay->setSingleStep(height::kKitSampleTime);
    m_delay->setValue(height::kKitDelay);
    m_delay->setSuffix(QStringLiteral(" s"));
    m_delay->setToolTip(tr("Loop delay τ [s] of the kit loop (4 Ts = 0.26 s; arrows step by "
                           "Ts = 0.065 s); 0 = no delay"));
    loopForm->addRow(tr("Dela&y τ:"), m_delay);
    m_pade = new QComboBox(loopBox);
    m_pade->addItem(tr("Exact e^(−sτ)"), 0);
    for (int order = 1; order <= kMaxPadeOrder; ++order)
        m_pade->addItem(tr("Pade order %1").arg(order), order);
    m_pade->setCurrentIndex(m_pade->findData(height::kDefaultPadeOrder));
    m_pade->setToolTip(tr("Rational approximation of e^(−sτ) used for the locus, the poles and "
                          "the step; 'Exact' draws the exact-delay locus and its dominant "
                          "roots and simulates the step with the exact delay"));
    loopForm->addRow(tr("Delay mode&l:"), m_pade);
    m_exactOverlay = new QCheckBox(tr("Overlay the &exact-delay locus"), loopBox);
    m_exactOverlay->setChecked(true);
    m_exactOverlay->setToolTip(tr("Draw the locus of the exact delay e^(−sτ) (grey, dashed) over "
                                  "the Pade one, to see where the approximation holds"));
    loopForm->addRow(QString(), m_exactOverlay);
    m_kMax = new QDoubleSpinBox(loopBox);
    m_kMax->setRange(0.0, kMaxKp);
    m_kMax->setDecimals(3);
    m_kMax->setSpecialValueText(tr("automatic"));
    m_kMax->setValue(0.0);
    m_kMax->setToolTip(tr("Largest gain k_p drawn on the locus (same unit as k_p); 0 = automatic "
                          "(three times the stability-limit gain, at least 10)"));
    loopForm->addRow(tr("k_p ma&x:"), m_kMax);
    return loopBox;
}

QGroupBox* RootLocusPanel::buildGainBox(QWidget* parent)
{
    auto* gainBox = new QGroupBox(tr("Gain k_&p"), parent);
    auto* gainLayout = new QVBoxLayout(gainBox);
    m_kp = new QDoubleSpinBox(gainBox);
    m_kp->setRange(kMinKp, kMaxKp);
    m_kp->setDecimals(4);
    m_kp->setValue(1.0);
    m_kp->setToolTip(tr("Proportional height gain k_p [1/s] (scheme 2: [N/m]); also set by "
                        "clicking or dragging along the locus"));
    m_kpSlider = new LogScaleSlider(kSliderStepsPerDecade, gainBox);
    m_kpSlider->setToolTip(tr("k_p on a logarithmic scale from 0.001 to k_p max (arrow keys: "
                              "fine, Page Up/Down: coarse)"));
    gainLayout->addWidget(m_kp);
    gainLayout->addWidget(m_kpSlider);
    return gainBox;
}

QGroupBox* RootLocusPanel::buildRequirementsBox(QWidget* parent)
{
    auto* designBox =
        new QGroupBox(tr("Design requirements (shaded where poles must not be)"), parent);
    auto* designForm = new QFormLayout(designBox);
    m_overshootOn = new QCheckBox(tr("&Overshoot ≤"), designBox);
    m_overshootOn->setToolTip(tr("Shade the s-plane region whose pole pairs overshoot more than "
                                 "the limit (damping below the matching ζ)"));
    m_overshoot = new QDoubleSpinBox(designBox);
    m_overshoot->setRange(0.1, 99.0);
    m_overshoot->setDecimals(2);
    m_overshoot->setValue(10.0);
    m_overshoot->setSuffix(QStringLiteral(" %"));
    m_overshoot->setToolTip(tr("Largest percent overshoot [%] of a pole pair: sets the minimum "
                               "damping ζ"));
    designForm->addRow(m_overshootOn, m_overshoot);
    m_settlingOn = new QCheckBox(tr("&Settling time ≤"), designBox);
    m_settlingOn->setToolTip(tr("Shade the region right of −4/t_s, whose poles settle slower "
                                "than the limit"));
    m_settling = new QDoubleSpinBox(designBox);
    m_settling->setRange(0.05, 100.0);
    m_settling->setDecimals(3);
    m_settling->setValue(2.0);
    m_settling->setSuffix(QStringLiteral(" s"));
    m_settling->setToolTip(tr("Longest 2 % settling time t_s [s]: poles must lie left of −4/t_s"));
    designForm->addRow(m_settlingOn, m_settling);
    m_grid = new QCheckBox(tr("Damping and natural-frequency &grid"), designBox);
    m_grid->setChecked(true);
    m_grid->setToolTip(tr("Rays of constant damping ζ and circles of constant natural frequency "
                          "ω_n [rad/s] on the locus and the pole-zero map"));
    designForm->addRow(m_grid);
    return designBox;
}

QWidget* RootLocusPanel::buildPlots(QWidget* parent)
{
    auto* plots = new QSplitter(Qt::Horizontal, parent);
    m_locusPlot = new RootLocusPlot(plots);
    m_locusPlot->setTitle(tr("Root locus in k_p"));
    auto* rightPlots = new QSplitter(Qt::Vertical, plots);
    m_stepPlot = new PlotWidget(rightPlots);
    m_stepPlot->setTitle(tr("Closed-loop step response"));
    m_stepPlot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                              {tr("Height h"), QStringLiteral("m")});
    m_stepPlot->setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
    m_poleZeroPlot = new RootLocusPlot(rightPlots);
    m_poleZeroPlot->setTitle(tr("Closed-loop pole-zero map"));
    m_poleZeroPlot->setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
    rightPlots->addWidget(m_stepPlot);
    rightPlots->addWidget(m_poleZeroPlot);
    plots->addWidget(m_locusPlot);
    plots->addWidget(rightPlots);
    plots->setStretchFactor(0, 3);
    plots->setStretchFactor(1, 2);
    return plots;
}

void RootLocusPanel::nameControls()
{
    // For GUI tests; the workspace field names.
    m_loop->setObjectName(QStringLiteral("loop"));
    m_kd->setObjectName(QStringLiteral("kd"));
    m_mass->setObjectName(QStringLiteral("mass"));
    m_delay->setObjectName(QStringLiteral("delay"));
    m_pade->setObjectName(QStringLiteral("padeOrder"));
    m_exactOverlay->setObjectName(QStringLiteral("exactOverlay"));
    m_kMax->setObjectName(QStringLiteral("kMax"));
    m_kp->setObjectName(QStringLiteral("kp"));
    m_kpSlider->setObjectName(QStringLiteral("kpSlider"));
    m_overshootOn->setObjectName(QStringLiteral("overshootRequirement"));
    m_overshoot->setObjectName(QStringLiteral("maxOvershootPercent"));
    m_settlingOn->setObjectName(QStringLiteral("settlingRequirement"));
    m_settling->setObjectName(QStringLiteral("maxSettlingTime"));
    m_grid->setObjectName(QStringLiteral("grid"));
}

void RootLocusPanel::connectControls()
{
    const auto rebuild = [this] {
        rebuildLocus();
        edited();
    };
    connect(m_loop, qOverload<int>(&QComboBox::currentIndexChanged), this, rebuild);
    connect(m_kd, qOverload<double>(&QDoubleSpinBox::valueChanged), this, rebuild);
    connect(m_mass, qOverload<double>(&QDoubleSpinBox::valueChanged), this, rebuild);
    connect(m_delay, qOverload<double>(&QDoubleSpinBox::valueChanged), this, rebuild);
    connect(m_pade, qOverload<int>(&QComboBox::currentIndexChanged), this, rebuild);
    connect(m_exactOverlay, &QCheckBox::toggled, this, rebuild);
    connect(m_kMax, qOverload<double>(&QDoubleSpinBox::valueChanged), this, rebuild);
    connect(m_kp, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double kp) {
        if (m_syncing)
            return;
        setKpValue(kp);
        edited();
    });
    connect(m_kpSlider, &LogScaleSlider::valueChanged, this, [this](int position) {
        if (m_syncing)
            return;
        setKpValue(m_kpSlider->valueAt(position));
        edited();
    });
    const auto requirements = [this] {
        updateRequirements();
        edited();
    };
    connect(m_overshootOn, &QCheckBox::toggled, this, requirements);
    connect(m_settlingOn, &QCheckBox::toggled, this, requirements);
    connect(m_overshoot, qOverload<double>(&QDoubleSpinBox::valueChanged), this, requirements);
    connect(m_settling, qOverload<double>(&QDoubleSpinBox::valueChanged), this, requirements);
    connect(m_grid, &QCheckBox::toggled, this, [this](bool on) {
        m_locusPlot->setGridVisible(on);
        m_poleZeroPlot->setGridVisible(on);
        edited();
    });
    connect(m_locusPlot, &RootLocusPlot::pointPicked, this, &RootLocusPanel::pickPoint);
    connect(m_poleZero, &PoleZeroMapBox::addCurrentRequested, this, [this] {
        if (addCurrentToPoleZeroMap())
            edited();
    });
    connect(m_poleZero, &PoleZeroMapBox::userEdited, this, &RootLocusPanel::edited);
}

double RootLocusPanel::kp() const
{
    return m_kpValue;
}

void RootLocusPanel::setKp(double kp)
{
    const bool quiet = m_quiet;
    m_quiet = true;
    setKpValue(kp);
    m_quiet = quiet;
}

void RootLocusPanel::setLoop(const QString& name)
{
    const int index = m_loop->findData(name);
    if (index < 0)
        return;
    const bool quiet = m_quiet;
    m_quiet = true;
    m_loop->setCurrentIndex(index);
    m_quiet = quiet;
}

void RootLocusPanel::setMass(double mass)
{
    const bool quiet = m_quiet;
    m_quiet = true;
    m_mass->setValue(mass);
    m_quiet = quiet;
}

void RootLocusPanel::setPadeOrder(int order)
{
    const int index = m_pade->findData(order);
    if (index < 0)
        return;
    const bool quiet = m_quiet;
    m_quiet = true;
    m_pade->setCurrentIndex(index);
    m_quiet = quiet;
}

void RootLocusPanel::edited()
{
    if (!m_quiet)
        emit userEdited();
}

io::RootLocusWorkspace RootLocusPanel::workspaceState() const
{
    io::RootLocusWorkspace state;
    state.loop = m_loop->currentData().toString().toStdString();
    state.kp = m_kpValue;
    state.kd = m_kd->value();
    state.delay = m_delay->value();
    state.padeOrder = m_pade->currentData().toInt();
    state.exactOverlay = m_exactOverlay->isChecked();
    state.kMax = m_kMax->value();
    state.overshootRequirement = m_overshootOn->isChecked();
    state.maxOvershootPercent = m_overshoot->value();
    state.settlingRequirement = m_settlingOn->isChecked();
    state.maxSettlingTime = m_settling->value();
    state.grid = m_grid->isChecked();
    state.poleZeroLoops = m_poleZero->entryTexts();
    return state;
}

void RootLocusPanel::restoreWorkspaceState(const io::RootLocusWorkspace& state)
{
    const bool quiet = m_quiet;
    m_quiet = true;
    {
        const QSignalBlocker b1(m_loop), b2(m_kd), b3(m_delay), b4(m_pade), b5(m_exactOverlay),
            b6(m_kMax), b7(m_kp), b8(m_kpSlider), b9(m_overshootOn), b10(m_overshoot),
            b11(m_settlingOn), b12(m_settling), b13(m_grid);
        const int loop = m_loop->findData(QString::fromStdString(state.loop));
        if (loop >= 0)
            m_loop->setCurrentIndex(loop);
        m_kd->setValue(state.kd);
        m_delay->setValue(state.delay);
        const int pade = m_pade->findData(state.padeOrder);
        if (pade >= 0)
            m_pade->setCurrentIndex(pade);
        m_exactOverlay->setChecked(state.exactOverlay);
        m_kMax->setValue(state.kMax);
        if (std::isfinite(state.kp) && state.kp > 0.0)
            m_kpValue = state.kp;
        m_kp->setValue(m_kpValue);
        m_overshootOn->setChecked(state.overshootRequirement);
        m_overshoot->setValue(state.maxOvershootPercent);
        m_settlingOn->setChecked(state.settlingRequirement);
        m_settling->setValue(state.maxSettlingTime);
        m_grid->setChecked(state.grid);
    }
    m_locusPlot->setGridVisible(state.grid);
    m_poleZeroPlot->setGridVisible(state.grid);
    m_poleZero->restoreEntries(state.poleZeroLoops);
    updateRequirements();
    rebuildLocus();
    m_quiet = quiet;
}

bool RootLocusPanel::exactDelay() const
{
    return m_loop->currentData().toString() == QLatin1String("kit") && m_delay->value() > 0.0 &&
           m_pade->currentData().toInt() == 0;
}

height::HeightLoopConfig RootLocusPanel::config() const
{
    height::HeightLoopConfig config;
    config.loop = height::parseLoopKind(m_loop->currentData().toString().toStdString());
    config.kp = m_kpValue;
    config.mass = m_mass->value();
    config.kd = m_kd->value() > 0.0 ? m_kd->value() : height::defaultInnerGain(config.mass);
    config.delay = config.loop == height::LoopKind::Kit ? m_delay->value() : 0.0;
    config.padeOrder =
        exactDelay() ? height::kExactDelayStandInOrder : m_pade->currentData().toInt();
    return config;
}

void RootLocusPanel::setKpValue(double kp)
{
    if (!(std::isfinite(kp) && kp > 0.0))
        return;
    m_kpValue = kp;
    m_syncing = true;
    m_kp->setValue(kp);
    m_syncing = false;
    syncSlider();
    updateGain();
    emit kpChanged(kp);
}

void RootLocusPanel::syncSlider()
{
    m_syncing = true;
    m_kpSlider->setValueRange(kMinKp, m_kMaxUsed);
    m_kpSlider->setLogValue(m_kpValue);
    m_syncing = false;
}

void RootLocusPanel::rebuildLocus()
{
    const height::HeightLoopConfig c = config();
    const bool kit = c.loop == height::LoopKind::Kit;
    const bool delayed = kit && c.delay > 0.0;
    const bool exact = exactDelay();
    m_kd->setEnabled(!kit);
    m_mass->setEnabled(!kit);
    m_delay->setEnabled(kit);
    m_pade->setEnabled(delayed);
    m_exactOverlay->setEnabled(delayed && !exact);
    m_poleZero->setCurrentLoopAddable(!exact);
    m_locusPlot->clearLocus();
    try {
        m_loopData = kit ? height::kitLocus(c.delay, delayed ? c.padeOrder : 1)
                     : c.loop == height::LoopKind::Scheme1 ? height::scheme1LocusInKp(c.kd, c.mass)
                                                           : height::scheme2LocusInKp(c.kd, c.mass);
        m_kMaxUsed = m_kMax->value() > 0.0
                         ? m_kMax->value()
                         : rlocus::automaticGainLimit(m_loopData.num, m_loopData.den);
        rlocus::RootLocusOptions options;
        options.kMax = m_kMaxUsed;
        m_locus = rlocus::rootLocus(m_loopData.num, m_loopData.den, options);
        if (!exact) {
            const QString approx = delayed ? tr(" with Pade(%1)").arg(c.padeOrder) : QString();
            m_locusPlot->addBranches(locusCurves(m_locus.branches), tr("locus") + approx);
        }
        std::vector<std::complex<double>> special;
        const height::LocusLoop plant = kit ? height::kitLocus(0.0, 1) : m_loopData;
        if (delayed && (exact || m_exactOverlay->isChecked())) {
            m_exactLoop = height::kitLocus(c.delay, 0);
            rlocus::DelayLocusOptions delayOptions;
            delayOptions.kMax = m_kMaxUsed;
            delayOptions.padeOrders = {};
            const rlocus::DelayLocus delayLocus = rlocus::delayRootLocus(
                m_exactLoop.num, m_exactLoop.den, m_exactLoop.delay, delayOptions);
            m_exactRadius = delayLocus.regionRadius;
            if (exact) {
                m_locusPlot->addBranches(locusCurves(delayLocus.branches),
                                         tr("locus, exact delay"));
                // Clicks pick among the exact roots; the special points are the exact ones.
                m_locus.branches = delayLocus.branches;
                m_locus.breakaways = delayLocus.breakaways;
                m_locus.crossings = delayLocus.crossings;
            } else {
                m_locusPlot->addBranches(locusCurves(delayLocus.branches), tr("exact delay"),
                                         QColor(128, 128, 128), Qt::DashLine);
            }
        }
        // With the exact delay the open-loop poles and zeros are the plant's (e^(-s tau) has
        // none); the Pade stand-in's would only clutter the view.
        m_locusPlot->addPoles(exact ? plant.den.roots() : m_locus.poles, tr("open-loop poles"));
        m_locusPlot->addZeros(exact ? plant.num.roots() : m_locus.zeros, tr("open-loop zeros"));
        for (const rlocus::Breakaway& b : m_locus.breakaways)
            special.push_back(b.point);
        for (const rlocus::Crossing& crossing : m_locus.crossings) {
            special.push_back(crossing.root);
            special.push_back(std::conj(crossing.root));
        }
        m_locusPlot->addPoints(special, tr("breakaway / crossing"));
        // Default view: the dominant part (special points and the plant's own poles, not the
        // far Pade poles), with room around it.
        std::vector<std::complex<double>> dominant = special;
        for (const auto& pole : rlocus::closedLoopRoots(plant.num, plant.den, 0.0))
            dominant.push_back(pole);
        // The schemes' closed-loop poles at the current gain (the kit's include far Pade poles).
        if (!kit)
            for (const auto& pole : rlocus::closedLoopRoots(m_loopData.num, m_loopData.den, c.kp))
                dominant.push_back(pole);
        double scale = 1.0;
        for (const auto& z : dominant)
            scale = std::max(scale, std::abs(z));
        scale *= kViewMargin;
        m_locusPlot->setHomeRange(std::make_pair(-scale, 0.4 * scale),
                                  std::make_pair(-0.7 * scale, 0.7 * scale));
        if (m_locus.asymptotes.count > 0 && !exact)
            m_locusPlot->setAsymptotes(m_locus.asymptotes.centroid, m_locus.asymptotes.anglesDeg);
        else
            m_locusPlot->setAsymptotes(std::nullopt, {});
        const height::LocusLoop& shown = exact ? m_exactLoop : m_loopData;
        QString text = tr("<b>%1</b><br>Characteristic equation: <tt>%2</tt>")
                           .arg(QString::fromStdString(shown.description).toHtmlEscaped(),
                                QString::fromStdString(shown.characteristic).toHtmlEscaped());
        if (m_kMax->value() <= 0.0)
            text += tr("<br>k_p drawn up to %1 (automatic)").arg(m_kMaxUsed, 0, 'g', 4);
        m_loopError.clear();
        m_loopText->setText(text);
    } catch (const std::exception& error) {
        m_loopError = QString::fromUtf8(error.what());
        showLoopError();
        m_locus = {};
    }
    m_poleZero->setMass(m_mass->value());
    syncSlider();
    updateGain();
    m_poleZero->redraw(true);
    m_locusPlot->resetView();
}

void RootLocusPanel::updateRequirements()
{
    std::optional<double> zeta;
    std::optional<double> sigma;
    if (m_overshootOn->isChecked())
        zeta = lti::dampingForOvershoot(m_overshoot->value());
    if (m_settlingOn->isChecked())
        sigma = lti::realPartForSettlingTime(m_settling->value());
    m_locusPlot->setRequirements(zeta, sigma);
    m_poleZeroPlot->setRequirements(zeta, sigma);
}

void RootLocusPanel::pickPoint(std::complex<double> s, bool finished)
{
    Q_UNUSED(finished);
    if (m_locus.branches.empty())
        return;
    const rlocus::GainAtPoint gain = rlocus::gainAt(m_locus, s);
    if (gain.branch < 0 || !(gain.nearestK > 0.0))
        return;
    setKpValue(std::max(kMinKp, gain.nearestK));
    edited();
}

void RootLocusPanel::updateGain()
{
    if (m_locus.branches.empty())
        return;
    const height::HeightLoopConfig c = config();
    const QString shown =
        ExportDialog::fileNameFromParts({m_loop->currentData().toString(),
                                         exactDelay()    ? QStringLiteral("exact")
                                         : c.delay > 0.0 ? QStringLiteral("pade%1").arg(c.padeOrder)
                                                         : QString(),
                                         QStringLiteral("kp%1").arg(c.kp, 0, 'g', 4)});
    m_locusPlot->setExportName(QStringLiteral("root-locus-") + shown);
    m_stepPlot->setExportName(QStringLiteral("root-locus-step-") + shown);
    try {
        const bool exact = exactDelay();
        const std::vector<std::complex<double>> poles =
            exact ? rlocus::dominantDelayRoots(m_exactLoop.num, m_exactLoop.den, m_exactLoop.delay,
                                               m_loopData.num, m_loopData.den, c.kp, m_exactRadius)
                  : rlocus::closedLoopRoots(m_loopData.num, m_loopData.den, c.kp, m_locus.sign);
        m_locusPlot->setMarkers(poles);
        QString text = tr("k_p = %1\nClosed-loop poles (damping ζ, natural frequency ω_n):")
                           .arg(c.kp, 0, 'g', 5);
        if (exact)
            text += tr("\n(exact delay: the roots with |s| ≤ %1 rad/s;\n the step is simulated "
                       "with the exact e^(−sτ))")
                        .arg(m_exactRadius, 0, 'g', 3);
        double slowest = 0.0;
        for (const lti::DampingInfo& info : lti::damping(poles)) {
            if (info.pole.imag() < -1e-12)
                continue;
            text += QStringLiteral("\n   %1   (ζ = %2, ω_n = %3 rad/s)")
                        .arg(complexText(info.pole))
                        .arg(info.zeta, 0, 'g', 3)
                        .arg(info.wn, 0, 'g', 4);
            if (info.pole.real() < 0.0)
                slowest = slowest == 0.0 ? -info.pole.real() : std::min(slowest, -info.pole.real());
        }
        const double duration =
            std::clamp(slowest > 0.0 ? kStepTimeConstants / slowest : kMaxStepDuration,
                       kMinStepDuration, kMaxStepDuration) +
            c.delay;
        height::HeightLoopConfig stepConfig = c;
        if (exact)
            stepConfig.padeOrder = 0; // the step needs no stand-in: simulated with the delay
        const lti::TimeResponse response =
            height::closedLoopStep(stepConfig, duration, duration / kStepSamples);
        const lti::StepInfo info = lti::stepInfo(response.time, response.output);
        text += tr("\nStep: overshoot %1 %, rise time %2 s,\n   settling time (2 %) %3 s")
                    .arg(percentText(info.overshootPercent))
                    .arg(info.riseTime, 0, 'g', 3)
                    .arg(info.settlingTime, 0, 'g', 3);
        setReadout(text, false);
        m_stepPlot->clearSeries();
        Series series;
        series.name = tr("k_p = %1").arg(c.kp, 0, 'g', 4);
        series.x = response.time;
        series.y = response.output;
        series.color = gainColor(m_stepPlot->theme(), c.kp);
        m_stepPlot->addSeries(series);
        m_stepPlot->clearOverlays();
        m_stepPlot->addHorizontalLine(1.0);
        m_stepPlot->resetView();

        const height::PoleZeroMap current =
            exact ? height::PoleZeroMap{poles, m_exactLoop.num.roots()}
                  : height::closedLoopPoleZero(c);
        height::PoleZeroEntry entry;
        entry.loop = c.loop;
        entry.kp = c.kp;
        entry.kd = c.loop == height::LoopKind::Kit ? 0.0 : m_kd->value();
        entry.padeOrder = c.padeOrder;
        entry.delay = c.delay;
        m_poleZero->setCurrentLoop(current, exact ? tr("now: kit, k_p = %1, exact delay (|s| ≤ %2)")
                                                        .arg(c.kp, 0, 'g', 4)
                                                        .arg(m_exactRadius, 0, 'g', 3)
                                                  : tr("now: %1").arg(QString::fromStdString(
                                                        height::poleZeroLabel(entry))));
    } catch (const std::exception& error) {
        setReadout(QString::fromUtf8(error.what()), true);
        m_poleZero->setCurrentLoop({}, {});
    }
}

// ---- pole-zero map ----

bool RootLocusPanel::addPoleZeroEntry(const QString& entry, QString* error)
{
    return m_poleZero->addEntry(entry, error);
}

bool RootLocusPanel::addCurrentToPoleZeroMap()
{
    if (exactDelay() || m_locus.branches.empty())
        return false;
    const height::HeightLoopConfig c = config();
    height::PoleZeroEntry entry;
    entry.loop = c.loop;
    entry.kp = c.kp;
    if (c.loop == height::LoopKind::Kit) {
        entry.delay = c.delay;
        entry.padeOrder = c.padeOrder;
    } else {
        entry.kd = m_kd->value();
    }
    return addPoleZeroEntry(QString::fromStdString(height::formatPoleZeroEntry(entry)));
}

void RootLocusPanel::removePoleZeroEntry(int index)
{
    m_poleZero->removeEntry(index);
}

void RootLocusPanel::clearPoleZeroMap()
{
    m_poleZero->clear();
}

QStringList RootLocusPanel::poleZeroEntries() const
{
    return m_poleZero->entries();
}

height::HeightLoopConfig RootLocusPanel::poleZeroEntryConfig(int index) const
{
    return height::poleZeroConfig(m_poleZero->entry(index), m_mass->value());
}

QString RootLocusPanel::poleZeroMessage() const
{
    return m_poleZero->message();
}

void RootLocusPanel::showLoopError()
{
    m_loopText->setText(QStringLiteral("<span style='color:%1'>%2</span>")
                            .arg(errorTextColor(palette()).name(), m_loopError.toHtmlEscaped()));
}

void RootLocusPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() != QEvent::PaletteChange)
        return;
    // The error red follows the theme.
    if (m_readoutError)
        m_readout->setStyleSheet(errorStyleSheet(palette()));
    if (!m_loopError.isEmpty())
        showLoopError();
}

void RootLocusPanel::setReadout(const QString& text, bool error)
{
    if (error != m_readoutError) {
        m_readoutError = error;
        m_readout->setStyleSheet(error ? errorStyleSheet(palette()) : QString());
    }
    m_readout->setText(text);
}

QString RootLocusPanel::readoutText() const
{
    return m_readout->text();
}

} // namespace ardrone::widgets
