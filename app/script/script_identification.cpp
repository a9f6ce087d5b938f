// Section 3.3 of the exported script: the workbench's identification (ident::identify) and the
// script's own fit of the same structure to the same samples (ardrone_lab_greybox_fit.m,
// ardrone_lab_tf_fit.m), each flight's fit and the parameters checked against the workbench's.
#include "app/script/script_identification.h"

#include "app/report/report_builder.h"
#include "core/common/error.h"
#include "core/common/format.h"
#include "core/ident/identification.h"

#include <cmath>
#include <stdexcept>

namespace ardrone::script {

namespace {

constexpr double kFitTolerance = 0.5;    ///< [points] of fit %
constexpr double kSampleTolerance = 0.0; ///< the windows hold the same samples
/// The script's fminsearch and the workbench's Levenberg-Marquardt stop at different points of a
/// flat valley of the cost (tau and d trade off): a parameter is checked within this many of the
/// workbench's standard deviations of it (what the flights determine), the offsets h0 to 2 mm.
constexpr double kParameterDeviations = 2.0;
constexpr double kOffsetTolerance = 2e-3; ///< [m]
constexpr double kPoleTolerance = 1e-6;   ///< closed-loop poles [1/s], damping [-]

std::string num(double value)
{
    return formatNumber(value, 6);
}

std::string index(std::size_t i)
{
    return std::to_string(i + 1);
}

/// The structure in words (what is fitted), from the table of grey-box structures.
std::string structureWords(const ident::StructureSpec& spec)
{
    if (spec.kind == ident::StructureKind::TransferFunction)
        return "per flight a transfer function from h_ref to h with " +
               std::to_string(spec.numPoles) + " poles and " + std::to_string(spec.numZeros) +
               " zeros" + (spec.estimateDelay ? ", times e^(-s d) with d estimated" : "") +
               ",\nplus the free response of an estimated initial condition (output error, as "
               "tfest)";
    const ident::GreyBoxStructure& s = spec.greyBoxStructure();
    std::string fitted;
    for (const ident::PlantParameter& p : s.parameters)
        fitted += (fitted.empty() ? "" : ", ") + p.name;
    return "one plant from the vertical-speed command w to the height h for all flights, behind "
           "the\nkit's sampled P controller (k_p at Ts = 0.065 s, rate transition, saturation "
           "+-1, transport\ndelay d on the 5 ms plant grid; its measurement held where the "
           "navdata were stale):\n  " +
           s.name + ": h/w = " + s.transferFunction + "; fitted: " + fitted + " and d";
}

/// The flights' windows loaded into ident_flights{i}, with their sample counts checked.
void loadFlights(ScriptText& out, const IdentificationExport& input)
{
    out.code("ident_flights = {};");
    for (std::size_t i = 0; i < input.flights.size(); ++i) {
        const IdentificationFlight& f = input.flights[i];
        out.comment(f.data.name + ": k_p = " + num(f.data.kp) + ", window " + num(f.windowStart) +
                    " to " + num(f.windowEnd) + " s");
        out.code("ident_flights{" + index(i) + "} = ardrone_lab_ident_flight(" +
                 quoted(f.relativePath) + ", " + literal(f.windowStart) + ", " +
                 literal(f.windowEnd) + ", " + literal(f.data.kp) + ", " +
                 stepsLiteral(f.data.steps) + ");");
        out.check("3.3 " + f.data.name + " samples", "numel(ident_flights{" + index(i) + "}.t)",
                  "wb_samples", literal(double(f.data.time.size())), CheckKind::Absolute,
                  kSampleTolerance);
    }
}

/// A fitted parameter beside the workbench's, checked within kParameterDeviations of its standard
/// deviation (a plain line where the workbench has none).
void checkParameter(ScriptText& out, const std::string& label, const std::string& expression,
                    const std::string& name, double value, double std)
{
    const double tolerance = kParameterDeviations * std;
    if (std::isfinite(tolerance) && tolerance > 0.0) {
        out.check(label, expression, "wb_" + name, literal(value), CheckKind::Absolute, tolerance);
        return;
    }
    out.code("fprintf('%-40s %-24.10g workbench %.10g (not determined: not checked)\\n', " +
             quoted(label) + ", " + expression + ", " + literal(value) + ");");
}

/// The script's value of a workbench parameter from ardrone_lab_greybox_model.m's fields (the
/// table's names; k_d derived from k_d/m).
std::string modelField(const std::string& parameter, double mass)
{
    if (parameter == "kd")
        return "ident_model.kd_over_m * " + literal(mass);
    return "ident_model." + parameter;
}

void greyBox(ScriptText& out, const IdentificationExport& input, const ident::StructureSpec& spec,
             const ident::IdentificationResult& result)
{
    out.comment("The joint fit (ardrone_lab_greybox_fit.m): the closed loop of each flight "
                "simulated as the workbench\ndoes (ardrone_lab_greybox_loop.m), h0 per flight by "
                "least squares, two weighted passes of\nfminsearch from a scan of the delay.");
    out.code("ident_start = tic;");
    out.code("[ident_model, ident_fit, ident_offset] = ardrone_lab_greybox_fit(" +
             quoted(ident::structureName(spec)) + ", ident_flights, " + literal(input.maxDelay) +
             ");");
    out.code("fprintf('3.3 grey box fitted in %.1f s\\n', toc(ident_start));");
    const ident::GreyBoxResult& grey = *result.greyBox;
    for (std::size_t i = 0; i < grey.flights.size(); ++i) {
        const std::string label = "3.3 fit " + grey.flights[i].name + " [%]";
        out.check(label, "ident_fit(" + index(i) + ")", "wb_fit",
                  literal(grey.flights[i].fitPercent), CheckKind::Absolute, kFitTolerance);
        out.check("3.3 h0 " + grey.flights[i].name + " [m]", "ident_offset(" + index(i) + ")",
                  "wb_offset", literal(grey.flights[i].offset), CheckKind::Absolute,
                  kOffsetTolerance);
    }
    for (const ident::NamedParameter& p : grey.params)
        checkParameter(out, "3.3 " + p.name + " [" + p.unit + "]", modelField(p.name, input.mass),
                       p.name, p.value, p.std);
}

/// The report's poles of each flight's closed loop, from the workbench's parameters: the
/// sampled loop (ZOH plant, exact delay d + Ts, d alone without the rate transition) and the
/// delay-free continuous one of the root locus, and the damping of the least damped identified
/// pole.
void closedLoopPoles(ScriptText& out, const ident::IdentificationResult& result)
{
    const ident::GreyBoxModel& m = result.greyBox->model;
    out.comment(
        "Closed-loop poles at the workbench's parameters (the report's table): the sampled\n"
        "loop, z from den(z) + k_p num(z) of ardrone_lab_greybox_discrete.m at the delay\n"
        "d/h plant steps (fractional: exact), s = ln(z)/Ts (z = 0: a pure delay, left\n"
        "out); those with |s| < " +
        num(report::kDominantPoleRadius) +
        " rad/s compared (the others are the delay's). Root locus:\n"
        "D(s) + k_p N(s) of the delay-free plant (companion form: D from A's last row,\n"
        "N from C).");
    std::string fields = "'structure', ident_model.structure";
    const ident::GreyBoxStructure& structure = ident::greyBoxStructure(m.structure);
    for (std::size_t i = 0; i < structure.parameters.size(); ++i)
        fields += ", " + quoted(structure.parameters[i].name) + ", " + literal(m.values[i]);
    out.code("wb_model = struct(" + fields + ", 'delay', " + literal(m.delay) + ");");
    out.code("wb_plant = ardrone_lab_greybox_plant(wb_model);");
    out.code("wb_loop = ardrone_lab_greybox_discrete(wb_plant, wb_model.delay / 0.005 - 13 * "
             "~wb_plant.rate_transition);");
    out.code("den_c = [1, -fliplr(wb_plant.A(end, :))];");
    out.code("num_c = [0, wb_plant.gain * fliplr(wb_plant.C)];");
    for (const ident::FlightIdentification& f : result.flights) {
        const std::string kp = literal(f.kp);
        out.code("z = roots(wb_loop.den + " + kp + " * wb_loop.num);");
        out.code("s = log(z(z ~= 0)) / 0.065;");
        std::vector<std::complex<double>> dominant;
        for (const std::complex<double>& p : f.closedLoop.poles)
            if (std::abs(p) < report::kDominantPoleRadius)
                dominant.push_back(p);
        const std::string label = "3.3 k_p = " + num(f.kp);
        out.check(label + " identified poles",
                  "s(abs(s) < " + num(report::kDominantPoleRadius) + ")", "wb_poles",
                  rootsLiteral(dominant), CheckKind::Roots, kPoleTolerance);
        out.check(label + " zeta identified", "min([1; -real(s) ./ abs(s)])", "wb_zeta",
                  literal(f.closedLoop.dampingRatio), CheckKind::Absolute, kPoleTolerance);
        out.check(label + " root-locus poles", "roots(den_c + " + kp + " * num_c)", "wb_poles",
                  rootsLiteral(f.closedLoop.rootLocusPoles), CheckKind::Roots, kPoleTolerance);
    }
}

/// Leave-one-flight-out: the structure fitted to the other flights predicts the held-out one
/// (its h0 by least squares, as ident::predictGreyBox).
void crossValidation(ScriptText& out, const IdentificationExport& input,
                     const ident::StructureSpec& spec, const ident::IdentificationResult& result)
{
    if (result.crossValidation.empty())
        return;
    out.comment(
        "Leave-one-flight-out cross-validation: fitted to the other flights, predicting the\n"
        "held-out one (its h0 by least squares; fits over the fresh samples).");
    out.code("ident_validation = zeros(numel(ident_flights), 1);");
    out.code("for held = 1:numel(ident_flights)");
    out.code("  fold_model = ardrone_lab_greybox_fit(" + quoted(ident::structureName(spec)) +
             ", ident_flights(setdiff(1:numel(ident_flights), held)), " + literal(input.maxDelay) +
             ");");
    out.code("  fold_response = ardrone_lab_greybox_response(fold_model, ident_flights(held));");
    out.code("  fresh = ident_flights{held}.fresh;");
    out.code("  h = ident_flights{held}.h(fresh);");
    out.code("  y = fold_response{1}(fresh);");
    out.code("  predicted = y + mean(h - y);");
    out.code("  ident_validation(held) = 100 * (1 - norm(h - predicted) / norm(h - mean(h)));");
    out.code("end");
    for (const ident::CrossValidationFold& fold : result.crossValidation) {
        std::size_t held = 0;
        while (held < input.flights.size() && input.flights[held].data.name != fold.heldOut)
            ++held;
        if (held == input.flights.size())
            continue; // every fold holds out one of the input flights
        out.check("3.3 held-out fit " + fold.heldOut + " [%]",
                  "ident_validation(" + index(held) + ")", "wb_validation",
                  literal(fold.validationFitPercent), CheckKind::Absolute, kFitTolerance);
    }
}

void transferFunctions(ScriptText& out, const IdentificationExport& input,
                       const ident::StructureSpec& spec, const ident::IdentificationResult& result)
{
    out.comment("Per flight (ardrone_lab_tf_fit.m; MATLAB's tfest where it exists): variable "
                "projection, the\nnumerator and the free response by least squares for given "
                "poles" +
                std::string(spec.estimateDelay ? " and delay" : "") +
                ", those by a grid and fminsearch.");
    out.code("ident_start = tic;");
    for (std::size_t i = 0; i < result.flights.size(); ++i) {
        const ident::FlightIdentification& f = result.flights[i];
        const ident::TfFitResult& tf = *f.transferFunction;
        out.code("[ident_num, ident_den, ident_delay, ident_fit] = ardrone_lab_tf_fit("
                 "ident_flights{" +
                 index(i) + "}, " + std::to_string(spec.numPoles) + ", " +
                 std::to_string(spec.numZeros) + ", " + (spec.estimateDelay ? "true" : "false") +
                 ", " + literal(input.maxDelay) + ");");
        out.check("3.3 fit " + f.name + " [%]", "ident_fit", "wb_fit", literal(f.fitPercent),
                  CheckKind::Absolute, kFitTolerance);
        const std::vector<double>& den = tf.model.den.coefficients();
        for (std::size_t j = 1; j < den.size(); ++j)
            checkParameter(out, "3.3 a" + std::to_string(j) + " " + f.name,
                           "ident_den(" + index(j) + ")", "a", den[j], tf.denominatorStd[j]);
        // Aligned from the constant term (the workbench drops an exactly zero leading one).
        const std::vector<double>& numerator = tf.model.num.coefficients();
        const std::size_t dropped = tf.numeratorStd.size() - numerator.size();
        for (std::size_t j = 0; j < numerator.size(); ++j)
            checkParameter(out, "3.3 b" + std::to_string(j + dropped) + " " + f.name,
                           "ident_num(" + index(j + dropped) + ")", "b", numerator[j],
                           tf.numeratorStd[j + dropped]);
        if (spec.estimateDelay)
            checkParameter(out, "3.3 delay " + f.name + " [s]", "ident_delay", "delay",
                           tf.model.delay, tf.delayStd);
        out.code("wb_poles = " + rootsLiteral(tf.poles) + ";");
        out.code("fprintf('%-40s %s\\n%40s workbench %s\\n', " + quoted("3.3 poles " + f.name) +
                 ", mat2str(roots(ident_den).', 5), '', mat2str(wb_poles.', 5));");
    }
    out.code("fprintf('3.3 transfer functions fitted in %.1f s\\n', toc(ident_start));");
}

} // namespace

void writeIdentification(ScriptText& out, const IdentificationExport& input)
{
    out.section("3.3",
                "Identification of the closed-loop height dynamics (" + input.structure + ")");
    if (input.flights.empty()) {
        out.comment("no flights at export time: nothing to identify");
        return;
    }
    ident::IdentificationRequest request;
    ident::IdentificationResult result;
    try {
        request.structure = ident::parseStructure(input.structure);
        if (request.structure.kind == ident::StructureKind::GreyBox &&
            ident::fitsFromSeveralStarts(request.structure.greyBoxStructure())) {
            out.comment("not refitted here: " + input.structure +
                        "'s cost has several minima (the workbench's fit runs from several\n"
                        "starts, this script's fminsearch from one); export inner-loop:osc to "
                        "refit it in Octave or MATLAB");
            return;
        }
        request.mass = input.mass;
        request.maxDelay = input.maxDelay;
        request.progress = input.progress;
        request.crossValidate = input.crossValidate &&
                                request.structure.kind != ident::StructureKind::TransferFunction &&
                                input.flights.size() >= 2;
        for (const IdentificationFlight& f : input.flights)
            request.flights.push_back(f.data);
        result = ident::identify(request);
    } catch (const Cancelled&) {
        throw;
    } catch (const std::runtime_error& error) {
        out.comment("the workbench's identification failed: " + std::string(error.what()));
        return;
    }
    out.comment(
        structureWords(request.structure) + ", d in [0, " + num(input.maxDelay) +
        "] s.\nEach flight's window as the workbench cut it. Checked: each flight's fit\n"
        "[%] = 100 (1 - ||h - h_model|| / ||h - mean h||) within " +
        num(kFitTolerance) + " points; each parameter within " + num(kParameterDeviations) +
        "\nstandard deviations of the workbench's estimate (what the flights determine: the two\n"
        "optimizers stop at different points of a flat valley of the cost).");
    loadFlights(out, input);
    if (result.greyBox) {
        greyBox(out, input, request.structure, result);
        closedLoopPoles(out, result);
        crossValidation(out, input, request.structure, result);
    } else
        transferFunctions(out, input, request.structure, result);
}

} // namespace ardrone::script
