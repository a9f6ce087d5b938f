#include "core/lti/transfer_function.h"

#include "core/common/error.h"
#include "core/common/format.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ardrone::lti {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Sample times closer than this (relative) are the same.
constexpr double kSampleTimeRelTol = 1e-12;
/// |p(1)| below this multiple of eps * sum|c_i| counts as a root at z = 1.
constexpr double kRootAtOneTol = 64.0 * std::numeric_limits<double>::epsilon();

void requireSameSampleTime(const TransferFunction& a, const TransferFunction& b,
                           const char* operation)
{
    if (std::abs(a.sampleTime - b.sampleTime) >
        kSampleTimeRelTol * std::max(a.sampleTime, b.sampleTime)) {
        std::ostringstream text;
        text << operation << ": the systems have different sample times (" << a.sampleTime
             << " s and " << b.sampleTime << " s; 0 = continuous)";
        throw InputError(text.str());
    }
}

double absSumAtOne(const Polynomial& p)
{
    double sum = 0.0;
    for (double c : p.coefficients())
        sum += std::abs(c);
    return sum;
}

} // namespace

void TransferFunction::validate() const
{
    if (den.isZero())
        throw InputError("transfer function: the denominator is zero");
    if (!std::isfinite(delay) || delay < 0.0) {
        std::ostringstream text;
        text << "transfer function: delay must be finite and >= 0 s, got " << delay;
        throw InputError(text.str());
    }
    if (!std::isfinite(sampleTime) || sampleTime < 0.0) {
        std::ostringstream text;
        text << "transfer function: sample time must be finite and >= 0 s (0 = continuous), got "
             << sampleTime;
        throw InputError(text.str());
    }
    if (delaySamples < 0)
        throw InputError("transfer function: delaySamples must be >= 0, got " +
                         std::to_string(delaySamples));
    if (sampleTime > 0.0 && delay != 0.0)
        throw InputError("transfer function: a discrete system carries its delay in "
                         "delaySamples, not in delay (got delay " +
                         std::to_string(delay) + " s)");
    if (sampleTime == 0.0 && delaySamples != 0)
        throw InputError("transfer function: delaySamples is for discrete systems only");
}

std::vector<Complex> TransferFunction::poles() const
{
    validate();
    return den.roots();
}

std::vector<Complex> TransferFunction::zeros() const
{
    validate();
    if (num.isZero())
        return {};
    return num.roots();
}

double TransferFunction::dcGain() const
{
    validate();
    if (num.isZero())
        return 0.0;
    if (isContinuous()) {
        // Lowest non-zero coefficients: G ~ (b s^tn) / (a s^td) as s -> 0+.
        const std::vector<double>& n = num.coefficients();
        const std::vector<double>& d = den.coefficients();
        std::size_t tn = 0;
        while (n[n.size() - 1 - tn] == 0.0)
            ++tn;
        std::size_t td = 0;
        while (d[d.size() - 1 - td] == 0.0)
            ++td;
        const double ratio = n[n.size() - 1 - tn] / d[d.size() - 1 - td];
        if (tn > td)
            return 0.0;
        if (tn < td)
            return std::copysign(kInf, ratio);
        return ratio;
    }
    // Discrete: cancel common factors (z - 1), then G(1).
    Polynomial n = num;
    Polynomial d = den;
    const Polynomial zMinusOne({1.0, -1.0});
    auto rootAtOne = [](const Polynomial& p) {
        return std::abs(p(1.0)) <= kRootAtOneTol * absSumAtOne(p);
    };
    while (n.degree() > 0 && d.degree() > 0 && rootAtOne(n) && rootAtOne(d)) {
        n = divide(n, zMinusOne).quotient;
        d = divide(d, zMinusOne).quotient;
    }
    if (rootAtOne(n))
        return 0.0;
    if (rootAtOne(d))
        return std::copysign(kInf, n(1.0) * d.derivative()(1.0));
    return n(1.0) / d(1.0);
}

Complex TransferFunction::evaluate(Complex point) const
{
    const Complex ratio = num(point) / den(point);
    if (isContinuous())
        return delay == 0.0 ? ratio : ratio * std::exp(-point * delay);
    return delaySamples == 0 ? ratio : ratio * std::pow(point, -delaySamples);
}

