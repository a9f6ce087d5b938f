#pragma once
/// \file Root locus of L(s) = k G(s) = k N(s)/D(s): the roots of D(s) + k N(s) = 0 for k in
/// [0, k_max] (positive, 180-degree locus) or of D(s) - k N(s) = 0 (negative, 0-degree locus).
///
/// Branches: one per root of D + k N (n = deg D >= m = deg N), started at the open-loop poles at
/// k = 0 and followed over a gain grid of at least `pointsHint` gains. Each step is refined until
/// no root moves more than `stepBound` (a fraction of the locus' size), roots are found by
/// Aberth-Ehrlich iteration from the previous roots moved along dr/dk = -N(r)/(D'(r) + k N'(r)),
/// and matched to those predictions by minimum total distance (Hungarian assignment), so every
/// branch is continuous. The gains of the breakaway points and of the stability-boundary crossings
/// are inserted into the grid, and the roots there are set to the exact points.
///
/// Exact special points (no interpolation):
///  - breakaway / break-in: roots of N D' - N' D = 0 with k = -D/N real in [0, k_max];
///  - asymptotes: centroid (sum p - sum z)/(n - m), angles (2q+1) 180/(n-m) (positive locus) or
///    2q 180/(n-m) (negative locus) degrees;
///  - crossings of the imaginary axis (continuous) or of the unit circle (discrete): the real
///    roots of Im(D(jw) N(-jw)) = 0 (a polynomial in w^2), resp. of the unit-circle analogue,
///    polished by Newton on D + k N = 0 in (w, k).
/// Discrete loops use the same algebra in z; only the stability boundary changes.
#include "core/lti/polynomial.h"

#include <complex>
#include <string>
#include <vector>

namespace ardrone::rlocus {

using Complex = std::complex<double>;

/// 180-degree locus (1 + k G = 0, negative feedback) or 0-degree locus (1 - k G = 0).
enum class LocusSign { Positive, Negative };
/// Continuous (s-plane, boundary = imaginary axis) or discrete (z-plane, boundary = unit circle).
enum class TimeDomain { Continuous, Discrete };

struct RootLocusOptions {
    double kMax = 100.0; ///< largest gain, > 0 (InputError otherwise)
    LocusSign sign = LocusSign::Positive;
    int pointsHint = 400; ///< the grid has at least this many gains (>= 2)
    TimeDomain domain = TimeDomain::Continuous;
    double sampleTime = 0.0; ///< [s] of a discrete loop (> 0 turns theta into omega)
    /// Largest root displacement per gain step, as a fraction of the locus scale (the largest
    /// modulus among poles, zeros, centroid, breakaway and crossing points; at least 1).
    double stepFraction = 0.01;
};

struct LocusPoint {
    double k = 0.0;
    Complex root;
};

/// One continuous branch, points in increasing k.
struct Branch {
    std::vector<LocusPoint> points;
};

enum class BreakawayKind {
    Breakaway, ///< real roots meet and leave the real axis as k grows (local max of k on the axis)
    BreakIn,   ///< a complex pair meets on the real axis (local min of k on the axis)
    Complex    ///< a multiple root off the real axis
};

struct Breakaway {
    double k = 0.0; ///< gain at the multiple root
    Complex point;  ///< the multiple root of D + k N
    BreakawayKind kind = BreakawayKind::Breakaway;
    int multiplicity = 2;
};

struct Asymptotes {
    int count = 0;                 ///< n - m (branches that go to infinity)
    double centroid = 0.0;         ///< (sum poles - sum zeros)/(n - m); NaN when count == 0
    std::vector<double> anglesDeg; ///< in [0, 360)
};

/// A root on the stability boundary: s = j omega (continuous) or z = e^(j theta) (discrete).
struct Crossing {
    double k = 0.0;
    double omega = 0.0; ///< [rad/s]; discrete: theta / sampleTime (theta when sampleTime is 0)
    double theta = 0.0; ///< [rad/sample], discrete only (0 for continuous)
    Complex root;       ///< j omega or e^(j theta), the upper half-plane one of a pair
};

struct RootLocus {
    lti::Polynomial num, den; ///< G = N/D as given (before the locus sign)
    LocusSign sign = LocusSign::Positive;
    TimeDomain domain = TimeDomain::Continuous;
    double sampleTime = 0.0;
    double kMax = 0.0;
    double stepBound = 0.0;    ///< largest allowed root displacement per step (absolute)
    std::vector<double> gains; ///< the gain grid, shared by every branch
    std::vector<Branch> branches;
    std::vector<Complex> poles, zeros;
    std::vector<Breakaway> breakaways;
    Asymptotes asymptotes;
    std::vector<Crossing> crossings; ///< sorted by k
    std::vector<std::string> warnings;
};

/// The whole locus; InputError for k_max <= 0 or not finite, pointsHint < 2, N zero, deg N > deg D.
RootLocus rootLocus(const lti::Polynomial& num, const lti::Polynomial& den,
                    const RootLocusOptions& options = {});

/// Breakaway and break-in points with gains in [0, kMax].
std::vector<Breakaway> breakawayPoints(const lti::Polynomial& num, const lti::Polynomial& den,
                                       double kMax, LocusSign sign = LocusSign::Positive);

Asymptotes asymptotes(const lti::Polynomial& num, const lti::Polynomial& den,
                      LocusSign sign = LocusSign::Positive);

/// Crossings of the stability boundary with 0 < k <= kMax, sorted by k.
std::vector<Crossing> boundaryCrossings(const lti::Polynomial& num, const lti::Polynomial& den,
                                        double kMax, LocusSign sign = LocusSign::Positive,
                                        TimeDomain domain = TimeDomain::Continuous,
                                        double sampleTime = 0.0);

/// The gain that puts a closed-loop root at s: k = -1/G(s) (negative locus: +1/G(s)).
struct GainAtPoint {
    Complex s;
    Complex kComplex;         ///< real and >= 0 exactly when s is on the locus
    double kMagnitude = 0;    ///< |1/G(s)|, the magnitude condition alone
    double angleErrorDeg = 0; ///< arg(kComplex) in (-180, 180]: 0 on the locus
    /// Nearest computed locus point.
    int branch = -1;
    int index = -1;
    double nearestK = 0.0;
    Complex nearestRoot;
    double distance = 0.0;
};
GainAtPoint gainAt(const RootLocus& locus, Complex s);

/// k = -D(s)/N(s) (negative locus: +D/N), without a computed locus.
Complex gainForPoint(const lti::Polynomial& num, const lti::Polynomial& den, Complex s,
                     LocusSign sign = LocusSign::Positive);

/// Roots of D + k N (negative locus: D - k N) at one gain.
std::vector<Complex> closedLoopRoots(const lti::Polynomial& num, const lti::Polynomial& den,
                                     double k, LocusSign sign = LocusSign::Positive);

std::string signName(LocusSign sign);
std::string domainName(TimeDomain domain);
std::string kindName(BreakawayKind kind);

/// A k_max for drawing a locus when the user asks for "automatic": the larger of
/// kAutoMinimumGain and kAutoGainMargin times the first stability-boundary crossing gain (or
/// times the largest breakaway gain below kAutoSearchGain when the locus never crosses).
double automaticGainLimit(const lti::Polynomial& num, const lti::Polynomial& den);
constexpr double kAutoMinimumGain = 10.0;
constexpr double kAutoGainMargin = 3.0;
constexpr double kAutoSearchGain = 1e4;

} // namespace ardrone::rlocus
