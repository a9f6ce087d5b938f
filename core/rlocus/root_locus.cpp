#include "core/rlocus/root_locus.h"

#include "core/common/error.h"
#include "core/rlocus/aberth.h"
#include "core/rlocus/assignment.h"
#include "core/rlocus/locus_math.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ardrone::rlocus {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Two roots of N D' - N' D closer than this (relative) are one multiple root.
constexpr double kClusterTol = 1e-7;
/// k = -D/N counts as real when |Im k| <= this * |k|.
constexpr double kRealGainTol = 1e-6;
/// A root counts as real when |Im| <= this * (1 + |root|).
constexpr double kRealRootTol = 1e-9;
/// Smallest gain step, relative to k_max (below it a step is accepted even if roots jump).
constexpr double kMinStepFraction = 1e-12;
/// Work cap: gains traced per requested grid gain (refinements near breakaways add some).
constexpr std::size_t kMaxTracedGainsPerHint = 64;
/// Coinciding starting points are separated by this fraction of the scale before Aberth.
constexpr double kSeparation = 1e-7;

void validate(const lti::Polynomial& num, const lti::Polynomial& den, double kMax)
{
    if (!(std::isfinite(kMax) && kMax > 0.0)) {
        std::ostringstream text;
        text << "root locus: k_max must be a finite number > 0 (got " << kMax << ")";
        throw InputError(text.str());
    }
    validateLoopPolynomials(num, den, "root locus");
}

double modulusMax(const std::vector<Complex>& values)
{
    double m = 0.0;
    for (const Complex& v : values)
        if (std::isfinite(std::abs(v)))
            m = std::max(m, std::abs(v));
    return m;
}

bool sameCrossing(const Crossing& a, const Crossing& b)
{
    return std::abs(a.k - b.k) <= 1e-9 * (1.0 + std::abs(a.k)) &&
           std::abs(a.omega - b.omega) <= 1e-9 * (1.0 + std::abs(a.omega)) &&
           std::abs(a.theta - b.theta) <= 1e-9 * (1.0 + std::abs(a.theta));
}

void addCrossing(std::vector<Crossing>& list, const Crossing& c)
{
    for (const Crossing& other : list)
        if (sameCrossing(other, c))
            return;
    list.push_back(c);
}

/// Newton on F(t, k) = D(s(t)) + k Ns(s(t)) = 0 with s = j t (continuous) or e^(j t)
/// (discrete); two real unknowns, two real equations.
bool polishCrossing(const lti::Polynomial& den, const lti::Polynomial& ns, TimeDomain domain,
                    double& t, double& k)
{
    constexpr int kMaxIterations = 40;
    for (int it = 0; it < kMaxIterations; ++it) {
        const Complex s = domain == TimeDomain::Continuous ? Complex(0.0, t) : std::polar(1.0, t);
        const Complex ds =
            domain == TimeDomain::Continuous ? Complex(0.0, 1.0) : Complex(0.0, 1.0) * s;
        Complex dv, dd, nv, nd;
        den.evaluateWithDerivative(s, dv, dd);
        ns.evaluateWithDerivative(s, nv, nd);
        const Complex f = dv + k * nv;
        const Complex ft = (dd + k * nd) * ds;
        const NewtonStep step = newtonStepTk(f, ft, nv, t, k);
        if (step != NewtonStep::Moved)
            return step == NewtonStep::Converged;
    }
    // Accept a limit cycle at rounding level.
    const Complex s = domain == TimeDomain::Continuous ? Complex(0.0, t) : std::polar(1.0, t);
    const double size = std::abs(den(s)) + std::abs(k) * std::abs(ns(s));
    return std::abs(den(s) + k * ns(s)) <= 1e-10 * std::max(size, 1e-300);
}