Complex TransferFunction::frequencyResponse(double omega) const
{
    if (isContinuous())
        return evaluate(Complex(0.0, omega));
    return evaluate(std::polar(1.0, omega * sampleTime));
}

TransferFunction TransferFunction::scaled(double gain) const
{
    TransferFunction result = *this;
    result.num *= gain;
    return result;
}

TransferFunction makeTransferFunction(const Polynomial& num, const Polynomial& den, double delay,
                                      double sampleTime)
{
    TransferFunction tf{num, den, delay, sampleTime, 0};
    tf.validate();
    return tf;
}

TransferFunction absorbDiscreteDelay(const TransferFunction& tf)
{
    tf.validate();
    if (tf.delaySamples == 0)
        return tf;
    TransferFunction result = tf;
    result.den *= Polynomial::monomial(tf.delaySamples);
    result.delaySamples = 0;
    return result;
}

TransferFunction series(const TransferFunction& a, const TransferFunction& b)
{
    a.validate();
    b.validate();
    requireSameSampleTime(a, b, "series");
    TransferFunction result;
    result.num = a.num * b.num;
    result.den = a.den * b.den;
    result.delay = a.delay + b.delay;
    result.sampleTime = a.sampleTime;
    result.delaySamples = a.delaySamples + b.delaySamples;
    return result;
}

TransferFunction parallel(const TransferFunction& a, const TransferFunction& b)
{
    a.validate();
    b.validate();
    requireSameSampleTime(a, b, "parallel");
    TransferFunction x = a;
    TransferFunction y = b;
    if (a.isContinuous() && a.delay != b.delay) {
        std::ostringstream text;
        text << "parallel: the branches have different delays (" << a.delay << " s and " << b.delay
             << " s), the sum is not a rational transfer function with one delay; "
             << "replace the delays by pade() approximations first";
        throw ComputationError(text.str());
    }
    if (a.isDiscrete() && a.delaySamples != b.delaySamples) {
        x = absorbDiscreteDelay(a);
        y = absorbDiscreteDelay(b);
    }
    TransferFunction result;
    result.num = x.num * y.den + y.num * x.den;
    result.den = x.den * y.den;
    result.delay = x.delay;
    result.sampleTime = x.sampleTime;
    result.delaySamples = x.delaySamples;
    return result;
}

TransferFunction feedback(const TransferFunction& forward, const TransferFunction& feedbackPath,
                          int sign)
{
    forward.validate();
    feedbackPath.validate();
    requireSameSampleTime(forward, feedbackPath, "feedback");
    if (sign != 1 && sign != -1)
        throw InputError("feedback: sign must be -1 (negative) or +1 (positive), got " +
                         std::to_string(sign));
    if (feedbackPath.num.isZero() || forward.num.isZero())
        return forward;
    if (forward.isContinuous() && (forward.delay > 0.0 || feedbackPath.delay > 0.0)) {
        std::ostringstream text;
        text << "feedback: the loop contains a delay of " << (forward.delay + feedbackPath.delay)
             << " s, so the closed loop is not a rational transfer function; replace the delay "
                "by a Pade approximation (pade(delay, order)) or simulate it exactly";
        throw ComputationError(text.str());
    }
    const TransferFunction g = absorbDiscreteDelay(forward);
    const TransferFunction h = absorbDiscreteDelay(feedbackPath);
    TransferFunction result;
    result.num = g.num * h.den;
    result.den = g.den * h.den - static_cast<double>(sign) * (g.num * h.num);
    result.sampleTime = g.sampleTime;
    if (result.den.isZero())
        throw ComputationError("feedback: the closed-loop denominator 1 - sign*G*H is "
                               "identically zero (singular algebraic loop)");
    return result;
}

TransferFunction feedback(const TransferFunction& forward)
{
    return feedback(forward, TransferFunction{{1.0}, {1.0}, 0.0, forward.sampleTime, 0}, -1);
}

