#pragma once
/// \file Root locus with an EXACT delay: the roots of the quasi-polynomial
///     D(s) + k N(s) e^(-s tau) = 0      (negative locus: D - k N e^(-s tau)),
/// which has infinitely many roots; the dominant ones (|s| <= regionRadius) are followed.
///
/// Method: the rational locus of G(s) Pade_M(s) (M = trackingOrder) is computed on a gain grid
/// (continuous branches, see root_locus.h); at every grid gain each Pade root inside the region
/// starts Newton on f(s) = D(s) + k N(s) e^(-s tau), f' = D' + k (N' - tau N) e^(-s tau) (from
/// the previous exact root moved by the Pade root's displacement when there is one). A result is
/// kept when Newton converged, it lies in the region and it is closer to its own start than
/// half the distance to any other Pade root; where that fails the branch is split.
///
/// Exact special points:
///  - crossings of the imaginary axis: arg(N(jw) e^(-jw tau)/D(jw)) = -180 deg (mod 360)
///    (negative locus: 0 deg), solved on the unwrapped phase (sum of the factors' angles)
///    by bracketing and bisection, then k = 1/|G(jw)| and a Newton polish of f = 0 in (w, k);
///  - multiple roots (breakaways): f = f' = 0 <=> N D' - N' D + tau N D = 0, a polynomial,
///    with k = -D(s) e^(s tau)/N(s) real in [0, k_max].
/// The Pade(n) loci of the requested orders are returned beside the exact one with their first
/// crossings, so a user sees where the approximation holds.
#include "core/rlocus/root_locus.h"

#include <vector>

namespace ardrone::rlocus {

struct DelayLocusOptions {
    double kMax = 100.0;
    LocusSign sign = LocusSign::Positive;
    int pointsHint = 400;
    double stepFraction = 0.01;
    std::vector<int> padeOrders = {1, 2, 3, 5}; ///< comparison loci (each 1..10)
    int trackingOrder = 8;                      ///< Pade order that seeds Newton (1..10)
    /// |s| bound of the followed region [rad/s]; 0 = trackingOrder / tau.
    double regionRadius = 0.0;
};

struct PadeComparison {
    int order = 0;
    RootLocus locus; ///< of G(s) Pade_order(s)
    bool hasCrossing = false;
    Crossing firstCrossing;         ///< smallest-gain crossing of the Pade loop
    double relativeGainError = 0.0; ///< (k_pade - k_exact)/k_exact of the first crossings
};

/// Stability limit: the smallest gain with a root on the imaginary axis.
struct StabilityLimit {
    bool found = false;
    double k = 0.0;
    double omega = 0.0; ///< [rad/s]
};

struct DelayLocus {
    lti::Polynomial num, den;
    double delay = 0.0; ///< tau [s]
    LocusSign sign = LocusSign::Positive;
    double kMax = 0.0;
    double regionRadius = 0.0; ///< [rad/s]
    int trackingOrder = 0;
    std::vector<double> gains;
    std::vector<Branch> branches; ///< exact roots, each a continuous run
    std::vector<Breakaway> breakaways;
    std::vector<Crossing> crossings; ///< exact, 0 < k <= kMax, sorted by k
    StabilityLimit stabilityLimit;   ///< exact, independent of kMax
    std::vector<PadeComparison> pade;
    std::vector<std::string> warnings;
};

/// InputError for tau <= 0 or not finite, k_max <= 0, Pade orders outside 1..10, improper G.
DelayLocus delayRootLocus(const lti::Polynomial& num, const lti::Polynomial& den, double delay,
                          const DelayLocusOptions& options = {});

/// Exact imaginary-axis crossings of 1 + k G(s) e^(-s tau) with 0 < k <= kMax, sorted by k
/// (at most maxCount of them, lowest frequencies first).
std::vector<Crossing> delayCrossings(const lti::Polynomial& num, const lti::Polynomial& den,
                                     double delay, double kMax,
                                     LocusSign sign = LocusSign::Positive, int maxCount = 64);

/// The smallest crossing gain with the exact delay (any k > 0).
StabilityLimit delayStabilityLimit(const lti::Polynomial& num, const lti::Polynomial& den,
                                   double delay, LocusSign sign = LocusSign::Positive);

/// Multiple roots of D + k N e^(-s tau) with 0 <= k <= kMax.
std::vector<Breakaway> delayBreakawayPoints(const lti::Polynomial& num, const lti::Polynomial& den,
                                            double delay, double kMax,
                                            LocusSign sign = LocusSign::Positive);

/// Newton on D(s) + k Ns(s) e^(-s tau) = 0 from `start` (Ns = N, or -N for the negative locus);
/// false if it did not converge.
bool refineDelayRoot(const lti::Polynomial& num, const lti::Polynomial& den, double delay, double k,
                     LocusSign sign, Complex& root);

/// The dominant closed-loop roots of D(s) + k N(s) e^(-s tau) = 0 (exact delay): the roots of
/// the Pade loop padeNum/padeDen at k with |s| <= radius, each refined by Newton on the exact
/// quasi-polynomial (refineDelayRoot); kept when converged inside the region, duplicates
/// merged, sorted by decreasing real part.
std::vector<Complex> dominantDelayRoots(const lti::Polynomial& num, const lti::Polynomial& den,
                                        double delay, const lti::Polynomial& padeNum,
                                        const lti::Polynomial& padeDen, double k, double radius);

} // namespace ardrone::rlocus