std::vector<Crossing> continuousCrossings(const lti::Polynomial& den, const lti::Polynomial& ns,
                                          double kMax, bool* alongBoundary)
{
    std::vector<Crossing> result;
    const double n0 = ns(0.0);
    if (n0 != 0.0) {
        const double k = -den(0.0) / n0;
        if (k > 0.0 && k <= kMax * (1.0 + 1e-12))
            addCrossing(result, Crossing{k, 0.0, 0.0, Complex(0.0, 0.0)});
    }
    // P(s) = D(s) Ns(-s); on s = j w: P = D(jw) conj(Ns(jw)), Im P = w Po(-w^2).
    const lti::Polynomial product = den * reflect(ns);
    const std::vector<double> odd = oddPart(product);
    if (odd.empty()) {
        if (alongBoundary)
            *alongBoundary = true;
        return result;
    }
    const lti::Polynomial po(odd);
    if (po.degree() == 0)
        return result;
    for (const Complex& x : po.roots()) {
        if (std::abs(x.imag()) > 1e-6 * std::abs(x) || !(x.real() < 0.0))
            continue;
        double w = std::sqrt(-x.real());
        const Complex jw(0.0, w);
        const Complex nv = ns(jw);
        if (std::abs(nv) == 0.0)
            continue;
        double k = (-den(jw) / nv).real();
        if (!polishCrossing(den, ns, TimeDomain::Continuous, w, k))
            continue;
        w = std::abs(w);
        if (w <= 0.0 || !(k > 0.0) || k > kMax * (1.0 + 1e-12))
            continue;
        addCrossing(result, Crossing{k, w, 0.0, Complex(0.0, w)});
    }
    return result;
}

std::vector<Crossing> discreteCrossings(const lti::Polynomial& den, const lti::Polynomial& ns,
                                        double kMax, double sampleTime)
{
    // On |z| = 1: D(z) conj(N(z)) = Q(z) z^-m with Q = D * reverse_m(N). Im(.) = 0 <=>
    // R(z) = z^(n-m) Q(z) - reverse_(n+m)(Q)(z) = 0 (degree 2n, anti-palindromic).
    const int n = den.degree();
    const int m = ns.degree();
    const std::vector<double> nRev(ns.coefficients().rbegin(), ns.coefficients().rend());
    std::vector<double> q = convolve(den.coefficients(), nRev); // length n + m + 1
    std::vector<double> r(static_cast<std::size_t>(2 * n + 1), 0.0);
    for (std::size_t i = 0; i < q.size(); ++i)
        r[i] += q[i]; // z^(n-m) Q: shift left
    for (std::size_t i = 0; i < q.size(); ++i)
        r[r.size() - 1 - i] -= q[i]; // Qrev padded at the front, aligned at the constant term
    (void)m;
    std::vector<Crossing> result;
    bool allZero = true;
    for (double c : r)
        if (c != 0.0)
            allZero = false;
    if (allZero)
        return result;
    const lti::Polynomial rp(r);
    std::vector<double> candidates = {0.0, kPi};
    if (rp.degree() > 0)
        for (const Complex& z : rp.roots())
            if (std::abs(std::abs(z) - 1.0) <= 1e-5 && z.imag() > 0.0)
                candidates.push_back(std::arg(z));
    for (double theta : candidates) {
        const Complex z = std::polar(1.0, theta);
        const Complex nv = ns(z);
        if (std::abs(nv) == 0.0)
            continue;
        double k = (-den(z) / nv).real();
        if (!polishCrossing(den, ns, TimeDomain::Discrete, theta, k))
            continue;
        theta = std::abs(std::remainder(theta, 2.0 * kPi));
        if (!(k > 0.0) || k > kMax * (1.0 + 1e-12))
            continue;
        const double omega = sampleTime > 0.0 ? theta / sampleTime : theta;
        addCrossing(result, Crossing{k, omega, theta, std::polar(1.0, theta)});
    }
    return result;
}

/// Moves coinciding starting points apart so that the Aberth correction stays finite.
void separate(std::vector<Complex>& z, double scale)
{
    const double offset = kSeparation * scale;
    for (std::size_t i = 0; i < z.size(); ++i)
        for (std::size_t j = i + 1; j < z.size(); ++j)
            if (std::norm(z[i] - z[j]) <= offset * offset) {
                z[i] += Complex(0.0, offset);
                z[j] -= Complex(0.0, offset);
            }
}

