#pragma once
/// \file SISO transfer functions G = num/den, continuous (s) or discrete (z), with a delay.
///
/// Continuous: G(s) = num(s)/den(s) e^(-s delay). Discrete (sampleTime > 0):
/// G(z) = num(z)/den(z) z^(-delaySamples); `delay` must be 0 for a discrete system.
/// The struct is an aggregate: TransferFunction{{0.15, 5.15}, {1, 5.82, 0}} works; call
/// validate() (or makeTransferFunction) where user input enters.
#include "core/lti/polynomial.h"

#include <vector>

namespace ardrone::lti {

struct TransferFunction {
    Polynomial num{std::vector<double>{0.0}};
    Polynomial den{std::vector<double>{1.0}};
    double delay = 0.0;      ///< input/output delay [s], continuous systems only
    double sampleTime = 0.0; ///< 0 = continuous, else discrete with sample time Ts [s]
    int delaySamples = 0;    ///< discrete delay z^-k [samples]

    bool isContinuous() const { return sampleTime == 0.0; }
    bool isDiscrete() const { return sampleTime > 0.0; }
    /// deg num <= deg den.
    bool isProper() const { return num.degree() <= den.degree() || num.isZero(); }

    /// InputError naming the fault: zero denominator, negative/non-finite delay or sample time,
    /// negative delaySamples, a continuous delay on a discrete system.
    void validate() const;

    std::vector<Complex> poles() const;
    std::vector<Complex> zeros() const;
    /// G(0) (continuous) or G(1) (discrete), common factors s (resp. z-1) cancelled first;
    /// +-Inf for a free integrator, NaN never. The delay does not change it.
    double dcGain() const;
    /// G at s (continuous, with e^(-s delay)) or at z (discrete, with z^-delaySamples).
    Complex evaluate(Complex point) const;
    /// Frequency response G(j w) (continuous) or G(e^(j w Ts)) (discrete), w [rad/s].
    Complex frequencyResponse(double omega) const;

    /// k * G (num scaled).
    TransferFunction scaled(double gain) const;
};

/// Validated construction.
TransferFunction makeTransferFunction(const Polynomial& num, const Polynomial& den,
                                      double delay = 0.0, double sampleTime = 0.0);

/// a * b (delays add). InputError when the sample times differ.
TransferFunction series(const TransferFunction& a, const TransferFunction& b);
/// a + b. Equal delays are kept; different continuous delays are not rational ->
/// ComputationError (use Pade); different discrete delays are absorbed into the polynomials.
TransferFunction parallel(const TransferFunction& a, const TransferFunction& b);
/// forward / (1 - sign * forward * feedbackPath), sign = -1 for negative feedback.
/// A continuous delay anywhere in the loop makes the result non-rational: ComputationError
/// telling the user to replace the delay by pade(). Discrete delays become z powers.
TransferFunction feedback(const TransferFunction& forward, const TransferFunction& feedbackPath,
                          int sign = -1);
/// forward / (1 + forward), unity negative feedback.
TransferFunction feedback(const TransferFunction& forward);

/// Cancels zero/pole pairs with |z - p| <= tol * max(1, |p|) (conjugate pairs together); the
/// high-frequency gain num.leading/den.leading is kept. Unchanged if nothing cancels.
TransferFunction minimalRealization(const TransferFunction& tf, double tol = 1e-6);

/// For a discrete system, z^-delaySamples moved into the denominator (delaySamples = 0).
TransferFunction absorbDiscreteDelay(const TransferFunction& tf);

/// Natural frequency and damping ratio of a pole. Continuous: wn = |p|, zeta = -Re(p)/|p|.
/// Discrete (sampleTime > 0): of the equivalent s = ln(z)/Ts (as MATLAB's damp).
/// A pole at the origin has wn = 0 and zeta = -1 (MATLAB/Octave convention).
struct DampingInfo {
    Complex pole;
    double wn = 0.0;   ///< natural frequency [rad/s]
    double zeta = 0.0; ///< damping ratio [-]
};
std::vector<DampingInfo> damping(const std::vector<Complex>& poles, double sampleTime = 0.0);

/// A pole or zero as every view writes it: each part by formatNumber(part, significantDigits)
/// with a proper minus sign (U+2212), "−13.9 + 17.55j", the real part alone when
/// |Im z| <= 1e-9 |z| (root-finder noise); `pair` writes a conjugate pair once, "−13.9 ± 17.55j".
std::string formatComplex(Complex z, int significantDigits, bool pair = false);

} // namespace ardrone::lti
