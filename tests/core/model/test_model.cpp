// Quadrotor model of issue 2 (handout 2.1-2.9): parameters, kinematics, forces, dynamics,
// equilibrium, linearization, integrators, flatness and transfer functions.
#include "core/common/error.h"
#include "core/model/dynamics.h"
#include "core/model/equilibrium.h"
#include "core/model/flatness.h"
#include "core/model/forces.h"
#include "core/model/integration.h"
#include "core/model/kinematics.h"
#include "core/model/linearization.h"
#include "core/model/parameters.h"
#include "core/model/transfer_functions.h"
#include "dormand_prince.h"
#include "testutils.h"

#include <QTemporaryDir>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

using namespace ardrone::model;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kDefaultFile = std::string(ARDRONE_DATA_DIR) + "/ardrone2-indoor-hull.json";

QuadrotorParameters parametersWith(RotorConfiguration configuration)
{
    QuadrotorParameters parameters = defaultParameters();
    parameters.configuration = configuration;
    return parameters;
}

const RotorConfiguration kConfigurations[] = {RotorConfiguration::Plus, RotorConfiguration::X};
const StateVector kStates[] = {StateVector::X, StateVector::X1};
const double kYaws[] = {0.0, 0.7, -2.5, kPi};

/// Expects InputError whose message contains every one of `needles`.
bool rejectsNaming(const json& document, const std::vector<std::string>& needles,
                   std::string* message)
{
    try {
        parametersFromJson(document, "test.json");
    } catch (const ardrone::InputError& error) {
        *message = error.what();
        for (const auto& needle : needles)
            if (message->find(needle) == std::string::npos)
                return false;
        return true;
    }
    *message = "accepted";
    return false;
}

/// Circle of radius 1.5 m at 0.6 rad/s with a slow height wave and a yaw ramp: y(t) and four
/// derivatives in closed form.
FlatOutput circleTrajectory(double t)
{
    const double radius = 1.5, w = 0.6, height = -2.0, wave = 0.2, wz = 0.5;
    const double yaw0 = 0.4, yawRate = 0.3;
    const double c = std::cos(w * t), s = std::sin(w * t);
    const double cz = std::cos(wz * t), sz = std::sin(wz * t);
    FlatOutput y;
    y.position << radius * c, radius * s, height + wave * sz;
    y.velocity << -radius * w * s, radius * w * c, wave * wz * cz;
    y.acceleration << -radius * w * w * c, -radius * w * w * s, -wave * wz * wz * sz;
    y.jerk << radius * w * w * w * s, -radius * w * w * w * c, -wave * wz * wz * wz * cz;
    y.snap << radius * std::pow(w, 4) * c, radius * std::pow(w, 4) * s, wave * std::pow(wz, 4) * sz;
    y.yaw = yaw0 + yawRate * t;
    y.yawRate = yawRate;
    y.yawAcceleration = 0.0;
    return y;
}

/// Largest |p(t_k) - p_ref(t_k)| [m] over the samples of a run in state x1.
double worstPositionError(const SimulationResult& run)
{
    double worst = 0.0;
    for (std::size_t k = 0; k < run.time.size(); ++k) {
        const Eigen::Vector3d p = run.states.row(static_cast<Eigen::Index>(k)).head<3>();
        worst = std::max(worst, (p - circleTrajectory(run.time[k]).position).norm());
    }
    return worst;
}

} // namespace

