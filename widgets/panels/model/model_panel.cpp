#include "widgets/panels/model/model_panel.h"

#include "core/common/error.h"
#include "core/lti/polynomial.h"
#include "core/model/dynamics.h"
#include "core/model/equilibrium.h"
#include "core/model/forces.h"
#include "core/model/linearization.h"
#include "core/model/symbolic_model.h"
#include "core/model/transfer_functions.h"
#include "widgets/common/inline_message.h"
#include "widgets/common/matrix_table.h"
#include "widgets/common/parameter_form.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/model/rotor_layout_widget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include <cmath>

namespace ardrone::widgets {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegreesPerRadian = 180.0 / kPi;
/// Width of the parameter column [px].
constexpr int kParameterColumnWidth = 390;
/// Significant digits of the transfer-function coefficients shown.
constexpr int kCoefficientDigits = 5;

/// Splits the core's "<source>: field '<key>' <message>" into key and message.
std::pair<QString, QString> fieldError(const QString& message)
{
    static const QRegularExpression pattern(QStringLiteral("field '([^']+)' (.*)$"));
    const QRegularExpressionMatch match = pattern.match(message);
    if (!match.hasMatch())
        return {QString(), message};
    return {match.captured(1), match.captured(2)};
}

QString polynomialText(const std::vector<double>& coefficients)
{
    if (coefficients.empty())
        return QStringLiteral("0");
    return QString::fromStdString(lti::Polynomial(coefficients).toString("s", kCoefficientDigits));
}

QString rationalHtml(const model::RationalFunction& f)
{
    const QString num = polynomialText(f.num);
    const QString den = polynomialText(f.den);
    if (num == QLatin1String("0"))
        return QStringLiteral("0");
    const auto group = [](const QString& text) {
        const bool sum = text.mid(1).contains(QLatin1String(" + ")) ||
                         text.mid(1).contains(QLatin1String(" - "));
        return sum ? QStringLiteral("(%1)").arg(text) : text;
    };
    return QStringLiteral("%1 / %2").arg(group(num).toHtmlEscaped(), group(den).toHtmlEscaped());
}

/// "Symbols: m = 0.42 kg (mass), ..." for the symbols the hover matrices use, with detJ's
/// definition when J is not diagonal.
QString symbolLegend(const model::SymbolicModel& symbolic, const model::QuadrotorParameters& p)
{
    const std::map<std::string, double> values = model::symbolValues(p, 0.0);
    QStringList items;
    for (const model::SymbolDefinition& symbol : model::symbolTable()) {
        const bool angle = symbol.name == "phi" || symbol.name == "theta" || symbol.name == "psi";
        const bool product = symbol.name == "Jxy" || symbol.name == "Jxz" || symbol.name == "Jyz";
        if (angle || symbol.name == "psi0" || symbol.name == "detJ" ||
            (product && symbolic.diagonalInertia))
            continue;
        items << QStringLiteral("%1 = %2 %3 (%4)")
                     .arg(MatrixTable::displaySymbolic(symbol.name),
                          QString::number(values.at(symbol.name), 'g', 6),
                          MatrixTable::displayUnit(symbol.unit),
                          QString::fromStdString(symbol.meaning))
                     .toHtmlEscaped();
    }
    items << QObject::tr("ψ0 = yaw at hover [rad] (left)").toHtmlEscaped();
    QString html = QObject::tr("<small><b>Symbols</b> (numbers and symbols both follow the "
                               "parameters; hover a cell for its expression and unit): %1.")
                       .arg(items.join(QStringLiteral("; ")));
    for (const model::SymbolDefinition& symbol : symbolic.auxiliary)
        html += QStringLiteral("<br>%1 = %2 [%3]")
                    .arg(MatrixTable::displaySymbolic(symbol.name).toHtmlEscaped(),
                         MatrixTable::displaySymbolic(symbol.definition).toHtmlEscaped(),
                         MatrixTable::displayUnit(symbol.unit).toHtmlEscaped());
    return html + QStringLiteral("</small>");
}

QLabel* equationLabel(const QString& html, QWidget* parent)
{
    auto* label = new QLabel(html, parent);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

} // namespace

ModelPanel::ModelPanel(QWidget* parent) : QWidget(parent), m_parameters(model::defaultParameters())
{
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    auto* outer = new QHBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    outer->addWidget(splitter);
    splitter->addWidget(buildInputColumn());
    splitter->addWidget(buildResultsColumn());
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    buildForcesPage();
    buildEquilibriumPage();
    buildLinearizationPage();
    buildTransferFunctionPage();
    connectControls();
    showFormValues(m_parameters);
    recompute();
}

QWidget* ModelPanel::buildInputColumn()
{
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->addWidget(buildParametersBox(left));
    leftLayout->addWidget(buildPointBox(left));
    leftLayout->addStretch(1);

    QScrollArea* leftScroll = sidePanelScrollArea(left);
    leftScroll->setMinimumWidth(kParameterColumnWidth);
    leftScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    return leftScroll;
}

QGroupBox* ModelPanel::buildParametersBox(QWidget* parent)
{
    auto* parametersBox = new QGroupBox(tr("Parameters"), parent);
    auto* parametersLayout = new QVBoxLayout(parametersBox);
    m_form = new ParameterForm(parametersBox);
    buildForm();
    parametersLayout->addWidget(m_form);
    auto* fileRow = new QHBoxLayout;
    auto* loadButton = new QPushButton(tr("Load…"), parametersBox);
    loadButton->setToolTip(tr("Read a parameter file (JSON, as data/ardrone2-indoor-hull.json)"));
    auto* saveButton = new QPushButton(tr("Save…"), parametersBox);
    saveButton->setToolTip(tr("Write these parameters to a JSON file"));
    auto* defaultsButton = new QPushButton(tr("Defaults"), parametersBox);
    defaultsButton->setToolTip(tr("Back to the AR.Drone 2.0 indoor-hull defaults"));
    fileRow->addWidget(loadButton);
    fileRow->addWidget(saveButton);
    fileRow->addWidget(defaultsButton);
    parametersLayout->addLayout(fileRow);
    connect(loadButton, &QPushButton::clicked, this, &ModelPanel::loadInteractive);
    connect(saveButton, &QPushButton::clicked, this, &ModelPanel::saveInteractive);
    connect(defaultsButton, &QPushButton::clicked, this, [this] {
        setParameters(model::defaultParameters());
        emit userEdited();
    });
    return parametersBox;
}

QGroupBox* ModelPanel::buildPointBox(QWidget* parent)
{
    auto* pointBox = new QGroupBox(tr("Configuration and linearization point"), parent);
    auto* pointForm = new QFormLayout(pointBox);
    m_configuration = new QComboBox(pointBox);
    m_configuration->addItem(tr("plus (handout Fig. 1)"), QStringLiteral("plus"));
    m_configuration->addItem(tr("x (real AR.Drone, 45°)"), QStringLiteral("x"));
    m_configuration->setToolTip(tr("Rotor layout: plus = rotors on the body axes (Fig. 1); x = "
                                   "rotors at 45 degrees to the body axes (handout 2.2)"));
    pointForm->addRow(tr("Rotor layout:"), m_configuration);
    m_yawDegrees = new QDoubleSpinBox(pointBox);
    m_yawDegrees->setRange(-180.0, 180.0);
    m_yawDegrees->setDecimals(2);
    m_yawDegrees->setSingleStep(5.0);
    m_yawDegrees->setSuffix(QStringLiteral(" °"));
    m_yawDegrees->setToolTip(tr("Hover yaw angle psi0 [deg] (2.6); it couples the horizontal "
                                "axes of the x1 state vector"));
    pointForm->addRow(tr("Yaw at hover ψ0:"), m_yawDegrees);
    m_state = new QComboBox(pointBox);
    m_state->addItem(tr("x = [ᴮp; v; λ; ω]  (body-frame position)"), QStringLiteral("x"));
    m_state->addItem(tr("x1 = [p; ṗ; λ; ω]  (inertial position)"), QStringLiteral("x1"));
    m_state->setToolTip(tr("State vector of the linearization (2.4, 2.7): x uses the position "
                           "and velocity in the body frame {B} (A, B do not depend on psi0), x1 "
                           "the inertial position and velocity (psi0 couples x and y)"));
    pointForm->addRow(tr("State vector:"), m_state);
    m_showSymbols = new QCheckBox(tr("Symbolic expression beside each number"), pointBox);
    m_showSymbols->setChecked(true);
    m_showSymbols->setToolTip(tr("Show the symbolic entry (in m, g, l, c, J, psi0) next to "
                                 "every number of M, N, P, L, L^-1, x0, u0, A and B; the tooltip "
                                 "of each cell always shows it with the unit"));
    pointForm->addRow(tr("Tables:"), m_showSymbols);
    return pointBox;
}

QWidget* ModelPanel::buildResultsColumn()
{
    auto* right = new QWidget;
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    m_status = new MessageLabel(right);
    m_status->setToolTip(tr("State of the model: errors that are not of a single field appear "
                            "here; the tables always show the last valid model"));
    rightLayout->addWidget(m_status);
    m_tabs = new QTabWidget(right);
    rightLayout->addWidget(m_tabs, 1);
    return right;
}

QVBoxLayout* ModelPanel::addPage(const QString& title, const QString& toolTip)
{
    auto* page = new QWidget;
    auto* layout = new QVBoxLayout(page);
    QScrollArea* scroll = sidePanelScrollArea(page);
    m_tabs->setTabToolTip(m_tabs->addTab(scroll, title), toolTip);
    return layout;
}

QLabel* ModelPanel::addTable(QVBoxLayout* layout, const QString& name, const QString& html)
{
    auto* label = equationLabel(html, nullptr);
    layout->addWidget(label);
    auto* table = new MatrixTable;
    table->setObjectName(name);
    table->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Maximum);
    layout->addWidget(table, 0, Qt::AlignLeft);
    m_tables.emplace_back(name, table);
    return label;
}

