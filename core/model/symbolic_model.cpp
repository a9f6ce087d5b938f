#include "core/model/symbolic_model.h"

#include "core/common/error.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ardrone::model {

namespace {

using Text = std::vector<std::vector<std::string>>;

Text zeros(int rows, int columns)
{
    return Text(static_cast<std::size_t>(rows),
                std::vector<std::string>(static_cast<std::size_t>(columns), "0"));
}

std::string& at(Text& text, int row, int column)
{
    return text[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
}

SymbolicMatrix makeMatrix(Text entries, const std::vector<std::string>& rowNames,
                          const std::vector<std::string>& columnNames,
                          const std::vector<std::string>& rowUnits,
                          const std::vector<std::string>& columnUnits)
{
    // Entry (i, j) maps column quantity j to row quantity i: unit = rowUnit / columnUnit.
    SymbolicMatrix matrix;
    matrix.entries = std::move(entries);
    matrix.rowNames = rowNames;
    matrix.columnNames = columnNames;
    for (const std::string& rowUnit : rowUnits) {
        std::vector<std::string> row;
        for (const std::string& columnUnit : columnUnits)
            row.push_back(unitRatio(rowUnit, columnUnit));
        matrix.units.push_back(row);
    }
    return matrix;
}

const std::vector<std::string> kRotors = {"f1", "f2", "f3", "f4"};
const std::vector<std::string> kForces = {"f_x", "f_y", "f_z"};
const std::vector<std::string> kTorques = {"n_x", "n_y", "n_z"};
const std::vector<std::string> kGravity = {"f_g,x", "f_g,y", "f_g,z"};

/// R(lambda)^T (handout R(lambda), Z-Y-X Euler angles): entry (i, j) = R(j, i).
Text rotationTranspose()
{
    const Text R = {{"cos(theta)*cos(psi)", "sin(phi)*sin(theta)*cos(psi) - cos(phi)*sin(psi)",
                     "cos(phi)*sin(theta)*cos(psi) + sin(phi)*sin(psi)"},
                    {"cos(theta)*sin(psi)", "sin(phi)*sin(theta)*sin(psi) + cos(phi)*cos(psi)",
                     "cos(phi)*sin(theta)*sin(psi) - sin(phi)*cos(psi)"},
                    {"-sin(theta)", "sin(phi)*cos(theta)", "cos(phi)*cos(theta)"}};
    Text transpose = zeros(3, 3);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            at(transpose, i, j) = R[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
    return transpose;
}

/// Rows n_x, n_y, n_z of P: column i = r_i x (-e3) + s_i c e3 = [-r_iy; r_ix; s_i c].
Text torqueRows(RotorConfiguration configuration)
{
    if (configuration == RotorConfiguration::Plus) // r = l [e1, -e2, -e1, e2]
        return {{"0", "l", "0", "-l"}, {"l", "0", "-l", "0"}, {"c", "-c", "c", "-c"}};
    // r = (l/sqrt(2)) [(1, 1), (1, -1), (-1, -1), (-1, 1)]
    const std::string k = "l/sqrt(2)", minusK = "-l/sqrt(2)";
    return {{minusK, k, k, minusK}, {k, k, minusK, minusK}, {"c", "-c", "c", "-c"}};
}

/// L^-1 written out (forces.h): rows f1..f4, columns T, n_x, n_y, n_z.
Text inverseInputRows(RotorConfiguration configuration)
{
    if (configuration == RotorConfiguration::Plus) {
        const std::string a = "1/(2*l)", minusA = "-1/(2*l)";
        return {{"1/4", "0", a, "1/(4*c)"},
                {"1/4", a, "0", "-1/(4*c)"},
                {"1/4", "0", minusA, "1/(4*c)"},
                {"1/4", minusA, "0", "-1/(4*c)"}};
    }
    const std::string a = "sqrt(2)/(4*l)", minusA = "-sqrt(2)/(4*l)";
    return {{"1/4", minusA, a, "1/(4*c)"},
            {"1/4", a, a, "-1/(4*c)"},
            {"1/4", a, minusA, "1/(4*c)"},
            {"1/4", minusA, minusA, "-1/(4*c)"}};
}

/// J^-1 of a symmetric J: 1/Jxx ... when diagonal, otherwise adj(J)/detJ.
Text inertiaInverse(bool diagonal)
{
    if (diagonal)
        return {{"1/Jxx", "0", "0"}, {"0", "1/Jyy", "0"}, {"0", "0", "1/Jzz"}};
    const std::string xx = "(Jyy*Jzz - Jyz^2)/detJ", yy = "(Jxx*Jzz - Jxz^2)/detJ",
                      zz = "(Jxx*Jyy - Jxy^2)/detJ", xy = "(Jxz*Jyz - Jxy*Jzz)/detJ",
                      xz = "(Jxy*Jyz - Jxz*Jyy)/detJ", yz = "(Jxy*Jxz - Jxx*Jyz)/detJ";
    return {{xx, xy, xz}, {xy, yy, yz}, {xz, yz, zz}};
}

const char* const kDetJDefinition =
    "Jxx*Jyy*Jzz + 2*Jxy*Jxz*Jyz - Jxx*Jyz^2 - Jyy*Jxz^2 - Jzz*Jxy^2";

// ---- Units -------------------------------------------------------------------------------

/// Exponents of kg, m, s, rad.
using Dimension = std::array<int, 4>;
constexpr std::array<const char*, 4> kBaseUnits = {"kg", "m", "s", "rad"};

Dimension parseUnitProduct(const std::string& text, const std::string& whole)
{
    Dimension dimension{};
    std::istringstream words(text);
    std::string word;
    while (words >> word) {
        int power = 1;
        const std::size_t caret = word.find('^');
        std::string name = word.substr(0, caret);
        if (caret != std::string::npos) {
            const std::string exponent = word.substr(caret + 1);
            char* end = nullptr;
            const long value = std::strtol(exponent.c_str(), &end, 10);
            if (exponent.empty() || *end != '\0')
                throw InputError("unit '" + whole + "': bad exponent in '" + word + "'");
            power = static_cast<int>(value);
        }
        if (name == "1")
            continue;
        if (name == "N") { // N = kg m s^-2
            dimension[0] += power;
            dimension[1] += power;
            dimension[2] -= 2 * power;
            continue;
        }
        bool known = false;
        for (std::size_t i = 0; i < kBaseUnits.size(); ++i)
            if (name == kBaseUnits[i]) {
                dimension[i] += power;
                known = true;
            }
        if (!known)
            throw InputError("unit '" + whole + "': unknown unit '" + name + "'");
    }
    return dimension;
}

Dimension parseUnit(const std::string& text)
{
    std::string cleaned;
    for (char ch : text)
        if (ch != '(' && ch != ')')
            cleaned += ch;
    const std::size_t slash = cleaned.find('/');
    Dimension dimension = parseUnitProduct(cleaned.substr(0, slash), text);
    if (slash != std::string::npos) {
        const Dimension below = parseUnitProduct(cleaned.substr(slash + 1), text);
        for (std::size_t i = 0; i < dimension.size(); ++i)
            dimension[i] -= below[i];
    }
    return dimension;
}

std::string formatProduct(const Dimension& dimension, int sign, int* count)
{
    std::string text;
    *count = 0;
    for (std::size_t i = 0; i < dimension.size(); ++i) {
        const int power = sign * dimension[i];
        if (power <= 0)
            continue;
        if (!text.empty())
            text += ' ';
        text += kBaseUnits[i];
        if (power != 1)
            text += "^" + std::to_string(power);
        ++*count;
    }
    return text;
}

// ---- Expression evaluator ----------------------------------------------------------------

class Parser {
public:
    Parser(const std::string& text, const std::map<std::string, double>& symbols)
        : m_text(text), m_symbols(symbols)
    {
    }

    double parse()
    {
        const double value = expression();
        skipSpaces();
        if (m_position != m_text.size())
            fail("unexpected '" + std::string(1, m_text[m_position]) + "'");
        return value;
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw InputError("expression '" + m_text + "': " + what + " at position " +
                         std::to_string(m_position + 1));
    }

    void skipSpaces()
    {
        while (m_position < m_text.size() &&
               std::isspace(static_cast<unsigned char>(m_text[m_position])))
            ++m_position;
    }

    bool accept(char ch)
    {
        skipSpaces();
        if (m_position < m_text.size() && m_text[m_position] == ch) {
            ++m_position;
            return true;
        }
        return false;
    }

    double expression()
    {
        double value = term();
        for (;;) {
            if (accept('+'))
                value += term();
            else if (accept('-'))
                value -= term();
            else
                return value;
        }
    }

    double term()
    {
        double value = unary();
        for (;;) {
            if (accept('*'))
                value *= unary();
            else if (accept('/'))
                value /= unary();
            else
                return value;
        }
    }

    double unary()
    {
        if (accept('-'))
            return -unary();
        if (accept('+'))
            return unary();
        return power();
    }

    double power()
    {
        const double base = primary();
        if (accept('^'))
            return std::pow(base, unary());
        return base;
    }

    double primary()
    {
        skipSpaces();
        if (m_position >= m_text.size())
            fail("unexpected end");
        const char ch = m_text[m_position];
        if (accept('(')) {
            const double value = expression();
            if (!accept(')'))
                fail("missing ')'");
            return value;
        }
        if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') {
            const char* begin = m_text.c_str() + m_position;
            char* end = nullptr;
            const double value = std::strtod(begin, &end);
            if (end == begin)
                fail("bad number");
            m_position += static_cast<std::size_t>(end - begin);
            return value;
        }
        if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
            const std::size_t start = m_position;
            while (m_position < m_text.size() &&
                   (std::isalnum(static_cast<unsigned char>(m_text[m_position])) ||
                    m_text[m_position] == '_'))
                ++m_position;
            const std::string name = m_text.substr(start, m_position - start);
            if (accept('(')) {
                const double argument = expression();
                if (!accept(')'))
                    fail("missing ')' after the argument of " + name);
                if (name == "sqrt")
                    return std::sqrt(argument);
                if (name == "sin")
                    return std::sin(argument);
                if (name == "cos")
                    return std::cos(argument);
                if (name == "tan")
                    return std::tan(argument);
                m_position = start;
                fail("unknown function '" + name + "'");
            }
            const auto found = m_symbols.find(name);
            if (found == m_symbols.end()) {
                m_position = start;
                fail("unknown symbol '" + name + "'");
            }
            return found->second;
        }
        fail("unexpected '" + std::string(1, ch) + "'");
    }

    const std::string& m_text;
    const std::map<std::string, double>& m_symbols;
    std::size_t m_position = 0;
};

} // namespace

