#include "core/rlocus/delay_locus.h"

#include "core/common/error.h"
#include "core/lti/pade.h"
#include "core/rlocus/locus_math.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ardrone::rlocus {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxPadeOrder = 10;
/// Largest phase change between two scan points [rad] (a crossing is one per 2 pi).
constexpr double kMaxPhaseStep = kPi / 4.0;
constexpr int kMaxNewtonIterations = 50;
/// Phase evaluations of one imaginary-axis scan (about 0.5 s of work).
constexpr long kMaxScanSteps = 4000000;
/// The stability limit is sought over this many phase wraps of the delay beyond the features.
constexpr int kLimitWraps = 16;

void validateDelay(const lti::Polynomial& num, const lti::Polynomial& den, double delay)
{
    if (!(std::isfinite(delay) && delay > 0.0)) {
        std::ostringstream text;
        text << "delay root locus: the delay must be a finite number > 0 s (got " << delay << ")";
        throw InputError(text.str());
    }
    validateLoopPolynomials(num, den, "delay root locus");
}

void validateOrder(int order, const std::string& what)
{
    if (order < 1 || order > kMaxPadeOrder)
        throw InputError("delay root locus: " + what + " must be 1.." +
                         std::to_string(kMaxPadeOrder) + " (got " + std::to_string(order) + ")");
}

/// Angle of (j w - r), continuous in w for a fixed root r off the imaginary axis.
double factorAngle(double w, Complex r)
{
    if (r.real() < 0.0)
        return std::atan2(w - r.imag(), -r.real()); // (-pi/2, pi/2)
    if (r.real() > 0.0)
        return kPi - std::atan2(w - r.imag(), r.real()); // (pi/2, 3 pi/2)
    return w >= r.imag() ? kPi / 2.0 : -kPi / 2.0;
}

/// Unwrapped arg( Ns(jw) e^(-jw tau) / D(jw) ) for w > 0.
struct PhaseFunction {
    std::vector<Complex> zeros, poles;
    double offset = 0.0; ///< arg of the leading-coefficient ratio (0 or pi)
    double tau = 0.0;
    double operator()(double w) const
    {
        double phase = offset - w * tau;
        for (const Complex& z : zeros)
            phase += factorAngle(w, z);
        for (const Complex& p : poles)
            phase -= factorAngle(w, p);
        return phase;
    }
};

/// Newton on F(w, k) = D(jw) + k Ns(jw) e^(-jw tau) = 0 in the two real unknowns.
bool polishDelayCrossing(const lti::Polynomial& den, const lti::Polynomial& ns, double tau,
                         double& w, double& k)
{
    for (int it = 0; it < kMaxNewtonIterations; ++it) {
        const Complex s(0.0, w);
        Complex dv, dd, nv, nd;
        den.evaluateWithDerivative(s, dv, dd);
        ns.evaluateWithDerivative(s, nv, nd);
        const Complex e = std::polar(1.0, -w * tau);
        const Complex f = dv + k * nv * e;
        const Complex fs = dd + k * (nd - tau * nv) * e; // df/ds
        const Complex fw = fs * Complex(0.0, 1.0);
        const NewtonStep step = newtonStepTk(f, fw, nv * e, w, k);
        if (step != NewtonStep::Moved)
            return step == NewtonStep::Converged;
    }
    const Complex s(0.0, w);
    const Complex e = std::polar(1.0, -w * tau);
    const double size = std::abs(den(s)) + std::abs(k) * std::abs(ns(s));
    return std::abs(den(s) + k * ns(s) * e) <= 1e-10 * std::max(size, 1e-300);
}

double featureScale(const std::vector<Complex>& zeros, const std::vector<Complex>& poles,
                    double tau)
{
    double scale = 1.0 / tau;
    for (const Complex& z : zeros)
        scale = std::max(scale, std::abs(z));
    for (const Complex& p : poles)
        scale = std::max(scale, std::abs(p));
    return scale;
}