void ModelPanel::buildForcesPage()
{
    QVBoxLayout* forcesPage = addPage(
        tr("Forces and torques (2.1-2.3)"),
        tr("M, N, P (f = M f_g + N f_T, n = P f_T), L and L^-1 (u = L f_T) with the rotor layout"));
    auto* forcesRow = new QHBoxLayout;
    forcesPage->addLayout(forcesRow, 1);
    auto* forces = new QVBoxLayout;
    forcesRow->addLayout(forces, 1);
    auto* layoutBox = new QGroupBox(tr("Rotor layout (seen from above)"));
    layoutBox->setMaximumWidth(420);
    auto* layoutLayout = new QVBoxLayout(layoutBox);
    m_layout = new RotorLayoutWidget(layoutBox);
    m_layout->setMinimumSize(320, 320);
    m_layoutCaption = new QLabel(layoutBox);
    m_layoutCaption->setWordWrap(true);
    layoutLayout->addWidget(m_layout);
    layoutLayout->addWidget(m_layoutCaption);
    layoutLayout->addStretch(1);
    forcesRow->addWidget(layoutBox, 0, Qt::AlignTop);
    m_mCaption = addTable(forces, QStringLiteral("M"), QString());
    addTable(forces, QStringLiteral("N"),
             tr("<b>N</b> (3×4): every rotor thrust f<sub>i</sub> acts along −z<sub>B</sub>."));
    addTable(forces, QStringLiteral("P"),
             tr("<b>P</b> (3×4): <b>n</b> = P <b>f</b><sub>T</sub> [N m], column i = "
                "r<sub>i</sub> × (−e<sub>3</sub>) + s<sub>i</sub> c e<sub>3</sub>."));
    addTable(forces, QStringLiteral("L"),
             tr("<b>L</b> (4×4): <b>u</b> = [T; <b>n</b>] = L <b>f</b><sub>T</sub> (2.3): total "
                "thrust and torques instead of the four rotor thrusts decouple the axes."));
    addTable(forces, QStringLiteral("L_inv"),
             tr("<b>L</b><sup>−1</sup> (written out by the core, not a numeric inverse): "
                "<b>f</b><sub>T</sub> = L<sup>−1</sup> <b>u</b>."));
    m_forcesSymbols = equationLabel(QString(), nullptr);
    forces->addWidget(m_forcesSymbols);
    forces->addStretch(1);
}

