#include "core/model/parameters.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/common/json_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace ardrone::model {

namespace {

using nlohmann::json;

/// Relative tolerance on |J - J^T| (rounding in a hand-typed file is not asymmetry).
constexpr double kSymmetryTolerance = 1e-9;

/// Verbatim copy of data/ardrone2-indoor-hull.json (test_model checks it is identical).
constexpr const char* kDefaultParametersText = R"json(
{
  "note": "Default model parameters of the Parrot AR.Drone 2.0 with the indoor hull. Every value carries its unit and its source: a datasheet, a paper, or 'estimate' (a value of the right order chosen by us, not measured). Replace the estimates with your own measurements for quantitative work.",
  "name": "Parrot AR.Drone 2.0, indoor hull",
  "mass": {
    "value": 0.42,
    "unit": "kg",
    "source": "datasheet: Parrot AR.Drone 2.0 technical specifications, weight 420 g with the indoor hull (380 g with the outdoor hull)"
  },
  "gravity": {
    "value": 9.81,
    "unit": "m/s^2",
    "source": "standard gravity 9.80665 m/s^2 (CGPM 1901), rounded to 9.81 as in the lab"
  },
  "inertia": {
    "value": [
      [0.0022, 0.0, 0.0],
      [0.0, 0.0029, 0.0],
      [0.0, 0.0, 0.0053]
    ],
    "unit": "kg m^2",
    "source": "estimate: diagonal inertia of the order commonly cited in AR.Drone modelling papers (Jxx about 2.2e-3, Jyy about 2.9e-3, Jzz about 5.3e-3 kg m^2); products of inertia neglected (symmetric frame)"
  },
  "arm_length": {
    "value": 0.18,
    "unit": "m",
    "source": "estimate: distance from the centre of mass to each rotor axis, from the frame geometry"
  },
  "torque_coefficient": {
    "value": 0.02,
    "unit": "m",
    "source": "estimate: ratio c = n_i / f_i of rotor drag torque to thrust, typical of small propellers (0.01 to 0.03 m)"
  },
  "configuration": {
    "value": "x",
    "source": "the real AR.Drone 2.0 has its arms at 45 degrees to the body axes (handout 2.2); the handout's Fig. 1 simplification is 'plus' (choose it with --config plus)"
  }
}
)json";

std::string prefix(const std::string& sourceName, const std::string& key)
{
    return sourceName + ": field '" + key + "'";
}

/// The value of `key`: a bare value or the "value" of a {"value", "unit", "source"} object.
const json& fieldValue(const json& object, const std::string& key, const std::string& unit,
                       const std::string& sourceName)
{
    const auto it = object.find(key);
    if (it == object.end())
        throw InputError(prefix(sourceName, key) + " is missing");
    if (!it->is_object())
        return *it;
    const auto value = it->find("value");
    if (value == it->end())
        throw InputError(prefix(sourceName, key) + " has no \"value\"");
    const auto givenUnit = it->find("unit");
    if (givenUnit != it->end()) {
        if (!givenUnit->is_string())
            throw InputError(prefix(sourceName, key) + " has a \"unit\" that is not a string");
        if (givenUnit->get<std::string>() != unit)
            throw InputError(prefix(sourceName, key) + " must be in '" + unit + "' (got '" +
                             givenUnit->get<std::string>() + "')");
    }
    return *value;
}

double numberField(const json& object, const std::string& key, const std::string& unit,
                   const std::string& sourceName)
{
    const json& value = fieldValue(object, key, unit, sourceName);
    if (!value.is_number())
        throw InputError(prefix(sourceName, key) + " must be a number (got " +
                         std::string(value.type_name()) + ")");
    return value.get<double>();
}

