#include "core/common/error.h"
#include "core/lti/balance.h"
#include "core/lti/horner.h"
#include "core/lti/polynomial.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace ardrone::lti {

namespace {

using detail::absSum;
using detail::horner;

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// First clustering radius (relative to |root|) for multiple-root detection; halved by
/// kClusterShrink until kClusterMinRadius.
constexpr double kClusterStartRadius = 5e-2;
constexpr double kClusterShrink = 0.1;
constexpr double kClusterMinRadius = 1e-10;
/// Newton iterations for polishing (quadratic convergence needs 1-3 from eig starting points).
constexpr int kMaxNewtonSteps = 12;

/// Largest degree whose companion matrix has a fixed maximum size: neither the matrix nor
/// Eigen's RealSchur on it allocates.
constexpr int kSmallDegree = 16;

/// Eigenvalues of the balanced companion matrix of monic x^n + a[1] x^(n-1) + ... + a[n] by
/// Eigen's RealSchur (T only, no Schur vectors; the companion matrix is upper Hessenberg
/// already). Matrix is MatrixXd or a fixed-maximum-size matrix.
template <typename Matrix>
void schurCompanionEigenvalues(const std::vector<double>& a, int n, std::vector<Complex>& out)
{
    using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1, Eigen::ColMajor,
                                 Matrix::MaxRowsAtCompileTime, 1>;
    Matrix H = Matrix::Zero(n, n);
    for (int j = 0; j < n; ++j)
        H(0, j) = -a[static_cast<std::size_t>(j) + 1];
    for (int i = 1; i < n; ++i)
        H(i, i - 1) = 1.0;
    Vector d(n);
    // Diagonal similarity by powers of two, keeps Hessenberg form.
    if (!detail::balance(H, d))
        throw ComputationError("polynomial roots: the coefficients divided by the leading one "
                               "overflow (degree " +
                               std::to_string(n) + "; the input's magnitudes are too far apart)");
    const double scale = H.cwiseAbs().maxCoeff();
    H /= scale;
    Eigen::RealSchur<Matrix> schur(n);
    schur.computeFromHessenberg(H, H, false);
    if (schur.info() != Eigen::Success)
        throw ComputationError("polynomial roots: the companion-matrix QR iteration did not "
                               "converge (degree " +
                               std::to_string(n) + ")");
    const Matrix& T = schur.matrixT();
    out.clear();
    int i = 0;
    while (i < n) {
        if (i == n - 1 || T(i + 1, i) == 0.0) {
            out.emplace_back(T(i, i) * scale, 0.0);
            ++i;
            continue;
        }
        // 2 x 2 block: eigenvalues (T11 + T00)/2 +- sqrt(p^2 + T10 T01), p = (T00 - T11)/2.
        const double p = 0.5 * (T(i, i) - T(i + 1, i + 1));
        const double maxval = std::max({std::abs(p), std::abs(T(i + 1, i)), std::abs(T(i, i + 1))});
        const double p0 = p / maxval;
        const double z =
            maxval * std::sqrt(std::abs(p0 * p0 + (T(i + 1, i) / maxval) * (T(i, i + 1) / maxval)));
        const double re = (T(i + 1, i + 1) + p) * scale;
        out.emplace_back(re, std::abs(z) * scale);
        out.emplace_back(re, -std::abs(z) * scale);
        i += 2;
    }
}

void companionEigenvalues(const std::vector<double>& a, int n, std::vector<Complex>& out)
{
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                kSmallDegree, kSmallDegree>;
    if (n <= kSmallDegree)
        schurCompanionEigenvalues<Small>(a, n, out);
    else
        schurCompanionEigenvalues<Eigen::MatrixXd>(a, n, out);
}

void rawRoots(const std::vector<double>& a, int n, std::vector<Complex>& out)
{
    // a is monic, a[0] = 1
    out.clear();
    if (n == 1) {
        out.emplace_back(-a[1], 0.0);
        return;
    }
    if (n == 2) {
        const double b = a[1];
        const double c = a[2];
        const double scale = std::max(std::abs(b), std::sqrt(std::abs(c)));
        const double bs = b / scale;
        const double cs = c / (scale * scale);
        const double disc = bs * bs - 4.0 * cs;
        if (disc >= 0.0) {
            const double q = -0.5 * (bs + std::copysign(std::sqrt(disc), bs));
            out.emplace_back(q * scale, 0.0);
            out.emplace_back(cs / q * scale, 0.0);
        } else {
            const double re = -0.5 * bs * scale;
            const double im = 0.5 * std::sqrt(-disc) * scale;
            out.emplace_back(re, im);
            out.emplace_back(re, -im);
        }
        return;
    }
    companionEigenvalues(a, n, out);
}

/// Polishing of raw roots against the original coefficients, see polynomial.h.
class RootPolisher {
public:
    RootPolisher(const std::vector<double>& monicCoefficients, int n,
                 const std::vector<Complex>& raw)
        : a_(monicCoefficients), n_(n), raw_(raw)
    {
        // Conjugate partners: the raw roots come as exact pairs (z, conj z) or real values.
        partner_.resize(raw_.size());
        for (std::size_t i = 0; i < raw_.size(); ++i) {
            if (raw_[i].imag() == 0.0)
                partner_[i] = i;
            else if (raw_[i].imag() > 0.0 && i + 1 < raw_.size() &&
                     raw_[i + 1] == std::conj(raw_[i]))
                partner_[i] = i + 1, partner_[i + 1] = i;
            else if (raw_[i].imag() < 0.0 && i > 0 && partner_[i - 1] == i) {
                // set above
            } else
                symmetric_ = false;
        }
    }