/// Reorders `found` so that found[i] belongs to the branch predicted at predicted[i].
void matchToPredictions(const std::vector<Complex>& predicted, std::vector<Complex>& found)
{
    const std::size_t n = predicted.size();
    // Fast path: identity is optimal when every found root is mutually nearest to its prediction.
    bool identity = true;
    for (std::size_t i = 0; i < n && identity; ++i) {
        const double own = std::norm(found[i] - predicted[i]);
        for (std::size_t j = 0; j < n; ++j)
            if (j != i && (std::norm(found[j] - predicted[i]) < own ||
                           std::norm(found[i] - predicted[j]) < own)) {
                identity = false;
                break;
            }
    }
    if (identity)
        return;
    std::vector<double> cost(n * n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            cost[i * n + j] = std::abs(predicted[i] - found[j]);
    const std::vector<int> column = minimumCostAssignment(cost, static_cast<int>(n));
    std::vector<Complex> reordered(n);
    for (std::size_t i = 0; i < n; ++i)
        reordered[i] = found[static_cast<std::size_t>(column[i])];
    found.swap(reordered);
}

/// A gain of the grid where the roots are known exactly.
struct SpecialGain {
    double k;
    std::vector<std::pair<Complex, int>> points; ///< exact root and how many roots sit there
};

/// The characteristic polynomial c(k) = D + k Ns on coefficients padded to the degree of D.
struct CharacteristicPolynomial {
    std::vector<double> d;  ///< D
    std::vector<double> np; ///< Ns, padded with leading zeros

    CharacteristicPolynomial(const lti::Polynomial& den, const lti::Polynomial& ns)
        : d(den.coefficients()), np(d.size(), 0.0)
    {
        std::copy(ns.coefficients().begin(), ns.coefficients().end(),
                  np.end() - static_cast<long>(ns.coefficients().size()));
    }
    void coefficientsAt(double k, std::vector<double>& c) const
    {
        c.resize(d.size());
        for (std::size_t i = 0; i < d.size(); ++i)
            c[i] = d[i] + k * np[i];
    }
    /// dr/dk = -Ns(r) / c'(r) at every root r of c(k) (0 where it is not finite).
    void slopes(double k, const std::vector<Complex>& roots, std::vector<Complex>& slope) const
    {
        for (std::size_t i = 0; i < roots.size(); ++i) {
            // Horner on the padded coefficients: Ns(r) and c'(r) = D'(r) + k Ns'(r).
            const Complex r = roots[i];
            Complex nv = np[0], cv = d[0] + k * np[0], cd = 0.0;
            for (std::size_t j = 1; j < d.size(); ++j) {
                nv = nv * r + np[j];
                cd = cd * r + cv;
                cv = cv * r + (d[j] + k * np[j]);
            }
            const double size = std::norm(cd);
            slope[i] = size > 0.0 ? -nv * std::conj(cd) / size : Complex(0.0, 0.0);
            if (!std::isfinite(slope[i].real()) || !std::isfinite(slope[i].imag()))
                slope[i] = Complex(0.0, 0.0);
        }
    }
};

void checkLocusOptions(const lti::Polynomial& num, const lti::Polynomial& den,
                       const RootLocusOptions& options)
{
    validate(num, den, options.kMax);
    if (options.pointsHint < 2)
        throw InputError("root locus: the number of points must be at least 2 (got " +
                         std::to_string(options.pointsHint) + ")");
    if (!(std::isfinite(options.stepFraction) && options.stepFraction > 0.0))
        throw InputError("root locus: the step fraction must be > 0");
    if (options.domain == TimeDomain::Discrete && !(options.sampleTime >= 0.0))
        throw InputError("root locus: the sample time must be >= 0");
}

/// The locus without branches: poles, zeros, asymptotes, breakaways, crossings, warnings.
RootLocus locusFeatures(const lti::Polynomial& num, const lti::Polynomial& den,
                        const lti::Polynomial& ns, const RootLocusOptions& options)
{
    RootLocus locus;
    locus.num = num;
    locus.den = den;
    locus.sign = options.sign;
    locus.domain = options.domain;
    locus.sampleTime = options.domain == TimeDomain::Discrete ? options.sampleTime : 0.0;
    locus.kMax = options.kMax;
    locus.poles = den.degree() > 0 ? den.roots() : std::vector<Complex>{};
    locus.zeros = num.degree() > 0 ? num.roots() : std::vector<Complex>{};
    locus.asymptotes = asymptotes(num, den, options.sign);
    locus.breakaways = breakawayPoints(num, den, options.kMax, options.sign);
    bool alongBoundary = false;
    if (options.domain == TimeDomain::Continuous)
        locus.crossings = continuousCrossings(den, ns, options.kMax, &alongBoundary);
    else
        locus.crossings = discreteCrossings(den, ns, options.kMax, options.sampleTime);
    std::sort(locus.crossings.begin(), locus.crossings.end(),
              [](const Crossing& a, const Crossing& b) { return a.k < b.k; });
    if (alongBoundary)
        locus.warnings.push_back("part of the locus lies on the stability boundary itself; no "
                                 "isolated crossings reported");
    return locus;
}

/// Warns when deg N = deg D and the leading coefficient of D + k N vanishes inside (0, k_max].
void warnRootThroughInfinity(RootLocus& locus, const CharacteristicPolynomial& c)
{
    if (locus.num.degree() != locus.den.degree())
        return;
    const double kInf = -c.d[0] / c.np[0];
    if (kInf > 0.0 && kInf <= locus.kMax) {
        std::ostringstream text;
        text << "the leading coefficient of D + k N vanishes at k = " << kInf
             << ": a root goes through infinity there";
        locus.warnings.push_back(text.str());
    }
}

/// Scale of the picture: poles, zeros, centroid, special points, roots at k_max (1 if all 0).
double pictureScale(const RootLocus& locus, const CharacteristicPolynomial& c)
{
    std::vector<Complex> features = locus.poles;
    features.insert(features.end(), locus.zeros.begin(), locus.zeros.end());
    for (const Breakaway& b : locus.breakaways)
        features.push_back(b.point);
    for (const Crossing& crossing : locus.crossings)
        features.push_back(crossing.root);
    if (locus.asymptotes.count > 0)
        features.push_back(Complex(locus.asymptotes.centroid, 0.0));
    std::vector<double> coefficients;
    c.coefficientsAt(locus.kMax, coefficients);
    const lti::Polynomial last(coefficients);
    if (last.degree() > 0) {
        const std::vector<Complex> r = last.roots();
        features.insert(features.end(), r.begin(), r.end());
    }
    const double scale = modulusMax(features);
    return scale > 0.0 ? scale : 1.0;
}

/// Breakaways and crossings in (0, k_max], sorted by gain, with their exact roots.
std::vector<SpecialGain> specialGains(const RootLocus& locus)
{
    std::vector<SpecialGain> specials;
    auto addSpecial = [&](double k, Complex point, int count) {
        if (!(k > 0.0 && k <= locus.kMax))
            return;
        for (SpecialGain& s : specials)
            if (std::abs(s.k - k) <= 1e-12 * locus.kMax) {
                s.points.push_back({point, count});
                return;
            }
        specials.push_back({k, {{point, count}}});
    };
    for (const Breakaway& b : locus.breakaways)
        addSpecial(b.k, b.point, b.multiplicity);
    for (const Crossing& c : locus.crossings) {
        addSpecial(c.k, c.root, 1);
        if (c.root.imag() != 0.0)
            addSpecial(c.k, std::conj(c.root), 1);
    }
    std::sort(specials.begin(), specials.end(),
              [](const SpecialGain& a, const SpecialGain& b) { return a.k < b.k; });
    return specials;
}

/// At a special gain the `count` roots nearest to each exact point (within stepBound) are set
/// onto it.
void snapToSpecial(const SpecialGain& special, double stepBound, std::vector<Complex>& found)
{
    const std::size_t nRoots = found.size();
    for (const auto& [point, count] : special.points)
        for (int c = 0; c < count; ++c) {
            std::size_t best = nRoots;
            double bestDistance = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < nRoots; ++i) {
                const double dist = std::abs(found[i] - point);
                if (found[i] != point && dist < bestDistance) {
                    bestDistance = dist;
                    best = i;
                }
            }
            if (best < nRoots && bestDistance <= stepBound)
                found[best] = point;
        }
}

