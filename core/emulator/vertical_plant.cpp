#include "core/emulator/vertical_plant.h"

#include "core/sim/hover_simulation.h"

namespace ardrone::emulator {

VerticalPlant::VerticalPlant(double step) : m_step(step)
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

void VerticalPlant::reset()
{
    m_x.setZero();
    m_climbRate = 0.0;
}

void VerticalPlant::advance(double gaz, double h)
{
    if (h == m_step) {
        m_x = m_phi * m_x + m_gamma * gaz;
    } else {
        const Eigen::Vector2d half = m_x + 0.5 * h * (m_a * m_x + m_b * gaz);
        m_x += h * (m_a * half + m_b * gaz);
    }
    m_climbRate = m_c * (m_a * m_x + m_b * gaz);
}

} // namespace ardrone::emulator
