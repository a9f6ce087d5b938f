#pragma once
/// \file Aberth-Ehrlich refinement of all roots of a real polynomial from starting points, for
/// following roots from one gain to the next (the one Aberth of the program; cold starts use
/// lti::Polynomial::roots). It stops per root as soon as |p(z)| is at rounding level
/// (|p(z)| <= 8 eps sum |c_i| |z|^i), which is what makes warm starts cheap.
#include <complex>
#include <vector>

namespace ardrone::rlocus {

/// Refines z (one starting point per root, z.size() == c.size() - 1) in place; c descending,
/// c[0] != 0. Returns false when it did not converge within maxIterations (z then undefined).
bool aberthRefine(const std::vector<double>& c, std::vector<std::complex<double>>& z,
                  int maxIterations = 60);

} // namespace ardrone::rlocus