Eigen::Matrix3d matrixField(const json& object, const std::string& key, const std::string& unit,
                            const std::string& sourceName)
{
    const json& value = fieldValue(object, key, unit, sourceName);
    const std::string shape = " must be a 3x3 array of rows of numbers";
    if (!value.is_array() || value.size() != 3)
        throw InputError(prefix(sourceName, key) + shape);
    Eigen::Matrix3d matrix;
    for (int i = 0; i < 3; ++i) {
        const json& row = value[static_cast<std::size_t>(i)];
        if (!row.is_array() || row.size() != 3)
            throw InputError(prefix(sourceName, key) + shape + " (row " + std::to_string(i + 1) +
                             " is not 3 numbers)");
        for (int j = 0; j < 3; ++j) {
            const json& entry = row[static_cast<std::size_t>(j)];
            if (!entry.is_number())
                throw InputError(prefix(sourceName, key) + shape + " (entry (" +
                                 std::to_string(i + 1) + "," + std::to_string(j + 1) + ") is " +
                                 std::string(entry.type_name()) + ")");
            matrix(i, j) = entry.get<double>();
        }
    }
    return matrix;
}

json valueObject(const json& value, const std::string& unit, const std::string& source)
{
    json object = {{"value", value}};
    if (!unit.empty())
        object["unit"] = unit;
    if (!source.empty())
        object["source"] = source;
    return object;
}

} // namespace

std::string configurationName(RotorConfiguration configuration)
{
    return configuration == RotorConfiguration::Plus ? "plus" : "x";
}

RotorConfiguration parseConfiguration(const std::string& text, const std::string& what)
{
    if (text == "plus" || text == "+")
        return RotorConfiguration::Plus;
    if (text == "x" || text == "X")
        return RotorConfiguration::X;
    throw InputError(what + " must be 'plus' or 'x' (got '" + text + "')");
}

void QuadrotorParameters::validate(const std::string& sourceName) const
{
    const auto inRange = [&](double value, const std::string& key, double low, double high,
                             const char* unit) {
        if (!std::isfinite(value))
            throw InputError(prefix(sourceName, key) + " must be a finite number (got " +
                             formatNumber(value) + ")");
        if (!(value > 0.0))
            throw InputError(prefix(sourceName, key) + " must be > 0 (got " + formatNumber(value) +
                             ")");
        if (value < low || value > high)
            throw InputError(prefix(sourceName, key) + " must be from " + formatNumber(low) +
                             " to " + formatNumber(high) + " " + unit + " (got " +
                             formatNumber(value) + ")");
    };
    inRange(mass, "mass", kMinMass, kMaxMass, "kg");
    inRange(gravity, "gravity", kMinGravity, kMaxGravity, "m/s^2");
    if (!inertia.allFinite())
        throw InputError(prefix(sourceName, "inertia") + " must contain finite numbers only");
    const double scale = inertia.cwiseAbs().maxCoeff();
    const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > kSymmetryTolerance * scale)
        throw InputError(prefix(sourceName, "inertia") +
                         " must be symmetric (|J - J^T| = " + formatNumber(asymmetry) + " kg m^2)");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
    const double smallest = eigen.eigenvalues().minCoeff();
    if (!(smallest > 0.0))
        throw InputError(prefix(sourceName, "inertia") +
                         " must be positive definite (smallest eigenvalue " +
                         formatNumber(smallest) + " kg m^2)");
    const double largest = eigen.eigenvalues().maxCoeff();
    if (smallest < kMinInertia || largest > kMaxInertia)
        throw InputError(prefix(sourceName, "inertia") + " must have eigenvalues from " +
                         formatNumber(kMinInertia) + " to " + formatNumber(kMaxInertia) +
                         " kg m^2 (got " + formatNumber(smallest) + " to " + formatNumber(largest) +
                         ")");
    inRange(armLength, "arm_length", kMinArmLength, kMaxArmLength, "m");
    if (!std::isfinite(torqueCoefficient))
        throw InputError(prefix(sourceName, "torque_coefficient") +
                         " must be a finite number (got " + formatNumber(torqueCoefficient) + ")");
    if (torqueCoefficient == 0.0)
        throw InputError(prefix(sourceName, "torque_coefficient") +
                         " must be != 0 (yaw would be uncontrollable)");
    const double size = std::abs(torqueCoefficient);
    if (size < kMinTorqueCoefficient || size > kMaxTorqueCoefficient)
        throw InputError(prefix(sourceName, "torque_coefficient") + " must have a size from " +
                         formatNumber(kMinTorqueCoefficient) + " to " +
                         formatNumber(kMaxTorqueCoefficient) + " m (got " +
                         formatNumber(torqueCoefficient) + ")");
}

