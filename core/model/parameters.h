#pragma once
/// \file Physical parameters of the quadrotor model (handout section 2), loaded from JSON.
///
/// File format (data/ardrone2-indoor-hull.json is the default): every parameter is either a bare
/// value or an object {"value": ..., "unit": "...", "source": "..."}; a given unit must be the
/// expected one. Keys: mass [kg], gravity [m/s^2], inertia [kg m^2] (3x3 array of rows),
/// arm_length [m], torque_coefficient [m], configuration ("plus" or "x"); optional "note", "name",
/// "description". Any other key is rejected (a typo must not pass silently).
#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace ardrone::model {

/// Rotor layout, seen from above (body frame x forward, y right, z down).
///
/// Plus (handout Fig. 1): rotor 1 at +x (front), 2 at -y (left), 3 at -x (back), 4 at +y (right).
/// Read from Fig. 1: x_B points towards rotor 1 and y_B towards rotor 4.
/// X (handout 2.2, the real AR.Drone): the plus layout turned by +45 degrees about z_B (from x_B
/// towards y_B): rotor 1 front-right, 2 front-left, 3 rear-left, 4 rear-right.
/// In both, rotors 1 and 3 have reaction torque +c f_i along z_B (down), rotors 2 and 4 -c f_i.
enum class RotorConfiguration { Plus, X };

/// "plus" or "x".
std::string configurationName(RotorConfiguration configuration);
/// Parses "plus"/"x" (also "+", "X"); throws InputError naming `what` otherwise.
RotorConfiguration parseConfiguration(const std::string& text, const std::string& what);

/// The ranges validate() accepts: wide around a small quadrotor, narrow enough that m g, J^-1
/// and L^-1 stay far from overflow and underflow (a mass of 5e-324 kg is a typo, not a drone).
constexpr double kMinMass = 1e-3, kMaxMass = 1e3;           ///< [kg]
constexpr double kMinGravity = 1e-2, kMaxGravity = 1e2;     ///< [m/s^2]
constexpr double kMinInertia = 1e-9, kMaxInertia = 1e3;     ///< eigenvalues of J [kg m^2]
constexpr double kMinArmLength = 1e-3, kMaxArmLength = 1e2; ///< [m]
constexpr double kMinTorqueCoefficient = 1e-6, kMaxTorqueCoefficient = 10.0; ///< |c| [m]

struct QuadrotorParameters {
    double mass = 0.0;                                 ///< m [kg]
    double gravity = 0.0;                              ///< g [m/s^2], along +z of the NED frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< J [kg m^2], body frame, symmetric PD
    double armLength = 0.0;                            ///< l [m], centre of mass to each rotor axis
    double torqueCoefficient = 0.0;                    ///< c [m], rotor reaction torque n_i = c f_i
    RotorConfiguration configuration = RotorConfiguration::X;

    /// Throws InputError "<sourceName>: field '<key>' must be ... (got ...)" unless every number
    /// is finite and m, g, l, |c| and the eigenvalues of J (symmetric) lie in the ranges above.
    void validate(const std::string& sourceName = "parameters") const;
    /// True when the products of inertia are zero (the transfer functions of 2.8 assume it).
    bool inertiaIsDiagonal() const;
};

/// Largest parameter file read [bytes] (the lab's are under 2 kB).
constexpr std::uintmax_t kMaxParameterFileBytes = 1024 * 1024;

/// Reads and validates a parameter file (a regular file within kMaxParameterFileBytes);
/// InputError names the file (missing, not a regular file, malformed JSON) or the field.
QuadrotorParameters loadParameters(const std::string& path);
/// Parses and validates; `sourceName` prefixes every error message (usually the file name).
QuadrotorParameters parametersFromJson(const nlohmann::json& json, const std::string& sourceName);
/// The file format above with {"value", "unit"} objects; `source` (if not empty) is written as the
/// "source" of every value.
nlohmann::json parametersToJson(const QuadrotorParameters& parameters,
                                const std::string& source = {});

/// The built-in copy of data/ardrone2-indoor-hull.json (a test checks that they are identical).
const nlohmann::json& defaultParametersJson();
/// The parameters of defaultParametersJson().
QuadrotorParameters defaultParameters();

} // namespace ardrone::model
