#pragma once
/// \file An independent implementation of the kit's height loop for the tests, written as an
/// event-driven simulation on an integer millisecond clock (no shared code with core/sim):
/// - every 65 ms the controller reads h and computes c = k_p (r - h);
/// - the value sat(c) is queued with arrival time now + 65 ms (rate transition) + 260 ms
///   (transport delay) and replaces the plant input at the first 5 ms tick at or after it;
/// - the plant ssH, written out as two scalar equations, advances every 5 ms, either by forward
///   Euler (the kit's ode1) or by RK4 with `substeps` sub-steps (fine enough to be "exact").
#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>
#include <vector>

namespace independent {

struct Step {
    double time;      ///< s
    double amplitude; ///< m
};

struct Output {
    std::vector<double> time, reference, height, command;
};

enum class Integrator { Euler, FineRk4 };

inline Output kitHover(double kp, const std::vector<Step>& steps, double durationSeconds,
                       Integrator integrator = Integrator::Euler, int substeps = 50)
{
    // ssH (devkit.md): x1' = a11 x1 + a12 x2 + b u, x2' = a21 x1, h = c1 x1 + c2 x2.
    const double a11 = -5.81998045, a12 = -3.60458884e-06, a21 = 3.81469727e-06;
    const double b = 1024.0, c1 = 1.49071420e-04, c2 = 1319.14535;
    const long tickMs = 5, controllerMs = 65, transportMs = 260;
    const long endMs = std::lround(durationSeconds * 1000.0);

    // Step times in ms, applied at the first controller instant at or after them.
    std::vector<std::pair<long, double>> applied;
    for (const Step& s : steps) {
        long ms = std::lround(std::ceil(s.time * 1000.0 - 1e-6));
        long at = ((ms + controllerMs - 1) / controllerMs) * controllerMs;
        applied.emplace_back(at, s.amplitude);
    }

    std::deque<std::pair<long, double>> queue; // (arrival ms, saturated command)
    double x1 = 0.0, x2 = 0.0, input = 0.0, command = 0.0;
    Output out;
    const auto derivative = [&](double y1, double y2, double u, double& d1, double& d2) {
        d1 = a11 * y1 + a12 * y2 + b * u;
        d2 = a21 * y1;
    };
    for (long now = 0; now <= endMs; now += tickMs) {
        const double h = c1 * x1 + c2 * x2;
        double reference = 0.0;
        for (const auto& [at, amplitude] : applied)
            if (at <= now)
                reference += amplitude;
        if (now % controllerMs == 0) {
            const double c = kp * (reference - h);
            command = std::max(-1.0, std::min(1.0, c));
            queue.emplace_back(now + controllerMs + transportMs, command);
        }
        while (!queue.empty() && queue.front().first <= now) {
            input = queue.front().second;
            queue.pop_front();
        }
        out.time.push_back(double(now) / 1000.0);
        out.reference.push_back(reference);
        out.height.push_back(h);
        out.command.push_back(command);
        const double dt = double(tickMs) / 1000.0;
        if (integrator == Integrator::Euler) {
            double d1, d2;
            derivative(x1, x2, input, d1, d2);
            x1 += dt * d1;
            x2 += dt * d2;
        } else {
            const double hs = dt / substeps;
            for (int i = 0; i < substeps; ++i) {
                double k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
                derivative(x1, x2, input, k1a, k1b);
                derivative(x1 + 0.5 * hs * k1a, x2 + 0.5 * hs * k1b, input, k2a, k2b);
                derivative(x1 + 0.5 * hs * k2a, x2 + 0.5 * hs * k2b, input, k3a, k3b);
                derivative(x1 + hs * k3a, x2 + hs * k3b, input, k4a, k4b);
                x1 += hs / 6.0 * (k1a + 2.0 * k2a + 2.0 * k3a + k4a);
                x2 += hs / 6.0 * (k1b + 2.0 * k2b + 2.0 * k3b + k4b);
            }
        }
    }
    return out;
}

/// Heights of `out` at `times` (multiples of the 5 ms tick, e.g. the records' 65 ms samples).
inline std::vector<double> heightsAt(const Output& out, const std::vector<double>& times)
{
    std::vector<double> heights;
    for (double t : times)
        heights.push_back(out.height.at(std::size_t(std::lround(t * 200.0))));
    return heights;
}

} // namespace independent
