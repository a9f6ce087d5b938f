#pragma once
/// \file Symbolic form of every matrix of handout 2.1-2.7 (M, N, P, L, L^-1, x0, u0, A, B), as
/// text beside the numeric core (forces.h, equilibrium.h, linearization.h), and a small evaluator
/// of that text (the tests evaluate every entry and compare it with the numeric matrices).
///
/// Expression grammar (Octave/MATLAB syntax, so an entry can be pasted into Octave):
///   expr := term (('+' | '-') term)*       term := unary (('*' | '/') unary)*
///   unary := ('-' | '+') unary | power     power := primary ('^' unary)?
///   primary := number | symbol | function '(' expr ')' | '(' expr ')'
/// functions sqrt, sin, cos, tan. Symbols (see symbolTable()): m [kg], g [m/s^2], l [m], c [m],
/// Jxx Jyy Jzz Jxy Jxz Jyz [kg m^2], psi0 [rad] (hover yaw), phi theta psi [rad] (the general
/// Euler angles of M), detJ [kg^3 m^6] = det(J) (only when J is not diagonal).
#include "core/model/dynamics.h"
#include "core/model/parameters.h"

#include <map>
#include <string>
#include <vector>

namespace ardrone::model {

/// One matrix: the expression and the unit of every entry, row-major (entries[row][column]).
struct SymbolicMatrix {
    std::vector<std::vector<std::string>> entries; ///< "0", "-g", "1/(2*l)", "-g*sin(psi0)"
    std::vector<std::vector<std::string>> units;   ///< "1" (dimensionless), "m", "1/kg", ...
    std::vector<std::string> rowNames;             ///< labels, as the numeric tables
    std::vector<std::string> columnNames;

    int rows() const { return static_cast<int>(entries.size()); }
    int columns() const { return entries.empty() ? 0 : static_cast<int>(entries.front().size()); }
};

/// A symbol of the expressions: name, what it is, unit, and (for auxiliary symbols such as
/// detJ) its definition in the other symbols.
struct SymbolDefinition {
    std::string name;
    std::string meaning;
    std::string unit;
    std::string definition; ///< empty for a parameter or angle
};

/// The symbolic matrices for one rotor configuration and state vector.
struct SymbolicModel {
    RotorConfiguration configuration = RotorConfiguration::X;
    StateVector state = StateVector::X;
    bool diagonalInertia = true;

    SymbolicMatrix M;      ///< R(lambda)^T for any lambda = [phi; theta; psi] (2.1)
    SymbolicMatrix Mhover; ///< M at hover, lambda0 = [0; 0; psi0]
    SymbolicMatrix N;      ///< f = M f_g + N f_T (2.1)
    SymbolicMatrix P;      ///< n = P f_T (2.1, 2.2)
    SymbolicMatrix L;      ///< u = L f_T (2.3)
    SymbolicMatrix Linv;   ///< f_T = L^-1 u (2.3)
    SymbolicMatrix x0;     ///< equilibrium state, p0 = 0 (2.6)
    SymbolicMatrix u0;     ///< equilibrium input (2.6)
    SymbolicMatrix A;      ///< delta_x_dot = A delta_x + B delta_u (2.7)
    SymbolicMatrix B;
    /// The auxiliary symbols the entries use (detJ when J is not diagonal), in evaluation order.
    std::vector<SymbolDefinition> auxiliary;
};

/// The symbolic matrices. `diagonalInertia` (usually parameters.inertiaIsDiagonal()) writes
/// J^-1 as 1/Jxx, 1/Jyy, 1/Jzz; otherwise as cofactors over detJ.
SymbolicModel symbolicModel(RotorConfiguration configuration, StateVector state,
                            bool diagonalInertia);
/// symbolicModel(parameters.configuration, state, parameters.inertiaIsDiagonal()).
SymbolicModel symbolicModel(const QuadrotorParameters& parameters, StateVector state);

/// Every symbol the expressions may use, with meaning and unit.
const std::vector<SymbolDefinition>& symbolTable();

/// Values of the symbols for `parameters`, hover yaw psi0 [rad] and Euler angles `lambda`
/// [rad] (phi, theta, psi of M; defaults to the hover attitude [0; 0; psi0] when not given).
std::map<std::string, double> symbolValues(const QuadrotorParameters& parameters, double yaw);
std::map<std::string, double> symbolValues(const QuadrotorParameters& parameters, double yaw,
                                           const Eigen::Vector3d& lambda);

/// Evaluates an expression of the grammar above. InputError naming the expression and the
/// position for a syntax error or an unknown symbol or function.
double evaluateExpression(const std::string& expression,
                          const std::map<std::string, double>& symbols);
/// Every entry of `matrix` evaluated.
Eigen::MatrixXd evaluateMatrix(const SymbolicMatrix& matrix,
                               const std::map<std::string, double>& symbols);

/// The unit of a ratio of units, simplified over m, kg, s, rad (N = kg m/s^2): e.g.
/// unitRatio("m/s", "s rad") = "m/(s^2 rad)", unitRatio("rad/s", "s N m") = "rad/(kg m^2)".
/// Units are products of m, kg, s, rad, N with optional "^k" and one "/"; "1" is dimensionless.
std::string unitRatio(const std::string& numerator, const std::string& denominator);

} // namespace ardrone::model
