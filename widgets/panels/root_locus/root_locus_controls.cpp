#include "widgets/panels/root_locus/root_locus_controls.h"

#include "core/height/height_control.h"
#include "core/height/kit_loop.h"
#include "widgets/common/log_scale_slider.h"
#include "widgets/common/number_field.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

namespace ardrone::widgets {

namespace {
/// The k_p slider is logarithmic: this many steps per decade, from kSliderMinimum.
constexpr int kSliderStepsPerDecade = 200;
constexpr double kSliderMinimum = 1e-3;
constexpr int kMaxPadeOrder = 10;
constexpr double kMaxDelay = 10.0;    ///< [s], as `ardrone-lab rlocus --delay`
constexpr double kMaxGainDrawn = 1e6; ///< as a workspace holds it (rootLocus.kMax)

QLabel* noteLabel(const QString& text, QWidget* parent)
{
    auto* label = new QLabel(text, parent);
    label->setWordWrap(true);
    QFont small = label->font();
    small.setPointSizeF(small.pointSizeF() * 0.9);
    label->setFont(small);
    return label;
}
} // namespace

RootLocusControls::RootLocusControls(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(buildLoopBox());
    layout->addWidget(buildGainBox());
    layout->addWidget(buildRequirementsBox());
    nameControls();
    connectControls();
    setLoop(QStringLiteral("kit"));
    updateEnabled();
}

QGroupBox* RootLocusControls::buildLoopBox()
{
    auto* loopBox = new QGroupBox(tr("Loop"), this);
    auto* loopForm = new QFormLayout(loopBox);
    m_loop = new QComboBox(loopBox);
    m_loop->addItem(tr("Scheme 1 (Fig. 2), vary k_p"), QStringLiteral("scheme1"));
    m_loop->addItem(tr("Scheme 2 (Fig. 3), vary k_p"), QStringLiteral("scheme2"));
    m_loop->addItem(tr("Kit: k_p H(s) e^(−sτ)"), QStringLiteral("kit"));
    m_loop->setToolTip(tr("The height loop whose root locus in k_p is drawn: scheme 1 (Fig. 2, "
                          "cascaded), scheme 2 (Fig. 3, PD) or the kit's identified model ssH "
                          "with the communication delay"));
    loopForm->addRow(tr("&Loop:"), m_loop);
    m_kd = new NumberSpinBox(loopBox);
    m_kd->setQuantityName(tr("k_d"));
    m_kd->setDomain(kGainMinimum, kGainMaximum);
    m_kd->setSpecialValue(0.0, tr("default (m · 5.82)"));
    m_kd->setSingleStep(0.05);
    m_kd->setSuffix(QStringLiteral(" N s/m"));
    m_kd->setToolTip(tr("Fixed inner gain (scheme 1) or derivative gain (scheme 2) k_d [N s/m] "
                        "while k_p varies; 0 = the default m · 5.81998 N s/m. Shared with the "
                        "Height control panel: a change here changes it there"));
    loopForm->addRow(tr("k_&d:"), m_kd);
    m_kdShared = noteLabel(tr("k_d is Height control's: one value in both panels"), loopBox);
    loopForm->addRow(m_kdShared);
    loopForm->addRow(m_kd->messageLabel());
    m_mass = new NumberSpinBox(loopBox);
    m_mass->setQuantityName(tr("m"));
    m_mass->setDomain(1e-3, 100.0);
    m_mass->setNumber(height::defaultMass());
    m_mass->setSuffix(QStringLiteral(" kg"));
    // The model's mass: one m, set in the Model panel (as Height control shows it).
    m_mass->setReadOnly(true);
    m_mass->setButtonSymbols(QAbstractSpinBox::NoButtons);
    m_mass->setToolTip(tr("Mass m [kg] of the schemes' plant 1/(m s²), from the Model panel "
                          "(change it there)"));
    loopForm->addRow(tr("m:"), m_mass);
    m_delay = new NumberSpinBox(loopBox);
    m_delay->setQuantityName(tr("Delay τ"));
    m_delay->setDomain(0.0, kMaxDelay);
    m_delay->setSingleStep(height::kKitSampleTime);
    m_delay->setNumber(height::kKitDelay);
    m_delay->setSuffix(QStringLiteral(" s"));
    m_delay->setToolTip(tr("Loop delay τ [s] of the kit loop (4 Ts = 0.26 s; arrows step by "
                           "Ts = 0.065 s); 0 = no delay"));
    loopForm->addRow(tr("Dela&y τ:"), m_delay);
    loopForm->addRow(m_delay->messageLabel());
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
    m_kMax = new NumberSpinBox(loopBox);
    m_kMax->setQuantityName(tr("k_p max"));
    m_kMax->setDomain(kGainMinimum, kMaxGainDrawn);
    m_kMax->setSpecialValue(0.0, tr("automatic"));
    m_kMax->setToolTip(tr("Largest gain k_p drawn on the locus (same unit as k_p); 0 = automatic "
                          "(three times the stability-limit gain, at least 10)"));
    loopForm->addRow(tr("k_p ma&x:"), m_kMax);
    loopForm->addRow(m_kMax->messageLabel());
    return loopBox;
}

QGroupBox* RootLocusControls::buildGainBox()
{
    auto* gainBox = new QGroupBox(tr("Gain k_&p"), this);
    auto* gainLayout = new QVBoxLayout(gainBox);
    m_kpBox = new NumberSpinBox(gainBox);
    m_kpBox->setQuantityName(tr("k_p"));
    m_kpBox->setDomain(kGainMinimum, kGainMaximum);
    m_kpBox->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    m_kpBox->setNumber(m_kpValue);
    m_kpBox->setToolTip(tr("Proportional height gain k_p [1/s] (scheme 2: [N/m]); kept exactly as "
                           "typed; also set by clicking or dragging along the locus"));
    m_kpSlider = new LogScaleSlider(kSliderStepsPerDecade, gainBox);
    m_kpSlider->setToolTip(tr("k_p on a logarithmic scale from 0.001 to k_p max (arrow keys: "
                              "fine, Page Up/Down: coarse)"));
    m_kpWhose = noteLabel(tr("This locus' own gain: Height control's k_p is set there"), gainBox);
    gainLayout->addWidget(m_kpBox);
    gainLayout->addWidget(m_kpBox->messageLabel());
    gainLayout->addWidget(m_kpSlider);
    gainLayout->addWidget(m_kpWhose);
    return gainBox;
}

QGroupBox* RootLocusControls::buildRequirementsBox()
{
    auto* designBox =
        new QGroupBox(tr("Design requirements (shaded where poles must not be)"), this);
    auto* designForm = new QFormLayout(designBox);
    m_overshootOn = new QCheckBox(tr("&Overshoot ≤"), designBox);
    m_overshootOn->setToolTip(tr("Shade the s-plane region whose pole pairs overshoot more than "
                                 "the limit (damping below the matching ζ)"));
    m_overshoot = new NumberSpinBox(designBox);
    m_overshoot->setQuantityName(tr("Overshoot limit"));
    m_overshoot->setDomain(0.1, 99.0);
    m_overshoot->setNumber(10.0);
    m_overshoot->setSuffix(QStringLiteral(" %"));
    m_overshoot->setToolTip(tr("Largest percent overshoot [%] of a pole pair: sets the minimum "
                               "damping ζ"));
    designForm->addRow(m_overshootOn, m_overshoot);
    designForm->addRow(m_overshoot->messageLabel());
    m_settlingOn = new QCheckBox(tr("&Settling time ≤"), designBox);
    m_settlingOn->setToolTip(tr("Shade the region right of −4/t_s, whose poles settle slower "
                                "than the limit"));
    m_settling = new NumberSpinBox(designBox);
    m_settling->setQuantityName(tr("Settling-time limit"));
    m_settling->setDomain(0.05, 100.0);
    m_settling->setNumber(2.0);
    m_settling->setSuffix(QStringLiteral(" s"));
    m_settling->setToolTip(tr("Longest 2 % settling time t_s [s]: poles must lie left of −4/t_s"));
    designForm->addRow(m_settlingOn, m_settling);
    designForm->addRow(m_settling->messageLabel());
    m_grid = new QCheckBox(tr("Damping and natural-frequency &grid"), designBox);
    m_grid->setChecked(true);
    m_grid->setToolTip(tr("Rays of constant damping ζ and circles of constant natural frequency "
                          "ω_n [rad/s] on the locus and the pole-zero map"));
    designForm->addRow(m_grid);
    return designBox;
}

void RootLocusControls::nameControls()
{
    // For GUI tests; the workspace field names.
    m_loop->setObjectName(QStringLiteral("loop"));
    m_kd->setObjectName(QStringLiteral("kd"));
    m_mass->setObjectName(QStringLiteral("mass"));
    m_delay->setObjectName(QStringLiteral("delay"));
    m_pade->setObjectName(QStringLiteral("padeOrder"));
    m_exactOverlay->setObjectName(QStringLiteral("exactOverlay"));
    m_kMax->setObjectName(QStringLiteral("kMax"));
    m_kpBox->setObjectName(QStringLiteral("kp"));
    m_kpSlider->setObjectName(QStringLiteral("kpSlider"));
    m_overshootOn->setObjectName(QStringLiteral("overshootRequirement"));
    m_overshoot->setObjectName(QStringLiteral("maxOvershootPercent"));
    m_settlingOn->setObjectName(QStringLiteral("settlingRequirement"));
    m_settling->setObjectName(QStringLiteral("maxSettlingTime"));
    m_grid->setObjectName(QStringLiteral("grid"));
    m_kdShared->setObjectName(QStringLiteral("kdShared"));
}

void RootLocusControls::connectControls()
{
    const auto loopEdit = [this] {
        updateEnabled();
        emit loopEdited();
    };
    connect(m_loop, qOverload<int>(&QComboBox::currentIndexChanged), this, loopEdit);
    connect(m_kd, &NumberSpinBox::numberCommitted, this, [this, loopEdit](double kd) {
        loopEdit();
        emit kdEdited(kd);
    });
    connect(m_delay, &NumberSpinBox::numberCommitted, this, loopEdit);
    connect(m_pade, qOverload<int>(&QComboBox::currentIndexChanged), this, loopEdit);
    connect(m_exactOverlay, &QCheckBox::toggled, this, loopEdit);
    connect(m_kMax, &NumberSpinBox::numberCommitted, this, loopEdit);
    connect(m_kpBox, &NumberSpinBox::numberCommitted, this, [this](double kp) {
        m_kpValue = kp; // exactly as typed: the slider only follows
        syncSlider();
        emit kpEdited(kp);
    });
    connect(m_kpSlider, &LogScaleSlider::valueChanged, this, [this](int position) {
        if (m_syncing)
            return;
        m_kpValue = m_kpSlider->valueAt(position);
        m_kpBox->setNumber(m_kpValue);
        emit kpEdited(m_kpValue);
    });
    for (QCheckBox* box : {m_overshootOn, m_settlingOn})
        connect(box, &QCheckBox::toggled, this, &RootLocusControls::requirementsEdited);
    for (NumberSpinBox* box : {m_overshoot, m_settling})
        connect(box, &NumberSpinBox::numberCommitted, this, &RootLocusControls::requirementsEdited);
    connect(m_grid, &QCheckBox::toggled, this, &RootLocusControls::gridEdited);
}

QString RootLocusControls::loop() const
{
    return m_loop->currentData().toString();
}

bool RootLocusControls::isKit() const
{
    return loop() == QLatin1String("kit");
}

double RootLocusControls::kdSetting() const
{
    return m_kd->number();
}

double RootLocusControls::mass() const
{
    return m_mass->number();
}

double RootLocusControls::delay() const
{
    return m_delay->number();
}

int RootLocusControls::padeOrder() const
{
    return m_pade->currentData().toInt();
}

bool RootLocusControls::exactDelay() const
{
    return isKit() && delay() > 0.0 && padeOrder() == 0;
}

bool RootLocusControls::exactOverlay() const
{
    return m_exactOverlay->isChecked();
}

double RootLocusControls::kMaxSetting() const
{
    return m_kMax->number();
}

double RootLocusControls::kp() const
{
    return m_kpValue;
}

std::optional<double> RootLocusControls::overshootLimit() const
{
    return m_overshootOn->isChecked() ? std::optional<double>(m_overshoot->number()) : std::nullopt;
}

std::optional<double> RootLocusControls::settlingLimit() const
{
    return m_settlingOn->isChecked() ? std::optional<double>(m_settling->number()) : std::nullopt;
}

bool RootLocusControls::grid() const
{
    return m_grid->isChecked();
}

void RootLocusControls::setLoop(const QString& name)
{
    const int index = m_loop->findData(name);
    if (index < 0)
        return;
    const QSignalBlocker blocker(m_loop);
    m_loop->setCurrentIndex(index);
    updateEnabled();
}

void RootLocusControls::setMass(double mass)
{
    m_mass->setNumber(mass);
}

void RootLocusControls::setPadeOrder(int order)
{
    const int index = m_pade->findData(order);
    if (index < 0)
        return;
    const QSignalBlocker blocker(m_pade);
    m_pade->setCurrentIndex(index);
    updateEnabled();
}

void RootLocusControls::setKdSetting(double kd)
{
    m_kd->setNumber(kd);
}

void RootLocusControls::setKp(double kp)
{
    if (!(std::isfinite(kp) && kp > 0.0))
        return;
    m_kpValue = kp;
    m_kpBox->setNumber(m_kpValue);
    syncSlider();
}

void RootLocusControls::setSliderMaximum(double kMax)
{
    m_sliderMaximum = kMax;
    syncSlider();
}

void RootLocusControls::syncSlider()
{
    m_syncing = true;
    m_kpSlider->setValueRange(kSliderMinimum, m_sliderMaximum);
    m_kpSlider->setLogValue(m_kpValue);
    m_syncing = false;
}

void RootLocusControls::updateEnabled()
{
    const bool kit = isKit();
    const bool delayed = kit && delay() > 0.0;
    m_kd->setEnabled(!kit);
    m_kdShared->setVisible(!kit);
    m_mass->setEnabled(!kit);
    m_delay->setEnabled(kit);
    m_pade->setEnabled(delayed);
    m_exactOverlay->setEnabled(delayed && !exactDelay());
}

void RootLocusControls::writeTo(io::RootLocusWorkspace& state) const
{
    state.loop = loop().toStdString();
    state.kp = m_kpValue;
    state.kd = kdSetting();
    state.delay = delay();
    state.padeOrder = padeOrder();
    state.exactOverlay = exactOverlay();
    state.kMax = kMaxSetting();
    state.overshootRequirement = m_overshootOn->isChecked();
    state.maxOvershootPercent = m_overshoot->number();
    state.settlingRequirement = m_settlingOn->isChecked();
    state.maxSettlingTime = m_settling->number();
    state.grid = grid();
}

void RootLocusControls::readFrom(const io::RootLocusWorkspace& state)
{
    const QSignalBlocker b1(m_loop), b2(m_pade), b3(m_exactOverlay), b4(m_overshootOn),
        b5(m_settlingOn), b6(m_grid);
    const int loopIndex = m_loop->findData(QString::fromStdString(state.loop));
    if (loopIndex >= 0)
        m_loop->setCurrentIndex(loopIndex);
    m_kd->setNumber(state.kd);
    m_delay->setNumber(state.delay);
    const int pade = m_pade->findData(state.padeOrder);
    if (pade >= 0)
        m_pade->setCurrentIndex(pade);
    m_exactOverlay->setChecked(state.exactOverlay);
    m_kMax->setNumber(state.kMax);
    if (std::isfinite(state.kp) && state.kp > 0.0)
        m_kpValue = state.kp;
    m_kpBox->setNumber(m_kpValue);
    m_overshootOn->setChecked(state.overshootRequirement);
    m_overshoot->setNumber(state.maxOvershootPercent);
    m_settlingOn->setChecked(state.settlingRequirement);
    m_settling->setNumber(state.maxSettlingTime);
    m_grid->setChecked(state.grid);
    updateEnabled();
}

} // namespace ardrone::widgets
