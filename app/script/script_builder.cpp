#include "app/script/script_builder.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/height/height_control.h"
#include "core/height/kit_loop.h"
#include "core/height/locus_ranges.h"
#include "core/ident/identification.h"
#include "core/lti/step_info.h"
#include "core/model/equilibrium.h"
#include "core/model/forces.h"
#include "core/model/linearization.h"
#include "core/model/transfer_functions.h"
#include "core/rlocus/root_locus.h"
#include "core/sim/hover_simulation.h"

#include "app/script/script_comparison.h"
#include "app/script/script_functions.h"
#include "app/script/script_identification.h"
#include "app/script/script_text.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

namespace ardrone::script {

namespace {

using Complex = std::complex<double>;

constexpr double kMatrixTolerance = 1e-9;    ///< model matrices, coefficients: relative
constexpr double kPoleTolerance = 1e-6;      ///< closed-loop poles and zeros [1/s]
constexpr double kOvershootTolerance = 0.01; ///< percentage points (20000-step sampling)
constexpr double kSettlingTolerance = 1e-3;  ///< [s]
constexpr double kHeightTolerance = 1e-3;    ///< kit simulation [m]
constexpr double kLocusGainTolerance = 1e-4; ///< breakaway and crossing gains: relative

/// The flight files 3.1-3.3 read, each read once (keyed by absolute path).
class FlightRecords {
public:
    const io::FlightRecord& read(const std::string& path)
    {
        const std::string key =
            QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
        auto found = m_records.find(key);
        if (found == m_records.end())
            found = m_records.emplace(key, io::readFlightFile(key)).first;
        return found->second;
    }

private:
    std::map<std::string, io::FlightRecord> m_records;
};

/// Everything the script's sections read.
struct ScriptContext {
    const report::ReportRequest& request;
    std::string source; ///< where the settings came from
    model::QuadrotorParameters parameters;
    double kd = 0.0; ///< the default resolved [N s/m]
    ScriptText& out;
    FlightRecords& flights;
};

/// For comments, labels and messages (6 significant digits); code uses literal().
std::string num(double value)
{
    return formatNumber(value);
}

std::vector<double> coefficients(const lti::Polynomial& p)
{
    return p.coefficients();
}

/// InputError for settings the core refuses (messages of the core's validators).
void checkOptions(const report::ReportRequest& request)
{
    const report::ReportOptions& options = request.options;
    if (request.outDir.empty())
        throw InputError("--out DIR is required");
    height::validateGain(options.kp, "k_p");
    if (options.kd != 0.0) // 0: the default m x 5.81998 1/s
        height::validateGain(options.kd, "k_d");
    height::kitClosedLoop(options.kp, height::kKitDelay, options.padeOrder); // order 1..10
    ident::parseStructure(options.identificationStructure);
    if (!request.flightDataDir.empty() &&
        !QFileInfo(QString::fromStdString(request.flightDataDir)).isDir())
        throw InputError("--data " + request.flightDataDir + ": no such folder");
}

model::QuadrotorParameters parametersOf(const report::ReportRequest& request)
{
    if (request.parameters) {
        request.parameters->validate("the workbench's model");
        return *request.parameters;
    }
    return request.parametersFile.empty() ? model::defaultParameters()
                                          : model::loadParameters(request.parametersFile);
}

void header(ScriptContext& context)
{
    ScriptText& out = context.out;
    const report::ReportRequest& request = context.request;
    out.comment(
        "ardrone_lab.m: Modeling and Identification of the Parrot AR.Drone, the numbers of the\n"
        "workbench's lab report recomputed question by question.\n"
        "Written by ardrone-lab " ARDRONE_VERSION
        " (ardrone-lab script). Runs from this folder in\n"
        "MATLAB with the Control System Toolbox and in GNU Octave with the package control:\n"
        "  run('ardrone_lab.m')\n"
        "Every check prints the script's value beside the workbench's (also written below as\n"
        "wb_* literals); the last line says whether all agree. Tolerances: model matrices and\n"
        "transfer-function coefficients 1e-9 relative, closed-loop poles and zeros 1e-6 1/s,\n"
        "overshoot 0.01 points, settling time 1 ms, root-locus breakaway and crossing gains\n"
        "1e-4 relative, kit simulation 1 mm, its fit to the flights 0.01 points (RMSE 0.1 mm,\n"
        "overshoot 0.01 points, settling 1 ms), identification fits 0.5 points.\n"
        "Settings (" +
        commentText(context.source) + "): k_p = " + num(request.options.kp) + " (m/s)/m, k_d = " +
        num(context.kd) + " N s/m, Pade order " + std::to_string(request.options.padeOrder) +
        ", identification structure " + commentText(request.options.identificationStructure) + ".");
    out.code("if exist('OCTAVE_VERSION', 'builtin')");
    out.code("  pkg load control");
    out.code("end");
    out.code("checks = struct('name', {}, 'error', {}, 'tolerance', {}, 'ok', {});");
}

/// 2.1-2.6: the parameters, the mixer L and the hover input.
void parametersAndHover(ScriptContext& context)
{
    ScriptText& out = context.out;
    const model::QuadrotorParameters& p = context.parameters;
    const report::ReportRequest& request = context.request;
    const std::string source =
        request.parameters ? "the workbench's model"
        : request.parametersFile.empty()
            ? "built-in ardrone2-indoor-hull.json"
            : QFileInfo(QString::fromStdString(request.parametersFile)).fileName().toStdString();
    out.section("2.1", "Model parameters (" + source + ")");
    out.code("m = " + literal(p.mass) + "; % mass [kg]");
    out.code("g = " + literal(p.gravity) + "; % gravity [m/s^2], along +z (NED)");
    out.code("J = " + matrixLiteral(p.inertia) + "; % inertia [kg m^2], body frame");
    out.code("l = " + literal(p.armLength) + "; % arm length [m]");
    out.code("c = " + literal(p.torqueCoefficient) +
             "; % rotor torque coefficient [m], n_i = c f_i");

    const bool plus = p.configuration == model::RotorConfiguration::Plus;
    out.section("2.3", std::string("Input transformation u = L f_T, u = [T; n_x; n_y; n_z] (") +
                           (plus ? "plus" : "X") + " configuration)");
    if (plus) {
        out.code("P = [0, l, 0, -l; l, 0, -l, 0; c, -c, c, -c]; % torques of f1..f4 (Fig. 1)");
    } else {
        out.code("k = l / sqrt(2); % rotor offset along each body axis");
        out.code("P = [-k, k, k, -k; k, k, -k, -k; c, -c, c, -c]; % torques of f1..f4");
    }
    out.code("L = [1, 1, 1, 1; P];");
    out.check("2.3 L", "L", "wb_L", matrixLiteral(model::inputMatrix(p), true), CheckKind::Relative,
              kMatrixTolerance);
    out.check("2.3 L^-1 (f_T = L^-1 u)", "inv(L)", "wb_Linv",
              matrixLiteral(model::inputMatrixInverse(p), true), CheckKind::Relative,
              kMatrixTolerance);

    out.section("2.6", "Hover equilibrium: u0 = [m g; 0; 0; 0]");
    out.code("u0 = [m * g; 0; 0; 0];");
    out.check("2.6 u0", "u0", "wb_u0", matrixLiteral(model::hoverEquilibrium(p).u0),
              CheckKind::Relative, kMatrixTolerance);
}

/// 2.7: A, B of the hover linearization (state x) written in the parameters.
void linearization(ScriptContext& context, const model::LinearModel& linear)
{
    ScriptText& out = context.out;
    out.section("2.7", "Linearization about hover, state x = [p; v; lambda; omega] (body frame)");
    out.comment("delta_p' = delta_v, delta_v' = g [-delta_theta; delta_phi; 0] - e3 delta_T / m,\n"
                "delta_lambda' = delta_omega, delta_omega' = J^-1 delta_n");
    out.code("A = zeros(12);");
    out.code("A(1:3, 4:6) = eye(3);");
    out.code("A(4, 8) = -g; % u' = -g theta");
    out.code("A(5, 7) = g;  % v' = g phi");
    out.code("A(7:9, 10:12) = eye(3);");
    out.code("Jinv = inv(J);");
    out.code("B = zeros(12, 4);");
    out.code("B(6, 1) = -1 / m; % w' = -T / m (z down)");
    out.code("B(10:12, 2:4) = Jinv;");
    out.code("hover = ss(A, B, eye(12), zeros(12, 4));");
    out.check("2.7 A", "hover.a", "wb_A", matrixLiteral(linear.A, true), CheckKind::Relative,
              kMatrixTolerance);
    out.check("2.7 B", "hover.b", "wb_B", matrixLiteral(linear.B, true), CheckKind::Relative,
              kMatrixTolerance);
}

/// One transfer function of 2.8/2.9: its definition in the parameters and the workbench's.
struct TransferCheck {
    std::string name;          ///< MATLAB variable, "G_phi"
    std::string definition;    ///< "tf(Jinv(1, 1), [1, 0, 0])"
    std::string meaning;       ///< "Phi/N_x = 1/(Jxx s^2)"
    int output = 0, input = 0; ///< 1-based row/column of the state-space response
    const model::RationalFunction* workbench = nullptr;
};

/// Coefficients against the workbench's, and the state-space response `response` (matrix of
/// C (sI - A)^-1 B at s = j) against the workbench's function at s = j.
void transferChecks(ScriptText& out, const std::string& question, const std::string& response,
                    const std::vector<TransferCheck>& functions)
{
    for (const TransferCheck& f : functions) {
        out.code(f.name + " = " + f.definition + "; % " + f.meaning);
        out.code("[num, den] = ardrone_lab_tf_coefficients(" + f.name + ");");
        out.check(question + " " + f.name + " numerator", "num", "wb_num",
                  rowLiteral(f.workbench->num), CheckKind::Relative, kMatrixTolerance);
        out.check(question + " " + f.name + " denominator", "den", "wb_den",
                  rowLiteral(f.workbench->den), CheckKind::Relative, kMatrixTolerance);
        out.check(question + " " + f.name + "(j) from ss",
                  response + "(" + std::to_string(f.output) + ", " + std::to_string(f.input) + ")",
                  "wb_value", rootsLiteral({f.workbench->evaluate(Complex(0.0, 1.0))}),
                  CheckKind::Relative, kMatrixTolerance);
    }
}

/// 2.8, 2.9: the transfer functions in the parameters, against the workbench's and the state
/// space.
void transferFunctions(ScriptContext& context, const model::LinearModel& linear)
{
    ScriptText& out = context.out;
    const model::QuadrotorParameters& p = context.parameters;
    const model::HoverTransferFunctions tf = model::hoverTransferFunctions(p, linear);
    out.section("2.8", "Transfer functions of the hover linearization (state x)");
    out.code("response = (1i * eye(12) - A) \\ B; % C (sI - A)^-1 B at s = j, C = I");
    transferChecks(
        out, "2.8", "response",
        {{"G_phi", "tf(Jinv(1, 1), [1, 0, 0])", "Phi/N_x = 1/(Jxx s^2)", 7, 2, &tf.phi},
         {"G_theta", "tf(Jinv(2, 2), [1, 0, 0])", "Theta/N_y = 1/(Jyy s^2)", 8, 3, &tf.theta},
         {"G_psi", "tf(Jinv(3, 3), [1, 0, 0])", "Psi/N_z = 1/(Jzz s^2)", 9, 4, &tf.psi},
         {"G_x", "tf(-g * Jinv(2, 2), [1, 0, 0, 0, 0])", "X/N_y = -g/(Jyy s^4)", 1, 3, &tf.x},
         {"G_y", "tf(g * Jinv(1, 1), [1, 0, 0, 0, 0])", "Y/N_x = g/(Jxx s^4)", 2, 2, &tf.y},
         {"G_z", "tf(-1 / m, [1, 0, 0])", "Z/T = -1/(m s^2)", 3, 1, &tf.z}});

    const double yaw = M_PI / 6.0; // as the report: 30 degrees
    const model::Equilibrium turned = model::hoverEquilibrium(p, Eigen::Vector3d::Zero(), yaw);
    const model::LinearModel inertial =
        model::hoverLinearization(p, turned, model::StateVector::X1);
    const model::HoverTransferFunctions tf1 = model::hoverTransferFunctions(p, inertial);
    out.section("2.9", "Inertial state x1 at psi0 = 30 deg: the horizontal axes couple");
    out.comment("x1 = [p; p'; lambda; omega] in {I}: p'' = -g [sin(psi0) phi + cos(psi0) theta;\n"
                "-cos(psi0) phi + sin(psi0) theta; 0] - e3 T / m");
    out.code("psi0 = pi / 6;");
    out.code("A1 = A;");
    out.code("A1(4:5, 7:8) = -g * [sin(psi0), cos(psi0); -cos(psi0), sin(psi0)];");
    out.check("2.9 A1", "A1", "wb_A1", matrixLiteral(inertial.A, true), CheckKind::Relative,
              kMatrixTolerance);
    out.code("response1 = (1i * eye(12) - A1) \\ B;");
    out.code("ax = -g * [sin(psi0), cos(psi0), 0] * Jinv; % x'' per unit torque");
    out.code("ay = -g * [-cos(psi0), sin(psi0), 0] * Jinv; % y'' per unit torque");
    out.code("s4 = [1, 0, 0, 0, 0];");
    transferChecks(
        out, "2.9", "response1",
        {{"X_Ny", "tf(ax(2), s4)", "X/N_y = -g cos(psi0)/(Jyy s^4)", 1, 3, &tf1.x},
         {"Y_Nx", "tf(ay(1), s4)", "Y/N_x = g cos(psi0)/(Jxx s^4)", 2, 2, &tf1.y},
         {"X_Nx", "tf(ax(1), s4)", "X/N_x = -g sin(psi0)/(Jxx s^4)", 1, 2, &tf1.xFromNx},
         {"Y_Ny", "tf(ay(2), s4)", "Y/N_y = -g sin(psi0)/(Jyy s^4)", 2, 3, &tf1.yFromNy}});
}

/// 2.10: both schemes closed with feedback(), their poles, zero and step characteristics.
void schemes(ScriptContext& context)
{
    ScriptText& out = context.out;
    const double kp = context.request.options.kp, kd = context.kd;
    const height::SchemeComparison cmp = height::compareSchemes(kp, kd, context.parameters.mass);
    out.section("2.10", "Height control schemes 1 (Fig. 2) and 2 (Fig. 3), h = -z, m h'' = u");
    out.code("kp = " + literal(kp) + "; % outer gain [(m/s)/m]");
    out.code("kd = " + literal(kd) + "; % inner gain of scheme 1, PD gain of scheme 2 [N s/m]");
    out.code("inner = feedback(tf(kd, [m, 0]), 1);            % h'/v = k_d / (m s + k_d)");
    out.code("scheme1 = feedback(kp * inner * tf(1, [1, 0]), 1); % h/h_ref, Fig. 2");
    out.code("scheme2 = feedback(tf([kd, kp], [m, 0, 0]), 1);    % h/h_ref, Fig. 3");
    for (const height::SchemeFigures* f : {&cmp.scheme1, &cmp.scheme2}) {
        const std::string& name = f->name;
        const std::string label = "2.10 " + name;
        out.check(label + " poles", "pole(" + name + ")", "wb_poles", rootsLiteral(f->poles),
                  CheckKind::Roots, kPoleTolerance);
        if (!f->zeros.empty())
            out.check(label + " zeros", "zero(" + name + ")", "wb_zeros", rootsLiteral(f->zeros),
                      CheckKind::Roots, kPoleTolerance);
        out.code("[~, den] = ardrone_lab_tf_coefficients(" + name +
                 "); % s^2 + 2 zeta w_n s + w_n^2");
        out.check(label + " w_n [rad/s]", "sqrt(den(3))", "wb_wn", literal(f->naturalFrequency),
                  CheckKind::Relative, kMatrixTolerance);
        out.check(label + " zeta", "den(2) / (2 * sqrt(den(3)))", "wb_zeta",
                  literal(f->dampingRatio), CheckKind::Relative, kMatrixTolerance);
        const lti::StepInfo info = lti::stepInfo(f->closedLoop);
        out.code("[overshoot, settling] = ardrone_lab_step_characteristics(" + name + ");");
        out.check(label + " overshoot [%]", "overshoot", "wb_overshoot",
                  literal(info.overshootPercent), CheckKind::Absolute, kOvershootTolerance);
        out.check(label + " settling 2% [s]", "settling", "wb_settling", literal(info.settlingTime),
                  CheckKind::Absolute, kSettlingTolerance);
    }
}

/// 2.11: the kit's H(s) from ssH and its closed loops with the delay as a Pade approximant at
/// the Table 1 gains.
void kitLoop(ScriptContext& context)
{
    ScriptText& out = context.out;
    const int order = context.request.options.padeOrder;
    const sim::LinearPlant kit = sim::kitPlant().linear;
    out.section("2.11", "The kit's height loop k_p H(s) e^(-0.26 s), the delay as Pade(" +
                            std::to_string(order) + ")");
    out.code("A_kit = " + matrixLiteral(kit.a) + "; % the kit's identified ssH (devkit)");
    out.code("B_kit = " + matrixLiteral(kit.b) + ";");
    out.code("C_kit = " + matrixLiteral(kit.c) + ";");
    out.comment("H(s) = C adj(sI - A) B / det(sI - A) of the 2-state ssH");
    out.code("den_H = [1, -trace(A_kit), A_kit(1, 1) * A_kit(2, 2) - A_kit(1, 2) * A_kit(2, 1)];");
    out.code("num_H = [C_kit * B_kit, C_kit * [-A_kit(2, 2), A_kit(1, 2); A_kit(2, 1), "
             "-A_kit(1, 1)] * B_kit];");
    const lti::TransferFunction H = height::kitHeightTransferFunction();
    const double leading = H.den.leading(); // the script's den_H is monic
    out.check("2.11 H numerator", "num_H", "wb_num",
              rowLiteral(coefficients((1.0 / leading) * H.num)), CheckKind::Relative,
              kMatrixTolerance);
    out.check("2.11 H denominator", "den_H", "wb_den", rowLiteral(coefficients(H.den.monic())),
              CheckKind::Relative, kMatrixTolerance);
    out.code("[num_P, den_P] = ardrone_lab_pade(" + num(height::kKitDelay) + ", " +
             std::to_string(order) + ");");
    for (const experiment::Table1Row& row : experiment::table1()) {
        const lti::TransferFunction closed =
            height::kitClosedLoop(row.kp, height::kKitDelay, order);
        out.code("kit_closed = feedback(" + literal(row.kp) +
                 " * tf(num_H, den_H) * tf(num_P, den_P), 1);");
        out.check("2.11 kit poles k_p = " + num(row.kp), "pole(kit_closed)", "wb_poles",
                  rootsLiteral(closed.poles()), CheckKind::Roots, kPoleTolerance);
    }
}

/// Sorted gains of `points` (breakaway gains are compared as a sorted list).
std::string sortedGains(const std::vector<rlocus::Breakaway>& points)
{
    std::vector<double> gains;
    for (const rlocus::Breakaway& b : points)
        gains.push_back(b.k);
    std::sort(gains.begin(), gains.end());
    return rowLiteral(gains);
}

/// The breakaway and break-in points of 1 + k num/den up to kMax, against the workbench's.
void breakawayChecks(ScriptText& out, const std::string& label, const std::string& loop,
                     const std::string& call, const std::vector<rlocus::Breakaway>& workbench)
{
    out.comment(loop);
    out.code("[points, gains] = " + call + ";");
    std::vector<Complex> points;
    for (const rlocus::Breakaway& b : workbench)
        points.push_back(b.point);
    out.check(label + " points", "points", "wb_points", rootsLiteral(points), CheckKind::Roots,
              kPoleTolerance);
    out.check(label + " gains", "gains", "wb_gains", sortedGains(workbench), CheckKind::Relative,
              kLocusGainTolerance);
}

/// One stability limit (gain and frequency) against the workbench's.
void limitChecks(ScriptText& out, const std::string& label, const std::string& call, double k,
                 double omega)
{
    out.code("[k_limit, omega_limit] = " + call + ";");
    out.check(label + " k_p", "k_limit", "wb_k", literal(k), CheckKind::Relative,
              kLocusGainTolerance);
    out.check(label + " omega [rad/s]", "omega_limit", "wb_omega", literal(omega),
              CheckKind::Relative, kLocusGainTolerance);
}

/// 2.11: the loci's special points: scheme 1's breakaways in k_p and k_d, the kit loop's without
/// the delay, and its stability limits with the exact delay and with Pade(1..5).
void locusPoints(ScriptContext& context)
{
    ScriptText& out = context.out;
    const double kp = context.request.options.kp, kd = context.kd, m = context.parameters.mass;
    out.section("2.11", "Root-locus special points (see ardrone_lab_breakaways.m and "
                        "ardrone_lab_crossing.m)");
    out.comment("Breakaway / break-in: N D' - N' D = 0 with k = -D/N real in [0, k_max].\n"
                "Stability limit: the smallest k > 0 with 1 + k N(jw)/D(jw) e^(-jw tau) = 0.");
    const double kdMax = height::kScheme1LocusMaxKdFactor * m;
    const height::LocusLoop inKp = height::scheme1LocusInKp(kd, m);
    breakawayChecks(out, "2.11 scheme 1 in k_p: breakaway", "scheme 1: 1 + k_p k_d/(s (m s + k_d))",
                    "ardrone_lab_breakaways(kd, [m, kd, 0], " +
                        literal(height::kScheme1LocusMaxKp) + ")",
                    rlocus::breakawayPoints(inKp.num, inKp.den, height::kScheme1LocusMaxKp));
    out.code("centroid = (sum(roots([m, kd, 0])) - sum(roots(kd))) / (2 - 0); % (sum p - sum z)/(n "
             "- m)");
    out.check("2.11 scheme 1 in k_p: asymptote centroid", "centroid", "wb_centroid",
              literal(rlocus::asymptotes(inKp.num, inKp.den).centroid), CheckKind::Relative,
              kMatrixTolerance);
    const height::LocusLoop inKd = height::scheme1LocusInKd(kp, m);
    breakawayChecks(out, "2.11 scheme 1 in k_d: breakaway", "scheme 1: 1 + k_d (s + k_p)/(m s^2)",
                    "ardrone_lab_breakaways([1, kp], [m, 0, 0], " + literal(kdMax) + ")",
                    rlocus::breakawayPoints(inKd.num, inKd.den, kdMax));
    const height::KitLoopAnalysis kit = height::analyzeKitLoop(height::kKitDelay);
    breakawayChecks(out, "2.11 kit without delay: breakaway", "the kit: 1 + k_p H(s)",
                    "ardrone_lab_breakaways(num_H, den_H, 1e4)", kit.breakawaysWithoutDelay);
    if (kit.exactLimit.found)
        limitChecks(out, "2.11 kit limit, exact delay:",
                    "ardrone_lab_crossing(num_H, den_H, " + literal(height::kKitDelay) + ")",
                    kit.exactLimit.k, kit.exactLimit.omega);
    for (const height::PadeLimit& limit : kit.padeLimits) {
        if (!limit.found)
            continue;
        const std::string order = std::to_string(limit.order);
        out.code("[num_Pn, den_Pn] = ardrone_lab_pade(" + literal(height::kKitDelay) + ", " +
                 order + ");");
        limitChecks(out, "2.11 kit limit, Pade(" + order + "):",
                    "ardrone_lab_crossing(conv(num_H, num_Pn), conv(den_H, den_Pn), 0)", limit.k,
                    limit.omega);
    }
}

/// One Table 1 row as the report simulates it: over the flight (and its window) when there is
/// one, else over 30 s.
struct KitRow {
    experiment::Table1Row row;
    std::optional<std::string> flightPath;                  ///< relative to the output folder
    std::optional<experiment::FlightComparison> comparison; ///< with a flight
    sim::HoverResult simulation;
};

KitRow simulateRow(const experiment::Table1Row& row, const QString& dataDir, const QString& outDir,
                   FlightRecords& flights, ScriptResult& result)
{
    KitRow kit{row, std::nullopt, std::nullopt, {}};
    const QString path =
        dataDir.isEmpty() ? QString()
                          : QDir(dataDir).absoluteFilePath(QString::fromStdString(row.flightFile));
    std::string problem = dataDir.isEmpty() ? "no flight-data folder given" : "";
    if (!path.isEmpty() && QFileInfo::exists(path)) {
        try {
            const io::FlightRecord& record = flights.read(path.toStdString());
            io::checkStepsInFlight(record, experiment::table1Steps(row),
                                   row.flightFile + " (its Table 1 steps)");
            kit.comparison =
                experiment::compareWithFlight(record, experiment::table1Experiment(row));
            kit.flightPath = QDir(outDir).relativeFilePath(path).toStdString();
            kit.simulation = kit.comparison->simulation;
            result.flightsFound.push_back(row.flightFile);
            return kit;
        } catch (const InputError& error) {
            problem = error.what();
        }
    } else if (!path.isEmpty()) {
        problem = row.flightFile + " not found";
    }
    result.missingData.push_back("k_p = " + num(row.kp) + ": " + problem);
    kit.simulation = sim::simulateHover(experiment::table1Experiment(row));
    return kit;
}

double maxHeight(const sim::HoverResult& r, double before)
{
    double peak = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < r.time.size() && r.time[i] < before; ++i)
        peak = std::max(peak, r.height[i]);
    return peak;
}

/// 3.1: the theory's second-order figures at one gain (scheme 1 matched to ssH) and the largest
/// step that does not saturate the command (|k_p step| <= 1).
void theoryChecks(ScriptText& out, const std::string& label, double kp)
{
    const experiment::TheoryModel theory = experiment::theoryModel(kp);
    out.code("a = -A_kit(1, 1); g_v = C_kit(2) * A_kit(2, 1) * B_kit(1) / a; % scheme 1 matched "
             "to ssH");
    out.code("w_n = sqrt(g_v * a * " + literal(kp) + "); zeta = a / (2 * w_n);");
    out.check(label + " theory w_n [rad/s]", "w_n", "wb_wn", literal(theory.naturalFrequency),
              CheckKind::Relative, kMatrixTolerance);
    out.check(label + " theory zeta", "zeta", "wb_zeta", literal(theory.dampingRatio),
              CheckKind::Relative, kMatrixTolerance);
    out.check(label + " theory overshoot [%]",
              "(zeta < 1) * 100 * exp(-pi * zeta / sqrt(max(1 - zeta^2, eps)))", "wb_overshoot",
              literal(theory.overshootPercent), CheckKind::Absolute, kOvershootTolerance);
    out.check(label + " largest unsaturated step [m]", "1 / " + literal(kp), "wb_step",
              literal(experiment::largestUnsaturatedStep(kp)), CheckKind::Relative,
              kMatrixTolerance);
}

/// 3.1: the kit's loop simulated for every Table 1 row, as an explicit loop; the rows flown,
/// for 3.2.
std::vector<FlownRow> kitSimulation(ScriptContext& context, ScriptResult& result)
{
    std::vector<FlownRow> flown;
    int index = 0;
    ScriptText& out = context.out;
    const QString dataDir = QString::fromStdString(context.request.flightDataDir);
    const QString outDir = QString::fromStdString(result.outDir);
    out.section("3.1", "Kit simulation of Table 1 (see ardrone_lab_kit_loop.m)");
    out.code("kit_t = cell(1, 4); kit_h = cell(1, 4); kit_duration = cell(1, 4);");
    out.code("kit_flight = cell(1, 4); % each flight's states, when found");
    out.comment("Over the flight (S.states.time, loaded by its path relative to this folder) or\n"
                "to the end of its identification window, as the report; 30 s without a flight.");
    for (const experiment::Table1Row& row : experiment::table1()) {
        const KitRow kit = simulateRow(row, dataDir, outDir, context.flights, result);
        const sim::HoverResult& r = kit.simulation;
        ++index;
        const std::string label = "3.1 k_p = " + num(row.kp);
        out.blank();
        out.comment("k_p = " + num(row.kp) + ": " + num(row.firstStep) + " m at " +
                    num(experiment::kFirstStepTime) + " s, +" + num(row.secondStep) + " m at " +
                    num(experiment::kSecondStepTime) + " s");
        out.code("duration = " + literal(r.time.back()) + "; % [s] as the workbench simulated");
        if (kit.flightPath) {
            out.code("flight_file = " + quoted(*kit.flightPath) + ";");
            out.code("if exist(flight_file, 'file')");
            out.code("  S = load(flight_file);");
            out.code("  duration = max(S.states.time(end), " + literal(kit.comparison->windowEnd) +
                     "); % end of the flight or of the workbench's window [s]");
            out.code("  kit_flight{" + std::to_string(index) + "} = S.states;");
            out.code("else");
            out.code("  fprintf('%s not found: simulated over %g s\\n', flight_file, duration);");
            out.code("end");
            flown.push_back({row.kp, index, experiment::table1Steps(row), *kit.comparison});
        } else {
            out.comment("no flight at export time (" + row.flightFile + ")");
        }
        theoryChecks(out, label, row.kp);
        out.code("[t, h, reference, saturated] = ardrone_lab_kit_loop(" + literal(row.kp) + ", " +
                 stepsLiteral(experiment::table1Steps(row)) + ", duration, A_kit, B_kit, C_kit);");
        const std::string i = "{" + std::to_string(index) + "}";
        out.code("kit_t" + i + " = t; kit_h" + i + " = h; kit_duration" + i +
                 " = duration; % for 3.2");
        out.check(label + " samples", "numel(t)", "wb_samples",
                  literal(static_cast<double>(r.time.size())), CheckKind::Absolute, 0.0);
        out.check(label + " saturated samples", "saturated", "wb_saturated",
                  literal(r.saturatedSamples), CheckKind::Absolute, 0.0);
        out.check(label + " peak before 15 s [m]", "max(h(t < 15))", "wb_peak",
                  literal(maxHeight(r, experiment::kSecondStepTime)), CheckKind::Absolute,
                  kHeightTolerance);
        out.check(label + " peak [m]", "max(h)", "wb_peak",
                  literal(maxHeight(r, std::numeric_limits<double>::infinity())),
                  CheckKind::Absolute, kHeightTolerance);
        out.check(label + " final [m]", "h(end)", "wb_final", literal(r.height.back()),
                  CheckKind::Absolute, kHeightTolerance);
    }
    return flown;
}

/// The flight of 3.3 at `path` prepared as the workbench does on loading it: k_p and steps from
/// its file name, the window given or detected.
IdentificationFlight identificationFlight(const ScriptFlight& flight, const QString& outDir,
                                          FlightRecords& flights)
{
    const auto experiment = experiment::inferFromFileName(flight.path);
    if (!experiment || experiment->steps.empty())
        throw InputError("its gain and steps are unknown (the file name is not "
                         "height_step_<kp>_<step2>.mat)");
    const io::FlightRecord& record = flights.read(flight.path);
    io::checkStepsInFlight(record, experiment->steps, "its steps (from the file name)");
    double start = 0.0, end = 0.0;
    if (flight.window) {
        std::tie(start, end) = *flight.window;
    } else {
        const io::FlightWindow w = io::detectFlightWindow(record, experiment->steps.back().time);
        start = w.identificationStart;
        end = w.identificationEnd;
    }
    IdentificationFlight out;
    out.relativePath =
        QDir(outDir).relativeFilePath(QString::fromStdString(flight.path)).toStdString();
    out.data = ident::prepareFlight(record, experiment->kp, experiment->steps, start, end);
    out.data.name = QFileInfo(QString::fromStdString(flight.path)).fileName().toStdString();
    out.windowStart = start;
    out.windowEnd = end;
    return out;
}

/// 3.3's flights: the request's, else the Table 1 flights of the data folder. A flight that
/// cannot be used is a line of result.missingData.
IdentificationExport identificationInput(const ScriptContext& context, const ScriptRequest& request,
                                         ScriptResult& result)
{
    IdentificationExport input;
    input.structure = request.report.options.identificationStructure;
    input.progress = request.progress;
    input.crossValidate = request.crossValidate;
    input.mass = context.parameters.mass;
    std::vector<ScriptFlight> flights;
    if (request.identificationFlights) {
        flights = *request.identificationFlights;
    } else if (!request.report.flightDataDir.empty()) {
        const QDir dir(QString::fromStdString(request.report.flightDataDir));
        for (const experiment::Table1Row& row : experiment::table1()) {
            const QString path = dir.absoluteFilePath(QString::fromStdString(row.flightFile));
            if (QFileInfo::exists(path))
                flights.push_back({path.toStdString(), std::nullopt});
        }
    }
    const QString outDir = QString::fromStdString(result.outDir);
    for (const ScriptFlight& flight : flights) {
        try {
            input.flights.push_back(identificationFlight(flight, outDir, context.flights));
            const IdentificationFlight& added = input.flights.back();
            result.identified.push_back(added.data.name + " (window " + num(added.windowStart) +
                                        "-" + num(added.windowEnd) + " s)");
        } catch (const InputError& error) {
            // A flight the settings name (a workspace's) is never dropped: the script is refused.
            if (request.identificationFlights)
                throw InputError(request.source + ": flight '" + flight.path +
                                 "': " + error.what());
            result.missingData.push_back("3.3: " + flight.path + ": " + error.what());
        }
    }
    return input;
}

void closing(ScriptText& out)
{
    out.section("Final check:", "do all numbers agree with the workbench's?");
    out.code("failed = checks(~[checks.ok]);");
    out.code("if isempty(failed)");
    out.code("  fprintf('check: all %d quantities agree with the workbench (tolerances as "
             "stated)\\n', numel(checks));");
    out.code("else");
    out.code("  fprintf('check: %d of %d quantities DIFFER from the workbench:%s\\n', "
             "numel(failed), numel(checks), sprintf(' %s;', failed.name));");
    out.code("end");
}

void writeText(const QString& path, const std::string& text)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(text.data(), qint64(text.size())) != qint64(text.size()) || !file.commit())
        throw InputError("cannot write " + path.toStdString() + ": " +
                         file.errorString().toStdString());
}

} // namespace

