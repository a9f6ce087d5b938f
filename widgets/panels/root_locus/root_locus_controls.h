#pragma once
/// \file The control column of the Root locus panel: the loop (scheme 1, scheme 2, kit), k_d and
/// m of the schemes, the kit's delay and its Pade order or the exact delay, the largest gain
/// drawn, the gain k_p (typed exactly, or on a logarithmic slider), the design requirements and
/// the grid. It holds what the user set and says when it changed; the panel computes.
#include "core/workspace/workspace.h"

#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;

namespace ardrone::widgets {

class LogScaleSlider;
class NumberSpinBox;

class RootLocusControls : public QWidget {
    Q_OBJECT
public:
    explicit RootLocusControls(QWidget* parent = nullptr);

    QString loop() const; ///< "scheme1", "scheme2", "kit"
    bool isKit() const;
    /// k_d [N s/m] as set: 0 = the default m * 5.82.
    double kdSetting() const;
    double mass() const;
    double delay() const;    ///< tau [s], kit
    int padeOrder() const;   ///< 1..10, 0 = exact
    bool exactDelay() const; ///< kit, tau > 0, exact
    bool exactOverlay() const;
    double kMaxSetting() const;                   ///< 0 = automatic
    double kp() const;                            ///< exactly as typed, picked or slid
    std::optional<double> overshootLimit() const; ///< [%], when the requirement is on
    std::optional<double> settlingLimit() const;  ///< [s], when the requirement is on
    bool grid() const;

    /// Programmatic settings (no signal).
    void setLoop(const QString& name);
    void setMass(double mass);
    void setPadeOrder(int order);
    /// k_d as Height control holds it (0: the default), shown as shared.
    void setKdSetting(double kd);
    /// Shows `kp` in the box and on the slider (no signal).
    void setKp(double kp);
    /// The slider spans 0.001 .. kMax (the k_max the locus was drawn to).
    void setSliderMaximum(double kMax);
    /// Enables what applies to the loop shown.
    void updateEnabled();

    void writeTo(io::RootLocusWorkspace& state) const;
    /// Every field of `state` it holds (no signal).
    void readFrom(const io::RootLocusWorkspace& state);

signals:
    /// The loop, k_d, m, delay, Pade order, overlay or k_max changed: the locus is drawn again.
    void loopEdited();
    /// The user set k_p (typed, slid); the value is exact.
    void kpEdited(double kp);
    /// The user set k_d (0: the default): Height control takes it too.
    void kdEdited(double kd);
    void requirementsEdited();
    void gridEdited(bool on);

private:
    QGroupBox* buildLoopBox();
    QGroupBox* buildGainBox();
    QGroupBox* buildRequirementsBox();
    void nameControls();
    void connectControls();
    void syncSlider();

    QComboBox* m_loop = nullptr;
    NumberSpinBox* m_kd = nullptr;
    QLabel* m_kdShared = nullptr;
    NumberSpinBox* m_mass = nullptr;
    NumberSpinBox* m_delay = nullptr;
    QComboBox* m_pade = nullptr;
    QCheckBox* m_exactOverlay = nullptr;
    NumberSpinBox* m_kMax = nullptr;
    NumberSpinBox* m_kpBox = nullptr;
    QLabel* m_kpWhose = nullptr;
    LogScaleSlider* m_kpSlider = nullptr;
    QCheckBox* m_overshootOn = nullptr;
    NumberSpinBox* m_overshoot = nullptr;
    QCheckBox* m_settlingOn = nullptr;
    NumberSpinBox* m_settling = nullptr;
    QCheckBox* m_grid = nullptr;
    double m_kpValue = 1.0; ///< exact
    double m_sliderMaximum = 10.0;
    bool m_syncing = false;
};

} // namespace ardrone::widgets
