#include "core/height/height_control.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/model/parameters.h"
#include "core/sim/hover_simulation.h"

#include <cmath>
#include <sstream>

namespace ardrone::height {

namespace {

constexpr double kPi = 3.14159265358979323846;

void validateAll(double kp, double kd, double mass)
{
    validateGain(kp, "k_p");
    validateGain(kd, "k_d");
    validateGain(mass, "m");
}

double overshootOfPair(double zeta)
{
    if (!(zeta < 1.0))
        return 0.0;
    return 100.0 * std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
}

SchemeFigures figures(const std::string& name, const SymbolicTransferFunction& symbolic,
                      const lti::TransferFunction& closedLoop, double wn, double zeta,
                      const std::string& wnText, const std::string& zetaText)
{
    SchemeFigures f;
    f.name = name;
    f.symbolic = symbolic;
    f.closedLoop = closedLoop;
    f.poles = closedLoop.poles();
    f.zeros = closedLoop.zeros();
    f.dcGain = closedLoop.dcGain();
    f.naturalFrequency = wn;
    f.dampingRatio = zeta;
    f.naturalFrequencyText = wnText;
    f.dampingRatioText = zetaText;
    f.polePairOvershootPercent = overshootOfPair(zeta);
    return f;
}

} // namespace

double defaultMass()
{
    return model::defaultParameters().mass;
}

double defaultInnerGain(double mass)
{
    validateGain(mass, "m");
    // One default k_d for every view: the scheme 1 matched to ssH (k_d/m = -A(0,0) of ssH).
    return mass * sim::matchedScheme1().kdOverMass;
}

void validateGain(double value, const std::string& field)
{
    if (!(std::isfinite(value) && value > 0.0)) {
        std::ostringstream text;
        text << field << " must be a finite number > 0 (got " << formatNumber(value) << ")";
        throw InputError(text.str());
    }
}

lti::TransferFunction scheme1InnerLoop(double kd, double mass)
{
    validateGain(kd, "k_d");
    validateGain(mass, "m");
    return lti::makeTransferFunction(lti::Polynomial({kd}), lti::Polynomial({mass, kd}));
}

lti::TransferFunction scheme1OpenLoop(double kp, double kd, double mass)
{
    validateAll(kp, kd, mass);
    return lti::makeTransferFunction(lti::Polynomial({kp * kd}), lti::Polynomial({mass, kd, 0.0}));
}

lti::TransferFunction scheme1ClosedLoop(double kp, double kd, double mass)
{
    validateAll(kp, kd, mass);
    return lti::makeTransferFunction(lti::Polynomial({kp * kd}),
                                     lti::Polynomial({mass, kd, kp * kd}));
}

lti::TransferFunction scheme2OpenLoop(double kp, double kd, double mass)
{
    validateAll(kp, kd, mass);
    return lti::makeTransferFunction(lti::Polynomial({kd, kp}), lti::Polynomial({mass, 0.0, 0.0}));
}

lti::TransferFunction scheme2ClosedLoop(double kp, double kd, double mass)
{
    validateAll(kp, kd, mass);
    return lti::makeTransferFunction(lti::Polynomial({kd, kp}), lti::Polynomial({mass, kd, kp}));
}

SymbolicTransferFunction scheme1InnerLoopSymbolic()
{
    return {"k_d", "m s + k_d"};
}
SymbolicTransferFunction scheme1OpenLoopSymbolic()
{
    return {"k_p k_d", "s (m s + k_d)"};
}
SymbolicTransferFunction scheme1ClosedLoopSymbolic()
{
    return {"k_p k_d", "m s^2 + k_d s + k_p k_d"};
}
SymbolicTransferFunction scheme2OpenLoopSymbolic()
{
    return {"k_d s + k_p", "m s^2"};
}
SymbolicTransferFunction scheme2ClosedLoopSymbolic()
{
    return {"k_d s + k_p", "m s^2 + k_d s + k_p"};
}

SchemeComparison compareSchemes(double kp, double kd, double mass)
{
    validateAll(kp, kd, mass);
    SchemeComparison c;
    const double wn1 = std::sqrt(kp * kd / mass);
    const double zeta1 = 0.5 * std::sqrt(kd / (mass * kp));
    const double wn2 = std::sqrt(kp / mass);
    const double zeta2 = kd / (2.0 * std::sqrt(mass * kp));
    c.scheme1 = figures("scheme1", scheme1ClosedLoopSymbolic(), scheme1ClosedLoop(kp, kd, mass),
                        wn1, zeta1, "sqrt(k_p k_d / m)", "(1/2) sqrt(k_d / (m k_p))");
    c.scheme2 = figures("scheme2", scheme2ClosedLoopSymbolic(), scheme2ClosedLoop(kp, kd, mass),
                        wn2, zeta2, "sqrt(k_p / m)", "k_d / (2 sqrt(m k_p))");
    c.innerLoopBandwidth = kd / mass;
    c.scheme2Zero = -kp / kd;
    c.equivalentScheme2Kp = kp * kd;
    c.scheme1CriticalKp = kd / (4.0 * mass);
    c.scheme2CriticalKp = kd * kd / (4.0 * mass);
    // Prose: the 4 significant digits the panel's and the report's figures show beside it.
    constexpr int kNoteDigits = 4;
    c.notes = {
        "both closed loops have DC gain 1 (no steady-state error to a step: the plant has an "
        "integrator)",
        "scheme 1 has no finite zero; scheme 2 has the zero s = -k_p/k_d = " +
            formatNumber(c.scheme2Zero, kNoteDigits) +
            " rad/s, which adds overshoot and speeds up the rise",
        "scheme 1 feeds back the measured vertical speed (inner loop of bandwidth k_d/m = " +
            formatNumber(c.innerLoopBandwidth, kNoteDigits) +
            " rad/s), so a step in h_ref is not differentiated; scheme 2 differentiates the error "
            "(a step in h_ref gives an impulse in the command)",
        "scheme 1: w_n = sqrt(k_p k_d/m), zeta = (1/2) sqrt(k_d/(m k_p)): raising k_p speeds the "
        "loop up and lowers the damping; scheme 2: w_n = sqrt(k_p/m), zeta = k_d/(2 sqrt(m k_p))",
        "the characteristic polynomials coincide for k_p(scheme 2) = k_p k_d(scheme 1) = " +
            formatNumber(c.equivalentScheme2Kp, kNoteDigits),
    };
    return c;
}

std::string gainName(VariedGain gain)
{
    return gain == VariedGain::Kp ? "kp" : "kd";
}

/// A loop 1 + k N(s)/D(s) = 0 in the gain `varied`, the other gain fixed at `fixedGain`.
static LocusLoop locusLoop(lti::Polynomial num, lti::Polynomial den, VariedGain varied,
                           double fixedGain, std::string description, std::string characteristic)
{
    LocusLoop loop;
    loop.num = std::move(num);
    loop.den = std::move(den);
    loop.gain = varied;
    loop.fixedGain = fixedGain;
    loop.description = std::move(description);
    loop.characteristic = std::move(characteristic);
    return loop;
}

LocusLoop scheme1LocusInKp(double kd, double mass)
{
    validateGain(kd, "k_d");
    validateGain(mass, "m");
    return locusLoop(lti::Polynomial({kd}), lti::Polynomial({mass, kd, 0.0}), VariedGain::Kp, kd,
                     "scheme 1 (Fig. 2), root locus in k_p for fixed k_d",
                     "1 + k_p k_d / (s (m s + k_d)) = 0");
}

LocusLoop scheme1LocusInKd(double kp, double mass)
{
    validateGain(kp, "k_p");
    validateGain(mass, "m");
    return locusLoop(lti::Polynomial({1.0, kp}), lti::Polynomial({mass, 0.0, 0.0}), VariedGain::Kd,
                     kp, "scheme 1 (Fig. 2), root locus in k_d for fixed k_p",
                     "1 + k_d (s + k_p) / (m s^2) = 0");
}

LocusLoop scheme2LocusInKp(double kd, double mass)
{
    validateGain(kd, "k_d");
    validateGain(mass, "m");
    return locusLoop(lti::Polynomial({1.0}), lti::Polynomial({mass, kd, 0.0}), VariedGain::Kp, kd,
                     "scheme 2 (Fig. 3), root locus in k_p for fixed k_d",
                     "1 + k_p / (s (m s + k_d)) = 0");
}

LocusLoop scheme2LocusInKd(double kp, double mass)
{
    validateGain(kp, "k_p");
    validateGain(mass, "m");
    return locusLoop(lti::Polynomial({1.0, 0.0}), lti::Polynomial({mass, 0.0, kp}), VariedGain::Kd,
                     kp, "scheme 2 (Fig. 3), root locus in k_d for fixed k_p",
                     "1 + k_d s / (m s^2 + k_p) = 0");
}

AnalyticBreakaway scheme1Breakaway(double kd, double mass)
{
    validateGain(kd, "k_d");
    validateGain(mass, "m");
    return {-kd / (2.0 * mass), kd / (4.0 * mass)};
}

} // namespace ardrone::height