std::string labScriptText(const ScriptRequest& scriptRequest, ScriptResult& result)
{
    const report::ReportRequest& request = scriptRequest.report;
    checkOptions(request);
    const model::QuadrotorParameters parameters = parametersOf(request);
    if (result.outDir.empty())
        result.outDir = QDir(QString::fromStdString(request.outDir)).absolutePath().toStdString();
    result.missingData = scriptRequest.leftOut;
    ScriptText text;
    FlightRecords flights;
    ScriptContext context{
        request,
        scriptRequest.source.empty() ? "the report's defaults" : scriptRequest.source,
        parameters,
        request.options.kd > 0.0 ? request.options.kd : height::defaultInnerGain(parameters.mass),
        text,
        flights};
    header(context);
    parametersAndHover(context);
    const model::LinearModel linear = model::hoverLinearization(
        parameters, model::hoverEquilibrium(parameters), model::StateVector::X);
    linearization(context, linear);
    transferFunctions(context, linear);
    schemes(context);
    kitLoop(context);
    locusPoints(context);
    writeFlightComparison(text, kitSimulation(context, result));
    writeIdentification(text, identificationInput(context, scriptRequest, result));
    closing(text);
    result.checks = text.checks();
    return text.text();
}

ScriptResult writeLabScript(const ScriptRequest& scriptRequest)
{
    const report::ReportRequest& request = scriptRequest.report;
    checkOptions(request);
    const QString outDir = QString::fromStdString(request.outDir);
    ScriptResult result;
    result.outDir = QDir(outDir).absolutePath().toStdString();
    // The whole text first: input that is refused leaves nothing on disk, not even the folder.
    const std::string text = labScriptText(scriptRequest, result);
    if (!QDir().mkpath(outDir))
        throw InputError("--out " + request.outDir + ": cannot create the folder");
    const QDir dir(outDir);
    result.scriptPath = dir.absoluteFilePath("ardrone_lab.m").toStdString();
    writeText(QString::fromStdString(result.scriptPath), text);
    result.files.push_back("ardrone_lab.m");
    std::vector<FunctionFile> files = functionFiles();
    for (const std::vector<FunctionFile>* more :
         {&comparisonFunctionFiles(), &identificationFunctionFiles()})
        files.insert(files.end(), more->begin(), more->end());
    for (const FunctionFile& f : files) {
        writeText(dir.absoluteFilePath(QString::fromStdString(f.name)), f.text);
        result.files.push_back(f.name);
    }
    return result;
}

} // namespace ardrone::script