/// Crossings with k <= kMax for 0 <= w <= wEnd, at most maxCount, sorted by w.
std::vector<Crossing> scanCrossings(const lti::Polynomial& num, const lti::Polynomial& den,
                                    double tau, double kMax, LocusSign sign, int maxCount,
                                    double wEnd)
{
    const lti::Polynomial ns = sign == LocusSign::Positive ? num : -num;
    PhaseFunction phase;
    phase.zeros = ns.degree() > 0 ? ns.roots() : std::vector<Complex>{};
    phase.poles = den.degree() > 0 ? den.roots() : std::vector<Complex>{};
    phase.offset = (ns.leading() / den.leading()) < 0.0 ? kPi : 0.0;
    phase.tau = tau;
    const double scale = featureScale(phase.zeros, phase.poles, tau);
    std::vector<Crossing> result;
    auto accept = [&](double w, double k) {
        if (!(k > 0.0) || k > kMax * (1.0 + 1e-12))
            return;
        for (const Crossing& c : result)
            if (std::abs(c.omega - w) <= 1e-9 * (1.0 + w))
                return;
        result.push_back(Crossing{k, w, 0.0, Complex(0.0, w)});
    };
    // w = 0: D(0) + k Ns(0) = 0.
    if (ns(0.0) != 0.0)
        accept(0.0, -den(0.0) / ns(0.0));

    // target phases: pi + 2 pi q
    auto level = [](double phi) { return std::floor((phi - kPi) / (2.0 * kPi)); };
    double w = 1e-9 * scale;
    double phi = phase(w);
    double step = 1e-3 * scale;
    const double maxStep = std::min(scale, kMaxPhaseStep / tau);
    for (long evaluations = 0; w < wEnd && static_cast<int>(result.size()) < maxCount;
         ++evaluations) {
        if (evaluations == kMaxScanSteps) {
            std::ostringstream text;
            text << "delay root locus: the imaginary-axis scan up to " << wEnd
                 << " rad/s needs more than " << kMaxScanSteps << " steps (delay " << tau
                 << " s, k_max " << kMax << "); use a delay nearer the loop's time scale "
                 << "or a smaller k_max";
            throw ComputationError(text.str());
        }
        step = std::min({step, wEnd - w, maxStep});
        const double wNext = w + step;
        const double phiNext = phase(wNext);
        if (std::abs(phiNext - phi) > kMaxPhaseStep && step > 1e-13 * (1.0 + w)) {
            step *= 0.5;
            continue;
        }
        const double q0 = level(phi), q1 = level(phiNext);
        if (q0 != q1) {
            const double target = kPi + 2.0 * kPi * std::max(q0, q1);
            double a = w, b = wNext;
            const double fa = phi - target;
            for (int it = 0; it < 200 && b - a > 4e-16 * b; ++it) {
                const double mid = 0.5 * (a + b);
                const double fm = phase(mid) - target;
                if ((fm < 0.0) == (fa < 0.0))
                    a = mid;
                else
                    b = mid;
            }
            double wc = 0.5 * (a + b);
            const Complex s(0.0, wc);
            double k = std::abs(den(s)) / std::abs(ns(s));
            double wp = wc, kp = k;
            if (polishDelayCrossing(den, ns, tau, wp, kp) &&
                std::abs(wp - wc) <= 1e-6 * (1.0 + wc) && kp > 0.0) {
                wc = wp;
                k = kp;
            }
            accept(wc, k);
        }
        w = wNext;
        phi = phiNext;
        step *= 1.5;
    }
    return result;
}

} // namespace

