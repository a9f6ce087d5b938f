// Polynomial roots (issue 11): the companion-matrix eigenvalues plus the multiple-root
// polisher, for the degrees the locus and the transfer functions meet (3..12), a repeated root
// (s+2)^5 and Wilkinson's W(10).
#include "core/lti/polynomial.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using ardrone::lti::Complex;
using ardrone::lti::Polynomial;

/// Well-separated roots: -1, -2 +- i, -3 -4 +- 2i, ... up to `degree` roots.
Polynomial separatedRoots(int degree)
{
    std::vector<Complex> roots;
    for (int k = 1; static_cast<int>(roots.size()) < degree; ++k) {
        if (static_cast<int>(roots.size()) + 2 <= degree && k % 2 == 0) {
            roots.emplace_back(-0.5 * k, 0.7 * k);
            roots.emplace_back(-0.5 * k, -0.7 * k);
        } else {
            roots.emplace_back(-1.3 * k, 0.0);
        }
    }
    return Polynomial::fromRoots(roots, 2.5);
}

void runRoots(benchmark::State& state, const Polynomial& p)
{
    for (auto _ : state) {
        std::vector<Complex> roots = p.roots();
        benchmark::DoNotOptimize(roots.data());
    }
}

void polynomialRootsSeparated(benchmark::State& state)
{
    runRoots(state, separatedRoots(static_cast<int>(state.range(0))));
}
BENCHMARK(polynomialRootsSeparated)->Arg(3)->Arg(5)->Arg(8)->Arg(12)->Unit(benchmark::kMicrosecond);

void polynomialRootsFiveFold(benchmark::State& state)
{
    runRoots(state, Polynomial::fromRoots(std::vector<Complex>(5, Complex(-2.0, 0.0))));
}
BENCHMARK(polynomialRootsFiveFold)->Unit(benchmark::kMicrosecond);

void polynomialRootsWilkinson10(benchmark::State& state)
{
    std::vector<Complex> roots;
    for (int k = 1; k <= 10; ++k)
        roots.emplace_back(static_cast<double>(k), 0.0);
    runRoots(state, Polynomial::fromRoots(roots));
}
BENCHMARK(polynomialRootsWilkinson10)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
