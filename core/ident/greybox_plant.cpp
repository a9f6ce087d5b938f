// The grey-box model's plant: named parameter values of a structure of greybox_structures.h as
// a transfer function and as the simulator's limited linear plant.
#include "core/ident/greybox.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/lti/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::ident {

namespace {

std::size_t indexOf(const GreyBoxStructure& s, const std::string& name)
{
    for (std::size_t i = 0; i < s.parameters.size(); ++i)
        if (s.parameters[i].name == name)
            return i;
    return s.parameters.size();
}

/// The velocity loop V(s) = gain num(s)/den(s) of the model, unit-gain num/den.
struct VelocityLoop {
    lti::Polynomial num{std::vector<double>{1.0}};
    lti::Polynomial den{std::vector<double>{1.0}};
    double gain = 1.0;
    double limit = std::numeric_limits<double>::infinity();
};

VelocityLoop velocityLoop(const GreyBoxModel& m)
{
    const GreyBoxStructure& s = greyBoxStructure(m.structure);
    if (m.values.size() != s.parameters.size())
        throw InputError("grey-box model '" + s.name + "': " + std::to_string(m.values.size()) +
                         " values for " + std::to_string(s.parameters.size()) + " parameters");
    for (std::size_t i = 0; i < s.parameters.size(); ++i) {
        const PlantParameter& p = s.parameters[i];
        const double v = m.values[i];
        if (!std::isfinite(v) || (p.logarithmic && !(v > 0.0)))
            throw InputError("grey-box model '" + s.name + "': " + p.name + " must be " +
                             (p.logarithmic ? "> 0" : "finite") + " (got " + formatNumber(v) + ")");
    }
    VelocityLoop loop;
    using lti::Polynomial;
    switch (s.shape) {
    case PlantShape::Scheme1: {
        const double a = m.value("kd_over_m");
        loop.num = Polynomial({a});
        loop.den = Polynomial({1.0, a});
        return loop;
    }
    case PlantShape::Lag:
        loop.den = Polynomial({m.value("tau"), 1.0});
        if (s.secondLag)
            loop.den = loop.den * Polynomial({m.value("tau2"), 1.0});
        break;
    case PlantShape::Resonance: {
        const double wn = m.value("wn"), zeta = m.value("zeta");
        loop.num = Polynomial({wn * wn});
        loop.den = Polynomial({1.0, 2.0 * zeta * wn, wn * wn});
        if (s.secondMode) { // V/K = wn^2/D1 + (K2/K) w2^2/D2 = (wn^2 D2 + (K2/K) w2^2 D1)/(D1 D2)
            const double w2 = m.value("w2"), zeta2 = m.value("zeta2");
            const Polynomial second({1.0, 2.0 * zeta2 * w2, w2 * w2});
            loop.num = loop.num * second + loop.den * (m.value("K2") / m.value("K") * w2 * w2);
            loop.den = loop.den * second;
        }
        break;
    }
    }
    if (s.zero)
        loop.num = loop.num * Polynomial({m.value("zero_inverse"), 1.0});
    loop.gain = m.value("K");
    if (s.limit)
        loop.limit = m.value("velocity_limit");
    return loop;
}

} // namespace

double GreyBoxModel::value(const std::string& name) const
{
    const GreyBoxStructure& s = greyBoxStructure(structure);
    const std::size_t i = indexOf(s, name);
    if (i >= s.parameters.size() || i >= values.size())
        throw InputError("grey-box model '" + s.name + "' has no parameter '" + name + "'");
    return values[i];
}

bool GreyBoxModel::has(const std::string& name) const
{
    const GreyBoxStructure& s = greyBoxStructure(structure);
    return indexOf(s, name) < s.parameters.size();
}

GreyBoxModel makeGreyBoxModel(const std::string& structure,
                              const std::vector<std::pair<std::string, double>>& values,
                              double delay)
{
    const GreyBoxStructure& s = greyBoxStructure(structure);
    GreyBoxModel m;
    m.structure = s.name;
    m.delay = delay;
    m.values.assign(s.parameters.size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<bool> given(s.parameters.size(), false);
    for (const auto& [name, value] : values) {
        const std::size_t i = indexOf(s, name);
        if (i >= s.parameters.size())
            throw InputError("grey-box model '" + s.name + "' has no parameter '" + name + "'");
        if (given[i])
            throw InputError("grey-box model '" + s.name + "': parameter '" + name +
                             "' given twice");
        given[i] = true;
        m.values[i] = value;
    }
    for (std::size_t i = 0; i < given.size(); ++i)
        if (!given[i])
            throw InputError("grey-box model '" + s.name + "': parameter '" + s.parameters[i].name +
                             "' is missing");
    return m;
}

GreyBoxModel startModel(const std::string& structure, double delay)
{
    const GreyBoxStructure& s = greyBoxStructure(structure);
    GreyBoxModel m;
    m.structure = s.name;
    m.delay = delay;
    for (const PlantParameter& p : s.parameters)
        m.values.push_back(p.start);
    return m;
}

sim::LimitedLinearPlant plantOf(const GreyBoxModel& model)
{
    const VelocityLoop v = velocityLoop(model);
    return sim::integratedVelocityLoop(v.num, v.den, v.gain, v.limit);
}

lti::TransferFunction plantTransferFunction(const GreyBoxModel& model)
{
    const VelocityLoop v = velocityLoop(model);
    return lti::makeTransferFunction(v.num * lti::Polynomial({v.gain}),
                                     v.den * lti::Polynomial({1.0, 0.0}), model.delay);
}

sim::HoverPlant hoverPlant(const GreyBoxModel& model)
{
    return sim::hoverPlant(plantOf(model), model.structure);
}

} // namespace ardrone::ident
