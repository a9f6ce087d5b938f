#pragma once
/// \file The emulated drone's vertical dynamics: the one place that advances the height from the
/// gaz command (the emulator's phases, take-off law, landing and free fall stay in
/// DroneEmulator). Today the kit's identified ssH (devkit.md), from gaz, the onboard
/// vertical-speed reference, to the height:
///     x' = A x + B u,  h = C x,   u = gaz in [-1, 1]
/// advanced exactly (zero-order hold) in fixed steps. Another model (an identified one with
/// altimeter noise) replaces this class alone.
#include <Eigen/Dense>

namespace ardrone::emulator {

class VerticalPlant {
public:
    /// `step`: the fixed integration step [s] (> 0, checked by the emulator).
    explicit VerticalPlant(double step);

    /// On the ground at rest: h = 0, dh/dt = 0.
    void reset();
    /// Advances by `h` [s] (at most the step) under `gaz`; a shorter step (the last one before
    /// a given time) uses the explicit midpoint rule, accurate enough for h < step.
    void advance(double gaz, double h);

    double height() const { return m_c * m_x; }      ///< [m]
    double climbRate() const { return m_climbRate; } ///< dh/dt [m/s]
    double step() const { return m_step; }           ///< [s]

private:
    double m_step;
    Eigen::Matrix2d m_phi;   ///< e^{A step}
    Eigen::Vector2d m_gamma; ///< int_0^step e^{A s} ds B
    Eigen::Matrix2d m_a;
    Eigen::Vector2d m_b;
    Eigen::RowVector2d m_c;
    Eigen::Vector2d m_x = Eigen::Vector2d::Zero();
    double m_climbRate = 0.0;
};

} // namespace ardrone::emulator