bool refineDelayRoot(const lti::Polynomial& num, const lti::Polynomial& den, double delay, double k,
                     LocusSign sign, Complex& root)
{
    const lti::Polynomial ns = sign == LocusSign::Positive ? num : -num;
    Complex s = root;
    for (int it = 0; it < kMaxNewtonIterations; ++it) {
        Complex dv, dd, nv, nd;
        den.evaluateWithDerivative(s, dv, dd);
        ns.evaluateWithDerivative(s, nv, nd);
        const Complex e = std::exp(-s * delay);
        const Complex f = dv + k * nv * e;
        const Complex fs = dd + k * (nd - delay * nv) * e;
        if (!std::isfinite(std::abs(f)) || std::abs(fs) == 0.0)
            return false;
        const Complex step = f / fs;
        s -= step;
        if (!std::isfinite(s.real()) || !std::isfinite(s.imag()))
            return false;
        if (std::abs(step) <= 1e-14 * (1.0 + std::abs(s))) {
            root = s;
            return true;
        }
    }
    // Accept a limit cycle at rounding level.
    const Complex e = std::exp(-s * delay);
    double size = 0.0, nsize = 0.0;
    for (double c : den.coefficients())
        size = size * std::abs(s) + std::abs(c);
    for (double c : ns.coefficients())
        nsize = nsize * std::abs(s) + std::abs(c);
    size += std::abs(k) * std::abs(e) * nsize;
    if (std::abs(den(s) + k * ns(s) * e) <= 1e-12 * size) {
        root = s;
        return true;
    }
    return false;
}

std::vector<Crossing> delayCrossings(const lti::Polynomial& num, const lti::Polynomial& den,
                                     double delay, double kMax, LocusSign sign, int maxCount)
{
    validateDelay(num, den, delay);
    if (!(kMax > 0.0) || std::isnan(kMax))
        throw InputError("delay root locus: k_max must be > 0");
    const int n = den.degree(), m = num.degree();
    const std::vector<Complex> z = num.degree() > 0 ? num.roots() : std::vector<Complex>{};
    const std::vector<Complex> p = den.degree() > 0 ? den.roots() : std::vector<Complex>{};
    const double scale = featureScale(z, p, delay);
    // Beyond the features |G| ~ |K| w^-(n-m): k = 1/|G| exceeds kMax past wK.
    double wEnd = 10.0 * scale + 2.0 * kPi * kLimitWraps / delay;
    if (n > m && std::isfinite(kMax)) {
        const double gainRatio = std::abs(num.leading() / den.leading());
        wEnd = std::max(wEnd, 4.0 * std::pow(gainRatio * kMax, 1.0 / (n - m)));
    }
    std::vector<Crossing> result = scanCrossings(num, den, delay, kMax, sign, maxCount, wEnd);
    std::sort(result.begin(), result.end(),
              [](const Crossing& a, const Crossing& b) { return a.k < b.k; });
    return result;
}

StabilityLimit delayStabilityLimit(const lti::Polynomial& num, const lti::Polynomial& den,
                                   double delay, LocusSign sign)
{
    validateDelay(num, den, delay);
    const std::vector<Complex> z = num.degree() > 0 ? num.roots() : std::vector<Complex>{};
    const std::vector<Complex> p = den.degree() > 0 ? den.roots() : std::vector<Complex>{};
    const double scale = featureScale(z, p, delay);
    const double wEnd = 10.0 * scale + 2.0 * kPi * kLimitWraps / delay;
    const std::vector<Crossing> all = scanCrossings(
        num, den, delay, std::numeric_limits<double>::infinity(), sign, 4 * kLimitWraps, wEnd);
    StabilityLimit limit;
    for (const Crossing& c : all)
        if (!limit.found || c.k < limit.k) {
            limit.found = true;
            limit.k = c.k;
            limit.omega = c.omega;
        }
    return limit;
}

