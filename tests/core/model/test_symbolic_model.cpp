// Symbolic matrices of handout 2.1-2.7 (core/model/symbolic_model.h): every entry evaluated at
// the parameters and compared with the numeric core, for both layouts and state vectors, two hover
// yaws and a diagonal and a full inertia tensor.
#include "core/common/error.h"
#include "core/model/equilibrium.h"
#include "core/model/forces.h"
#include "core/model/linearization.h"
#include "core/model/symbolic_model.h"
#include "testutils.h"

#include <algorithm>

using namespace ardrone::model;

namespace {

/// Largest |symbolic - numeric| over every matrix of every case (printed for the report).
double g_maxError = 0.0;

/// A positive definite J with all products of inertia non-zero and distinct [kg m^2].
Eigen::Matrix3d fullInertia()
{
    Eigen::Matrix3d J;
    J << 0.0022, 1.0e-4, -2.0e-4, 1.0e-4, 0.0029, 3.0e-4, -2.0e-4, 3.0e-4, 0.0053;
    return J;
}

void compareMatrix(const char* name, const SymbolicMatrix& symbolic, const Eigen::MatrixXd& numeric,
                   const std::map<std::string, double>& values, double tolerance)
{
    QCOMPARE(symbolic.rows(), static_cast<int>(numeric.rows()));
    QCOMPARE(symbolic.columns(), static_cast<int>(numeric.cols()));
    QCOMPARE(static_cast<int>(symbolic.units.size()), symbolic.rows());
    QCOMPARE(static_cast<int>(symbolic.rowNames.size()), symbolic.rows());
    QCOMPARE(static_cast<int>(symbolic.columnNames.size()), symbolic.columns());
    const Eigen::MatrixXd evaluated = evaluateMatrix(symbolic, values);
    const double error = (evaluated - numeric).cwiseAbs().maxCoeff();
    g_maxError = std::max(g_maxError, error);
    QVERIFY2(error <= tolerance, qPrintable(QStringLiteral("%1: max |symbolic - numeric| = %2")
                                                .arg(QLatin1String(name))
                                                .arg(error)));
}

} // namespace

class TestSymbolicModel : public QObject {
    Q_OBJECT
private slots:
    void evaluatorFollowsPrecedence();
    void evaluatorRejectsBadExpressions();
    void unitsSimplify();
    void symbolicMatchesNumeric_data();
    void symbolicMatchesNumeric();
    void generalGravityMatrixMatchesRotation();
    void labelsAndUnitsOfTheEntries();
    void cleanupTestCase();
};

void TestSymbolicModel::evaluatorFollowsPrecedence()
{
    const std::map<std::string, double> s = {{"l", 0.25}, {"a", 3.0}};
    ARDRONE_COMPARE_NEAR(evaluateExpression("1 + 2*3^2", s), 19.0, 0.0);
    ARDRONE_COMPARE_NEAR(evaluateExpression("-2^2", s), -4.0, 0.0); // as Octave
    ARDRONE_COMPARE_NEAR(evaluateExpression("2^-1", s), 0.5, 0.0);
    ARDRONE_COMPARE_NEAR(evaluateExpression("8/2/2", s), 2.0, 0.0); // left associative
    ARDRONE_COMPARE_NEAR(evaluateExpression("1 - 2 - 3", s), -4.0, 0.0);
    ARDRONE_COMPARE_NEAR(evaluateExpression("1/(2*l)", s), 2.0, 0.0);
    ARDRONE_COMPARE_NEAR(evaluateExpression("-l/sqrt(2)", s), -0.25 / std::sqrt(2.0), 0.0);
    ARDRONE_COMPARE_NEAR(evaluateExpression("sin(a)^2 + cos(a)^2", s), 1.0, 1e-15);
    ARDRONE_COMPARE_NEAR(evaluateExpression("tan(a) - sin(a)/cos(a)", s), 0.0, 1e-15);
    ARDRONE_COMPARE_NEAR(evaluateExpression(" 1.5e-3 * 2 ", s), 3e-3, 1e-18);
}

