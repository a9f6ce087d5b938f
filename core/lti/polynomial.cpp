#include "core/lti/polynomial.h"

#include "core/common/error.h"
#include "core/lti/horner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ardrone::lti {

namespace {

/// Complex roots whose conjugates agree within this relative distance form one real quadratic.
constexpr double kConjugateMatchTol = 1e-8;

void checkFinite(const std::vector<double>& c)
{
    for (std::size_t i = 0; i < c.size(); ++i)
        if (!std::isfinite(c[i])) {
            std::ostringstream text;
            text << "polynomial coefficient " << i << " (of s^" << (c.size() - 1 - i)
                 << ") is not finite: " << c[i];
            throw InputError(text.str());
        }
}

} // namespace

Polynomial::Polynomial() : c_{0.0} {}

Polynomial::Polynomial(std::vector<double> coefficients) : c_(std::move(coefficients))
{
    checkFinite(c_);
    trim();
}

Polynomial::Polynomial(std::initializer_list<double> coefficients) : c_(coefficients)
{
    checkFinite(c_);
    trim();
}

void Polynomial::trim()
{
    std::size_t first = 0;
    while (first + 1 < c_.size() && c_[first] == 0.0)
        ++first;
    if (first > 0)
        c_.erase(c_.begin(), c_.begin() + static_cast<std::ptrdiff_t>(first));
    if (c_.empty())
        c_.push_back(0.0);
}

Polynomial Polynomial::monomial(int n, double c)
{
    if (n < 0)
        throw InputError("monomial power must be >= 0, got " + std::to_string(n));
    std::vector<double> coefficients(static_cast<std::size_t>(n) + 1, 0.0);
    coefficients[0] = c;
    return Polynomial(std::move(coefficients));
}

Polynomial Polynomial::fromRoots(const std::vector<Complex>& roots, double leading)
{
    if (!std::isfinite(leading))
        throw InputError("fromRoots: the leading coefficient is not finite");
    std::vector<bool> used(roots.size(), false);
    std::vector<double> c{leading};
    auto multiply = [&c](const std::vector<double>& factor) {
        std::vector<double> result(c.size() + factor.size() - 1, 0.0);
        for (std::size_t i = 0; i < c.size(); ++i)
            for (std::size_t j = 0; j < factor.size(); ++j)
                result[i + j] += c[i] * factor[j];
        c.swap(result);
    };
    for (std::size_t i = 0; i < roots.size(); ++i) {
        const Complex r = roots[i];
        if (!std::isfinite(r.real()) || !std::isfinite(r.imag()))
            throw InputError("fromRoots: root " + std::to_string(i) + " is not finite");
        if (used[i])
            continue;
        used[i] = true;
        if (r.imag() == 0.0) {
            multiply({1.0, -r.real()});
            continue;
        }
        // Find the conjugate partner.
        std::size_t best = roots.size();
        double bestDistance = std::numeric_limits<double>::infinity();
        for (std::size_t j = i + 1; j < roots.size(); ++j) {
            if (used[j])
                continue;
            const double d = std::abs(roots[j] - std::conj(r));
            if (d < bestDistance) {
                bestDistance = d;
                best = j;
            }
        }
        if (best == roots.size() || bestDistance > kConjugateMatchTol * std::abs(r)) {
            std::ostringstream text;
            text << "fromRoots: complex root " << r.real() << (r.imag() >= 0 ? "+" : "") << r.imag()
                 << "i has no conjugate partner (real coefficients need pairs)";
            throw InputError(text.str());
        }
        used[best] = true;
        const Complex avg = 0.5 * (r + std::conj(roots[best]));
        multiply({1.0, -2.0 * avg.real(), std::norm(avg)});
    }
    return Polynomial(std::move(c));
}

double Polynomial::coefficientOfPower(int power) const
{
    const int n = degree();
    if (power < 0 || power > n)
        return 0.0;
    return c_[static_cast<std::size_t>(n - power)];
}

double Polynomial::operator()(double s) const
{
    double p = c_[0];
    for (std::size_t i = 1; i < c_.size(); ++i)
        p = p * s + c_[i];
    return p;
}

Complex Polynomial::operator()(Complex s) const
{
    Complex p = c_[0];
    for (std::size_t i = 1; i < c_.size(); ++i)
        p = p * s + c_[i];
    return p;
}

void Polynomial::evaluateWithDerivative(Complex s, Complex& value, Complex& derivativeValue) const
{
    detail::horner(c_.data(), degree(), s, value, derivativeValue);
}