/// Follows the roots of c(k) from k = 0 (the poles) to k_max: predictor dr/dk dk (clipped to
/// the step bound), Aberth corrector, matching to the predictions; the step is halved while a
/// root moves farther than the step bound.
class BranchTracer {
public:
    BranchTracer(RootLocus& locus, const CharacteristicPolynomial& c, double scale)
        : m_locus(locus), m_c(c), m_scale(scale), m_current(locus.poles), m_slope(m_current.size()),
          m_predicted(m_current.size()), m_bound2(locus.stepBound * locus.stepBound),
          m_minStep(kMinStepFraction * locus.kMax)
    {
    }

    /// Traces with the grid k_max / (hint - 1) refined at the special gains.
    void run(int hint, const std::vector<SpecialGain>& specials)
    {
        const std::size_t nRoots = m_current.size();
        m_locus.branches.assign(nRoots, Branch{});
        for (Branch& b : m_locus.branches)
            b.points.reserve(static_cast<std::size_t>(hint) + 16);
        m_locus.gains.reserve(static_cast<std::size_t>(hint) + 16);
        record(0.0);
        m_c.slopes(0.0, m_current, m_slope);
        const double baseStep = m_locus.kMax / (hint - 1);
        double k = 0.0;
        long baseIndex = 0;
        std::size_t specialIndex = 0;
        while (k < m_locus.kMax) {
            while (baseIndex < hint - 1 && baseIndex * baseStep <= k)
                ++baseIndex;
            double target = baseIndex >= hint - 1 ? m_locus.kMax : baseIndex * baseStep;
            while (specialIndex < specials.size() && specials[specialIndex].k <= k)
                ++specialIndex;
            const SpecialGain* special = nullptr;
            if (specialIndex < specials.size() && specials[specialIndex].k <= target) {
                target = specials[specialIndex].k;
                special = &specials[specialIndex];
            }
            if (m_locus.gains.size() > kMaxTracedGainsPerHint * std::size_t(hint)) {
                std::ostringstream text;
                text << "root locus: more than " << m_locus.gains.size()
                     << " gain steps before k_max = " << m_locus.kMax << " (reached k = " << k
                     << "; the roots move too fast for the step bound): use a smaller k_max";
                throw ComputationError(text.str());
            }
            const double reached = step(k, target);
            if (special && reached == target)
                snapToSpecial(*special, m_locus.stepBound, m_found);
            k = reached;
            m_current = m_found;
            record(k);
            m_c.slopes(k, m_current, m_slope);
        }
        if (m_forcedSteps > 0) {
            std::ostringstream text;
            text << m_forcedSteps << " gain step(s) reached the smallest step with a root moving "
                 << "more than the step bound (" << m_locus.stepBound << ")";
            m_locus.warnings.push_back(text.str());
        }
    }

private:
    /// One accepted step from k toward target (halved until no root moves farther than the
    /// step bound, or the step is minimal); m_found holds the roots there. Returns the gain.
    double step(double k, double target)
    {
        const std::size_t nRoots = m_current.size();
        for (;;) {
            const double dk = target - k;
            for (std::size_t i = 0; i < nRoots; ++i) {
                Complex delta = m_slope[i] * dk;
                const double length2 = std::norm(delta);
                if (length2 > m_bound2)
                    delta *= m_locus.stepBound / std::sqrt(length2);
                m_predicted[i] = m_current[i] + delta;
            }
            m_found = m_predicted;
            separate(m_found, m_scale);
            m_c.coefficientsAt(target, m_coefficients);
            if (m_coefficients[0] != 0.0 && !aberthRefine(m_coefficients, m_found)) {
                const lti::Polynomial c(m_coefficients);
                m_found = c.degree() == static_cast<int>(nRoots) ? c.roots() : m_predicted;
            }
            // (a vanishing leading coefficient = a root at infinity: the guesses are kept)
            matchToPredictions(m_predicted, m_found);
            double displacement2 = 0.0;
            for (std::size_t i = 0; i < nRoots; ++i)
                displacement2 = std::max(displacement2, std::norm(m_found[i] - m_current[i]));
            if (displacement2 <= m_bound2 || dk <= m_minStep) {
                if (displacement2 > m_bound2)
                    ++m_forcedSteps;
                return target;
            }
            target = k + 0.5 * dk;
        }
    }

