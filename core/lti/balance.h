#pragma once
/// \file Diagonal balancing by powers of two (Parlett-Reinsch): H <- D^-1 H D, exact in binary
/// arithmetic, makes row and column norms comparable before eigenvalues or exponentials.
#include <cmath>

namespace ardrone::lti::detail {

/// Stop after this many sweeps even if a sweep still changed something.
constexpr int kMaxBalanceSweeps = 64;
/// A balancing step is taken only if it reduces the row+column norm by at least 5 %.
constexpr double kBalanceGain = 0.95;
/// At most this many factors of 2 per step: the scale stays finite (2^500) for any finite norms.
constexpr int kMaxBalanceDoublings = 500;

/// Balances the square matrix H in place; scaleOut(i) receives D(i,i). Scale is any vector
/// type with operator() and setOnes(). Returns false (H untouched) when an entry is NaN or Inf:
/// the caller reports it (no norm of such a matrix is meaningful).
template <typename Matrix, typename Scale> [[nodiscard]] bool balance(Matrix& H, Scale& scaleOut)
{
    const auto n = H.rows();
    scaleOut.setOnes();
    if (!H.allFinite())
        return false;
    for (int sweep = 0; sweep < kMaxBalanceSweeps; ++sweep) {
        bool converged = true;
        for (decltype(H.rows()) i = 0; i < n; ++i) {
            double colNorm = 0.0;
            double rowNorm = 0.0;
            for (decltype(H.rows()) j = 0; j < n; ++j)
                if (j != i) {
                    colNorm += std::abs(H(j, i));
                    rowNorm += std::abs(H(i, j));
                }
            const double total = colNorm + rowNorm;
            if (colNorm == 0.0 || rowNorm == 0.0 || !std::isfinite(total))
                continue;
            double f = 1.0;
            double col = colNorm;
            for (int k = 0; k < kMaxBalanceDoublings && col < rowNorm / 2.0; ++k) {
                f *= 2.0;
                col *= 4.0;
            }
            for (int k = 0; k < kMaxBalanceDoublings && col >= rowNorm * 2.0; ++k) {
                f /= 2.0;
                col /= 4.0;
            }
            if (colNorm * f + rowNorm / f < kBalanceGain * total) {
                converged = false;
                H.row(i) /= f;
                H.col(i) *= f;
                scaleOut(i) *= f;
            }
        }
        if (converged)
            break;
    }
    return true;
}

} // namespace ardrone::lti::detail