void ModelPanel::buildEquilibriumPage()
{
    QVBoxLayout* equilibrium =
        addPage(tr("Equilibrium (2.6)"), tr("Hover state x0 and input u0 at yaw psi0"));
    addTable(equilibrium, QStringLiteral("x0"),
             tr("<b>x</b><sub>0</sub>: hover at <b>p</b><sub>0</sub> = 0 with yaw ψ<sub>0</sub> "
                "(velocities and rates zero, λ<sub>0</sub> = [0; 0; ψ<sub>0</sub>])."));
    addTable(equilibrium, QStringLiteral("u0"),
             tr("<b>u</b><sub>0</sub> = [m g; 0; 0; 0]: thrust balances weight, no torque."));
    equilibrium->addStretch(1);
}

void ModelPanel::buildLinearizationPage()
{
    QVBoxLayout* linear = addPage(tr("Linearization A, B (2.7)"),
                                  tr("delta_x_dot = A delta_x + B delta_u about hover"));
    addTable(linear, QStringLiteral("A"),
             tr("<b>A</b> (12×12): δ<b>ẋ</b> = A δ<b>x</b> + B δ<b>u</b> about hover. Rows "
                "and columns are labelled by state."));
    addTable(linear, QStringLiteral("B"),
             tr("<b>B</b> (12×4): columns T, n<sub>x</sub>, "
                "n<sub>y</sub>, n<sub>z</sub>."));
    m_linearSymbols = equationLabel(QString(), nullptr);
    linear->addWidget(m_linearSymbols);
    linear->addStretch(1);
}