    void record(double k)
    {
        m_locus.gains.push_back(k);
        for (std::size_t i = 0; i < m_current.size(); ++i)
            m_locus.branches[i].points.push_back({k, m_current[i]});
    }

    RootLocus& m_locus;
    const CharacteristicPolynomial& m_c;
    double m_scale;
    std::vector<Complex> m_current, m_slope, m_predicted, m_found;
    std::vector<double> m_coefficients;
    double m_bound2;
    double m_minStep;
    int m_forcedSteps = 0;
};

} // namespace

std::string signName(LocusSign sign)
{
    return sign == LocusSign::Positive ? "positive" : "negative";
}

std::string domainName(TimeDomain domain)
{
    return domain == TimeDomain::Continuous ? "continuous" : "discrete";
}

std::string kindName(BreakawayKind kind)
{
    switch (kind) {
    case BreakawayKind::Breakaway:
        return "breakaway";
    case BreakawayKind::BreakIn:
        return "break-in";
    case BreakawayKind::Complex:
        return "complex";
    }
    return "breakaway";
}

Complex gainForPoint(const lti::Polynomial& num, const lti::Polynomial& den, Complex s,
                     LocusSign sign)
{
    const Complex n = num(s);
    const Complex d = den(s);
    const double sg = sign == LocusSign::Positive ? -1.0 : 1.0;
    if (n == 0.0)
        return Complex(std::numeric_limits<double>::infinity(), 0.0);
    return sg * d / n;
}

