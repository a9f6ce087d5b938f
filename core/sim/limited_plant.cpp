#include "core/sim/limited_plant.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/lti/discretize.h"

#include <algorithm>
#include <cmath>

namespace ardrone::sim {

LimitedLinearSteppedPlant::LimitedLinearSteppedPlant(LimitedLinearPlant plant)
    : m_plant(std::move(plant))
{
    if (!(m_plant.gain > 0.0) || !std::isfinite(m_plant.gain))
        throw InputError("limited plant: gain must be > 0 (got " + formatNumber(m_plant.gain) +
                         ")");
    if (!(m_plant.limit > 0.0))
        throw InputError("limited plant: limit must be > 0 m/s (got " +
                         formatNumber(m_plant.limit) + ")");
    linearPlant(m_plant.linear); // validates sizes and finiteness
    m_rest = restState(m_plant.linear, 1.0);
    m_state = Eigen::VectorXd::Zero(m_plant.linear.a.rows());
}

void LimitedLinearSteppedPlant::reset(double height)
{
    m_state = m_rest * height;
}

double LimitedLinearSteppedPlant::height() const
{
    return m_plant.linear.c.dot(m_state);
}

double LimitedLinearSteppedPlant::input(double command) const
{
    return std::clamp(m_plant.gain * command, -m_plant.limit, m_plant.limit);
}

void LimitedLinearSteppedPlant::advance(double command, double step)
{
    if (step != m_cachedStep) {
        const lti::ZohMatrices zoh = lti::zohMatrices(m_plant.linear.a, m_plant.linear.b, step);
        m_phi = zoh.phi;
        m_gamma = zoh.gamma.col(0);
        m_cachedStep = step;
    }
    m_state = m_phi * m_state + m_gamma * input(command);
}

std::unique_ptr<SteppedPlant> LimitedLinearSteppedPlant::clone() const
{
    return std::make_unique<LimitedLinearSteppedPlant>(*this);
}

HoverPlant hoverPlant(const LimitedLinearPlant& plant, std::string description)
{
    if (std::isinf(plant.limit) && plant.limit > 0.0) {
        LinearPlant folded = plant.linear;
        folded.b *= plant.gain;
        return linearPlant(std::move(folded), std::move(description));
    }
    HoverPlant out;
    out.kind = PlantKind::Custom;
    out.description = std::move(description);
    out.linear = plant.linear;
    out.stepped = std::make_shared<LimitedLinearSteppedPlant>(plant);
    return out;
}

LimitedLinearPlant integratedVelocityLoop(const lti::Polynomial& num, const lti::Polynomial& den,
                                          double gain, double limit)
{
    const std::vector<double> d = (den * lti::Polynomial({1.0, 0.0})).coefficients();
    const std::vector<double>& b = num.coefficients();
    const std::size_t n = d.size() - 1;
    if (b.size() > n)
        throw InputError("velocity loop: the numerator " + num.toString() +
                         " has a degree >= that of the plant " +
                         (den * lti::Polynomial({1.0, 0.0})).toString());
    LimitedLinearPlant plant;
    plant.linear.a = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(n));
    plant.linear.b = Eigen::VectorXd::Zero(Eigen::Index(n));
    plant.linear.c = Eigen::RowVectorXd::Zero(Eigen::Index(n));
    for (std::size_t i = 0; i + 1 < n; ++i)
        plant.linear.a(Eigen::Index(i), Eigen::Index(i + 1)) = 1.0;
    for (std::size_t j = 0; j < n; ++j) // the state x^(j): x^(n) = (u - sum d_(n-j) x^(j)) / d_0
        plant.linear.a(Eigen::Index(n - 1), Eigen::Index(j)) = -d[n - j] / d[0];
    plant.linear.b(Eigen::Index(n - 1)) = 1.0;
    for (std::size_t j = 0; j < b.size(); ++j) // h = sum b_(m-j) x^(j) / d_0
        plant.linear.c(Eigen::Index(j)) = b[b.size() - 1 - j] / d[0];
    plant.gain = gain;
    plant.limit = limit;
    return plant;
}

} // namespace ardrone::sim
