#include "widgets/panels/root_locus/root_locus_panel.h"

#include "core/common/format.h"
#include "core/lti/step_info.h"
#include "core/rlocus/delay_locus.h"
#include "widgets/common/gain_colors.h"
#include "widgets/common/message_colors.h"
#include "widgets/common/number_text.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/root_locus/pole_zero_map_box.h"
#include "widgets/panels/root_locus/root_locus_controls.h"
#include "widgets/panels/root_locus/root_locus_readout.h"
#include "widgets/panels/shared/locus_curves.h"
#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ardrone::widgets {

namespace {
/// The smallest gain a click on the locus picks.
constexpr double kMinPickedKp = 1e-3;
/// A picked gain's significant digits: a pixel's worth of locus, not 4.4110275689223055.
constexpr int kPickedKpDigits = 4;

/// The step plot's window [s]: 1.5 settling times within these bounds.
constexpr double kMinStepDuration = 2.0;
constexpr double kMaxStepDuration = 600.0;
constexpr int kStepSamples = 1500;
/// The default locus view spans this many times the dominant points' distance from 0.
constexpr double kViewMargin = 1.6;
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
    connectControls();

    m_quiet = true;
    rebuildLocus();
    m_quiet = false;
}

QWidget* RootLocusPanel::buildControls(QWidget* parent)
{
    auto* controls = new QWidget(parent);
    auto* layout = new QVBoxLayout(controls);
    layout->setContentsMargins(0, 0, 6, 0);
    m_controls = new RootLocusControls(controls);
    layout->addWidget(m_controls);
    m_poleZero = new PoleZeroMapBox(controls);
    layout->addWidget(m_poleZero);
    m_loopText = new QLabel(controls);
    m_loopText->setWordWrap(true);
    m_loopText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_loopText);
    m_readout = new QLabel(controls);
    m_readout->setObjectName(QStringLiteral("readout"));
    // Plain text without word wrap, lines broken by hand: a rich-text label re-parses and lays
    // out its HTML on every gain move, which cost as much as replotting two plots.
    m_readout->setWordWrap(false);
    m_readout->setTextFormat(Qt::PlainText);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_readout);
    layout->addStretch(1);
    return controls;
}

QWidget* RootLocusPanel::buildPlots(QWidget* parent)
{
    auto* plots = new QSplitter(Qt::Horizontal, parent);
    m_locusPlot = new RootLocusPlot(plots);
    m_locusPlot->setTitle(tr("Root locus in k_p"));
    m_locusPlot->setObjectName(QStringLiteral("rootLocusPlot"));
    auto* rightPlots = new QSplitter(Qt::Vertical, plots);
    m_stepPlot = new PlotWidget(rightPlots);
    m_stepPlot->setTitle(tr("Closed-loop step response"));
    m_stepPlot->setObjectName(QStringLiteral("rootLocusStepPlot"));
    m_stepPlot->setAxisLabels({tr("Time t"), QStringLiteral("s")},
                              {tr("Height h"), QStringLiteral("m")});
    m_stepPlot->setLegendAlignment(Qt::AlignBottom | Qt::AlignRight);
    m_poleZeroPlot = new RootLocusPlot(rightPlots);
    m_poleZeroPlot->setTitle(tr("Closed-loop pole-zero map"));
    m_poleZeroPlot->setObjectName(QStringLiteral("rootLocusPoleZeroPlot"));
    m_poleZeroPlot->setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
    rightPlots->addWidget(m_stepPlot);
    rightPlots->addWidget(m_poleZeroPlot);
    plots->addWidget(m_locusPlot);
    plots->addWidget(rightPlots);
    plots->setStretchFactor(0, 3);
    plots->setStretchFactor(1, 2);
    return plots;
}