class TestModel : public QObject {
    Q_OBJECT
private slots:
    // ---- parameters ------------------------------------------------------------------------
    void defaultFileEqualsBuiltIn()
    {
        std::ifstream file(kDefaultFile);
        QVERIFY2(file.good(), kDefaultFile.c_str());
        const json onDisk = json::parse(file);
        QVERIFY2(onDisk == defaultParametersJson(),
                 "data/ardrone2-indoor-hull.json and the built-in copy differ");
        const QuadrotorParameters fromFile = loadParameters(kDefaultFile);
        const QuadrotorParameters builtIn = defaultParameters();
        ARDRONE_COMPARE_NEAR(fromFile.mass, builtIn.mass, 0.0);
        ARDRONE_COMPARE_MATRIX(fromFile.inertia, builtIn.inertia, 0.0);
        QVERIFY(fromFile.configuration == builtIn.configuration);
    }
    void defaultFileHasUnitAndSourceForEveryValue()
    {
        const json& document = defaultParametersJson();
        QVERIFY(document.contains("note"));
        for (const char* key :
             {"mass", "gravity", "inertia", "arm_length", "torque_coefficient", "configuration"}) {
            QVERIFY2(document.at(key).contains("source"), key);
            QVERIFY2(!document.at(key).at("source").get<std::string>().empty(), key);
        }
        for (const char* key : {"mass", "gravity", "inertia", "arm_length", "torque_coefficient"})
            QVERIFY2(document.at(key).contains("unit"), key);
        const QuadrotorParameters parameters = defaultParameters();
        ARDRONE_COMPARE_NEAR(parameters.mass, 0.42, 0.01); // Parrot: 420 g with indoor hull
        QVERIFY(parameters.inertiaIsDiagonal());
    }
    void jsonRoundTrip()
    {
        QuadrotorParameters parameters = defaultParameters();
        parameters.inertia(0, 1) = parameters.inertia(1, 0) = 1e-4;
        parameters.configuration = RotorConfiguration::Plus;
        const QuadrotorParameters back =
            parametersFromJson(parametersToJson(parameters, "test"), "round trip");
        ARDRONE_COMPARE_NEAR(back.mass, parameters.mass, 0.0);
        ARDRONE_COMPARE_NEAR(back.gravity, parameters.gravity, 0.0);
        ARDRONE_COMPARE_NEAR(back.armLength, parameters.armLength, 0.0);
        ARDRONE_COMPARE_NEAR(back.torqueCoefficient, parameters.torqueCoefficient, 0.0);
        ARDRONE_COMPARE_MATRIX(back.inertia, parameters.inertia, 0.0);
        QVERIFY(back.configuration == RotorConfiguration::Plus);
        QVERIFY(!back.inertiaIsDiagonal());
    }
    void badParametersNameTheField()
    {
        const json good = defaultParametersJson();
        std::string message;
        json bad = good;
        bad["mass"]["value"] = -1;
        QVERIFY2(rejectsNaming(bad, {"test.json", "'mass'", "> 0", "-1"}, &message),
                 message.c_str());
        bad = good;
        bad["inertia"]["value"][0][1] = 1e-4; // J(1,2) != J(2,1)
        QVERIFY2(rejectsNaming(bad, {"'inertia'", "symmetric"}, &message), message.c_str());
        bad = good;
        bad["inertia"]["value"] = {{1e-3, 0, 0}, {0, -1e-3, 0}, {0, 0, 1e-3}};
        QVERIFY2(rejectsNaming(bad, {"'inertia'", "positive definite"}, &message), message.c_str());
        bad = good;
        bad["inertia"]["value"] = {{1e-3, 2e-3, 0}, {2e-3, 1e-3, 0}, {0, 0, 1e-3}}; // eig -1e-3
        QVERIFY2(rejectsNaming(bad, {"'inertia'", "positive definite"}, &message), message.c_str());
        bad = good;
        bad["torque_coefficient"]["value"] = 0.0;
        QVERIFY2(rejectsNaming(bad, {"'torque_coefficient'", "!= 0"}, &message), message.c_str());
        bad = good;
        bad["arm_length"]["value"] = std::nan("");
        QVERIFY2(rejectsNaming(bad, {"'arm_length'", "finite"}, &message), message.c_str());
        bad = good;
        bad["gravity"] = 1e308 * 10.0; // +inf as a bare value
        QVERIFY2(rejectsNaming(bad, {"'gravity'", "finite"}, &message), message.c_str());
        bad = good;
        bad.erase("arm_length");
        QVERIFY2(rejectsNaming(bad, {"'arm_length'", "missing"}, &message), message.c_str());
        bad = good;
        bad["mass"]["value"] = "heavy";
        QVERIFY2(rejectsNaming(bad, {"'mass'", "number", "string"}, &message), message.c_str());
        bad = good;
        bad["mass"]["unit"] = "g";
        QVERIFY2(rejectsNaming(bad, {"'mass'", "'kg'", "'g'"}, &message), message.c_str());
        bad = good;
        bad["inertia"]["value"] = {{1, 0}, {0, 1}};
        QVERIFY2(rejectsNaming(bad, {"'inertia'", "3x3"}, &message), message.c_str());
        bad = good;
        bad["configuration"]["value"] = "hexa";
        QVERIFY2(rejectsNaming(bad, {"'configuration'", "hexa"}, &message), message.c_str());
        bad = good;
        bad["arm_lenght"] = 0.2;
        QVERIFY2(rejectsNaming(bad, {"'arm_lenght'", "not a model parameter"}, &message),
                 message.c_str());
        QVERIFY2(rejectsNaming(json::array(), {"test.json", "object"}, &message), message.c_str());
    }
    void badFilesNameTheFile()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string malformed = dir.filePath("malformed.json").toStdString();
        std::ofstream(malformed) << "{\"mass\": 0.4,";
        try {
            loadParameters(malformed);
            QFAIL("malformed JSON accepted");
        } catch (const ardrone::InputError& error) {
            const std::string message = error.what();
            QVERIFY2(message.find("malformed.json") != std::string::npos, message.c_str());
            QVERIFY2(message.find("malformed JSON") != std::string::npos, message.c_str());
        }
        const std::string missing = dir.filePath("missing.json").toStdString();
        try {
            loadParameters(missing);
            QFAIL("missing file accepted");
        } catch (const ardrone::InputError& error) {
            QVERIFY2(std::string(error.what()).find("missing.json") != std::string::npos,
                     error.what());
        }
        const std::string negative = dir.filePath("negative.json").toStdString();
        json document = defaultParametersJson();
        document["mass"]["value"] = -1;
        std::ofstream(negative) << document.dump();
        try {
            loadParameters(negative);
            QFAIL("negative mass accepted");
        } catch (const ardrone::InputError& error) {
            const std::string message = error.what();
            QVERIFY2(message.find("negative.json: field 'mass' must be > 0 (got -1)") !=
                         std::string::npos,
                     message.c_str());
        }
    }

    // ---- kinematics ------------------------------------------------------------------------
    void rotationIsOrthonormalAndZyx()
    {
        std::mt19937 random(20260312);
        std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.5, 1.5);
        for (int trial = 0; trial < 20; ++trial) {
            const Eigen::Vector3d lambda(angle(random), pitch(random), angle(random));
            const Eigen::Matrix3d R = rotationMatrix(lambda);
            ARDRONE_COMPARE_MATRIX(R.transpose() * R, Eigen::Matrix3d::Identity(), 1e-14);
            ARDRONE_COMPARE_NEAR(R.determinant(), 1.0, 1e-14);
            const Eigen::Matrix3d zyx = (Eigen::AngleAxisd(lambda(2), Eigen::Vector3d::UnitZ()) *
                                         Eigen::AngleAxisd(lambda(1), Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(lambda(0), Eigen::Vector3d::UnitX()))
                                            .toRotationMatrix();
            ARDRONE_COMPARE_MATRIX(R, zyx, 1e-14);
        }
        // Yaw by +90 degrees turns body x (forward) into inertial y (east).
        const Eigen::Vector3d east = rotationMatrix({0, 0, kPi / 2}) * Eigen::Vector3d::UnitX();
        ARDRONE_COMPARE_MATRIX(east, Eigen::Vector3d::UnitY(), 1e-15);
    }
    void eulerRatesMatchRotationDerivative()
    {
        // R_dot = R S(omega) with lambda_dot = Q omega, checked by central differences.
        const Eigen::Vector3d lambda(0.3, -0.4, 1.1), omega(0.5, -0.2, 0.8);
        const double h = 1e-6;
        const Eigen::Vector3d lambdaDot = eulerRateMatrix(lambda) * omega;
        const Eigen::Matrix3d Rdot =
            (rotationMatrix(lambda + h * lambdaDot) - rotationMatrix(lambda - h * lambdaDot)) /
            (2 * h);
        ARDRONE_COMPARE_MATRIX(Rdot, rotationMatrix(lambda) * skew(omega), 1e-9);
    }
    void eulerRatesRefusedAtGimbalLock()
    {
        QVERIFY(!eulerRatesDefined({0.1, kPi / 2 - 1e-9, 0.0}));
        QVERIFY(!eulerRatesDefined({0.1, -kPi / 2, 0.0}));
        QVERIFY(eulerRatesDefined({0.1, kPi / 2 - 1e-3, 0.0}));
        QVERIFY_THROWS_EXCEPTION(ardrone::ComputationError,
                                 eulerRateMatrix({0.1, kPi / 2 - 1e-9, 0.0}));
        Vector12 x = Vector12::Zero();
        x(index::Theta) = -kPi / 2;
        QVERIFY_THROWS_EXCEPTION(ardrone::ComputationError,
                                 dynamicsX(defaultParameters(), x, Vector4::Zero()));
        try {
            eulerRateMatrix({0.0, kPi / 2, 0.0});
            QFAIL("Q accepted at theta = pi/2");
        } catch (const ardrone::ComputationError& error) {
            QVERIFY2(std::string(error.what()).find("pi/2") != std::string::npos, error.what());
        }
    }
    void skewIsCrossProduct()
    {
        const Eigen::Vector3d a(1.5, -2.0, 0.25), b(-0.5, 3.0, 7.0);
        ARDRONE_COMPARE_MATRIX(skew(a) * b, a.cross(b), 1e-15);
        ARDRONE_COMPARE_MATRIX(skew(a).transpose(), -skew(a), 0.0);
    }

    // ---- forces and torques (2.1-2.3) -------------------------------------------------------
    void plusTorqueMatrixAsDerived()
    {
        const QuadrotorParameters p = parametersWith(RotorConfiguration::Plus);
        const double l = p.armLength, c = p.torqueCoefficient;
        Matrix34 expected;
        expected << 0, l, 0, -l, // n_x = l (f2 - f4): rotor 4 at +y lifts the right side
            l, 0, -l, 0,         // n_y = l (f1 - f3): rotor 1 at +x pitches the nose up
            c, -c, c, -c;        // n_z = c (f1 - f2 + f3 - f4)
        ARDRONE_COMPARE_MATRIX(torqueMatrix(p), expected, 1e-16);
        Matrix34 N = Matrix34::Zero();
        N.row(2) << -1, -1, -1, -1;
        ARDRONE_COMPARE_MATRIX(thrustForceMatrix(), N, 0.0);
        // Rotor 1 at +x, rotor 4 at +y (Fig. 1).
        ARDRONE_COMPARE_MATRIX(rotorPositions(p).col(0), Eigen::Vector3d(l, 0, 0), 1e-16);
        ARDRONE_COMPARE_MATRIX(rotorPositions(p).col(3), Eigen::Vector3d(0, l, 0), 1e-16);
    }
    void xTorqueMatrixAsDerived()
    {
        const QuadrotorParameters p = parametersWith(RotorConfiguration::X);
        const double k = p.armLength / std::sqrt(2.0), c = p.torqueCoefficient;
        Matrix34 expected;
        expected << -k, k, k, -k, // rotors 1 (front-right) and 4 (rear-right) at +y
            k, k, -k, -k,         // rotors 1 and 2 in front
            c, -c, c, -c;
        ARDRONE_COMPARE_MATRIX(torqueMatrix(p), expected, 1e-16);
        const Matrix34 plus = torqueMatrix(parametersWith(RotorConfiguration::Plus));
        QVERIFY((torqueMatrix(p).topRows<2>() - plus.topRows<2>()).cwiseAbs().maxCoeff() >
                0.1 * p.armLength);
        ARDRONE_COMPARE_MATRIX(torqueMatrix(p).row(2), plus.row(2), 0.0);
    }
    void inputMatrixInverseIsExact()
    {
        for (const auto configuration : kConfigurations) {
            const QuadrotorParameters p = parametersWith(configuration);
            const Eigen::Matrix4d L = inputMatrix(p), Linv = inputMatrixInverse(p);
            ARDRONE_COMPARE_MATRIX(L * Linv, Eigen::Matrix4d::Identity(), 1e-14);
            ARDRONE_COMPARE_MATRIX(Linv * L, Eigen::Matrix4d::Identity(), 1e-14);
            ARDRONE_COMPARE_MATRIX(L.row(0), Eigen::RowVector4d::Ones(), 0.0);
            ARDRONE_COMPARE_MATRIX(L.bottomRows<3>(), torqueMatrix(p), 0.0);
        }
    }
    void forceAndTorqueFromRotors()
    {
        const QuadrotorParameters p = parametersWith(RotorConfiguration::Plus);
        const Vector4 fT(1.0, 1.2, 0.9, 1.1);
        const Eigen::Vector3d lambda(0.2, -0.1, 0.6);
        const Eigen::Vector3d expected =
            rotationMatrix(lambda).transpose() * Eigen::Vector3d(0, 0, p.mass * p.gravity) -
            Eigen::Vector3d(0, 0, fT.sum());
        ARDRONE_COMPARE_MATRIX(bodyForce(p, lambda, fT), expected, 1e-14);
        Eigen::Vector3d torque = Eigen::Vector3d::Zero();
        const Matrix34 r = rotorPositions(p);
        for (int i = 0; i < 4; ++i)
            torque +=
                Eigen::Vector3d(r.col(i)).cross(Eigen::Vector3d(0, 0, -fT(i))) +
                rotorTorqueSigns()(i) * p.torqueCoefficient * fT(i) * Eigen::Vector3d::UnitZ();
        ARDRONE_COMPARE_MATRIX(bodyTorque(p, fT), torque, 1e-15);
    }

    // ---- dynamics, equilibrium, linearization (2.4, 2.6, 2.7) --------------------------------
    void stateConversionsAndConsistentDynamics()
    {
        const QuadrotorParameters p = defaultParameters();
        Vector12 x;
        x << 1.0, -2.0, -3.0, 0.4, -0.3, 0.2, 0.1, -0.2, 0.9, 0.3, -0.5, 0.7;
        const Vector4 u(4.0, 0.01, -0.02, 0.003);
        const Vector12 x1 = x1FromX(x);
        ARDRONE_COMPARE_MATRIX(xFromX1(x1), x, 1e-14);
        // The derivative of x1 = [R Bp; R v; ...] along g must equal g1(x1).
        const double h = 1e-6;
        const Vector12 xDot = dynamicsX(p, x, u);
        const Vector12 x1Dot = (x1FromX(x + h * xDot) - x1FromX(x - h * xDot)) / (2 * h);
        ARDRONE_COMPARE_MATRIX(x1Dot, dynamicsX1(p, x1, u), 1e-7);
    }
    void equilibriumResidualIsZero()
    {
        for (const auto configuration : kConfigurations)
            for (const double yaw : kYaws) {
                const QuadrotorParameters p = parametersWith(configuration);
                const Equilibrium eq = hoverEquilibrium(p, {1.0, -2.0, -1.5}, yaw);
                ARDRONE_COMPARE_NEAR(eq.u0(0), p.mass * p.gravity, 0.0);
                ARDRONE_COMPARE_MATRIX(xFromX1(eq.x10), eq.x0, 1e-15);
                for (const auto state : kStates) {
                    const Vector12 residual = dynamics(p, state, eq.state(state), eq.u0);
                    QVERIFY2(residual.norm() < 1e-12, std::to_string(residual.norm()).c_str());
                }
                // Rotor thrusts at hover are all m g / 4.
                ARDRONE_COMPARE_MATRIX(inputMatrixInverse(p) * eq.u0,
                                       Vector4::Constant(p.mass * p.gravity / 4), 1e-15);
            }
    }
    void analyticLinearizationMatchesNumericJacobian()
    {
        for (const auto configuration : kConfigurations)
            for (const auto state : kStates)
                for (const double yaw : kYaws) {
                    QuadrotorParameters p = parametersWith(configuration);
                    const Equilibrium eq = hoverEquilibrium(p, {0.5, 1.5, -2.0}, yaw);
                    const LinearModel closed = hoverLinearization(p, eq, state);
                    const LinearModel analytic = linearize(p, state, eq.state(state), eq.u0, 1e-12);
                    const Jacobians numeric =
                        numericLinearization(p, state, eq.state(state), eq.u0);
                    ARDRONE_COMPARE_MATRIX(analytic.A, closed.A, 1e-12);
                    ARDRONE_COMPARE_MATRIX(analytic.B, closed.B, 1e-9);
                    ARDRONE_COMPARE_MATRIX(numeric.A, closed.A, 1e-6);
                    ARDRONE_COMPARE_MATRIX(numeric.B, closed.B, 1e-6);
                    QCOMPARE(closed.stateNames.size(), std::size_t(12));
                }
    }
    void bodyStateLinearizationIndependentOfYaw()
    {
        const QuadrotorParameters p = defaultParameters();
        const LinearModel a = hoverLinearization(p, hoverEquilibrium(p, {}, 0.0), StateVector::X);
        const LinearModel b =
            hoverLinearization(p, hoverEquilibrium(p, {3, 4, -1}, 2.0), StateVector::X);
        ARDRONE_COMPARE_MATRIX(a.A, b.A, 0.0);
        ARDRONE_COMPARE_MATRIX(a.B, b.B, 0.0);
        ARDRONE_COMPARE_NEAR(a.A(index::U, index::Theta), -p.gravity, 0.0);
        ARDRONE_COMPARE_NEAR(a.A(index::V, index::Phi), p.gravity, 0.0);
        ARDRONE_COMPARE_NEAR(a.B(index::W, index::T), -1.0 / p.mass, 1e-15);
        ARDRONE_COMPARE_NEAR(a.B(index::P, index::Nx), 1.0 / p.inertia(0, 0), 1e-9);
        // With x1, psi0 = pi/2 turns pitch into an east (y) acceleration.
        const LinearModel c =
            hoverLinearization(p, hoverEquilibrium(p, {}, kPi / 2), StateVector::X1);
        ARDRONE_COMPARE_NEAR(c.A(index::V, index::Theta), -p.gravity, 1e-12);
        ARDRONE_COMPARE_NEAR(c.A(index::U, index::Theta), 0.0, 1e-12);
    }
    void fullInertiaLinearizationMatchesNumeric()
    {
        QuadrotorParameters p = defaultParameters();
        p.inertia(0, 2) = p.inertia(2, 0) = 2e-4;
        p.inertia(0, 1) = p.inertia(1, 0) = -1e-4;
        p.validate();
        // Away from hover too: the analytic Jacobians hold at any point.
        Vector12 x;
        x << 1.0, -2.0, -3.0, 0.4, -0.3, 0.2, 0.1, -0.2, 0.9, 0.3, -0.5, 0.7;
        const Vector4 u(4.0, 0.01, -0.02, 0.003);
        for (const auto state : kStates) {
            const Jacobians analytic = analyticJacobians(p, state, x, u);
            const Jacobians numeric = numericJacobians(
                [&](const Vector12& xx, const Vector4& uu) { return dynamics(p, state, xx, uu); },
                x, u);
            ARDRONE_COMPARE_MATRIX(numeric.A, analytic.A, 1e-6);
            ARDRONE_COMPARE_MATRIX(numeric.B, analytic.B, 1e-6);
        }
    }
    void linearModelPredictsSmallNonlinearMotion()
    {
        // A small torque pulse about hover at psi0 = 0.7: the linear model (deviation variables of
        // the header) must follow the nonlinear one to second order in the perturbation.
        const QuadrotorParameters p = parametersWith(RotorConfiguration::X);
        const Eigen::Vector3d p0(1.0, -2.0, -3.0);
        const Equilibrium eq = hoverEquilibrium(p, p0, 0.7);
        const double amplitude = 1e-6; // [N m]
        const auto pulse = [amplitude](double t) {
            Vector4 du = Vector4::Zero();
            if (t < 0.2)
                du << 0.01 * amplitude / 1e-3, amplitude, -0.5 * amplitude, 0.3 * amplitude;
            return du;
        };
        SimulationOptions options;
        options.endTime = 1.0;
        options.outputStep = 0.1;
        options.fixedStep = 1e-3;
        for (const auto state : kStates) {
            const LinearModel lin = hoverLinearization(p, eq, state);
            const Rhs linear = [&lin](double, const Eigen::VectorXd& dx,
                                      const Eigen::VectorXd& du) {
                return Eigen::VectorXd(lin.A * dx + lin.B * du);
            };
            const InputFunction deviation = [pulse](double t, const Eigen::VectorXd&) {
                return Eigen::VectorXd(pulse(t));
            };
            const InputFunction full = [pulse, &eq](double t, const Eigen::VectorXd&) {
                return Eigen::VectorXd(eq.u0 + pulse(t));
            };
            const SimulationResult small =
                simulateRk4(linear, deviation, Eigen::VectorXd(Vector12::Zero()), options);
            const SimulationResult big =
                simulateRk4(quadrotorRhs(p, state), full, eq.state(state), options);
            const Eigen::Index last = big.states.rows() - 1;
            const Vector12 x = big.states.row(last).transpose();
            Vector12 dx = x - eq.state(state);
            if (state == StateVector::X) // delta_p = R(lambda)^T (p - p0)
                dx.head<3>() = x.head<3>() - rotationMatrix(x.segment<3>(6)).transpose() * p0;
            const Vector12 predicted = small.states.row(last).transpose();
            qInfo("linear vs nonlinear after 1 s (%s): max |dx| %.3g, max difference %.3g",
                  stateVectorName(state).c_str(), predicted.cwiseAbs().maxCoeff(),
                  (dx - predicted).cwiseAbs().maxCoeff());
            QVERIFY(predicted.cwiseAbs().maxCoeff() > 1e-4); // the pulse moved the drone
            ARDRONE_COMPARE_MATRIX(dx, predicted, 1e-3 * predicted.cwiseAbs().maxCoeff());
        }
    }
    void linearizeRefusesNonEquilibrium()
    {
        const QuadrotorParameters p = defaultParameters();
        const Equilibrium eq = hoverEquilibrium(p, {}, 0.3);
        Vector4 u = eq.u0;
        u(0) *= 1.01;
        try {
            linearize(p, StateVector::X, eq.x0, u, 1e-9);
            QFAIL("a non-equilibrium was linearized");
        } catch (const ardrone::ComputationError& error) {
            const std::string message = error.what();
            QVERIFY2(message.find("not an equilibrium") != std::string::npos, message.c_str());
            QVERIFY2(message.find("dw/dt") != std::string::npos, message.c_str());
        }
        Vector12 x = eq.x10;
        x(index::Phi) = 0.1;
        QVERIFY_THROWS_EXCEPTION(ardrone::ComputationError,
                                 linearize(p, StateVector::X1, x, eq.u0, 1e-9));
    }
    // ---- integrators ------------------------------------------------------------------------
    void hoverStaysPutInBothIntegrators()
    {
        for (const auto state : kStates) {
            const QuadrotorParameters p = defaultParameters();
            const Equilibrium eq = hoverEquilibrium(p, {1.0, 2.0, -3.0}, 0.8);
            SimulationOptions options;
            options.endTime = 10.0;
            options.outputStep = 0.05;
            options.fixedStep = 0.01;
            const Eigen::VectorXd x0 = eq.state(state);
            const auto rhs = quadrotorRhs(p, state);
            const auto input = constantInput(eq.u0);
            const SimulationResult rk4 = simulateRk4(rhs, input, x0, options);
            const SimulationResult dp45 = simulateDormandPrince(rhs, input, x0, options);
            for (const SimulationResult* run : {&rk4, &dp45}) {
                QCOMPARE(run->time.size(), std::size_t(201));
                ARDRONE_COMPARE_NEAR(run->time.back(), 10.0, 0.0);
                const Eigen::VectorXd last = run->states.bottomRows<1>().transpose();
                ARDRONE_COMPARE_MATRIX(last, x0, 1e-12);
                ARDRONE_COMPARE_MATRIX(Eigen::VectorXd(run->inputs.bottomRows<1>().transpose()),
                                       Eigen::VectorXd(eq.u0), 0.0);
            }
            QCOMPARE(rk4.acceptedSteps, 1000L);
        }
    }
    void freeFallFollowsGravity()
    {
        const QuadrotorParameters p = defaultParameters();
        const double z0 = -10.0, duration = 1.2;
        for (const auto state : kStates) {
            Vector12 x1 = Vector12::Zero();
            x1(index::Z) = z0;
            x1(index::Psi) = 0.5;
            const Vector12 x0 = state == StateVector::X ? xFromX1(x1) : x1;
            SimulationOptions options;
            options.endTime = duration;
            options.outputStep = 0.1;
            options.fixedStep = 0.01;
            AdaptiveStepOptions tolerances;
            tolerances.relativeTolerance = 1e-10;
            tolerances.absoluteTolerance = 1e-12;
            const auto rhs = quadrotorRhs(p, state);
            const auto input = constantInput(Vector4::Zero());
            for (const SimulationResult& run :
                 {simulateRk4(rhs, input, x0, options),
                  simulateDormandPrince(rhs, input, x0, options, tolerances)})
                for (std::size_t k = 0; k < run.time.size(); ++k) {
                    const double t = run.time[k];
                    Vector12 x = run.states.row(static_cast<Eigen::Index>(k)).transpose();
                    if (state == StateVector::X)
                        x = x1FromX(x);
                    ARDRONE_COMPARE_NEAR(x(index::Z), z0 + 0.5 * p.gravity * t * t, 1e-9);
                    ARDRONE_COMPARE_NEAR(x(index::W), p.gravity * t, 1e-9);
                    ARDRONE_COMPARE_NEAR(x(index::X), 0.0, 1e-12);
                }
        }
    }
    void dormandPrinceControlsTheError()
    {
        // x_dot = [x2; -w^2 x1]: x1 = cos(w t). Error must follow the tolerance, with fewer steps
        // for a looser tolerance.
        const double w = 2.0;
        const Rhs oscillator = [w](double, const Eigen::VectorXd& x, const Eigen::VectorXd&) {
            Eigen::VectorXd dx(2);
            dx << x(1), -w * w * x(0);
            return dx;
        };
        const Eigen::VectorXd x0 = Eigen::Vector2d(1.0, 0.0);
        long previousSteps = 0;
        double previousError = 1.0;
        for (const double tolerance : {1e-4, 1e-7, 1e-10}) {
            SimulationOptions options;
            options.endTime = 10.0;
            options.outputStep = 0.5;
            AdaptiveStepOptions tolerances;
            tolerances.relativeTolerance = tolerance;
            tolerances.absoluteTolerance = tolerance;
            const SimulationResult run = simulateDormandPrince(
                oscillator, constantInput(Eigen::VectorXd(0)), x0, options, tolerances);
            double worst = 0.0;
            for (std::size_t k = 0; k < run.time.size(); ++k)
                worst = std::max(worst, std::abs(run.states(static_cast<Eigen::Index>(k), 0) -
                                                 std::cos(w * run.time[k])));
            // Global error over 3 periods stays within a few hundred times the local tolerance.
            qInfo("DP45 tol %.0e: worst error %.3g, %ld accepted, %ld rejected steps", tolerance,
                  worst, run.acceptedSteps, run.rejectedSteps);
            QVERIFY2(worst < 300.0 * tolerance, std::to_string(worst).c_str());
            QVERIFY(worst < previousError);
            QVERIFY(run.acceptedSteps > previousSteps);
            // 5th order: about tolerance^(-1/5) more steps per decade, far below fixed-step counts.
            QVERIFY2(run.acceptedSteps < 20 * std::pow(tolerance, -0.2) + 40,
                     std::to_string(run.acceptedSteps).c_str());
            QVERIFY(run.rhsEvaluations >= 6 * (run.acceptedSteps + run.rejectedSteps));
            previousSteps = run.acceptedSteps;
            previousError = worst;
        }
        // RK4 global error is O(h^4).
        SimulationOptions options;
        options.endTime = 10.0;
        options.outputStep = 0.5;
        double errors[2];
        int i = 0;
        for (const double step : {0.02, 0.01}) {
            options.fixedStep = step;
            const SimulationResult run =
                simulateRk4(oscillator, constantInput(Eigen::VectorXd(0)), x0, options);
            errors[i++] = std::abs(run.states(run.states.rows() - 1, 0) - std::cos(w * 10.0));
        }
        ARDRONE_COMPARE_REL(errors[0] / errors[1], 16.0, 0.0, 0.1);
    }
    void zeroOrderHoldHoldsTheInput()
    {
        // x_dot = u with u = t sampled every 0.5 s: x(1) = 0 * 0.5 + 0.5 * 0.5 = 0.25.
        const Rhs integrator = [](double, const Eigen::VectorXd&, const Eigen::VectorXd& u) {
            return u;
        };
        const InputFunction ramp = [](double t, const Eigen::VectorXd&) {
            return Eigen::VectorXd::Constant(1, t);
        };
        SimulationOptions options;
        options.endTime = 1.0;
        options.outputStep = 0.5;
        options.fixedStep = 0.1;
        options.inputHold = InputHold::ZeroOrderHold;
        const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(1);
        ARDRONE_COMPARE_NEAR(simulateRk4(integrator, ramp, x0, options).states(2, 0), 0.25, 1e-14);
        ARDRONE_COMPARE_NEAR(simulateDormandPrince(integrator, ramp, x0, options).states(2, 0),
                             0.25, 1e-12);
        options.inputHold = InputHold::Continuous; // exact: t^2/2
        ARDRONE_COMPARE_NEAR(simulateRk4(integrator, ramp, x0, options).states(2, 0), 0.5, 1e-14);
    }
    void integratorsRefuseBadInput()
    {
        const auto rhs = quadrotorRhs(defaultParameters(), StateVector::X);
        SimulationOptions options;
        options.endTime = -1.0;
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 simulateRk4(rhs, constantInput(Vector4::Zero()),
                                             Eigen::VectorXd(Vector12::Zero()), options));
        options.endTime = 1.0;
        QVERIFY_THROWS_EXCEPTION(ardrone::ComputationError,
                                 simulateDormandPrince(rhs, constantInput(Eigen::VectorXd(3)),
                                                       Eigen::VectorXd(Vector12::Zero()), options));
        int calls = 0;
        options.progress = [&calls](int, int) { return ++calls < 3; };
        QVERIFY_THROWS_EXCEPTION(ardrone::Cancelled,
                                 simulateRk4(rhs, constantInput(Vector4::Zero()),
                                             Eigen::VectorXd(Vector12::Zero()), options));
        QCOMPARE(calls, 3);
    }

    // ---- flatness (2.5) ---------------------------------------------------------------------
    void flatAttitudeAtHoverAndTilt()
    {
        const QuadrotorParameters p = defaultParameters();
        const FlatAttitude hover = flatAttitude(p, Eigen::Vector3d::Zero(), 1.0);
        ARDRONE_COMPARE_NEAR(hover.thrust, p.mass * p.gravity, 1e-14);
        ARDRONE_COMPARE_NEAR(hover.roll, 0.0, 1e-15);
        ARDRONE_COMPARE_NEAR(hover.pitch, 0.0, 1e-15);
        // Accelerating north at g tan(0.3) with psi = 0 needs pitch -0.3 (nose down).
        const FlatAttitude forward =
            flatAttitude(p, Eigen::Vector3d(p.gravity * std::tan(0.3), 0, 0), 0.0);
        ARDRONE_COMPARE_NEAR(forward.pitch, -0.3, 1e-14);
        ARDRONE_COMPARE_NEAR(forward.roll, 0.0, 1e-15);
        ARDRONE_COMPARE_NEAR(forward.thrust, p.mass * p.gravity / std::cos(0.3), 1e-13);
        QVERIFY_THROWS_EXCEPTION(ardrone::ComputationError,
                                 flatAttitude(p, Eigen::Vector3d(0, 0, p.gravity), 0.0));
    }
    void flatStateSatisfiesTheDynamics()
    {
        // Round trip at sampled instants: state and input from y, then g1 must give back
        // p_ddot, and lambda_dot, omega_dot must match finite differences of the flat state.
        for (const auto configuration : kConfigurations) {
            const QuadrotorParameters p = parametersWith(configuration);
            for (const double t : {0.0, 1.3, 4.7}) {
                const FlatState s = flatState(p, circleTrajectory(t));
                const Vector12 x1Dot = dynamicsX1(p, s.x1, s.u);
                ARDRONE_COMPARE_MATRIX(Eigen::Vector3d(x1Dot.segment<3>(3)),
                                       circleTrajectory(t).acceleration, 1e-12);
                const double h = 1e-5;
                const FlatState after = flatState(p, circleTrajectory(t + h));
                const FlatState before = flatState(p, circleTrajectory(t - h));
                ARDRONE_COMPARE_MATRIX(Eigen::Vector3d(x1Dot.segment<3>(6)),
                                       Eigen::Vector3d((after.lambda - before.lambda) / (2 * h)),
                                       1e-8);
                ARDRONE_COMPARE_MATRIX(Eigen::Vector3d(x1Dot.segment<3>(9)),
                                       Eigen::Vector3d((after.omega - before.omega) / (2 * h)),
                                       1e-8);
                ARDRONE_COMPARE_MATRIX(x1FromX(s.x), s.x1, 1e-14);
            }
        }
    }
    void flatnessInputsFlyTheTrajectoryOpenLoop()
    {
        const QuadrotorParameters p = defaultParameters();
        const QuadrotorParameters params = p;
        const InputFunction feedforward = [params](double t, const Eigen::VectorXd&) {
            return Eigen::VectorXd(flatState(params, circleTrajectory(t)).u);
        };
        SimulationOptions options;
        options.endTime = 8.0;
        options.outputStep = 0.1;
        AdaptiveStepOptions tolerances;
        tolerances.relativeTolerance = 1e-11;
        tolerances.absoluteTolerance = 1e-12;
        const Eigen::VectorXd x10 = flatState(p, circleTrajectory(0.0)).x1;
        const SimulationResult dp45 = simulateDormandPrince(quadrotorRhs(p, StateVector::X1),
                                                            feedforward, x10, options, tolerances);
        const double error = worstPositionError(dp45);
        qInfo("flatness open loop, 8 s circle: worst position error %.3g m, %ld DP45 steps", error,
              dp45.acceptedSteps);
        QVERIFY2(error < 1e-6, std::to_string(error).c_str());
        // The same inputs in state x: convert back and compare.
        const SimulationResult inBody = simulateDormandPrince(
            quadrotorRhs(p, StateVector::X), feedforward, xFromX1(x10), options, tolerances);
        SimulationResult converted = inBody;
        for (Eigen::Index k = 0; k < converted.states.rows(); ++k)
            converted.states.row(k) =
                x1FromX(Vector12(inBody.states.row(k).transpose())).transpose();
        QVERIFY2(worstPositionError(converted) < 1e-6,
                 std::to_string(worstPositionError(converted)).c_str());
        // Without the attitude feedforward (hover thrust only) the drone leaves the circle.
        const SimulationResult hoverOnly =
            simulateDormandPrince(quadrotorRhs(p, StateVector::X1),
                                  constantInput(hoverEquilibrium(p).u0), x10, options, tolerances);
        QVERIFY(worstPositionError(hoverOnly) > 0.5);
    }

    // ---- transfer functions (2.8, 2.9) --------------------------------------------------------
    void transferFunctionsOfBodyState()
    {
        for (const double yaw : kYaws) {
            const QuadrotorParameters p = defaultParameters();
            const LinearModel model =
                hoverLinearization(p, hoverEquilibrium(p, {1, 2, -3}, yaw), StateVector::X);
            const HoverTransferFunctions tf = hoverTransferFunctions(p, model);
            const double Jxx = p.inertia(0, 0), Jyy = p.inertia(1, 1), Jzz = p.inertia(2, 2);
            const double g = p.gravity;
            const std::vector<double> s2 = {1, 0, 0}, s4 = {1, 0, 0, 0, 0};
            ARDRONE_COMPARE_NEAR(tf.phi.num.at(0), 1 / Jxx, 1e-9);
            QVERIFY(tf.phi.num.size() == 1 && tf.phi.den == s2);
            ARDRONE_COMPARE_NEAR(tf.theta.num.at(0), 1 / Jyy, 1e-9);
            ARDRONE_COMPARE_NEAR(tf.psi.num.at(0), 1 / Jzz, 1e-9);
            QVERIFY(tf.x.num.size() == 1 && tf.x.den == s4);
            ARDRONE_COMPARE_NEAR(tf.x.num.at(0), -g / Jyy, 1e-8);
            ARDRONE_COMPARE_NEAR(tf.y.num.at(0), g / Jxx, 1e-8);
            QVERIFY(tf.z.num.size() == 1 && tf.z.den == s2);
            ARDRONE_COMPARE_NEAR(tf.z.num.at(0), -1 / p.mass, 1e-12);
            QCOMPARE(tf.phi.text, std::string("1/(Jxx s^2)"));
            QCOMPARE(tf.x.text, std::string("-g/(Jyy s^4)"));
            QCOMPARE(tf.y.text, std::string("g/(Jxx s^4)"));
            QCOMPARE(tf.z.text, std::string("-1/(m s^2)"));
            QCOMPARE(tf.xFromNx.num, std::vector<double>{0.0});
            QCOMPARE(tf.yFromNy.num, std::vector<double>{0.0});
            // 2.9: G_y = (g/s^2) G_phi, G_x = -(g/s^2) G_theta, checked at points of s.
            for (const std::complex<double> s : {std::complex<double>(0.3, 1.1), {2.0, -0.5}}) {
                ARDRONE_COMPARE_COMPLEX(tf.y.evaluate(s), g / (s * s) * tf.phi.evaluate(s),
                                        1e-9 * std::abs(tf.y.evaluate(s)));
                ARDRONE_COMPARE_COMPLEX(tf.x.evaluate(s), -g / (s * s) * tf.theta.evaluate(s),
                                        1e-9 * std::abs(tf.x.evaluate(s)));
            }
        }
    }
    void transferFunctionsOfInertialStateCoupleWithYaw()
    {
        const QuadrotorParameters p = parametersWith(RotorConfiguration::Plus);
        const double yaw = 0.7, g = p.gravity, Jxx = p.inertia(0, 0), Jyy = p.inertia(1, 1);
        const LinearModel model =
            hoverLinearization(p, hoverEquilibrium(p, {}, yaw), StateVector::X1);
        const HoverTransferFunctions tf = hoverTransferFunctions(p, model);
        ARDRONE_COMPARE_NEAR(tf.x.num.at(0), -g * std::cos(yaw) / Jyy, 1e-8);
        ARDRONE_COMPARE_NEAR(tf.y.num.at(0), g * std::cos(yaw) / Jxx, 1e-8);
        ARDRONE_COMPARE_NEAR(tf.xFromNx.num.at(0), -g * std::sin(yaw) / Jxx, 1e-8);
        ARDRONE_COMPARE_NEAR(tf.yFromNy.num.at(0), -g * std::sin(yaw) / Jyy, 1e-8);
        QCOMPARE(tf.x.den.size(), std::size_t(5));
        QCOMPARE(tf.x.text, std::string("-g cos(psi0)/(Jyy s^4)"));
        QCOMPARE(tf.xFromNx.text, std::string("-g sin(psi0)/(Jxx s^4)"));
        QVERIFY(tf.interpretation.find("psi0") != std::string::npos);
        // At psi0 = 0 the inertial state gives the body-state result.
        const HoverTransferFunctions zero =
            hoverTransferFunctions(p, hoverLinearization(p, hoverEquilibrium(p), StateVector::X1));
        ARDRONE_COMPARE_NEAR(zero.x.num.at(0), -g / Jyy, 1e-8);
        QCOMPARE(zero.xFromNx.num, std::vector<double>{0.0});
    }
    void stateSpaceTransferFunctionOfAKnownSystem()
    {
        // Mass-spring-damper x'' = -2 x - 3 x' + u: 1/(s^2 + 3 s + 2), velocity s/(s^2+3s+2).
        Eigen::MatrixXd A(2, 2), B(2, 1);
        A << 0, 1, -2, -3;
        B << 0, 1;
        const RationalFunction position = stateSpaceTransferFunction(A, B, 0, 0);
        QCOMPARE(position.num, std::vector<double>{1.0});
        QCOMPARE(position.den, (std::vector<double>{1.0, 3.0, 2.0}));
        const RationalFunction velocity = stateSpaceTransferFunction(A, B, 1, 0);
        QCOMPARE(velocity.num, (std::vector<double>{1.0, 0.0}));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, stateSpaceTransferFunction(A, B, 2, 0));
    }
    void fullInertiaTransferFunctionsUseInverseInertia()
    {
        QuadrotorParameters p = defaultParameters();
        p.inertia(0, 1) = p.inertia(1, 0) = 3e-4;
        const LinearModel model = hoverLinearization(p, hoverEquilibrium(p), StateVector::X);
        const HoverTransferFunctions tf = hoverTransferFunctions(p, model);
        const Eigen::Matrix3d Jinv = p.inertia.inverse();
        ARDRONE_COMPARE_NEAR(tf.phi.num.at(0), Jinv(0, 0), 1e-9);
        ARDRONE_COMPARE_NEAR(tf.yFromNy.num.at(0), p.gravity * Jinv(0, 1), 1e-8);
        QCOMPARE(tf.phi.text, std::string("[J^-1]xx/s^2"));
    }
};

QTEST_APPLESS_MAIN(TestModel)
#include "test_model.moc"