void TestSymbolicModel::evaluatorRejectsBadExpressions()
{
    const std::map<std::string, double> s = {{"m", 1.0}};
    for (const char* bad : {"m +", "(m", "m)", "q * m", "exp(m)", "2 ** m", "", "sqrt(m"}) {
        try {
            evaluateExpression(bad, s);
            QFAIL(qPrintable(QStringLiteral("accepted '%1'").arg(QLatin1String(bad))));
        } catch (const ardrone::InputError& error) {
            QVERIFY(QString::fromUtf8(error.what()).contains(QLatin1String(bad)));
        }
    }
    try {
        evaluateExpression("2*q", s);
        QFAIL("unknown symbol accepted");
    } catch (const ardrone::InputError& error) {
        QCOMPARE(QString::fromUtf8(error.what()),
                 QStringLiteral("expression '2*q': unknown symbol 'q' at position 3"));
    }
}

void TestSymbolicModel::unitsSimplify()
{
    QCOMPARE(unitRatio("m/s", "s rad"), std::string("m/(s^2 rad)"));
    QCOMPARE(unitRatio("rad/s", "s N m"), std::string("rad/(kg m^2)"));
    QCOMPARE(unitRatio("m/s", "s N"), std::string("1/kg"));
    QCOMPARE(unitRatio("m", "s m/s"), std::string("1"));
    QCOMPARE(unitRatio("N m", "N"), std::string("m"));
    QCOMPARE(unitRatio("N", "N m"), std::string("1/m"));
    QCOMPARE(unitRatio("kg m^2", "1"), std::string("kg m^2"));
    QVERIFY_THROWS_EXCEPTION(ardrone::InputError, unitRatio("furlong", "1"));
}

void TestSymbolicModel::symbolicMatchesNumeric_data()
{
    QTest::addColumn<int>("configuration");
    QTest::addColumn<int>("state");
    QTest::addColumn<double>("yaw");
    QTest::addColumn<bool>("diagonal");
    for (const auto configuration : {RotorConfiguration::Plus, RotorConfiguration::X})
        for (const auto state : {StateVector::X, StateVector::X1})
            for (const double yaw : {0.0, 0.7})
                for (const bool diagonal : {true, false})
                    QTest::addRow(
                        "%s, %s, psi0 = %g, J %s", configurationName(configuration).c_str(),
                        stateVectorName(state).c_str(), yaw, diagonal ? "diagonal" : "full")
                        << static_cast<int>(configuration) << static_cast<int>(state) << yaw
                        << diagonal;
}

void TestSymbolicModel::symbolicMatchesNumeric()
{
    QFETCH(int, configuration);
    QFETCH(int, state);
    QFETCH(double, yaw);
    QFETCH(bool, diagonal);
    QuadrotorParameters p = defaultParameters();
    p.configuration = static_cast<RotorConfiguration>(configuration);
    if (!diagonal)
        p.inertia = fullInertia();
    p.validate();
    QCOMPARE(p.inertiaIsDiagonal(), diagonal);
    const StateVector which = static_cast<StateVector>(state);

    const SymbolicModel s = symbolicModel(p, which);
    QCOMPARE(s.diagonalInertia, diagonal);
    QCOMPARE(s.auxiliary.empty(), diagonal); // detJ only for a full J
    const std::map<std::string, double> values = symbolValues(p, yaw);
    const Equilibrium eq = hoverEquilibrium(p, Eigen::Vector3d::Zero(), yaw);
    const LinearModel lin = hoverLinearization(p, eq, which);
    // Entries reach 1/Jxx ~ 455: 1e-12 is a few ulps of them.
    const double tolerance = 1e-12;
    compareMatrix("M (hover)", s.Mhover, gravityForceMatrix(eq.x0.segment<3>(index::Phi)), values,
                  tolerance);
    compareMatrix("M (general, at hover)", s.M, gravityForceMatrix(Eigen::Vector3d(0, 0, yaw)),
                  values, tolerance);
    compareMatrix("N", s.N, thrustForceMatrix(), values, tolerance);
    compareMatrix("P", s.P, torqueMatrix(p), values, tolerance);
    compareMatrix("L", s.L, inputMatrix(p), values, tolerance);
    compareMatrix("L^-1", s.Linv, inputMatrixInverse(p), values, tolerance);
    compareMatrix("x0", s.x0, eq.state(which), values, tolerance);
    compareMatrix("u0", s.u0, eq.u0, values, tolerance);
    compareMatrix("A", s.A, lin.A, values, tolerance);
    compareMatrix("B", s.B, lin.B, values, tolerance);
    // And against the Jacobians of the nonlinear g / g1 at the same point (independent path).
    const LinearModel jac = linearize(p, which, eq.state(which), eq.u0);
    compareMatrix("A (Jacobian)", s.A, jac.A, values, tolerance);
    compareMatrix("B (Jacobian)", s.B, jac.B, values, tolerance);
    // The symbolic L^-1 is the inverse of the symbolic L.
    const Eigen::MatrixXd product = evaluateMatrix(s.L, values) * evaluateMatrix(s.Linv, values);
    ARDRONE_COMPARE_MATRIX(product, Eigen::MatrixXd::Identity(4, 4), 1e-12);
}

