// Sections 2.1-2.9: forces and torques, the rotor layouts, the input transformation, the
// nonlinear dynamics, flatness, hover, linearization and transfer functions.
#include "app/report/report_part.h"

#include "core/model/equilibrium.h"
#include "core/model/forces.h"
#include "core/model/linearization.h"
#include "core/model/transfer_functions.h"

#include "app/report/report_text.h"

#include <cmath>
#include <utility>

namespace ardrone::report {

namespace {

const std::vector<std::string> kRotors = {"f1", "f2", "f3", "f4"};

/// Transfer functions as rows "name, symbolic, numerator, denominator".
ReportTable transferFunctionTable(
    std::string name, std::string title,
    const std::vector<std::pair<const char*, const model::RationalFunction*>>& functions,
    std::vector<std::string> commands)
{
    ReportTable t;
    t.name = std::move(name);
    t.title = std::move(title);
    t.headers = {"Transfer function", "Symbolic", "Numerator", "Denominator"};
    for (const auto& [label, f] : functions)
        t.rows.push_back({label, f->text, polyText(f->num), polyText(f->den)});
    t.commands = std::move(commands);
    return t;
}

class ModelPart : public ReportPart {
public:
    void write(ReportContext& context) const override
    {
        forcesAndInputs(context);
        context.progress.next();
        const model::Equilibrium equilibrium = model::hoverEquilibrium(context.parameters);
        const model::LinearModel linear =
            model::hoverLinearization(context.parameters, equilibrium, model::StateVector::X);
        dynamicsAndHover(context, linear);
        context.progress.next();
        linearization(context, linear);
        context.progress.next();
    }

private:
    /// 2.1-2.3.
    void forcesAndInputs(ReportContext& context) const
    {
        ReportWriter& out = context.out;
        const model::QuadrotorParameters& parameters = context.parameters;
        const std::string modelCommand = context.evidence.model();
        const std::string plusModel = context.evidence.model("--config plus");
        const std::string crossModel = context.evidence.model("--config x");
        model::QuadrotorParameters plus = parameters, cross = parameters;
        plus.configuration = model::RotorConfiguration::Plus;
        cross.configuration = model::RotorConfiguration::X;

        out.section(m_prose, "2.1");
        ReportTable p;
        p.name = "parameters";
        p.title = "Model parameters";
        p.headers = {"Parameter", "Symbol", "Value", "Unit"};
        p.rows = {{"mass", "m", num(parameters.mass, 6), "kg"},
                  {"gravity", "g", num(parameters.gravity, 6), "m/s^2"},
                  {"inertia", "Jxx", num(parameters.inertia(0, 0), 6), "kg m^2"},
                  {"inertia", "Jyy", num(parameters.inertia(1, 1), 6), "kg m^2"},
                  {"inertia", "Jzz", num(parameters.inertia(2, 2), 6), "kg m^2"},
                  {"arm length", "l", num(parameters.armLength, 6), "m"},
                  {"torque coefficient", "c", num(parameters.torqueCoefficient, 6), "m"},
                  {"configuration", "", model::configurationName(parameters.configuration), ""}};
        p.commands = {modelCommand};
        out.table(p);
        out.text(m_prose.text("2.1 body frame"));
        out.bullets(m_prose.items("2.1 matrices"));
        out.table(withCommands(matrixTable("M_hover", "M = R(λ0)^T at λ0 = 0 (body axes = NED)",
                                           model::gravityForceMatrix(Eigen::Vector3d::Zero()),
                                           {"fx", "fy", "fz"}, {"fg_x", "fg_y", "fg_z"}, "M"),
                               {modelCommand}));
        out.table(
            withCommands(matrixTable("N", "N (f = M f_g + N f_T), both layouts",
                                     model::thrustForceMatrix(), {"fx", "fy", "fz"}, kRotors, "N"),
                         {plusModel, crossModel}));
        ReportTable ps;
        ps.name = "P_plus_symbolic";
        ps.title = "P of the plus layout (Fig. 1), symbolic";
        ps.headers = {"P", "f1", "f2", "f3", "f4"};
        ps.rows = {
            {"nx", "0", "l", "0", "-l"}, {"ny", "l", "0", "-l", "0"}, {"nz", "c", "-c", "c", "-c"}};
        ps.commands = {plusModel};
        out.table(ps);
        out.table(
            withCommands(matrixTable("P_plus", "P of the plus layout [m], numeric",
                                     model::torqueMatrix(plus), {"nx", "ny", "nz"}, kRotors, "P"),
                         {plusModel}));
        context.progress.next();

        out.section(m_prose, "2.2");
        out.text(m_prose.text("2.2 answer"));
        ReportTable xs;
        xs.name = "P_x_symbolic";
        xs.title = "P of the X layout (AR.Drone), symbolic, k = l/√2";
        xs.headers = {"P", "f1", "f2", "f3", "f4"};
        xs.rows = {{"nx", "-k", "k", "k", "-k"},
                   {"ny", "k", "k", "-k", "-k"},
                   {"nz", "c", "-c", "c", "-c"}};
        xs.commands = {crossModel};
        out.table(xs);
        out.table(
            withCommands(matrixTable("P_x", "P of the X layout [m], numeric",
                                     model::torqueMatrix(cross), {"nx", "ny", "nz"}, kRotors, "P"),
                         {crossModel}));
        out.staffNote(m_prose.items("2.2 discussion"));

        out.section(m_prose, "2.3");
        out.text(m_prose.text(
            "2.3 answer", {{"configuration", model::configurationName(parameters.configuration)}}));
        out.bullets(m_prose.items(parameters.configuration == model::RotorConfiguration::Plus
                                      ? "2.3 mixer plus"
                                      : "2.3 mixer x"));
        const std::vector<std::string> inputs = model::inputNames();
        out.table(withCommands(
            matrixTable("L", "L (u = L f_T)", model::inputMatrix(parameters), inputs, kRotors, "L"),
            {modelCommand}));
        out.table(withCommands(matrixTable("L_inverse", "L^-1 (f_T = L^-1 u)",
                                           model::inputMatrixInverse(parameters), kRotors, inputs,
                                           "L^-1"),
                               {modelCommand}));
        out.discussion(m_prose.items("2.3 discussion"));
    }

