#pragma once
/// \file A linear plant behind a limited input gain, the shape of every grey-box plant of the
/// identification and of the drone's identified vertical-speed loop:
///
///   u = min(max(gain w, -limit), limit),   x' = A x + B u,   h = C x,
///
/// w the (saturated, delayed) vertical-speed command [-1, 1], u the speed the onboard loop is
/// asked for [m/s] (limit: the firmware's own climb-speed limit; infinite: none), (A, B, C) the
/// unit-gain velocity loop followed by the integrator to the height. Advanced exactly over each
/// step with w held (zero-order hold: x = e^(A h) x + int_0^h e^(A s) ds B u), so that the
/// limited plant needs no finer step than its input changes.
#include "core/lti/polynomial.h"
#include "core/sim/hover_simulation.h"

#include <limits>
#include <memory>
#include <string>

namespace ardrone::sim {

struct LimitedLinearPlant {
    LinearPlant linear;                                     ///< from u [m/s] to h [m]
    double gain = 1.0;                                      ///< u per unit command
    double limit = std::numeric_limits<double>::infinity(); ///< |u| <= limit [m/s]
};

/// The plant advanced step by step (SteppedPlant), from rest at a height.
class LimitedLinearSteppedPlant : public SteppedPlant {
public:
    /// InputError for a plant without an integrator to rest on, non-finite matrices or a
    /// gain or limit that is not > 0.
    explicit LimitedLinearSteppedPlant(LimitedLinearPlant plant);
    void reset(double height) override;
    double height() const override;
    void advance(double command, double step) override;
    std::unique_ptr<SteppedPlant> clone() const override;

    /// The speed asked of the onboard loop for `command`: clamp(gain command, +-limit).
    double input(double command) const;

private:
    LimitedLinearPlant m_plant;
    Eigen::VectorXd m_state;
    Eigen::VectorXd m_rest; ///< the state at rest at 1 m (scaled by reset's height)
    double m_cachedStep = -1.0;
    Eigen::MatrixXd m_phi;
    Eigen::VectorXd m_gamma;
};

/// As a HoverPlant: linear (the gain folded into B) when the limit is infinite, else stepped.
HoverPlant hoverPlant(const LimitedLinearPlant& plant, std::string description);

/// The velocity loop V(s) = gain num(s)/den(s) followed by the integrator to the height, h = V/s
/// u, in the controllable companion form of num / (den s) (the output does not depend on the
/// realization; the integrator is its rest mode). InputError for num of degree >= deg den + 1.
LimitedLinearPlant integratedVelocityLoop(const lti::Polynomial& num, const lti::Polynomial& den,
                                          double gain, double limit);

} // namespace ardrone::sim