void TestSymbolicModel::generalGravityMatrixMatchesRotation()
{
    const QuadrotorParameters p = defaultParameters();
    const SymbolicModel s = symbolicModel(p, StateVector::X);
    for (const Eigen::Vector3d& lambda :
         {Eigen::Vector3d(0.3, -0.2, 0.7), Eigen::Vector3d(-1.1, 0.9, -2.5)}) {
        compareMatrix("M (general)", s.M, gravityForceMatrix(lambda), symbolValues(p, 0.0, lambda),
                      1e-15);
    }
}

void TestSymbolicModel::labelsAndUnitsOfTheEntries()
{
    using namespace index;
    const SymbolicModel x = symbolicModel(RotorConfiguration::X, StateVector::X, true);
    const SymbolicModel x1 = symbolicModel(RotorConfiguration::Plus, StateVector::X1, true);
    QCOMPARE(x.A.rowNames, stateNames(StateVector::X));
    QCOMPARE(x1.A.columnNames, stateNames(StateVector::X1));
    QCOMPARE(x.B.columnNames, inputNames());
    QCOMPARE(x.A.entries[U][Theta], std::string("-g"));
    QCOMPARE(x1.A.entries[U][Theta], std::string("-g*cos(psi0)"));
    QCOMPARE(x.B.entries[W][T], std::string("-1/m"));
    QCOMPARE(x.B.entries[P][Nx], std::string("1/Jxx"));
    QCOMPARE(x.A.units[U][Theta], std::string("m/(s^2 rad)"));
    QCOMPARE(x.A.units[X][U], std::string("1"));
    QCOMPARE(x.B.units[W][T], std::string("1/kg"));
    QCOMPARE(x.B.units[P][Nx], std::string("rad/(kg m^2)"));
    QCOMPARE(x.P.units[0][0], std::string("m"));
    QCOMPARE(x.Linv.units[0][T], std::string("1"));
    QCOMPARE(x.Linv.units[0][Nx], std::string("1/m"));
    QCOMPARE(x.u0.units[T][0], std::string("N"));
    QCOMPARE(x.x0.units[Psi][0], std::string("rad"));
    // Every symbol used is in the table (evaluating with only the table's symbols succeeds).
    std::map<std::string, double> table;
    for (const SymbolDefinition& symbol : symbolTable())
        table[symbol.name] = 1.5;
    const SymbolicModel full = symbolicModel(RotorConfiguration::X, StateVector::X1, false);
    for (const SymbolicMatrix* m : {&full.M, &full.Mhover, &full.N, &full.P, &full.L, &full.Linv,
                                    &full.x0, &full.u0, &full.A, &full.B})
        QVERIFY(evaluateMatrix(*m, table).allFinite());
}

void TestSymbolicModel::cleanupTestCase()
{
    qInfo("max |symbolic - numeric| over all cases: %.3g", g_maxError);
}

QTEST_APPLESS_MAIN(TestSymbolicModel)
#include "test_symbolic_model.moc"