void ModelPanel::buildTransferFunctionPage()
{
    QVBoxLayout* transfer = addPage(
        tr("Transfer functions (2.8, 2.9)"),
        tr("G_phi, G_theta, G_psi, G_x, G_y, G_z, symbolic and numeric, and their relations"));
    m_transferFunctions = equationLabel(QString(), nullptr);
    m_transferFunctions->setTextFormat(Qt::RichText);
    transfer->addWidget(m_transferFunctions);
    transfer->addStretch(1);
}

void ModelPanel::connectControls()
{
    connect(m_form, &ParameterForm::edited, this, &ModelPanel::onEdited);
    connect(m_configuration, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &ModelPanel::onEdited);
    // Programmatic setters block these signals, so every one of them is a user edit.
    connect(m_state, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        recompute();
        emit userEdited();
    });
    connect(m_yawDegrees, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this](double degrees) {
                m_yaw = degrees / kDegreesPerRadian;
                recompute();
                emit userEdited();
            });
    connect(m_showSymbols, &QCheckBox::toggled, this, [this](bool visible) {
        for (const auto& entry : m_tables)
            entry.second->setSymbolicVisible(visible);
    });
}

void ModelPanel::buildForm()
{
    const QString inertiaTip = tr("Inertia tensor entry [kg m^2] in the body frame; J must be "
                                  "symmetric positive definite");
    m_form->addField({QStringLiteral("mass"),
                      tr("Mass m"),
                      QStringLiteral("kg"),
                      tr("Total mass m [kg], > 0"),
                      0.0,
                      {}});
    m_form->addField({QStringLiteral("gravity"),
                      tr("Gravity g"),
                      QStringLiteral("m/s²"),
                      tr("Gravitational acceleration g [m/s^2], > 0"),
                      0.0,
                      {}});
    m_form->addField({QStringLiteral("arm_length"),
                      tr("Arm length l"),
                      QStringLiteral("m"),
                      tr("Distance l [m] from the centre of mass to each rotor axis, > 0"),
                      0.0,
                      {}});
    m_form->addField({QStringLiteral("torque_coefficient"),
                      tr("Torque coefficient c"),
                      QStringLiteral("m"),
                      tr("Rotor reaction torque n_i = c f_i: c [m], != 0 (sign: spin sense)"),
                      0.0,
                      {}});
    m_form->addSection(tr("Inertia J (symmetric)"));
    const char* const keys[] = {"jxx", "jyy", "jzz", "jxy", "jxz", "jyz"};
    const char* const labels[] = {"J_xx", "J_yy", "J_zz", "J_xy", "J_xz", "J_yz"};
    for (int i = 0; i < 6; ++i)
        m_form->addField({QString::fromLatin1(keys[i]), QString::fromLatin1(labels[i]),
                          QStringLiteral("kg m²"), inertiaTip, 0.0, QStringLiteral("inertia")});
}