std::string unitRatio(const std::string& numerator, const std::string& denominator)
{
    Dimension dimension = parseUnit(numerator);
    const Dimension below = parseUnit(denominator);
    for (std::size_t i = 0; i < dimension.size(); ++i)
        dimension[i] -= below[i];
    int upCount = 0, downCount = 0;
    const std::string up = formatProduct(dimension, 1, &upCount);
    const std::string down = formatProduct(dimension, -1, &downCount);
    if (downCount == 0)
        return up.empty() ? "1" : up;
    return (up.empty() ? "1" : up) + "/" + (downCount > 1 ? "(" + down + ")" : down);
}

SymbolicModel symbolicModel(RotorConfiguration configuration, StateVector state,
                            bool diagonalInertia)
{
    using namespace index;
    SymbolicModel model;
    model.configuration = configuration;
    model.state = state;
    model.diagonalInertia = diagonalInertia;
    const std::vector<std::string> one3(3, "1"), one4(4, "1"), newtons(4, "N");
    const std::vector<std::string> forceUnits(3, "N"), torqueUnits(3, "N m");
    const std::vector<std::string> states = stateNames(state), inputs = inputNames();
    const std::vector<std::string> sUnits = stateUnits(), uUnits = inputUnits();

    // 2.1: f = M f_g + N f_T with M = R(lambda)^T, N = -e3 [1 1 1 1]; n = P f_T.
    model.M = makeMatrix(rotationTranspose(), kForces, kGravity, one3, one3);
    model.Mhover = makeMatrix(
        {{"cos(psi0)", "sin(psi0)", "0"}, {"-sin(psi0)", "cos(psi0)", "0"}, {"0", "0", "1"}},
        kForces, kGravity, one3, one3);
    Text n = zeros(3, 4);
    for (int j = 0; j < 4; ++j)
        at(n, 2, j) = "-1";
    model.N = makeMatrix(n, kForces, kRotors, one3, one4);
    const Text p = torqueRows(configuration);
    model.P = makeMatrix(p, kTorques, kRotors, torqueUnits, newtons);

    // 2.3: L = [1 1 1 1; P].
    Text l = {{"1", "1", "1", "1"}};
    l.insert(l.end(), p.begin(), p.end());
    model.L = makeMatrix(l, inputs, kRotors, uUnits, newtons);
    model.Linv = makeMatrix(inverseInputRows(configuration), kRotors, inputs, newtons, uUnits);

    // 2.6: hover at p0 = 0 with yaw psi0: x0 = [0; 0; (0, 0, psi0); 0], u0 = [m g; 0; 0; 0].
    Text x0 = zeros(12, 1);
    at(x0, Psi, 0) = "psi0";
    model.x0 = makeMatrix(x0, states, {"x0"}, sUnits, {"1"});
    Text u0 = zeros(4, 1);
    at(u0, T, 0) = "m*g";
    model.u0 = makeMatrix(u0, inputs, {"u0"}, uUnits, {"1"});
    // Vectors: the quantity's own unit ("N", not the simplified "kg m/s^2").
    for (std::size_t i = 0; i < sUnits.size(); ++i)
        model.x0.units[i][0] = sUnits[i];
    for (std::size_t i = 0; i < uUnits.size(); ++i)
        model.u0.units[i][0] = uUnits[i];

    // 2.7 (linearization.h): delta_p_dot = delta_v; delta_v_dot from gravity and thrust;
    // delta_lambda_dot = delta_omega (Q(lambda0) = I); delta_omega_dot = J^-1 delta_n.
    Text a = zeros(12, 12);
    for (int i = 0; i < 3; ++i) {
        at(a, X + i, U + i) = "1";
        at(a, Phi + i, P + i) = "1";
    }
    if (state == StateVector::X) {
        at(a, U, Theta) = "-g"; // g R^T e3 = g [-sin(theta); sin(phi) cos(theta); ...]
        at(a, V, Phi) = "g";
    } else { // -(T0/m) R e3 with T0 = m g, differentiated at lambda0 = [0; 0; psi0]
        at(a, U, Phi) = "-g*sin(psi0)";
        at(a, U, Theta) = "-g*cos(psi0)";
        at(a, V, Phi) = "g*cos(psi0)";
        at(a, V, Theta) = "-g*sin(psi0)";
    }
    // d(x_i)/dt = A_ij x_j: unit of A_ij = unit(x_i) / (s unit(x_j)).
    std::vector<std::string> rateUnits;
    for (const std::string& unit : sUnits)
        rateUnits.push_back("s " + unit);
    model.A = makeMatrix(a, states, states, sUnits, rateUnits);
    Text b = zeros(12, 4);
    at(b, W, T) = "-1/m";
    const Text jInverse = inertiaInverse(diagonalInertia);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            at(b, P + i, Nx + j) =
                jInverse[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    std::vector<std::string> inputRateUnits;
    for (const std::string& unit : uUnits)
        inputRateUnits.push_back("s " + unit);
    model.B = makeMatrix(b, states, inputs, sUnits, inputRateUnits);

    if (!diagonalInertia)
        model.auxiliary.push_back(
            {"detJ", "determinant of the inertia tensor J", "kg^3 m^6", kDetJDefinition});
    return model;
}

SymbolicModel symbolicModel(const QuadrotorParameters& parameters, StateVector state)
{
    return symbolicModel(parameters.configuration, state, parameters.inertiaIsDiagonal());
}

const std::vector<SymbolDefinition>& symbolTable()
{
    static const std::vector<SymbolDefinition> table = {
        {"m", "mass", "kg", ""},
        {"g", "gravitational acceleration", "m/s^2", ""},
        {"l", "arm length (centre of mass to rotor axis)", "m", ""},
        {"c", "rotor torque coefficient, n_i = c f_i", "m", ""},
        {"Jxx", "moment of inertia about x_B", "kg m^2", ""},
        {"Jyy", "moment of inertia about y_B", "kg m^2", ""},
        {"Jzz", "moment of inertia about z_B", "kg m^2", ""},
        {"Jxy", "product of inertia", "kg m^2", ""},
        {"Jxz", "product of inertia", "kg m^2", ""},
        {"Jyz", "product of inertia", "kg m^2", ""},
        {"psi0", "yaw angle at hover", "rad", ""},
        {"phi", "roll angle", "rad", ""},
        {"theta", "pitch angle", "rad", ""},
        {"psi", "yaw angle", "rad", ""},
        {"detJ", "determinant of the inertia tensor J", "kg^3 m^6", kDetJDefinition}};
    return table;
}

std::map<std::string, double> symbolValues(const QuadrotorParameters& parameters, double yaw,
                                           const Eigen::Vector3d& lambda)
{
    const Eigen::Matrix3d& J = parameters.inertia;
    std::map<std::string, double> values = {{"m", parameters.mass},
                                            {"g", parameters.gravity},
                                            {"l", parameters.armLength},
                                            {"c", parameters.torqueCoefficient},
                                            {"Jxx", J(0, 0)},
                                            {"Jyy", J(1, 1)},
                                            {"Jzz", J(2, 2)},
                                            {"Jxy", J(0, 1)},
                                            {"Jxz", J(0, 2)},
                                            {"Jyz", J(1, 2)},
                                            {"psi0", yaw},
                                            {"phi", lambda(0)},
                                            {"theta", lambda(1)},
                                            {"psi", lambda(2)}};
    values["detJ"] = evaluateExpression(kDetJDefinition, values);
    return values;
}

std::map<std::string, double> symbolValues(const QuadrotorParameters& parameters, double yaw)
{
    return symbolValues(parameters, yaw, Eigen::Vector3d(0.0, 0.0, yaw));
}

double evaluateExpression(const std::string& expression,
                          const std::map<std::string, double>& symbols)
{
    return Parser(expression, symbols).parse();
}

Eigen::MatrixXd evaluateMatrix(const SymbolicMatrix& matrix,
                               const std::map<std::string, double>& symbols)
{
    Eigen::MatrixXd values(matrix.rows(), matrix.columns());
    for (int i = 0; i < matrix.rows(); ++i)
        for (int j = 0; j < matrix.columns(); ++j)
            values(i, j) = evaluateExpression(
                matrix.entries[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], symbols);
    return values;
}

} // namespace ardrone::model