std::vector<Complex> closedLoopRoots(const lti::Polynomial& num, const lti::Polynomial& den,
                                     double k, LocusSign sign)
{
    const lti::Polynomial ns = sign == LocusSign::Positive ? num : -num;
    const lti::Polynomial c = den + k * ns;
    if (c.degree() == 0)
        return {};
    return c.roots();
}

Asymptotes asymptotes(const lti::Polynomial& num, const lti::Polynomial& den, LocusSign sign)
{
    validate(num, den, 1.0);
    Asymptotes a;
    const int n = den.degree();
    const int m = num.degree();
    a.count = n - m;
    if (a.count == 0) {
        a.centroid = std::numeric_limits<double>::quiet_NaN();
        return a;
    }
    // Sum of roots = -c1/c0 for c0 s^d + c1 s^(d-1) + ...
    const double sumPoles = n >= 1 ? -den.coefficients()[1] / den.coefficients()[0] : 0.0;
    const double sumZeros = m >= 1 ? -num.coefficients()[1] / num.coefficients()[0] : 0.0;
    a.centroid = (sumPoles - sumZeros) / a.count;
    for (int q = 0; q < a.count; ++q) {
        const double angle = sign == LocusSign::Positive ? (2.0 * q + 1.0) * 180.0 / a.count
                                                         : 2.0 * q * 180.0 / a.count;
        a.anglesDeg.push_back(std::fmod(angle, 360.0));
    }
    return a;
}