TransferFunction minimalRealization(const TransferFunction& tf, double tol)
{
    tf.validate();
    if (!(tol >= 0.0) || !std::isfinite(tol))
        throw InputError("minimalRealization: tolerance must be finite and >= 0");
    if (tf.num.isZero())
        return TransferFunction{{0.0}, {1.0}, tf.delay, tf.sampleTime, tf.delaySamples};
    std::vector<Complex> zeros = tf.num.roots();
    std::vector<Complex> poles = tf.den.roots();
    std::vector<bool> zeroUsed(zeros.size(), false);
    std::vector<bool> poleUsed(poles.size(), false);
    auto nearestPole = [&](Complex target, std::size_t exclude) {
        std::size_t best = poles.size();
        double bestDistance = kInf;
        for (std::size_t j = 0; j < poles.size(); ++j) {
            if (poleUsed[j] || j == exclude)
                continue;
            const double d = std::abs(poles[j] - target);
            if (d <= tol * std::max(1.0, std::abs(poles[j])) && d < bestDistance) {
                bestDistance = d;
                best = j;
            }
        }
        return best;
    };
    bool cancelled = false;
    for (std::size_t i = 0; i < zeros.size(); ++i) {
        const Complex z = zeros[i];
        if (zeroUsed[i] || z.imag() < 0.0)
            continue;
        if (z.imag() == 0.0) {
            const std::size_t p = nearestPole(z, poles.size());
            if (p < poles.size() && poles[p].imag() == 0.0) {
                zeroUsed[i] = poleUsed[p] = true;
                cancelled = true;
            }
            continue;
        }
        // Complex zero: cancel together with its conjugate.
        std::size_t partner = zeros.size();
        for (std::size_t k = 0; k < zeros.size(); ++k)
            if (!zeroUsed[k] && k != i && zeros[k] == std::conj(z)) {
                partner = k;
                break;
            }
        if (partner == zeros.size())
            continue;
        const std::size_t p = nearestPole(z, poles.size());
        if (p == poles.size())
            continue;
        const std::size_t q = nearestPole(std::conj(z), p);
        if (q == poles.size())
            continue;
        zeroUsed[i] = zeroUsed[partner] = poleUsed[p] = poleUsed[q] = true;
        cancelled = true;
    }
    if (!cancelled)
        return tf;
    std::vector<Complex> keptZeros;
    std::vector<Complex> keptPoles;
    for (std::size_t i = 0; i < zeros.size(); ++i)
        if (!zeroUsed[i])
            keptZeros.push_back(zeros[i]);
    for (std::size_t j = 0; j < poles.size(); ++j)
        if (!poleUsed[j])
            keptPoles.push_back(poles[j]);
    TransferFunction result = tf;
    result.num = Polynomial::fromRoots(keptZeros, tf.num.leading());
    result.den = Polynomial::fromRoots(keptPoles, tf.den.leading());
    return result;
}

std::vector<DampingInfo> damping(const std::vector<Complex>& poles, double sampleTime)
{
    if (!std::isfinite(sampleTime) || sampleTime < 0.0)
        throw InputError("damping: sample time must be finite and >= 0 s");
    std::vector<DampingInfo> result;
    result.reserve(poles.size());
    for (const Complex& pole : poles) {
        DampingInfo info;
        info.pole = pole;
        Complex s = pole;
        if (sampleTime > 0.0) {
            if (pole == 0.0) {
                info.wn = kInf;
                info.zeta = 1.0;
                result.push_back(info);
                continue;
            }
            s = std::log(pole) / sampleTime;
        }
        info.wn = std::abs(s);
        info.zeta = info.wn == 0.0 ? -1.0 : -s.real() / info.wn;
        result.push_back(info);
    }
    return result;
}

std::string formatComplex(Complex z, int significantDigits, bool pair)
{
    const std::string minus = "\u2212";
    const auto signed_ = [&](double value) {
        const std::string text = formatNumber(value, significantDigits);
        return !text.empty() && text.front() == '-' ? minus + text.substr(1) : text;
    };
    if (!(std::abs(z.imag()) > 1e-9 * std::abs(z)))
        return signed_(z.real());
    const std::string sign = pair ? "\u00b1" : z.imag() < 0.0 ? minus : "+";
    return signed_(z.real()) + " " + sign + " " +
           formatNumber(std::abs(z.imag()), significantDigits) + "j";
}

} // namespace ardrone::lti