Polynomial Polynomial::derivative() const
{
    const int n = degree();
    if (n == 0)
        return Polynomial();
    std::vector<double> d(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        d[static_cast<std::size_t>(i)] = c_[static_cast<std::size_t>(i)] * (n - i);
    return Polynomial(std::move(d));
}

Polynomial Polynomial::monic() const
{
    if (isZero())
        throw InputError("cannot normalise the zero polynomial");
    return *this / leading();
}

bool Polynomial::isApprox(const Polynomial& other, double relTol, double absTol) const
{
    const int n = std::max(degree(), other.degree());
    double scale = 0.0;
    for (int k = 0; k <= n; ++k)
        scale = std::max(
            {scale, std::abs(coefficientOfPower(k)), std::abs(other.coefficientOfPower(k))});
    for (int k = 0; k <= n; ++k)
        if (std::abs(coefficientOfPower(k) - other.coefficientOfPower(k)) > absTol + relTol * scale)
            return false;
    return true;
}

std::string Polynomial::toString(const std::string& variable, int precision) const
{
    std::ostringstream text;
    text.precision(precision);
    const int n = degree();
    bool first = true;
    for (int i = 0; i <= n; ++i) {
        const double c = c_[static_cast<std::size_t>(i)];
        const int power = n - i;
        if (c == 0.0 && !(n == 0))
            continue;
        const double magnitude = std::abs(c);
        if (first)
            text << (c < 0 ? "-" : "");
        else
            text << (c < 0 ? " - " : " + ");
        first = false;
        const bool showNumber = power == 0 || magnitude != 1.0;
        if (showNumber)
            text << magnitude;
        if (power > 0) {
            if (showNumber)
                text << " ";
            text << variable;
            if (power > 1)
                text << "^" << power;
        }
    }
    return text.str();
}

Polynomial& Polynomial::operator+=(const Polynomial& other)
{
    const std::size_t n = std::max(c_.size(), other.c_.size());
    std::vector<double> sum(n, 0.0);
    for (std::size_t i = 0; i < c_.size(); ++i)
        sum[n - c_.size() + i] += c_[i];
    for (std::size_t i = 0; i < other.c_.size(); ++i)
        sum[n - other.c_.size() + i] += other.c_[i];
    c_.swap(sum);
    trim();
    return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& other)
{
    return *this += -other;
}

Polynomial& Polynomial::operator*=(const Polynomial& other)
{
    if (isZero() || other.isZero()) {
        c_.assign(1, 0.0);
        return *this;
    }
    std::vector<double> product(c_.size() + other.c_.size() - 1, 0.0);
    for (std::size_t i = 0; i < c_.size(); ++i)
        for (std::size_t j = 0; j < other.c_.size(); ++j)
            product[i + j] += c_[i] * other.c_[j];
    c_.swap(product);
    trim();
    return *this;
}

Polynomial& Polynomial::operator*=(double scalar)
{
    if (!std::isfinite(scalar))
        throw InputError("polynomial scaled by a non-finite number");
    for (double& c : c_)
        c *= scalar;
    trim();
    if (scalar == 0.0)
        c_.assign(1, 0.0);
    return *this;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b)
{
    Polynomial r = a;
    return r += b;
}
Polynomial operator-(const Polynomial& a, const Polynomial& b)
{
    Polynomial r = a;
    return r -= b;
}
Polynomial operator*(const Polynomial& a, const Polynomial& b)
{
    Polynomial r = a;
    return r *= b;
}
Polynomial operator-(const Polynomial& a)
{
    return a * -1.0;
}
Polynomial operator+(const Polynomial& a, double b)
{
    return a + Polynomial({b});
}
Polynomial operator+(double a, const Polynomial& b)
{
    return Polynomial({a}) + b;
}
Polynomial operator-(const Polynomial& a, double b)
{
    return a - Polynomial({b});
}
Polynomial operator-(double a, const Polynomial& b)
{
    return Polynomial({a}) - b;
}
Polynomial operator*(const Polynomial& a, double b)
{
    Polynomial r = a;
    return r *= b;
}
Polynomial operator*(double a, const Polynomial& b)
{
    Polynomial r = b;
    return r *= a;
}
Polynomial operator/(const Polynomial& a, double b)
{
    if (b == 0.0 || !std::isfinite(b))
        throw InputError("polynomial divided by " + std::to_string(b));
    return a * (1.0 / b);
}

bool operator==(const Polynomial& a, const Polynomial& b)
{
    return a.coefficients() == b.coefficients();
}
bool operator!=(const Polynomial& a, const Polynomial& b)
{
    return !(a == b);
}

PolynomialDivision divide(const Polynomial& a, const Polynomial& b)
{
    if (b.isZero())
        throw InputError("polynomial division by the zero polynomial");
    const int na = a.degree();
    const int nb = b.degree();
    if (na < nb || a.isZero())
        return {Polynomial(), a};
    std::vector<double> r = a.coefficients();
    const std::vector<double>& d = b.coefficients();
    std::vector<double> q(static_cast<std::size_t>(na - nb) + 1, 0.0);
    for (int i = 0; i <= na - nb; ++i) {
        const double factor = r[static_cast<std::size_t>(i)] / d[0];
        q[static_cast<std::size_t>(i)] = factor;
        for (int j = 0; j <= nb; ++j)
            r[static_cast<std::size_t>(i + j)] -= factor * d[static_cast<std::size_t>(j)];
        r[static_cast<std::size_t>(i)] = 0.0;
    }
    std::vector<double> remainder(r.end() - std::max(nb, 1), r.end());
    return {Polynomial(std::move(q)), Polynomial(std::move(remainder))};
}

} // namespace ardrone::lti
