#pragma once
/// \file Horner evaluation on real descending coefficients c[0..n] (n = degree), shared by the
/// polynomial arithmetic and the root polisher.
#include <complex>

namespace ardrone::lti::detail {

/// p(s) and p'(s) in one pass.
inline void horner(const double* c, int n, std::complex<double> s, std::complex<double>& p,
                   std::complex<double>& dp)
{
    p = c[0];
    dp = 0.0;
    for (int i = 1; i <= n; ++i) {
        dp = dp * s + p;
        p = p * s + c[i];
    }
}

/// Running error bound of Horner at |s|: sum |c_i| |s|^(n-i).
inline double absSum(const double* c, int n, double absS)
{
    double sum = std::abs(c[0]);
    for (int i = 1; i <= n; ++i)
        sum = sum * absS + std::abs(c[i]);
    return sum;
}

} // namespace ardrone::lti::detail