std::vector<Breakaway> delayBreakawayPoints(const lti::Polynomial& num, const lti::Polynomial& den,
                                            double delay, double kMax, LocusSign sign)
{
    validateDelay(num, den, delay);
    const lti::Polynomial ns = sign == LocusSign::Positive ? num : -num;
    // f = f' = 0 with f = D + k Ns e^(-s tau) <=> Ns D' - Ns' D + tau Ns D = 0.
    const lti::Polynomial b = ns * den.derivative() - ns.derivative() * den + delay * (ns * den);
    std::vector<Breakaway> result;
    if (b.degree() < 1)
        return result;
    auto gain = [&](Complex s) { return -den(s) * std::exp(s * delay) / ns(s); };
    for (const Complex& root : b.roots()) {
        Complex s = root;
        const bool real = std::abs(s.imag()) <= 1e-9 * (1.0 + std::abs(s));
        if (real)
            s = Complex(s.real(), 0.0);
        if (std::abs(ns(s)) == 0.0)
            continue;
        const std::optional<double> gainHere = admissibleBreakawayGain(gain(s), kMax, 1e-6);
        if (!gainHere)
            continue;
        const double k = *gainHere;
        Breakaway point;
        point.k = k;
        point.point = s;
        if (!real) {
            point.kind = BreakawayKind::Complex;
        } else {
            const double h = 1e-4 * (1.0 + std::abs(s.real()));
            const double left = gain(Complex(s.real() - h, 0.0)).real();
            const double right = gain(Complex(s.real() + h, 0.0)).real();
            point.kind =
                (left > k && right > k) ? BreakawayKind::BreakIn : BreakawayKind::Breakaway;
        }
        result.push_back(point);
    }
    std::sort(result.begin(), result.end(),
              [](const Breakaway& a, const Breakaway& c) { return a.k < c.k; });
    return result;
}