std::vector<Breakaway> breakawayPoints(const lti::Polynomial& num, const lti::Polynomial& den,
                                       double kMax, LocusSign sign)
{
    validate(num, den, kMax);
    const lti::Polynomial ns = sign == LocusSign::Positive ? num : -num;
    // d/ds (D/N) = 0 <=> N D' - N' D = 0.
    const lti::Polynomial b = ns * den.derivative() - ns.derivative() * den;
    std::vector<Breakaway> result;
    if (b.isZero() || b.degree() == 0)
        return result;
    const std::vector<Complex> roots = b.roots();
    std::vector<char> used(roots.size(), 0);
    for (std::size_t i = 0; i < roots.size(); ++i) {
        if (used[i])
            continue;
        used[i] = 1;
        int multiplicity = 2;
        Complex s = roots[i];
        for (std::size_t j = i + 1; j < roots.size(); ++j)
            if (!used[j] && std::abs(roots[j] - s) <= kClusterTol * (1.0 + std::abs(s))) {
                used[j] = 1;
                ++multiplicity;
            }
        const bool real = std::abs(s.imag()) <= kRealRootTol * (1.0 + std::abs(s));
        if (real)
            s = Complex(s.real(), 0.0);
        const Complex nv = ns(s);
        if (std::abs(nv) == 0.0)
            continue;
        const std::optional<double> gainHere =
            admissibleBreakawayGain(-den(s) / nv, kMax, kRealGainTol);
        if (!gainHere)
            continue;
        const double k = *gainHere;
        Breakaway point;
        point.k = k;
        point.point = s;
        point.multiplicity = multiplicity;
        if (!real) {
            point.kind = BreakawayKind::Complex;
        } else {
            // At a stationary point of k(sigma) = -D/N: k'' = -(D'' N - D N'')/N^2.
            const double x = s.real();
            const double second = -(den.derivative().derivative()(x) * ns(x) -
                                    den(x) * ns.derivative().derivative()(x)) /
                                  (ns(x) * ns(x));
            point.kind = (second > 0.0 && multiplicity == 2) ? BreakawayKind::BreakIn
                                                             : BreakawayKind::Breakaway;
        }
        result.push_back(point);
    }
    std::sort(result.begin(), result.end(), [](const Breakaway& a, const Breakaway& b) {
        return a.k < b.k || (a.k == b.k && a.point.imag() > b.point.imag());
    });
    return result;
}

std::vector<Crossing> boundaryCrossings(const lti::Polynomial& num, const lti::Polynomial& den,
                                        double kMax, LocusSign sign, TimeDomain domain,
                                        double sampleTime)
{
    validate(num, den, kMax);
    const lti::Polynomial ns = sign == LocusSign::Positive ? num : -num;
    std::vector<Crossing> result = domain == TimeDomain::Continuous
                                       ? continuousCrossings(den, ns, kMax, nullptr)
                                       : discreteCrossings(den, ns, kMax, sampleTime);
    std::sort(result.begin(), result.end(),
              [](const Crossing& a, const Crossing& b) { return a.k < b.k; });
    return result;
}

RootLocus rootLocus(const lti::Polynomial& num, const lti::Polynomial& den,
                    const RootLocusOptions& options)
{
    checkLocusOptions(num, den, options);
    const lti::Polynomial ns = options.sign == LocusSign::Positive ? num : -num;
    RootLocus locus = locusFeatures(num, den, ns, options);
    if (den.degree() == 0)
        return locus;
    const CharacteristicPolynomial c(den, ns);
    warnRootThroughInfinity(locus, c);
    const double scale = pictureScale(locus, c);
    locus.stepBound = options.stepFraction * scale;
    BranchTracer(locus, c, scale).run(options.pointsHint, specialGains(locus));
    return locus;
}

GainAtPoint gainAt(const RootLocus& locus, Complex s)
{
    GainAtPoint g;
    g.s = s;
    g.kComplex = gainForPoint(locus.num, locus.den, s, locus.sign);
    g.kMagnitude = std::abs(g.kComplex);
    g.angleErrorDeg = std::isfinite(g.kMagnitude) ? std::arg(g.kComplex) * 180.0 / kPi : 0.0;
    g.distance = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < locus.branches.size(); ++b) {
        const auto& points = locus.branches[b].points;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double dist = std::abs(points[i].root - s);
            if (dist < g.distance) {
                g.distance = dist;
                g.branch = static_cast<int>(b);
                g.index = static_cast<int>(i);
                g.nearestK = points[i].k;
                g.nearestRoot = points[i].root;
            }
        }
    }
    return g;
}

double automaticGainLimit(const lti::Polynomial& num, const lti::Polynomial& den)
{
    const std::vector<Crossing> crossings = boundaryCrossings(num, den, kAutoSearchGain);
    if (!crossings.empty())
        return std::max(kAutoMinimumGain, kAutoGainMargin * crossings.front().k);
    double largest = 0.0;
    for (const Breakaway& b : breakawayPoints(num, den, kAutoSearchGain))
        largest = std::max(largest, b.k);
    return std::max(kAutoMinimumGain, kAutoGainMargin * largest);
}

} // namespace ardrone::rlocus