bool QuadrotorParameters::inertiaIsDiagonal() const
{
    return inertia(0, 1) == 0.0 && inertia(0, 2) == 0.0 && inertia(1, 2) == 0.0 &&
           inertia(1, 0) == 0.0 && inertia(2, 0) == 0.0 && inertia(2, 1) == 0.0;
}

QuadrotorParameters loadParameters(const std::string& path)
{
    return parametersFromJson(readJsonFile(path, path, path, "a parameter file",
                                           {kMaxParameterFileBytes, "parameter files"}),
                              path);
}

QuadrotorParameters parametersFromJson(const json& document, const std::string& sourceName)
{
    if (!document.is_object())
        throw InputError(sourceName + ": a parameter file must be a JSON object (got " +
                         std::string(document.type_name()) + ")");
    static const std::set<std::string> known = {
        "note",    "name",       "description",        "mass",         "gravity",
        "inertia", "arm_length", "torque_coefficient", "configuration"};
    for (const auto& item : document.items())
        if (known.count(item.key()) == 0)
            throw InputError(prefix(sourceName, item.key()) +
                             " is not a model parameter (known: mass, gravity, inertia, "
                             "arm_length, torque_coefficient, configuration, note)");

    QuadrotorParameters parameters;
    parameters.mass = numberField(document, "mass", "kg", sourceName);
    parameters.gravity = numberField(document, "gravity", "m/s^2", sourceName);
    parameters.inertia = matrixField(document, "inertia", "kg m^2", sourceName);
    parameters.armLength = numberField(document, "arm_length", "m", sourceName);
    parameters.torqueCoefficient = numberField(document, "torque_coefficient", "m", sourceName);
    const json& configuration = fieldValue(document, "configuration", "", sourceName);
    if (!configuration.is_string())
        throw InputError(prefix(sourceName, "configuration") + " must be \"plus\" or \"x\" (got " +
                         std::string(configuration.type_name()) + ")");
    parameters.configuration =
        parseConfiguration(configuration.get<std::string>(), prefix(sourceName, "configuration"));
    parameters.validate(sourceName);
    return parameters;
}

json parametersToJson(const QuadrotorParameters& parameters, const std::string& source)
{
    json inertia = json::array();
    for (int i = 0; i < 3; ++i)
        inertia.push_back(
            {parameters.inertia(i, 0), parameters.inertia(i, 1), parameters.inertia(i, 2)});
    return {
        {"mass", valueObject(parameters.mass, "kg", source)},
        {"gravity", valueObject(parameters.gravity, "m/s^2", source)},
        {"inertia", valueObject(inertia, "kg m^2", source)},
        {"arm_length", valueObject(parameters.armLength, "m", source)},
        {"torque_coefficient", valueObject(parameters.torqueCoefficient, "m", source)},
        {"configuration", valueObject(configurationName(parameters.configuration), "", source)}};
}

const json& defaultParametersJson()
{
    static const json document = json::parse(kDefaultParametersText);
    return document;
}

QuadrotorParameters defaultParameters()
{
    static const QuadrotorParameters parameters =
        parametersFromJson(defaultParametersJson(), "ardrone2-indoor-hull.json (built-in)");
    return parameters;
}

} // namespace ardrone::model