    bool run(std::vector<Complex>& out)
    {
        if (!symmetric_)
            return false;
        out.clear();
        // Fast path (the common case): no two roots within the first clustering radius.
        bool isolated = true;
        for (std::size_t i = 0; i < raw_.size() && isolated; ++i)
            for (std::size_t j = i + 1; j < raw_.size(); ++j)
                if (std::abs(raw_[i] - raw_[j]) <=
                    kClusterStartRadius * std::max(std::abs(raw_[i]), std::abs(raw_[j]))) {
                    isolated = false;
                    break;
                }
        if (isolated) {
            for (const Complex& z : raw_) {
                if (z.imag() == 0.0) {
                    out.emplace_back(newtonSimple(z).real(), 0.0);
                } else if (z.imag() > 0.0) {
                    const Complex polished = newtonSimple(z);
                    out.push_back(polished);
                    out.push_back(std::conj(polished));
                }
            }
            return out.size() == raw_.size();
        }
        std::vector<std::size_t> all(raw_.size());
        std::iota(all.begin(), all.end(), 0);
        processGroup(all, kClusterStartRadius, out);
        return out.size() == raw_.size();
    }

    /// Newton on p from z, keeping steps only while |p| decreases.
    Complex newtonSimple(Complex z) const
    {
        Complex p, dp;
        horner(a_.data(), n_, z, p, dp);
        double absP = std::abs(p);
        for (int it = 0; it < kMaxNewtonSteps && absP > 0.0; ++it) {
            if (dp == 0.0)
                break;
            const Complex step = p / dp;
            const Complex candidate = z - step;
            Complex pc, dpc;
            horner(a_.data(), n_, candidate, pc, dpc);
            if (!(std::abs(pc) < absP))
                break;
            z = candidate;
            p = pc;
            dp = dpc;
            absP = std::abs(pc);
            if (std::abs(step) <= kEps * std::abs(z))
                break;
        }
        return z;
    }

private:
    const std::vector<double>& derivativeCoefficients(int order)
    {
        while (static_cast<int>(derivs_.size()) <= order) {
            if (derivs_.empty()) {
                derivs_.push_back(a_);
                continue;
            }
            const std::vector<double>& prev = derivs_.back();
            const int deg = static_cast<int>(prev.size()) - 1;
            std::vector<double> d(std::max(deg, 1), 0.0);
            for (int i = 0; i < deg; ++i)
                d[i] = prev[i] * (deg - i);
            derivs_.push_back(d);
        }
        return derivs_[order];
    }

    /// Tries c as a root of multiplicity m; returns true and the refined value if it is one.
    bool tryMultiple(Complex& c, int m)
    {
        const std::vector<double>& q = derivativeCoefficients(m - 1);
        const int qn = static_cast<int>(q.size()) - 1;
        if (qn < 1)
            return false;
        // Newton on the simple root of p^(m-1).
        for (int it = 0; it < kMaxNewtonSteps; ++it) {
            Complex v, dv;
            horner(q.data(), qn, c, v, dv);
            if (dv == 0.0)
                break;
            const Complex step = v / dv;
            c -= step;
            if (std::abs(step) <= 2.0 * kEps * std::abs(c))
                break;
        }
        // p^(j)(c) must vanish to rounding level for j = 0..m-2.
        for (int j = 0; j <= m - 2; ++j) {
            const std::vector<double>& d = derivativeCoefficients(j);
            const int dn = static_cast<int>(d.size()) - 1;
            Complex v, dv;
            horner(d.data(), dn, c, v, dv);
            const double bound = 2.0 * (dn + 1) * kEps * absSum(d.data(), dn, std::abs(c));
            if (!(std::abs(v) <= bound))
                return false;
        }
        return true;
    }

