#pragma once
/// \file Real polynomials in descending powers (MATLAB order): p(s) = c[0] s^n + ... + c[n].
///
/// Arithmetic in polynomial.cpp, roots in polynomial_roots.cpp.
/// Roots: eigenvalues of the balanced companion matrix (Eigen's RealSchur, on a fixed-maximum-
/// size matrix up to degree 16 so that nothing allocates), then polishing on the ORIGINAL
/// coefficients (no deflation). Eigenvalues of a root of multiplicity m scatter on a circle of
/// radius ~ (eps * cond)^(1/m); polishing therefore first clusters them and tests each cluster
/// for being one multiple root: the cluster mean is refined by Newton on p^(m-1) (where the root
/// is simple) and accepted when p, p', ..., p^(m-2) vanish there to rounding level. Clusters that
/// fail the test are split with a smaller radius; single roots get Newton steps on p that are
/// kept only while they reduce |p|. Measured (tests/core/lti/test_lti.cpp, polynomialRoots*):
///   (s+1)^3, (s+1)^2 (s+2), (s+2)^5, (s^2+2s+5)^2: all roots to < 1e-13 (relative);
///   (s+1)^2 (s+1.001): all three to ~1e-10 (the coefficient rounding alone allows ~1e-6);
///   Wilkinson W(10) = prod (s-k), k=1..10: every root to < 1e-9 (raw eig: ~1e-10..1e-9);
///   s^2 + 2s + 1 - d (two roots 2 sqrt(d) apart, near breakaway): correct to ~eps/sqrt(d).
/// Cost (bench/bench_polynomial.cpp, CPU medians under load): degree 3 / 5 / 8 / 12: 1.4 / 3.5 /
/// 9.6 / 23 us; (s+2)^5 6.2 us; W(10) 10.6 us (the former hand-written eigenvalue-only Francis
/// QR: 0.9 / 2.3 / 7.4 / 17, 5.4, 9.8 us).
#include <complex>
#include <initializer_list>
#include <string>
#include <vector>

namespace ardrone::lti {

using Complex = std::complex<double>;

class Polynomial {
public:
    /// The zero polynomial.
    Polynomial();
    /// Descending coefficients; leading zeros are trimmed; NaN/Inf -> InputError.
    Polynomial(std::vector<double> coefficients);
    Polynomial(std::initializer_list<double> coefficients);

    /// Real polynomial leading * prod (s - r_i); complex roots must come in conjugate pairs
    /// (matched within 1e-8 relative), otherwise InputError.
    static Polynomial fromRoots(const std::vector<Complex>& roots, double leading = 1.0);
    /// The monomial c s^n.
    static Polynomial monomial(int n, double c = 1.0);

    /// Degree; the zero polynomial has degree 0 (see isZero()).
    int degree() const { return static_cast<int>(c_.size()) - 1; }
    bool isZero() const { return c_.size() == 1 && c_[0] == 0.0; }
    const std::vector<double>& coefficients() const { return c_; }
    double leading() const { return c_.front(); }
    /// Coefficient of s^power (0 beyond the degree).
    double coefficientOfPower(int power) const;

    double operator()(double s) const;
    Complex operator()(Complex s) const;
    /// p(s) and p'(s) in one Horner pass.
    void evaluateWithDerivative(Complex s, Complex& value, Complex& derivativeValue) const;

    Polynomial derivative() const;
    /// Divided by the leading coefficient (InputError for the zero polynomial).
    Polynomial monic() const;

    /// All degree() roots (with multiplicity), conjugate pairs exact, see the file comment.
    std::vector<Complex> roots() const;

    /// |a - b| coefficient-wise <= absTol + relTol * max|coefficient| (degrees may differ by
    /// leading coefficients within tolerance).
    bool isApprox(const Polynomial& other, double relTol = 1e-12, double absTol = 0.0) const;

    /// "s^2 + 5.82 s + 1.375e-11" with the given variable name.
    std::string toString(const std::string& variable = "s", int precision = 6) const;

    Polynomial& operator+=(const Polynomial& other);
    Polynomial& operator-=(const Polynomial& other);
    Polynomial& operator*=(const Polynomial& other);
    Polynomial& operator*=(double scalar);

private:
    void trim();
    std::vector<double> c_;
};

Polynomial operator+(const Polynomial& a, const Polynomial& b);
Polynomial operator-(const Polynomial& a, const Polynomial& b);
Polynomial operator*(const Polynomial& a, const Polynomial& b);
Polynomial operator-(const Polynomial& a);
Polynomial operator+(const Polynomial& a, double b);
Polynomial operator+(double a, const Polynomial& b);
Polynomial operator-(const Polynomial& a, double b);
Polynomial operator-(double a, const Polynomial& b);
Polynomial operator*(const Polynomial& a, double b);
Polynomial operator*(double a, const Polynomial& b);
Polynomial operator/(const Polynomial& a, double b);

/// Exact coefficient equality (after trimming); use isApprox for tolerances.
bool operator==(const Polynomial& a, const Polynomial& b);
bool operator!=(const Polynomial& a, const Polynomial& b);

/// Euclidean division a = q b + r with deg r < deg b (InputError when b is zero).
struct PolynomialDivision {
    Polynomial quotient, remainder;
};
PolynomialDivision divide(const Polynomial& a, const Polynomial& b);

/// Convenience: s (the Laplace or z variable).
inline Polynomial variable()
{
    return Polynomial({1.0, 0.0});
}

} // namespace ardrone::lti
