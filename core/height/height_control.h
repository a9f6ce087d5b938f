#pragma once
/// \file Height control schemes of handout 2.10-2.11 (h = -z, plant m h'' = u):
///
/// Scheme 1 (Fig. 2): outer gain k_p on h_ref - h, inner velocity loop k_d on (k_p e - h'),
/// plant 1/(m s) -> h', then 1/s -> h.
///   inner loop   h'/v  = k_d / (m s + k_d)                (bandwidth k_d/m rad/s)
///   open loop    L1(s) = k_p k_d / (s (m s + k_d))
///   closed loop  h/h_ref = k_p k_d / (m s^2 + k_d s + k_p k_d)
///   w_n = sqrt(k_p k_d / m), zeta = (1/2) sqrt(k_d / (m k_p))
/// Scheme 2 (Fig. 3): PD (k_p + k_d s) on the error, plant 1/(m s^2).
///   open loop    L2(s) = (k_d s + k_p) / (m s^2)
///   closed loop  h/h_ref = (k_d s + k_p) / (m s^2 + k_d s + k_p)     (zero at -k_p/k_d)
///   w_n = sqrt(k_p / m), zeta = k_d / (2 sqrt(m k_p))
/// Both have unit DC gain. Scheme 2 equals scheme 1's poles for k_p2 = k_p1 k_d but adds the
/// zero -k_p/k_d (more overshoot, faster rise); scheme 1 differentiates nothing (it feeds back
/// the measured h' instead of the derivative of the error), so a step in h_ref is not
/// differentiated.
///
/// Root loci (characteristic equation D(s) + k N(s) = 0 in the varied gain k):
///   scheme 1 in k_p (k_d fixed): N = k_d,     D = m s^2 + k_d s  -> breakaway s = -k_d/(2m) at
///                                                                    k_p = k_d/(4m)
///   scheme 1 in k_d (k_p fixed): N = s + k_p, D = m s^2         -> break-in s = -2 k_p at
///                                                                    k_d = 4 m k_p
///   scheme 2 in k_p (k_d fixed): N = 1,       D = m s^2 + k_d s  -> breakaway at k_p = k_d^2/(4m)
///   scheme 2 in k_d (k_p fixed): N = s,       D = m s^2 + k_p
#include "core/lti/transfer_function.h"

#include <string>
#include <vector>

namespace ardrone::height {

using Complex = std::complex<double>;

/// ssH's lag pole 5.81998 1/s as devkit.md rounds it; the default k_d/m of scheme 1 is its
/// exact value -A(0,0) = 5.81998045 of ssH (defaultInnerGain).
constexpr double kDefaultInnerBandwidth = 5.81998; // [rad/s]

/// m of the model's default parameter file (data/ardrone2-indoor-hull.json) [kg].
double defaultMass();
/// m * 5.81998045 [N s/m]: m sim::matchedScheme1().kdOverMass, as `simulate` and Experiments.
double defaultInnerGain(double mass);

/// InputError naming the field ("k_p", "k_d" or "m") unless finite and > 0.
void validateGain(double value, const std::string& field);

/// A transfer function as text in the symbols k_p, k_d, m and s.
struct SymbolicTransferFunction {
    std::string num, den;
    std::string text() const { return "(" + num + ") / (" + den + ")"; }
};

lti::TransferFunction scheme1InnerLoop(double kd, double mass);
lti::TransferFunction scheme1OpenLoop(double kp, double kd, double mass);
lti::TransferFunction scheme1ClosedLoop(double kp, double kd, double mass);
lti::TransferFunction scheme2OpenLoop(double kp, double kd, double mass);
lti::TransferFunction scheme2ClosedLoop(double kp, double kd, double mass);

SymbolicTransferFunction scheme1InnerLoopSymbolic();
SymbolicTransferFunction scheme1OpenLoopSymbolic();
SymbolicTransferFunction scheme1ClosedLoopSymbolic();
SymbolicTransferFunction scheme2OpenLoopSymbolic();
SymbolicTransferFunction scheme2ClosedLoopSymbolic();

/// Closed-loop figures of one scheme at given gains.
struct SchemeFigures {
    std::string name;                  ///< "scheme1" / "scheme2"
    SymbolicTransferFunction symbolic; ///< h/h_ref
    lti::TransferFunction closedLoop;  ///< h/h_ref in numbers
    std::vector<Complex> poles, zeros;
    double dcGain = 0.0;
    double naturalFrequency = 0.0;    ///< w_n [rad/s]
    double dampingRatio = 0.0;        ///< zeta [-]
    std::string naturalFrequencyText; ///< w_n in symbols
    std::string dampingRatioText;     ///< zeta in symbols
    /// Overshoot of the pole pair alone, 100 exp(-zeta pi / sqrt(1 - zeta^2)) (0 if zeta >= 1) [%].
    double polePairOvershootPercent = 0.0;
};

/// Where the two schemes differ, at given gains.
struct SchemeComparison {
    SchemeFigures scheme1, scheme2;
    double innerLoopBandwidth = 0.0; ///< scheme 1: k_d/m [rad/s], the inner loop's pole -k_d/m
    double scheme2Zero = 0.0;        ///< -k_p/k_d [rad/s]
    /// k_p of scheme 2 with the same poles as scheme 1 at these gains: k_p k_d.
    double equivalentScheme2Kp = 0.0;
    /// Critical damping (zeta = 1): scheme 1 at k_p = k_d/(4m), scheme 2 at k_p = k_d^2/(4m).
    double scheme1CriticalKp = 0.0, scheme2CriticalKp = 0.0;
    std::vector<std::string> notes; ///< the differences in words
};

SchemeComparison compareSchemes(double kp, double kd, double mass);

/// Which gain a locus varies.
enum class VariedGain { Kp, Kd };
std::string gainName(VariedGain gain); ///< "kp" / "kd"

/// A loop for the root locus: D(s) + k N(s) e^(-s delay) = 0 in the varied gain k.
struct LocusLoop {
    lti::Polynomial num, den;
    double delay = 0.0; ///< [s], exact (0 = none)
    VariedGain gain = VariedGain::Kp;
    double fixedGain = 0.0; ///< the other gain (k_d or k_p); 0 when there is none (kit)
    std::string description;
    std::string characteristic; ///< "1 + k_p k_d / (s (m s + k_d)) = 0" etc.
};

LocusLoop scheme1LocusInKp(double kd, double mass);
LocusLoop scheme1LocusInKd(double kp, double mass);
LocusLoop scheme2LocusInKp(double kd, double mass);
LocusLoop scheme2LocusInKd(double kp, double mass);

/// The analytic breakaway of scheme 1 in k_p: s = -k_d/(2m), k_p = k_d/(4m).
struct AnalyticBreakaway {
    double point = 0.0; ///< [rad/s] on the real axis
    double gain = 0.0;
};
AnalyticBreakaway scheme1Breakaway(double kd, double mass);

} // namespace ardrone::height