    void processGroup(const std::vector<std::size_t>& group, double radius,
                      std::vector<Complex>& out)
    {
        // Single-linkage clusters: |zi - zj| <= radius * max(|zi|, |zj|).
        const std::size_t g = group.size();
        std::vector<int> label(g, -1);
        int clusters = 0;
        for (std::size_t i = 0; i < g; ++i) {
            if (label[i] >= 0)
                continue;
            label[i] = clusters;
            std::vector<std::size_t> stack{i};
            while (!stack.empty()) {
                const std::size_t k = stack.back();
                stack.pop_back();
                for (std::size_t j = 0; j < g; ++j) {
                    if (label[j] >= 0)
                        continue;
                    const Complex zk = raw_[group[k]];
                    const Complex zj = raw_[group[j]];
                    if (std::abs(zk - zj) <= radius * std::max(std::abs(zk), std::abs(zj))) {
                        label[j] = clusters;
                        stack.push_back(j);
                    }
                }
            }
            ++clusters;
        }
        for (int cl = 0; cl < clusters; ++cl) {
            std::vector<std::size_t> members;
            for (std::size_t i = 0; i < g; ++i)
                if (label[i] == cl)
                    members.push_back(group[i]);
            const std::size_t first = members.front();
            const bool selfConjugate =
                std::find(members.begin(), members.end(), partner_[first]) != members.end();
            if (!selfConjugate && raw_[first].imag() < 0.0)
                continue; // mirrored from the upper half plane
            if (members.size() == 1) {
                const Complex z = raw_[first];
                if (z.imag() == 0.0) {
                    out.emplace_back(newtonSimple(z).real(), 0.0);
                } else {
                    const Complex polished = newtonSimple(z);
                    out.push_back(polished);
                    out.push_back(std::conj(polished));
                }
                continue;
            }
            Complex mean = 0.0;
            for (std::size_t k : members)
                mean += raw_[k];
            mean /= static_cast<double>(members.size());
            if (selfConjugate)
                mean = Complex(mean.real(), 0.0);
            Complex c = mean;
            const int m = static_cast<int>(members.size());
            if (tryMultiple(c, m)) {
                if (selfConjugate) {
                    for (int k = 0; k < m; ++k)
                        out.emplace_back(c.real(), 0.0);
                } else {
                    for (int k = 0; k < m; ++k)
                        out.push_back(c);
                    for (int k = 0; k < m; ++k)
                        out.push_back(std::conj(c));
                }
                continue;
            }
            if (radius * kClusterShrink >= kClusterMinRadius) {
                processGroup(members, radius * kClusterShrink, out);
                continue;
            }
            for (std::size_t k : members) {
                const Complex z = raw_[k];
                if (z.imag() == 0.0) {
                    out.emplace_back(newtonSimple(z).real(), 0.0);
                } else if (z.imag() > 0.0 || !selfConjugate) {
                    const Complex polished = newtonSimple(z);
                    out.push_back(polished);
                    out.push_back(std::conj(polished));
                }
            }
        }
    }

    const std::vector<double>& a_;
    int n_;
    const std::vector<Complex>& raw_;
    std::vector<std::size_t> partner_;
    std::vector<std::vector<double>> derivs_;
    bool symmetric_ = true;
};

} // namespace

std::vector<Complex> Polynomial::roots() const
{
    std::vector<Complex> result;
    const int n = degree();
    if (n == 0)
        return result;
    // Exact zero roots from trailing zero coefficients.
    int zeroRoots = 0;
    while (zeroRoots < n && c_[static_cast<std::size_t>(n - zeroRoots)] == 0.0)
        ++zeroRoots;
    const int m = n - zeroRoots;
    result.reserve(static_cast<std::size_t>(n));
    if (m > 0) {
        std::vector<double> a(static_cast<std::size_t>(m) + 1);
        const double lead = c_[0];
        for (int i = 0; i <= m; ++i)
            a[static_cast<std::size_t>(i)] = c_[static_cast<std::size_t>(i)] / lead;
        a[0] = 1.0;
        std::vector<Complex> raw;
        raw.reserve(static_cast<std::size_t>(m));
        rawRoots(a, m, raw);
        if (m == 1) {
            result = raw;
        } else {
            RootPolisher polisher(a, m, raw);
            if (!polisher.run(result)) {
                result.clear();
                for (const Complex& z : raw)
                    result.push_back(polisher.newtonSimple(z));
            }
        }
    }
    for (int i = 0; i < zeroRoots; ++i)
        result.emplace_back(0.0, 0.0);
    return result;
}

} // namespace ardrone::lti
