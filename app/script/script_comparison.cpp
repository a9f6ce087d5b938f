#include "app/script/script_comparison.h"

#include "core/common/format.h"

#include <cmath>

namespace ardrone::script {

namespace {

constexpr double kFitTolerance = 0.01;       ///< percentage points
constexpr double kRmseTolerance = 1e-4;      ///< [m]
constexpr double kOvershootTolerance = 0.01; ///< percentage points
constexpr double kSettlingTolerance = 1e-3;  ///< [s]

constexpr const char* kTheory =
    R"(function [t, h] = ardrone_lab_theory(kp, step_times, step_amplitudes, duration, A, B, C)
%ARDRONE_LAB_THEORY The handout's theory for the kit (report 3.2): scheme 1 matched to ssH,
%   a = -A(1,1), g_v = C(2) A(2,1) B(1) / a, without sampling, saturation or delay:
%   T(s) = g_v a kp / (s^2 + a s + g_v a kp), states [h'; h], reference held on the 5 ms grid
%   (a step lands on the first sample at or after its time), stepped exactly (c2d, zoh).
dt = 0.005;
a = -A(1, 1);
g_v = C(2) * A(2, 1) * B(1) / a;
gain = g_v * a * kp;
loop = c2d(ss([-a, -gain; 1, 0], [gain; 0], [0, 1], 0), dt);
count = round(duration / dt) + 1;
t = (0:count - 1)' * dt;
r = zeros(count, 1);
for i = 1:numel(step_times)
  index = max(0, ceil(step_times(i) / dt - 1e-9 * max(1, step_times(i) / dt)));
  r(index + 1:end) = r(index + 1:end) + step_amplitudes(i);
end
[Phi, Gamma] = ssdata(loop);
x = zeros(2, 1);
h = zeros(count, 1);
for i = 1:count
  h(i) = x(2);
  x = Phi * x + Gamma * r(i);
end
end
)";

constexpr const char* kStepMetrics =
    R"(function [overshoot, settling] = ardrone_lab_step_metrics(t, y, step_time, window, threshold)
%ARDRONE_LAB_STEP_METRICS Overshoot [%] and settling time [s after the step] of the step at
%   STEP_TIME inside WINDOW = [start, end] (report 3.2), as MATLAB stepinfo on the shifted
%   response: y0 = mean y over start <= t < step_time; after = samples step_time <= t <= end;
%   yf = mean y over the last 2 s of those; A = yf - y0;
%   overshoot = 100 max(0, max sign(A) (y - yf)) / |A| over the samples after the step;
%   settling: the time after which |y - yf| stays <= threshold |A|, interpolated between samples
%   (NaN if the last sample is still outside the band).
t = t(:);
y = y(:);
inside = t >= window(1) & t <= window(2);
before = inside & t < step_time;
after = find(inside & t >= step_time);
y0 = mean(y(before));
ta = t(after) - step_time;
ya = y(after);
yf = mean(ya(t(after) >= t(after(end)) - 2));
A = yf - y0;
overshoot = 100 * max(0, max(sign(A) * (ya - yf))) / abs(A);
e = abs(ya - yf);
band = threshold * abs(A);
last = find(e > band, 1, 'last');
if e(end) > band
  settling = NaN;
elseif isempty(last)
  settling = ta(1);
else
  settling = ta(last) + (e(last) - band) / (e(last) - e(last + 1)) * (ta(last + 1) - ta(last));
end
end
)";

std::string cell(const char* name, int index)
{
    return std::string(name) + "{" + std::to_string(index) + "}";
}

/// The three step metrics of one response against the workbench's.
void metricChecks(ScriptText& out, const std::string& label, const std::string& call,
                  const experiment::ResponseMetrics& workbench)
{
    out.code("[overshoot, settling] = " + call + ";");
    out.check(label + " overshoot [%]", "overshoot", "wb_overshoot",
              literal(workbench.overshootPercent), CheckKind::Absolute, kOvershootTolerance);
    out.check(label + " settling 5% [s]", "settling", "wb_settling",
              literal(workbench.settlingTime), CheckKind::Absolute, kSettlingTolerance);
}

void writeRow(ScriptText& out, const FlownRow& row)
{
    const experiment::FlightComparison& c = row.comparison;
    const std::string label = "3.2 k_p = " + formatNumber(row.kp);
    const std::string flight = cell("kit_flight", row.index);
    out.blank();
    out.comment("k_p = " + formatNumber(row.kp) + ": the workbench's window (detected on loading " +
                "the flight: airborne and settled, before the landing)");
    out.code("window = " + rowLiteral({c.windowStart, c.windowEnd}) + "; % [s]");
    out.code("if isempty(" + flight + ")");
    out.code("  th = NaN; hf = NaN; % the flight was not found: the checks below differ");
    out.code("else");
    out.code("  inside = " + flight + ".time >= window(1) & " + flight + ".time <= window(2);");
    out.code("  th = " + flight + ".time(inside);");
    out.code("  hf = " + flight + ".signals.values(inside, 9);");
    out.code("end");
    out.code("hs = interp1(" + cell("kit_t", row.index) + ", " + cell("kit_h", row.index) +
             ", th); % the kit simulation of 3.1 at the flight's samples");
    out.code("[t_theory, h_theory] = ardrone_lab_theory(" + literal(row.kp) + ", " +
             stepsLiteral(row.steps) + ", " + cell("kit_duration", row.index) +
             ", A_kit, B_kit, C_kit);");
    out.code("ht = interp1(t_theory, h_theory, th);");
    out.check(label + " fit sim [%]", "fit_percent(hf, hs)", "wb_fit", literal(c.fitPercent),
              CheckKind::Absolute, kFitTolerance);
    out.check(label + " RMSE sim [m]", "sqrt(mean((hf - hs).^2))", "wb_rmse", literal(c.rmse),
              CheckKind::Absolute, kRmseTolerance);
    out.check(label + " fit theory [%]", "fit_percent(hf, ht)", "wb_fit",
              literal(c.theoryFitPercent), CheckKind::Absolute, kFitTolerance);
    out.check(label + " RMSE theory [m]", "sqrt(mean((hf - ht).^2))", "wb_rmse",
              literal(c.theoryRmse), CheckKind::Absolute, kRmseTolerance);
    if (std::isnan(c.flightMetrics.stepTime))
        return; // no step inside the window: the workbench has no metrics either
    const std::string threshold = literal(experiment::kDefaultSettlingThreshold);
    const std::string sampled = literal(c.flightMetrics.stepTime);
    out.comment("The step of " + formatNumber(c.flightMetrics.stepAmplitude) + " m at " +
                formatNumber(c.flightMetrics.stepTime) +
                " s (its controller sample; the theory's at " +
                formatNumber(c.theoryMetrics.stepTime) + " s), 5 % band");
    out.code("if isempty(" + flight + ")");
    out.code("  flight_t = NaN(2, 1); flight_h = NaN(2, 1);");
    out.code("else");
    out.code("  flight_t = " + flight + ".time; flight_h = " + flight + ".signals.values(:, 9);");
    out.code("end");
    metricChecks(out, label + " flight",
                 "ardrone_lab_step_metrics(flight_t, flight_h, " + sampled + ", window, " +
                     threshold + ")",
                 c.flightMetrics);
    metricChecks(out, label + " sim",
                 "ardrone_lab_step_metrics(" + cell("kit_t", row.index) + ", " +
                     cell("kit_h", row.index) + ", " + sampled + ", window, " + threshold + ")",
                 c.simulationMetrics);
    metricChecks(out, label + " theory",
                 "ardrone_lab_step_metrics(t_theory, h_theory, " +
                     literal(c.theoryMetrics.stepTime) + ", window, " + threshold + ")",
                 c.theoryMetrics);
}

} // namespace

void writeFlightComparison(ScriptText& out, const std::vector<FlownRow>& rows)
{
    out.section("3.2", "Simulation and theory against the flights (see ardrone_lab_theory.m and "
                       "ardrone_lab_step_metrics.m)");
    if (rows.empty()) {
        out.comment("no flights at export time: nothing to compare");
        return;
    }
    out.comment("fit = 100 (1 - ||h_flight - h_model|| / ||h_flight - mean(h_flight)||) [%], as\n"
                "MATLAB compare; the models interpolated linearly at the flight's samples.");
    out.code("fit_percent = @(y, yhat) 100 * (1 - norm(y - yhat) / norm(y - mean(y)));");
    for (const FlownRow& row : rows)
        writeRow(out, row);
}

const std::vector<FunctionFile>& comparisonFunctionFiles()
{
    static const std::vector<FunctionFile> files = {{"ardrone_lab_theory.m", kTheory},
                                                    {"ardrone_lab_step_metrics.m", kStepMetrics}};
    return files;
}

} // namespace ardrone::script
