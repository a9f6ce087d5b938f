#include "app/gui/live_trace.h"

#include <algorithm>
#include <cmath>

namespace ardrone::app {

namespace {
constexpr double kDegreesPerRadian = 180.0 / M_PI;
}

void LiveTrace::append(double t, const protocol::NavdataDemo& demo, double referenceHeight)
{
    time.push_back(t);
    height.push_back(demo.altitudeM());
    reference.push_back(referenceHeight);
    phi.push_back(demo.phiRad() * kDegreesPerRadian);
    theta.push_back(demo.thetaRad() * kDegreesPerRadian);
    psi.push_back(demo.psiRad() * kDegreesPerRadian);
    vx.push_back(demo.vxMps());
    vy.push_back(demo.vyMps());
    vz.push_back(demo.vzMps());
}

void LiveTrace::clear()
{
    for (auto* v : {&time, &height, &reference, &phi, &theta, &psi, &vx, &vy, &vz})
        v->clear();
}

void LiveTrace::trimBefore(double t)
{
    const auto first = std::lower_bound(time.begin(), time.end(), t) - time.begin();
    if (first == 0)
        return;
    for (auto* v : {&time, &height, &reference, &phi, &theta, &psi, &vx, &vy, &vz})
        v->erase(v->begin(), v->begin() + first);
}

void LiveTrace::shiftTime(double offset)
{
    for (double& t : time)
        t += offset;
}

} // namespace ardrone::app