void RootLocusPanel::connectControls()
{
    connect(m_controls, &RootLocusControls::loopEdited, this, [this] {
        rebuildLocus();
        edited();
    });
    connect(m_controls, &RootLocusControls::kdEdited, this, &RootLocusPanel::kdEdited);
    connect(m_controls, &RootLocusControls::kpEdited, this, [this](double kp) {
        updateGain();
        emit kpChanged(kp);
        edited();
    });
    connect(m_controls, &RootLocusControls::requirementsEdited, this, [this] {
        updateRequirements();
        edited();
    });
    connect(m_controls, &RootLocusControls::gridEdited, this, [this](bool on) {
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
    return m_controls->kp();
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
    m_controls->setLoop(name);
    rebuildLocus();
}

void RootLocusPanel::setMass(double mass)
{
    if (mass == m_controls->mass())
        return;
    m_controls->setMass(mass);
    rebuildLocus();
}

void RootLocusPanel::setPadeOrder(int order)
{
    m_controls->setPadeOrder(order);
    rebuildLocus();
}

void RootLocusPanel::setKdSetting(double kd)
{
    if (kd == m_controls->kdSetting())
        return;
    m_controls->setKdSetting(kd);
    rebuildLocus();
}

double RootLocusPanel::kdSetting() const
{
    return m_controls->kdSetting();
}

void RootLocusPanel::edited()
{
    if (!m_quiet)
        emit userEdited();
}

io::RootLocusWorkspace RootLocusPanel::workspaceState() const
{
    io::RootLocusWorkspace state;
    m_controls->writeTo(state);
    state.poleZeroLoops = m_poleZero->entryTexts();
    return state;
}

void RootLocusPanel::restoreWorkspaceState(const io::RootLocusWorkspace& state)
{
    const bool quiet = m_quiet;
    m_quiet = true;
    m_controls->readFrom(state);
    m_locusPlot->setGridVisible(state.grid);
    m_poleZeroPlot->setGridVisible(state.grid);
    m_poleZero->restoreEntries(state.poleZeroLoops);
    updateRequirements();
    rebuildLocus();
    m_quiet = quiet;
}

bool RootLocusPanel::exactDelay() const
{
    return m_controls->exactDelay();
}

height::HeightLoopConfig RootLocusPanel::config() const
{
    height::HeightLoopConfig config;
    config.loop = height::parseLoopKind(m_controls->loop().toStdString());
    config.kp = m_controls->kp();
    config.mass = m_controls->mass();
    const double kd = m_controls->kdSetting();
    config.kd = kd > 0.0 ? kd : height::defaultInnerGain(config.mass);
    config.delay = config.loop == height::LoopKind::Kit ? m_controls->delay() : 0.0;
    config.padeOrder = exactDelay() ? height::kExactDelayStandInOrder : m_controls->padeOrder();
    return config;
}

void RootLocusPanel::setKpValue(double kp)
{
    if (!(std::isfinite(kp) && kp > 0.0))
        return;
    m_controls->setKp(kp);
    updateGain();
    emit kpChanged(kp);
}

void RootLocusPanel::rebuildLocus()
{
    const height::HeightLoopConfig c = config();
    const bool kit = c.loop == height::LoopKind::Kit;
    const bool delayed = kit && c.delay > 0.0;
    const bool exact = exactDelay();
    m_poleZero->setCurrentLoopAddable(!exact);
    m_locusPlot->clearLocus();
    try {
        m_loopData = kit ? height::kitLocus(c.delay, delayed ? c.padeOrder : 1)
                     : c.loop == height::LoopKind::Scheme1 ? height::scheme1LocusInKp(c.kd, c.mass)
                                                           : height::scheme2LocusInKp(c.kd, c.mass);
        const double kMax = m_controls->kMaxSetting();
        m_kMaxUsed = kMax > 0.0 ? kMax : rlocus::automaticGainLimit(m_loopData.num, m_loopData.den);
        rlocus::RootLocusOptions options;
        options.kMax = m_kMaxUsed;
        m_locus = rlocus::rootLocus(m_loopData.num, m_loopData.den, options);
        if (!exact) {
            const QString approx = delayed ? tr(" with Pade(%1)").arg(c.padeOrder) : QString();
            m_locusPlot->addBranches(locusCurves(m_locus.branches), tr("locus") + approx);
        }
        drawLocusDecoration(c);
        const height::LocusLoop& shown = exact ? m_exactLoop : m_loopData;
        QString text = tr("<b>%1</b><br>Characteristic equation: <tt>%2</tt>")
                           .arg(QString::fromStdString(shown.description).toHtmlEscaped(),
                                QString::fromStdString(shown.characteristic).toHtmlEscaped());
        if (kMax <= 0.0)
            text += tr("<br>k_p drawn up to %1 (automatic)").arg(numberText(m_kMaxUsed));
        m_loopError.clear();
        m_loopText->setText(text);
    } catch (const std::exception& error) {
        m_loopError = QString::fromUtf8(error.what());
        showLoopError();
        m_locus = {};
    }
    m_poleZero->setMass(m_controls->mass());
    m_controls->setSliderMaximum(m_kMaxUsed);
    updateGain();
    m_poleZero->redraw(true);
    m_locusPlot->resetView();
}

void RootLocusPanel::drawLocusDecoration(const height::HeightLoopConfig& c)
{
    const bool kit = c.loop == height::LoopKind::Kit;
    const bool delayed = kit && c.delay > 0.0;
    const bool exact = exactDelay();
    const height::LocusLoop plant = kit ? height::kitLocus(0.0, 1) : m_loopData;
    if (delayed && (exact || m_controls->exactOverlay())) {
        m_exactLoop = height::kitLocus(c.delay, 0);
        rlocus::DelayLocusOptions delayOptions;
        delayOptions.kMax = m_kMaxUsed;
        delayOptions.padeOrders = {};
        const rlocus::DelayLocus delayLocus = rlocus::delayRootLocus(
            m_exactLoop.num, m_exactLoop.den, m_exactLoop.delay, delayOptions);
        if (exact) {
            m_locusPlot->addBranches(locusCurves(delayLocus.branches), tr("locus, exact delay"));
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
    std::vector<std::complex<double>> special;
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
}

void RootLocusPanel::updateRequirements()
{
    const std::optional<double> overshoot = m_controls->overshootLimit();
    const std::optional<double> settling = m_controls->settlingLimit();
    std::optional<double> zeta;
    std::optional<double> sigma;
    if (overshoot)
        zeta = lti::dampingForOvershoot(*overshoot);
    if (settling)
        sigma = lti::realPartForSettlingTime(*settling);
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
    setKpValue(std::max(kMinPickedKp, roundToSignificant(gain.nearestK, kPickedKpDigits)));
    edited();
}

void RootLocusPanel::updateGain()
{
    if (m_locus.branches.empty())
        return;
    const height::HeightLoopConfig c = config();
    const QString shown =
        ExportDialog::fileNameFromParts({m_controls->loop(),
                                         exactDelay()    ? QStringLiteral("exact")
                                         : c.delay > 0.0 ? QStringLiteral("pade%1").arg(c.padeOrder)
                                                         : QString(),
                                         QStringLiteral("kp%1").arg(exactText(c.kp))});
    m_locusPlot->setExportName(QStringLiteral("root-locus-") + shown);
    m_stepPlot->setExportName(QStringLiteral("root-locus-step-") + shown);
    try {
        // The figures `ardrone-lab step` prints for this loop and gain, from the same function.
        height::LoopStepOptions options;
        options.exactDelay = exactDelay();
        options.withPeakError = false;
        m_step = height::loopStep(c, options);
        m_locusPlot->setMarkers(m_step.poles);
        setReadout(rootLocusReadout(m_step), false);
        m_readout->setToolTip(tr("The command line computes the same numbers: %1 --json")
                                  .arg(equivalentStepCommand(m_step)));
        drawStep(m_step);
        showCurrentOnPoleZeroMap(m_step);
    } catch (const std::exception& error) {
        m_step = {};
        setReadout(QString::fromUtf8(error.what()), true);
        m_poleZero->setCurrentLoop({}, {});
    }
}

void RootLocusPanel::drawStep(const height::LoopStep& step)
{
    const double duration =
        height::loopStepPlotWindow(step, kMinStepDuration, kMaxStepDuration) + step.config.delay;
    const lti::TimeResponse response = height::loopStepCurve(step, duration, kStepSamples);
    m_stepPlot->clearSeries();
    Series series;
    series.name = tr("k_p = %1").arg(exactText(step.config.kp));
    series.x = response.time;
    series.y = response.output;
    series.color = gainColor(m_stepPlot->theme(), step.config.kp);
    m_stepPlot->addSeries(series);
    m_stepPlot->clearOverlays();
    m_stepPlot->addHorizontalLine(1.0);
    m_stepPlot->resetView();
}

void RootLocusPanel::showCurrentOnPoleZeroMap(const height::LoopStep& step)
{
    const height::HeightLoopConfig& c = step.config;
    // With the exact delay: its dominant roots and the plant's zeros (e^(-s tau) has none).
    const height::PoleZeroMap current{step.poles, step.exactDelay ? step.open.num.roots()
                                                                  : step.closed.zeros()};
    height::PoleZeroEntry entry;
    entry.loop = c.loop;
    entry.kp = c.kp;
    entry.kd = c.loop == height::LoopKind::Kit ? 0.0 : m_controls->kdSetting();
    entry.padeOrder = c.padeOrder;
    entry.delay = c.delay;
    m_poleZero->setCurrentLoop(
        current, step.exactDelay
                     ? tr("now: kit, k_p = %1, exact delay (|s| ≤ %2)")
                           .arg(exactText(c.kp), numberText(step.exactRadius, 3))
                     : tr("now: %1").arg(QString::fromStdString(height::poleZeroLabel(entry))));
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
        entry.kd = m_controls->kdSetting();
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
    return height::poleZeroConfig(m_poleZero->entry(index), m_controls->mass());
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