    /// 2.4-2.6.
    void dynamicsAndHover(ReportContext& context, const model::LinearModel& linear) const
    {
        ReportWriter& out = context.out;
        out.section(m_prose, "2.4");
        out.text(m_prose.text("2.4 answer"));
        out.bullets(m_prose.items("2.4 equations"));

        out.section(m_prose, "2.5");
        out.text(m_prose.text("2.5 answer"));
        out.bullets(m_prose.items("2.5 equations"));
        out.discussion(m_prose.items("2.5 discussion"));

        out.section(m_prose, "2.6");
        out.text(m_prose.text("2.6 answer"));
        Eigen::MatrixXd eq(1, 16);
        eq << linear.x0.transpose(), linear.u0.transpose();
        std::vector<std::string> names = linear.stateNames;
        const std::vector<std::string> inputs = model::inputNames();
        names.insert(names.end(), inputs.begin(), inputs.end());
        ReportTable equilibrium =
            matrixTable("equilibrium", "Hover equilibrium x0 (first 12) and u0 [N, N m]", eq,
                        {"value"}, names, "");
        equilibrium.commands = {context.evidence.model()};
        out.table(equilibrium);
    }

    /// 2.7-2.9.
    void linearization(ReportContext& context, const model::LinearModel& linear) const
    {
        ReportWriter& out = context.out;
        const model::QuadrotorParameters& parameters = context.parameters;
        const std::vector<std::string> modelCommands = {context.evidence.model()};
        out.section(m_prose, "2.7");
        out.text(m_prose.text("2.7 answer"));
        out.table(withCommands(matrixTable("A", "A (state x, hover)", linear.A, linear.stateNames,
                                           linear.stateNames, "d/dt", 4),
                               modelCommands));
        out.table(withCommands(matrixTable("B", "B (state x, hover)", linear.B, linear.stateNames,
                                           linear.inputNames, "d/dt", 5),
                               modelCommands));

        out.section(m_prose, "2.8");
        const model::HoverTransferFunctions tf = model::hoverTransferFunctions(parameters, linear);
        out.table(transferFunctionTable("transfer_functions",
                                        "Transfer functions of the hover linearization (state x)",
                                        {{"G_φ = Φ/N_x", &tf.phi},
                                         {"G_θ = Θ/N_y", &tf.theta},
                                         {"G_ψ = Ψ/N_z", &tf.psi},
                                         {"G_x = X/N_y", &tf.x},
                                         {"G_y = Y/N_x", &tf.y},
                                         {"G_z = Z/T", &tf.z}},
                                        modelCommands));

        out.section(m_prose, "2.9");
        out.bullets({tf.yVersusPhi, tf.xVersusTheta});
        const double yaw = M_PI / 6.0; // 30 degrees, an example of psi0
        const model::Equilibrium turned =
            model::hoverEquilibrium(parameters, Eigen::Vector3d::Zero(), yaw);
        const model::LinearModel inertial =
            model::hoverLinearization(parameters, turned, model::StateVector::X1);
        const model::HoverTransferFunctions tf1 =
            model::hoverTransferFunctions(parameters, inertial);
        out.table(transferFunctionTable(
            "transfer_functions_psi0_30deg",
            "Inertial state x1 at ψ0 = 30 deg: the horizontal axes couple",
            {{"X/N_y", &tf1.x},
             {"Y/N_x", &tf1.y},
             {"X/N_x", &tf1.xFromNx},
             {"Y/N_y", &tf1.yFromNy}},
            {context.evidence.model("--state x1 --psi0 " + commandNumber(yaw))}));
        std::vector<std::string> staff = {tf.interpretation};
        for (const std::string& paragraph : m_prose.items("2.9 discussion"))
            staff.push_back(paragraph);
        out.discussion(staff);
    }

    Prose m_prose{":/report/model.md"};
};

} // namespace

std::unique_ptr<ReportPart> modelPart()
{
    return std::make_unique<ModelPart>();
}

} // namespace ardrone::report
