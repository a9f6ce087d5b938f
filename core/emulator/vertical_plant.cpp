#include "core/emulator/vertical_plant.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/sim/hover_simulation.h"

#include <cmath>

namespace ardrone::emulator {

KitVerticalPlant::KitVerticalPlant(double step) : m_step(step)
{
    const sim::LinearPlant ssH = sim::kitPlant().linear;
    m_a = ssH.a;
    m_b = ssH.b;
    m_c = ssH.c;
    Eigen::MatrixXd phi;
    Eigen::VectorXd gamma;
    sim::stepMatrices(ssH, step, sim::PlantSolver::Exact, phi, gamma);
    m_phi = phi;
    m_gamma = gamma;
}

void KitVerticalPlant::reset()
{
    m_x.setZero();
    m_climbRate = 0.0;
}

void KitVerticalPlant::advance(double gaz, double h)
{
    if (h == m_step) {
        m_x = m_phi * m_x + m_gamma * gaz;
    } else {
        const Eigen::Vector2d half = m_x + 0.5 * h * (m_a * m_x + m_b * gaz);
        m_x += h * (m_a * half + m_b * gaz);
    }
    m_climbRate = m_c * (m_a * m_x + m_b * gaz);
}

std::unique_ptr<VerticalPlant> KitVerticalPlant::clone() const
{
    return std::make_unique<KitVerticalPlant>(*this);
}

namespace {
ident::IdentifiedPlant withoutOwnLatency(ident::IdentifiedPlant plant, double step,
                                         double ownLatency)
{
    if (!(ownLatency >= 0.0) || !std::isfinite(ownLatency))
        throw InputError("emulator: its own latency must be >= 0 s (got " +
                         formatNumber(ownLatency) + ")");
    if (ownLatency > plant.model.delay + 0.5 * step)
        throw InputError(plant.source + ": the model's latency " + formatNumber(plant.model.delay) +
                         " s is shorter than the emulator's own " + formatNumber(ownLatency) +
                         " s");
    plant.model.delay = std::max(0.0, plant.model.delay - ownLatency);
    return plant;
}
} // namespace

IdentifiedVerticalPlant::IdentifiedVerticalPlant(const ident::IdentifiedPlant& plant, double step,
                                                 double ownLatency)
    : m_drone(withoutOwnLatency(plant, step, ownLatency), step)
{
    m_drone.reset(0.0);
}

void IdentifiedVerticalPlant::reset()
{
    m_drone.reset(0.0);
    m_climbRate = 0.0;
}

void IdentifiedVerticalPlant::advance(double gaz, double h)
{
    const double before = m_drone.height();
    m_drone.advance(gaz, h);
    m_climbRate = (m_drone.height() - before) / h;
}

std::unique_ptr<VerticalPlant> IdentifiedVerticalPlant::clone() const
{
    return std::make_unique<IdentifiedVerticalPlant>(*this);
}

std::unique_ptr<VerticalPlant> makeVerticalPlant(const std::optional<ident::IdentifiedPlant>& plant,
                                                 double step, double ownLatency)
{
    if (plant)
        return std::make_unique<IdentifiedVerticalPlant>(*plant, step, ownLatency);
    return std::make_unique<KitVerticalPlant>(step);
}

} // namespace ardrone::emulator