DelayLocus delayRootLocus(const lti::Polynomial& num, const lti::Polynomial& den, double delay,
                          const DelayLocusOptions& options)
{
    validateDelay(num, den, delay);
    validateOrder(options.trackingOrder, "the tracking Pade order");
    for (int order : options.padeOrders)
        validateOrder(order, "a Pade order");
    if (!(std::isfinite(options.kMax) && options.kMax > 0.0)) {
        std::ostringstream text;
        text << "delay root locus: k_max must be a finite number > 0 (got " << options.kMax << ")";
        throw InputError(text.str());
    }
    if (!(options.regionRadius >= 0.0))
        throw InputError("delay root locus: the region radius must be >= 0");

    DelayLocus result;
    result.num = num;
    result.den = den;
    result.delay = delay;
    result.sign = options.sign;
    result.kMax = options.kMax;
    result.trackingOrder = options.trackingOrder;
    result.regionRadius =
        options.regionRadius > 0.0 ? options.regionRadius : options.trackingOrder / delay;

    RootLocusOptions rational;
    rational.kMax = options.kMax;
    rational.sign = options.sign;
    rational.pointsHint = options.pointsHint;
    rational.stepFraction = options.stepFraction;

    auto padeLocus = [&](int order) {
        std::string warning;
        const lti::TransferFunction p = lti::pade(delay, order, &warning);
        RootLocus locus = rootLocus(num * p.num, den * p.den, rational);
        if (!warning.empty())
            locus.warnings.push_back(warning);
        return locus;
    };

    // Exact special points.
    result.crossings = delayCrossings(num, den, delay, options.kMax, options.sign);
    result.stabilityLimit = delayStabilityLimit(num, den, delay, options.sign);
    result.breakaways = delayBreakawayPoints(num, den, delay, options.kMax, options.sign);

    // Exact branches seeded by the tracking Pade locus.
    const RootLocus track = padeLocus(options.trackingOrder);
    result.gains = track.gains;
    const std::size_t nb = track.branches.size();
    const std::size_t ng = track.gains.size();
    const double radius = result.regionRadius;
    const double closeTol = 1e-9 * radius;
    std::vector<std::vector<Complex>> exact(nb, std::vector<Complex>(ng));
    std::vector<std::vector<char>> valid(nb, std::vector<char>(ng, 0));
    for (std::size_t j = 0; j < ng; ++j) {
        const double k = track.gains[j];
        for (std::size_t b = 0; b < nb; ++b) {
            const Complex p = track.branches[b].points[j].root;
            if (!(std::abs(p) <= radius))
                continue;
            Complex root = (j > 0 && valid[b][j - 1])
                               ? exact[b][j - 1] + (p - track.branches[b].points[j - 1].root)
                               : p;
            bool ok = k == 0.0 ? (root = p, true)
                               : refineDelayRoot(num, den, delay, k, options.sign, root);
            if (!ok && j > 0 && valid[b][j - 1]) {
                root = p;
                ok = refineDelayRoot(num, den, delay, k, options.sign, root);
            }
            if (!ok || !(std::abs(root) <= radius))
                continue;
            // It must belong to this Pade root: nearer than half the gap to any other one.
            double gap = std::numeric_limits<double>::infinity();
            for (std::size_t o = 0; o < nb; ++o) {
                const double dist = std::abs(track.branches[o].points[j].root - p);
                if (o != b && dist > closeTol)
                    gap = std::min(gap, dist);
            }
            if (std::abs(root - p) > 0.5 * gap && std::abs(root - p) > closeTol)
                continue;
            exact[b][j] = root;
            valid[b][j] = 1;
        }
        // Two branches on one exact root: keep the one whose Pade root is nearer.
        for (std::size_t b = 0; b < nb; ++b)
            for (std::size_t o = b + 1; o < nb; ++o)
                if (valid[b][j] && valid[o][j] && std::abs(exact[b][j] - exact[o][j]) <= closeTol) {
                    const double db = std::abs(exact[b][j] - track.branches[b].points[j].root);
                    const double dob = std::abs(exact[o][j] - track.branches[o].points[j].root);
                    if (std::abs(track.branches[b].points[j].root -
                                 track.branches[o].points[j].root) > closeTol)
                        (db <= dob ? valid[o][j] : valid[b][j]) = 0;
                }
    }
    for (std::size_t b = 0; b < nb; ++b) {
        Branch run;
        for (std::size_t j = 0; j < ng; ++j) {
            if (valid[b][j]) {
                run.points.push_back({track.gains[j], exact[b][j]});
            } else if (!run.points.empty()) {
                result.branches.push_back(std::move(run));
                run = Branch{};
            }
        }
        if (!run.points.empty())
            result.branches.push_back(std::move(run));
    }

    // Pade comparison loci.
    for (int order : options.padeOrders) {
        PadeComparison cmp;
        cmp.order = order;
        cmp.locus = order == options.trackingOrder ? track : padeLocus(order);
        const std::vector<Crossing> all = boundaryCrossings(
            cmp.locus.num, cmp.locus.den, std::numeric_limits<double>::max(), options.sign);
        if (!all.empty()) {
            cmp.hasCrossing = true;
            cmp.firstCrossing = all.front();
            if (result.stabilityLimit.found)
                cmp.relativeGainError =
                    (cmp.firstCrossing.k - result.stabilityLimit.k) / result.stabilityLimit.k;
        }
        result.pade.push_back(std::move(cmp));
    }
    return result;
}

std::vector<Complex> dominantDelayRoots(const lti::Polynomial& num, const lti::Polynomial& den,
                                        double delay, const lti::Polynomial& padeNum,
                                        const lti::Polynomial& padeDen, double k, double radius)
{
    /// Two refined roots closer than this (relative to the region) are one root.
    constexpr double kMergeFraction = 1e-7;
    std::vector<Complex> roots;
    for (Complex root : closedLoopRoots(padeNum, padeDen, k)) {
        if (std::abs(root) > radius)
            continue;
        if (!refineDelayRoot(num, den, delay, k, LocusSign::Positive, root) ||
            std::abs(root) > radius)
            continue;
        const bool duplicate = std::any_of(roots.begin(), roots.end(), [&](const Complex& r) {
            return std::abs(r - root) <= kMergeFraction * radius;
        });
        if (!duplicate)
            roots.push_back(root);
    }
    std::sort(roots.begin(), roots.end(), [](const Complex& a, const Complex& b) {
        return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
    });
    return roots;
}

} // namespace ardrone::rlocus