void ModelPanel::showFormValues(const model::QuadrotorParameters& p)
{
    m_form->setValue(QStringLiteral("mass"), p.mass);
    m_form->setValue(QStringLiteral("gravity"), p.gravity);
    m_form->setValue(QStringLiteral("arm_length"), p.armLength);
    m_form->setValue(QStringLiteral("torque_coefficient"), p.torqueCoefficient);
    m_form->setValue(QStringLiteral("jxx"), p.inertia(0, 0));
    m_form->setValue(QStringLiteral("jyy"), p.inertia(1, 1));
    m_form->setValue(QStringLiteral("jzz"), p.inertia(2, 2));
    m_form->setValue(QStringLiteral("jxy"), p.inertia(0, 1));
    m_form->setValue(QStringLiteral("jxz"), p.inertia(0, 2));
    m_form->setValue(QStringLiteral("jyz"), p.inertia(1, 2));
    const QSignalBlocker blocker(m_configuration);
    m_configuration->setCurrentIndex(p.configuration == model::RotorConfiguration::Plus ? 0 : 1);
}

void ModelPanel::setParameters(const model::QuadrotorParameters& parameters)
{
    parameters.validate("parameters");
    m_parameters = parameters;
    showFormValues(parameters);
    m_form->clearErrors();
    recompute();
    emit parametersChanged(m_parameters);
}

void ModelPanel::onEdited()
{
    const model::QuadrotorParameters previous = m_parameters;
    recompute();
    const bool changed =
        previous.mass != m_parameters.mass || previous.gravity != m_parameters.gravity ||
        previous.inertia != m_parameters.inertia || previous.armLength != m_parameters.armLength ||
        previous.torqueCoefficient != m_parameters.torqueCoefficient ||
        previous.configuration != m_parameters.configuration;
    if (changed) {
        emit parametersChanged(m_parameters);
        emit userEdited();
    }
}

void ModelPanel::recompute()
{
    const model::QuadrotorParameters candidate = candidateParameters();
    if (!showFieldErrors(candidate))
        return;
    m_parameters = candidate;
    showModel();
}

model::QuadrotorParameters ModelPanel::candidateParameters() const
{
    // The candidate: typed numbers, the last valid value where a field is not a number.
    const auto number = [this](const char* key, double fallback) {
        return m_form->value(QString::fromLatin1(key)).value_or(fallback);
    };
    model::QuadrotorParameters candidate = m_parameters;
    candidate.mass = number("mass", m_parameters.mass);
    candidate.gravity = number("gravity", m_parameters.gravity);
    candidate.armLength = number("arm_length", m_parameters.armLength);
    candidate.torqueCoefficient = number("torque_coefficient", m_parameters.torqueCoefficient);
    const Eigen::Matrix3d& J = m_parameters.inertia;
    const double jxy = number("jxy", J(0, 1));
    const double jxz = number("jxz", J(0, 2));
    const double jyz = number("jyz", J(1, 2));
    candidate.inertia << number("jxx", J(0, 0)), jxy, jxz, jxy, number("jyy", J(1, 1)), jyz, jxz,
        jyz, number("jzz", J(2, 2));
    candidate.configuration = m_configuration->currentData().toString() == QLatin1String("plus")
                                  ? model::RotorConfiguration::Plus
                                  : model::RotorConfiguration::X;
    return candidate;
}

