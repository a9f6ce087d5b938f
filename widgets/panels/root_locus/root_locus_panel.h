#pragma once
/// \file Root-locus panel (handout 2.11, 3.2): the locus of a height loop in k_p, clicked or
/// dragged to set the gain, the closed-loop poles and the step response at that gain, the
/// damping / natural-frequency grid, requirement regions, breakaways and asymptotes, and for the
/// kit loop the Pade order with the exact-delay locus overlaid. Beside them a closed-loop
/// pole-zero map: the current loop live, plus loops the user adds at their gains, overlaid.
#include "core/height/height_loops.h"
#include "core/height/loop_step.h"
#include "core/rlocus/root_locus.h"
#include "core/workspace/workspace.h"

#include <QWidget>

#include <complex>

class QLabel;

namespace ardrone::widgets {

class PlotWidget;
class PoleZeroMapBox;
class RootLocusControls;
class RootLocusPlot;

class RootLocusPanel : public QWidget {
    Q_OBJECT
public:
    explicit RootLocusPanel(QWidget* parent = nullptr);

    double kp() const;
    void setKp(double kp);
    /// "scheme1", "scheme2" or "kit".
    void setLoop(const QString& name);
    void setMass(double mass); ///< m [kg] of the schemes (from the Model panel; not a user edit)
    /// 1..10, or 0 = the exact delay.
    void setPadeOrder(int order);
    /// k_d of the schemes as Height control holds it (0: the default m * 5.82); no userEdited.
    void setKdSetting(double kd);
    double kdSetting() const;

    /// Every setting of the panel (mass excepted: it belongs to the Model panel).
    io::RootLocusWorkspace workspaceState() const;
    /// Applies every field (bad pole-zero entries are left out and named in the panel), rebuilds
    /// the locus and redraws; does not emit userEdited.
    void restoreWorkspaceState(const io::RootLocusWorkspace& state);

    /// Overlays the current loop at the current gain on the pole-zero map (false in exact-delay
    /// mode, which has no finite pole set).
    bool addCurrentToPoleZeroMap();
    /// Overlays one "loop:kp[...]" entry (see core/height/pole_zero_map.h); false and the
    /// message naming the entry for a bad one.
    bool addPoleZeroEntry(const QString& entry, QString* error = nullptr);
    void removePoleZeroEntry(int index);
    void clearPoleZeroMap();
    /// The overlaid entries in their text form.
    QStringList poleZeroEntries() const;
    /// The closed-loop configuration an overlaid entry is drawn for (mass of the panel).
    height::HeightLoopConfig poleZeroEntryConfig(int index) const;

    RootLocusPlot* locusPlot() const { return m_locusPlot; }
    PlotWidget* stepPlot() const { return m_stepPlot; }
    RootLocusPlot* poleZeroPlot() const { return m_poleZeroPlot; }
    const rlocus::RootLocus& locus() const { return m_locus; }
    /// The figures at the current gain (closed-loop poles, step characteristics), as shown.
    QString readoutText() const;
    /// What the readout and the step plot were computed from (core/height/loop_step.h).
    const height::LoopStep& currentStep() const { return m_step; }
    /// The inline message of the pole-zero box (last refused entry), empty when none.
    QString poleZeroMessage() const;

public slots:
    /// The gain of the locus point nearest to s (from the core's gainAt).
    void pickPoint(std::complex<double> s, bool finished);

signals:
    void kpChanged(double kp);
    /// The user set k_d here (0: the default): Height control takes it (one k_d, two panels).
    void kdEdited(double kd);
    /// After every edit the user makes in the panel (not after restoreWorkspaceState or setMass).
    void userEdited();

protected:
    void changeEvent(QEvent* event) override;

private:
    void showLoopError();
    QWidget* buildControls(QWidget* parent);
    QWidget* buildPlots(QWidget* parent);
    void connectControls();
    height::HeightLoopConfig config() const;
    bool exactDelay() const;
    void rebuildLocus();
    /// The special points (breakaways, crossings) and the default view; the exact-delay locus.
    void drawLocusDecoration(const height::HeightLoopConfig& c);
    void updateGain();
    void drawStep(const height::LoopStep& step);
    void showCurrentOnPoleZeroMap(const height::LoopStep& step);
    void updateRequirements();
    void setKpValue(double kp);
    void edited();
    void setReadout(const QString& text, bool error);

    RootLocusControls* m_controls = nullptr;
    QLabel* m_readout = nullptr;
    QLabel* m_loopText = nullptr;
    PoleZeroMapBox* m_poleZero = nullptr;
    RootLocusPlot* m_locusPlot = nullptr;
    PlotWidget* m_stepPlot = nullptr;
    RootLocusPlot* m_poleZeroPlot = nullptr;
    rlocus::RootLocus m_locus;
    height::LocusLoop m_loopData;
    height::LocusLoop m_exactLoop; ///< kit with the exact delay (exact mode and overlay)
    height::LoopStep m_step;       ///< at the current gain
    double m_kMaxUsed = 10.0;      ///< the k_max the locus was drawn to (automatic resolved)
    bool m_readoutError = false;
    QString m_loopError;  ///< the loop's error shown in m_loopText (empty: none)
    bool m_quiet = false; ///< programmatic change: no userEdited
};

} // namespace ardrone::widgets
