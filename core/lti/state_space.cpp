#include "core/lti/state_space.h"

#include "core/common/error.h"
#include "core/lti/balance.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <sstream>

namespace ardrone::lti {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// Numerator coefficients below this multiple of eps * |operands| are subtraction noise.
constexpr double kNoiseFactor = 64.0;

void requireSize(const Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols, const char* name)
{
    if (M.rows() != rows || M.cols() != cols) {
        std::ostringstream text;
        text << "state space: " << name << " is " << M.rows() << "x" << M.cols() << ", expected "
             << rows << "x" << cols << " (SISO)";
        throw InputError(text.str());
    }
    if (!M.allFinite())
        throw InputError(std::string("state space: ") + name + " has non-finite entries");
}

} // namespace

void StateSpace::validate() const
{
    const Eigen::Index n = A.rows();
    requireSize(A, n, n, "A");
    requireSize(B, n, 1, "B");
    requireSize(C, 1, n, "C");
    requireSize(D, 1, 1, "D");
    if (!std::isfinite(delay) || delay < 0.0)
        throw InputError("state space: delay must be finite and >= 0 s");
    if (!std::isfinite(sampleTime) || sampleTime < 0.0)
        throw InputError("state space: sample time must be finite and >= 0 s");
    if (delaySamples < 0)
        throw InputError("state space: delaySamples must be >= 0");
    if (sampleTime > 0.0 && delay != 0.0)
        throw InputError("state space: a discrete system carries its delay in delaySamples");
    if (sampleTime == 0.0 && delaySamples != 0)
        throw InputError("state space: delaySamples is for discrete systems only");
}

std::vector<Complex> StateSpace::poles() const
{
    validate();
    std::vector<Complex> result;
    if (A.rows() == 0)
        return result;
    Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
    if (solver.info() != Eigen::Success)
        throw ComputationError("state space: eigenvalues of A did not converge");
    for (Eigen::Index i = 0; i < A.rows(); ++i)
        result.push_back(solver.eigenvalues()(i));
    return result;
}

Polynomial characteristicPolynomial(const Eigen::MatrixXd& M)
{
    const Eigen::Index n = M.rows();
    if (M.cols() != n)
        throw InputError("characteristicPolynomial: matrix is not square");
    if (n == 0)
        return Polynomial({1.0});
    Eigen::MatrixXd H = M;
    if (n > 2) {
        Eigen::HessenbergDecomposition<Eigen::MatrixXd> hessenberg(M);
        H = hessenberg.matrixH();
    }
    // La Budde: p_k = (s - h_kk) p_{k-1} - sum_{i<k} h_ik (prod_{j=i+1..k} h_{j,j-1}) p_{i-1},
    // polynomials stored ascending (index = power) during the recurrence.
    std::vector<std::vector<double>> p(static_cast<std::size_t>(n) + 1);
    p[0] = {1.0};
    for (Eigen::Index k = 1; k <= n; ++k) {
        const std::vector<double>& prev = p[static_cast<std::size_t>(k - 1)];
        std::vector<double> next(static_cast<std::size_t>(k) + 1, 0.0);
        const double hkk = H(k - 1, k - 1);
        for (std::size_t j = 0; j < prev.size(); ++j) {
            next[j + 1] += prev[j];
            next[j] -= hkk * prev[j];
        }
        double product = 1.0;
        for (Eigen::Index i = k - 1; i >= 1; --i) {
            product *= H(i, i - 1); // h_{i+1,i} in 1-based terms
            const double factor = H(i - 1, k - 1) * product;
            if (factor == 0.0)
                continue;
            const std::vector<double>& older = p[static_cast<std::size_t>(i - 1)];
            for (std::size_t j = 0; j < older.size(); ++j)
                next[j] -= factor * older[j];
        }
        p[static_cast<std::size_t>(k)] = next;
    }
    std::vector<double> descending(p.back().rbegin(), p.back().rend());
    return Polynomial(std::move(descending));
}

StateSpace toStateSpace(const TransferFunction& tf)
{
    tf.validate();
    if (!tf.isProper()) {
        std::ostringstream text;
        text << "toStateSpace: the transfer function is improper (numerator degree "
             << tf.num.degree() << " > denominator degree " << tf.den.degree() << ")";
        throw InputError(text.str());
    }
    const int n = tf.den.degree();
    const double a0 = tf.den.leading();
    std::vector<double> a(static_cast<std::size_t>(n) + 1);
    std::vector<double> b(static_cast<std::size_t>(n) + 1, 0.0);
    for (int i = 0; i <= n; ++i)
        a[static_cast<std::size_t>(i)] = tf.den.coefficients()[static_cast<std::size_t>(i)] / a0;
    const std::vector<double>& nc = tf.num.coefficients();
    for (std::size_t i = 0; i < nc.size(); ++i)
        b[b.size() - nc.size() + i] = nc[i] / a0;
    StateSpace ss;
    ss.delay = tf.delay;
    ss.sampleTime = tf.sampleTime;
    ss.delaySamples = tf.delaySamples;
    const double d = b[0];
    ss.D = Eigen::MatrixXd::Constant(1, 1, d);
    ss.A = Eigen::MatrixXd::Zero(n, n);
    ss.B = Eigen::MatrixXd::Zero(n, 1);
    ss.C = Eigen::MatrixXd::Zero(1, n);
    if (n == 0)
        return ss;
    for (int j = 0; j < n; ++j) {
        ss.A(0, j) = -a[static_cast<std::size_t>(j) + 1];
        ss.C(0, j) = b[static_cast<std::size_t>(j) + 1] - a[static_cast<std::size_t>(j) + 1] * d;
    }
    for (int i = 1; i < n; ++i)
        ss.A(i, i - 1) = 1.0;
    ss.B(0, 0) = 1.0;
    Eigen::VectorXd scale(n);
    if (!detail::balance(ss.A, scale))
        throw ComputationError("state space: the denominator divided by its leading coefficient "
                               "overflows (the input's magnitudes are too far apart)");
    // A <- D^-1 A D, so B <- D^-1 B, C <- C D.
    ss.B.array().col(0) /= scale.array();
    ss.C.array().row(0) *= scale.transpose().array();
    return ss;
}

TransferFunction toTransferFunction(const StateSpace& ss)
{
    ss.validate();
    TransferFunction tf;
    tf.sampleTime = ss.sampleTime;
    tf.delay = ss.delay;
    tf.delaySamples = ss.delaySamples;
    const double d = ss.D(0, 0);
    if (ss.order() == 0) {
        tf.num = Polynomial({d});
        tf.den = Polynomial({1.0});
        return tf;
    }
    const Polynomial open = characteristicPolynomial(ss.A);
    const Polynomial closed = characteristicPolynomial(ss.A - ss.B * ss.C);
    std::vector<double> num(open.coefficients().size(), 0.0);
    const std::vector<double>& co = open.coefficients();
    const std::vector<double>& cc = closed.coefficients();
    const int n = ss.order();
    for (std::size_t i = 0; i < num.size(); ++i) {
        const double difference = cc[i] - co[i];
        const double noise = kNoiseFactor * n * kEps * (std::abs(cc[i]) + std::abs(co[i]));
        num[i] = (std::abs(difference) <= noise ? 0.0 : difference) + d * co[i];
    }
    tf.num = Polynomial(std::move(num));
    tf.den = open;
    return tf;
}

} // namespace ardrone::lti