bool ModelPanel::showFieldErrors(const model::QuadrotorParameters& candidate)
{
    // Each field checked by the core on its own, so every bad field shows its error.
    m_form->clearErrors();
    bool valid = m_form->allNumbers();
    QStringList general; // errors that name no field of the form
    const auto check = [&](const model::QuadrotorParameters& trial) {
        try {
            trial.validate("parameters");
        } catch (const InputError& error) {
            const auto [key, message] = fieldError(QString::fromUtf8(error.what()));
            if (!m_form->setError(key, message))
                general << QString::fromUtf8(error.what());
            valid = false;
        }
    };
    const auto withField = [&](auto assign) {
        model::QuadrotorParameters trial = m_parameters;
        assign(trial);
        check(trial);
    };
    withField([&](auto& t) { t.mass = candidate.mass; });
    withField([&](auto& t) { t.gravity = candidate.gravity; });
    withField([&](auto& t) { t.armLength = candidate.armLength; });
    withField([&](auto& t) { t.torqueCoefficient = candidate.torqueCoefficient; });
    withField([&](auto& t) { t.inertia = candidate.inertia; });
    if (valid)
        check(candidate);
    if (!valid) {
        m_status->setMessages(MessageKind::Error,
                              QStringList{tr("Some parameters are not valid (see the red "
                                             "messages): the results below are still those of "
                                             "the last valid model.")} +
                                  general);
        return false;
    }
    return true;
}

void ModelPanel::showModel()
{
    // Everything the panel shows, from the core.
    try {
        const model::QuadrotorParameters& p = m_parameters;
        const model::StateVector state = m_state->currentData().toString() == QLatin1String("x1")
                                             ? model::StateVector::X1
                                             : model::StateVector::X;
        const model::Equilibrium eq = model::hoverEquilibrium(p, Eigen::Vector3d::Zero(), yaw());
        const model::LinearModel lin = model::hoverLinearization(p, eq, state);
        const model::HoverTransferFunctions tf = model::hoverTransferFunctions(p, lin);

        m_mCaption->setText(
            tr("<b>f</b> = M <b>f</b><sub>g</sub> + N <b>f</b><sub>T</sub> (2.1), forces in "
               "{B} [N]. <b>M</b> = R(λ)<sup>T</sup>, shown at hover λ<sub>0</sub> = [0; 0; "
               "%1 rad] (hover here for the general M); <b>f</b><sub>g</sub> = m g e<sub>3</sub> "
               "in "
               "{I}.")
                .arg(yaw(), 0, 'g', 4));
        showMatrices(p, state, eq, lin);
        m_transferFunctions->setText(transferFunctionHtml(p, tf));
        showRotorLayout(p);
        m_status->setMessages(
            MessageKind::Plain,
            {tr("Model of %1 kg, %2 configuration: every table below follows the "
                "parameters as you type.")
                 .arg(p.mass, 0, 'g', 6)
                 .arg(QString::fromStdString(model::configurationName(p.configuration)))});
    } catch (const std::exception& error) {
        m_status->setMessages(MessageKind::Error, {QString::fromUtf8(error.what())});
    }
}

void ModelPanel::showMatrices(const model::QuadrotorParameters& p, model::StateVector state,
                              const model::Equilibrium& eq, const model::LinearModel& lin)
{
    const Eigen::Vector3d lambda0 = eq.x0.segment<3>(model::index::Phi);
    // Numbers from the numeric core, symbols (and labels, units) from the symbolic one.
    const model::SymbolicModel symbolic = model::symbolicModel(p, state);
    table(QStringLiteral("M"))->setMatrix(model::gravityForceMatrix(lambda0), symbolic.Mhover);
    table(QStringLiteral("N"))->setMatrix(model::thrustForceMatrix(), symbolic.N);
    table(QStringLiteral("P"))->setMatrix(model::torqueMatrix(p), symbolic.P);
    table(QStringLiteral("L"))->setMatrix(model::inputMatrix(p), symbolic.L);
    table(QStringLiteral("L_inv"))->setMatrix(model::inputMatrixInverse(p), symbolic.Linv);
    table(QStringLiteral("x0"))->setMatrix(eq.state(state), symbolic.x0);
    table(QStringLiteral("u0"))->setMatrix(eq.u0, symbolic.u0);
    table(QStringLiteral("A"))->setMatrix(lin.A, symbolic.A);
    table(QStringLiteral("B"))->setMatrix(lin.B, symbolic.B);
    // The general M = R(lambda)^T (any attitude), row by row, on the caption above it.
    QStringList generalRows;
    for (const std::vector<std::string>& row : symbolic.M.entries) {
        QStringList entries;
        for (const std::string& entry : row)
            entries << MatrixTable::displaySymbolic(entry);
        generalRows << QStringLiteral("[ ") + entries.join(QStringLiteral(",   ")) +
                           QStringLiteral(" ]");
    }
    m_mCaption->setToolTip(tr("M = R(λ)ᵀ for any attitude λ = [φ; θ; ψ] (dimensionless):\n%1")
                               .arg(generalRows.join(QLatin1Char('\n'))));
    const QString legend = symbolLegend(symbolic, p);
    m_forcesSymbols->setText(legend);
    m_linearSymbols->setText(legend);
}

QString ModelPanel::transferFunctionHtml(const model::QuadrotorParameters& p,
                                         const model::HoverTransferFunctions& tf) const
{
    // Transfer functions: definition, symbolic, numeric.
    struct Row {
        const char* name;
        const char* definition;
        const model::RationalFunction* f;
    };
    const Row rows[] = {{"G<sub>φ</sub>", "Φ(s)/N<sub>x</sub>(s)", &tf.phi},
                        {"G<sub>θ</sub>", "Θ(s)/N<sub>y</sub>(s)", &tf.theta},
                        {"G<sub>ψ</sub>", "Ψ(s)/N<sub>z</sub>(s)", &tf.psi},
                        {"G<sub>x</sub>", "X(s)/N<sub>y</sub>(s)", &tf.x},
                        {"G<sub>y</sub>", "Y(s)/N<sub>x</sub>(s)", &tf.y},
                        {"G<sub>z</sub>", "Z(s)/T(s)", &tf.z},
                        {"X/N<sub>x</sub>", "coupling", &tf.xFromNx},
                        {"Y/N<sub>y</sub>", "coupling", &tf.yFromNy}};
    QString html =
        tr("<p>Transfer functions of the linearization about hover, state %1, "
           "ψ<sub>0</sub> = %2 rad%3.</p>")
            .arg(m_state->currentData().toString())
            .arg(yaw(), 0, 'g', 4)
            .arg(p.inertiaIsDiagonal() ? QString() : tr(" (J is not diagonal: 2.8 assumes it is)"));
    html += QStringLiteral("<table cellspacing='0' cellpadding='5' border='1' "
                           "style='border-collapse:collapse'>");
    html += tr("<tr><th>Transfer function</th><th>Definition</th><th>Symbolic</th>"
               "<th>Numeric</th></tr>");
    for (const Row& row : rows)
        html += QStringLiteral("<tr><td>%1</td><td>%2</td><td><tt>%3</tt></td>"
                               "<td><tt>%4</tt></td></tr>")
                    .arg(QString::fromUtf8(row.name), QString::fromUtf8(row.definition),
                         QString::fromStdString(row.f->text).toHtmlEscaped(), rationalHtml(*row.f));
    html += QStringLiteral("</table>");
    html += tr("<p><b>Relations (2.9)</b><br><tt>%1</tt><br><tt>%2</tt></p><p>%3</p>")
                .arg(QString::fromStdString(tf.yVersusPhi).toHtmlEscaped(),
                     QString::fromStdString(tf.xVersusTheta).toHtmlEscaped(),
                     QString::fromStdString(tf.interpretation).toHtmlEscaped());
    return html;
}

void ModelPanel::showRotorLayout(const model::QuadrotorParameters& p)
{
    // Rotor layout: from the core's rotor positions and torque signs. A reaction torque
    // +c f_i along z_B (down) means the rotor spins about -z_B: counter-clockwise from above.
    const model::Matrix34 positions = model::rotorPositions(p);
    const model::Vector4 signs = model::rotorTorqueSigns();
    std::vector<RotorDrawing> drawing;
    for (int i = 0; i < 4; ++i)
        drawing.push_back(
            {QPointF(positions(0, i), positions(1, i)), signs(i) * p.torqueCoefficient > 0.0});
    const bool plus = p.configuration == model::RotorConfiguration::Plus;
    m_layout->setRotors(drawing, plus ? tr("plus configuration") : tr("x configuration"));
    m_layoutCaption->setText(
        plus ? tr("Numbering of handout Fig. 1: rotor 1 at +x<sub>B</sub> (front), 2 at "
                  "−y<sub>B</sub> (left), 3 at −x<sub>B</sub> (back), 4 at +y<sub>B</sub> "
                  "(right). Rotors 1 and 3 have reaction torque +c f<sub>i</sub> along "
                  "z<sub>B</sub>, 2 and 4 −c f<sub>i</sub>.")
             : tr("The plus layout turned by 45° about z<sub>B</sub>: rotor 1 front-right, "
                  "2 front-left, 3 rear-left, 4 rear-right. Rotors 1 and 3 have reaction "
                  "torque +c f<sub>i</sub> along z<sub>B</sub>, 2 and 4 −c f<sub>i</sub>."));
}

MatrixTable* ModelPanel::table(const QString& name) const
{
    for (const auto& [key, table] : m_tables)
        if (key == name)
            return table;
    return nullptr;
}

QString ModelPanel::transferFunctionText() const
{
    return m_transferFunctions->text();
}

QString ModelPanel::statusText() const
{
    return m_status->plainText();
}

double ModelPanel::yaw() const
{
    return m_yaw;
}

void ModelPanel::setYaw(double radians)
{
    if (!std::isfinite(radians))
        throw InputError("yaw psi0 must be a finite number of radians");
    m_yaw = radians;
    {
        const QSignalBlocker blocker(m_yawDegrees);
        m_yawDegrees->setValue(radians * kDegreesPerRadian);
    }
    recompute();
}

QString ModelPanel::stateVector() const
{
    return m_state->currentData().toString();
}

void ModelPanel::setStateVector(const QString& name)
{
    const int index = m_state->findData(name);
    if (index < 0)
        throw InputError("state vector must be \"x\" or \"x1\" (got \"" + name.toStdString() +
                         "\")");
    {
        const QSignalBlocker blocker(m_state);
        m_state->setCurrentIndex(index);
    }
    recompute();
}

io::ModelWorkspace ModelPanel::workspaceState() const
{
    io::ModelWorkspace state;
    state.parameters = m_parameters;
    state.yaw = m_yaw;
    state.stateVector = stateVector().toStdString();
    return state;
}

void ModelPanel::restoreWorkspaceState(const io::ModelWorkspace& state)
{
    // Check everything first: a refused workspace leaves the panel as it was.
    state.parameters.validate("model.parameters");
    if (!std::isfinite(state.yaw))
        throw InputError("model.yaw must be a finite number of radians");
    const int stateIndex = m_state->findData(QString::fromStdString(state.stateVector));
    if (stateIndex < 0)
        throw InputError("model.stateVector must be \"x\" or \"x1\" (got \"" + state.stateVector +
                         "\")");
    {
        const QSignalBlocker yawBlocker(m_yawDegrees);
        const QSignalBlocker stateBlocker(m_state);
        m_yaw = state.yaw;
        m_yawDegrees->setValue(state.yaw * kDegreesPerRadian);
        m_state->setCurrentIndex(stateIndex);
    }
    setParameters(state.parameters); // recomputes and emits parametersChanged
}

bool ModelPanel::loadParametersFile(const QString& path, QString* error)
{
    try {
        setParameters(model::loadParameters(path.toStdString()));
        return true;
    } catch (const std::exception& failure) {
        const QString message = QString::fromUtf8(failure.what());
        m_status->setMessages(MessageKind::Error, {message});
        if (error)
            *error = message;
        return false;
    }
}

bool ModelPanel::saveParametersFile(const QString& path, QString* error) const
{
    QSaveFile file(path);
    const std::string text = model::parametersToJson(m_parameters).dump(2) + "\n";
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(text.data(), static_cast<qint64>(text.size())) < 0 || !file.commit()) {
        if (error)
            *error = tr("%1: could not write (%2)").arg(path, file.errorString());
        return false;
    }
    return true;
}

void ModelPanel::loadInteractive()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load parameters"), QString(),
                                                      tr("Parameter files (*.json)"));
    if (!path.isEmpty() && loadParametersFile(path))
        emit userEdited();
}

void ModelPanel::saveInteractive()
{
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save parameters"), QStringLiteral("parameters.json"),
                                     tr("Parameter files (*.json)"));
    QString error;
    if (!path.isEmpty() && !saveParametersFile(path, &error))
        m_status->setMessages(MessageKind::Error, {error});
}

} // namespace ardrone::widgets
