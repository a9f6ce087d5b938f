// The function files of the exported script, as text. Only functions MATLAB (Control System
// Toolbox) and GNU Octave (package control) both have are called; pade and stepinfo only where
// ardrone_lab_has.m finds them.
#include "app/script/script_functions.h"

namespace ardrone::script {

namespace {

constexpr const char* kCheck =
    R"(function results = ardrone_lab_check(results, name, value, workbench, kind, tolerance)
%ARDRONE_LAB_CHECK Compares a number of the script with the workbench's, prints both and
%   appends the outcome to RESULTS (fields name, error, tolerance, ok).
%   kind 'relative': max |value - workbench| <= tolerance * max |workbench|
%   kind 'absolute': max |value - workbench| <= tolerance
%   kind 'roots':    every root of either list lies within tolerance of a root of the other
%   Sizes must agree; NaN agrees only with NaN (a response that never settles).
shape = size(workbench);
value = value(:);
workbench = workbench(:);
if numel(value) ~= numel(workbench) || any(isnan(value) ~= isnan(workbench))
  err = Inf;
elseif strcmp(kind, 'roots')
  err = 0;
  for i = 1:numel(value)
    err = max(err, min(abs(workbench - value(i))));
  end
  for i = 1:numel(workbench)
    err = max(err, min(abs(value - workbench(i))));
  end
else
  known = ~isnan(workbench);
  err = max([0; abs(value(known) - workbench(known))]);
  scale = max([0; abs(workbench(known))]);
  if strcmp(kind, 'relative') && scale > 0
    err = err / scale;
  end
end
ok = err <= tolerance;
if ok
  verdict = 'ok';
else
  verdict = 'DIFFERS';
end
if numel(workbench) == 1 && numel(value) == 1
  fprintf('%-40s %-24s workbench %-24s %s error %.1e <= %.0e: %s\n', name, ...
          num2str(value, 12), num2str(workbench, 12), kind, err, tolerance, verdict);
elseif numel(workbench) <= 6
  fprintf('%-40s %s\n%40s workbench %s\n%40s %s error %.1e <= %.0e: %s\n', name, ...
          mat2str(value.', 10), '', mat2str(workbench.', 10), '', kind, err, tolerance, verdict);
else
  fprintf('%-40s [%dx%d] max %s error %.1e <= %.0e: %s\n', name, shape(1), shape(2), kind, ...
          err, tolerance, verdict);
end
results(end + 1) = struct('name', name, 'error', err, 'tolerance', tolerance, 'ok', ok);
end
)";

constexpr const char* kTfCoefficients = R"(function [num, den] = ardrone_lab_tf_coefficients(G)
%ARDRONE_LAB_TF_COEFFICIENTS Numerator and denominator of the SISO transfer function G in
%   descending powers of s, leading zeros dropped, denominator monic (as the workbench writes
%   them).
[num, den] = tfdata(G, 'v');
den = den(find(den ~= 0, 1):end);
first = find(num ~= 0, 1);
if isempty(first)
  num = 0;
else
  num = num(first:end);
end
num = num / den(1);
den = den / den(1);
end
)";

constexpr const char* kPade = R"(function [num, den] = ardrone_lab_pade(delay, order)
%ARDRONE_LAB_PADE Pade approximant num(s)/den(s) of e^(-s delay), den monic. Uses pade where it
%   exists (MATLAB; the Octave control package 3.4 has none), otherwise the same coefficients:
%   Q(x) = sum_k (2n-k)! n! / ((2n)! k! (n-k)!) x^k, e^(-x) ~ Q(-x) / Q(x), x = s delay.
if ardrone_lab_has('pade')
  [num, den] = pade(delay, order);
else
  n = order;
  k = n:-1:0;
  q = factorial(2 * n - k) * factorial(n) ./ (factorial(2 * n) * factorial(k) .* factorial(n - k));
  den = q .* delay .^ k;
  num = den .* (-1) .^ k;
end
num = num / den(1);
den = den / den(1);
end
)";

constexpr const char* kStepCharacteristics =
    R"(function [overshoot, settling] = ardrone_lab_step_characteristics(G)
%ARDRONE_LAB_STEP_CHARACTERISTICS Overshoot [%] and 2 % settling time [s] of the unit step of the
%   stable SISO transfer function G, sampled as the workbench does: 20000 steps over
%   15 / min|Re p| (the slowest mode decays by e^-15), final value G(0).
%   stepinfo is used where it exists; otherwise (the Octave control package 3.4) its definitions:
%   overshoot = 100 max(0, max y - yf) / |yf|; settling = the time after which
%   |y - yf| stays within 2 % of its largest value, interpolated between samples.
[num, den] = ardrone_lab_tf_coefficients(G);
final = polyval(num, 0) / polyval(den, 0);
duration = 15 / min(abs(real(pole(G))));
dt = duration / 20000;
t = (0:20000)' * dt;
y = step(G, t);
y = y(:);
if ardrone_lab_has('stepinfo')
  info = stepinfo(y, t, final);
  overshoot = info.Overshoot;
  settling = info.SettlingTime;
  return;
end
overshoot = 100 * max(0, max(y - final)) / abs(final);
e = abs(y - final);
band = 0.02 * max(e);
last = find(e > band, 1, 'last');
if isempty(last)
  settling = t(1);
elseif last == numel(t)
  settling = NaN;
else
  settling = t(last) + (e(last) - band) / (e(last) - e(last + 1)) * dt;
end
end
)";

constexpr const char* kKitLoop =
    R"(function [t, h, reference, saturated] = ardrone_lab_kit_loop(kp, step_times, step_amplitudes, duration, A, B, C)
%ARDRONE_LAB_KIT_LOOP The kit's hover loop (ARDroneHoverSim, handout 3.1) with plant
%   x' = A x + B u, h = C x:
%   controller every Ts = 0.065 s: c_k = kp (h_ref(t_k) - h(t_k));
%   rate transition 0.065 s -> 0.005 s: the plant rate holds c_(k-1) over [t_k, t_k+1);
%   saturation u = min(max(c, -1), 1); transport delay 0.26 s = 52 plant steps;
%   plant at the fixed step 0.005 s by Euler (Simulink ode1): x_n+1 = x_n + dt (A x_n + B u_n-52).
%   A reference step lands on the first controller sample at or after its time.
%   Returns h(t_n) and the reference at t_n = n dt, n = 0..round(duration / dt), and how many
%   controller samples asked for more than the limit.
Ts = 0.065;
dt = 0.005;
delay = 4 * Ts;
limit = 1;
ratio = round(Ts / dt);
delay_steps = ceil(delay / dt - 1e-9 * max(1, delay / dt));
count = round(duration / dt) + 1;
step_samples = max(0, ceil(step_times / Ts - 1e-9 * max(1, step_times / Ts)));
Phi = eye(size(A, 1)) + dt * A;
Gamma = dt * B;
x = zeros(size(A, 1), 1);
ring = zeros(delay_steps + 1, 1);
t = (0:count - 1)' * dt;
h = zeros(count, 1);
reference = zeros(count, 1);
level = 0;
next = 1;
previous = 0;
held = 0;
saturated = 0;
for i = 0:count - 1
  y = C * x;
  if mod(i, ratio) == 0
    k = i / ratio;
    while next <= numel(step_samples) && step_samples(next) <= k
      level = level + step_amplitudes(next);
      next = next + 1;
    end
    output = kp * (level - y);
    if abs(output) > limit
      saturated = saturated + 1;
    end
    held = min(max(previous, -limit), limit);
    previous = output;
  end
  ring(mod(i, delay_steps + 1) + 1) = held;
  if i >= delay_steps
    u_plant = ring(mod(i - delay_steps, delay_steps + 1) + 1);
  else
    u_plant = 0;
  end
  h(i + 1) = y;
  reference(i + 1) = level;
  x = Phi * x + Gamma * u_plant;
end
end
)";

constexpr const char* kHas = R"(function yes = ardrone_lab_has(name)
%ARDRONE_LAB_HAS True when the toolbox function NAME exists (exist(name) is 2, 3, 5 or 6: a
%   file, MEX, built-in or P-code). The script's own formulas stand in for pade, stepinfo and
%   tfest where it is false (GNU Octave's control 3.4 has none of them); replace this file by
%   one returning false to run those formulas anywhere.
yes = any(exist(name) == [2, 3, 5, 6]);
end
)";

constexpr const char* kBreakaways =
    R"(function [points, gains] = ardrone_lab_breakaways(num, den, kmax)
%ARDRONE_LAB_BREAKAWAYS Breakaway and break-in points of the root locus of
%   den(s) + k num(s) = 0, k in [0, kmax]: the roots of N D' - N' D = 0 where
%   k = -D(s)/N(s) is real (|Im k| <= 1e-9 max(1, |k|)) and in [0, kmax].
%   POINTS sorted by real part, GAINS sorted ascending (both columns).
a = conv(num, polyder(den));
b = conv(polyder(num), den);
n = max(numel(a), numel(b));
q = [zeros(1, n - numel(a)), a] - [zeros(1, n - numel(b)), b];
r = roots(q);
k = -polyval(den, r) ./ polyval(num, r);
keep = abs(imag(k)) <= 1e-9 * max(1, abs(k)) & real(k) >= -1e-12 & real(k) <= kmax;
[~, order] = sort(real(r(keep)));
candidates = r(keep);
points = candidates(order);
gains = sort(max(0, real(k(keep)))) + 0; % + 0: no -0
end
)";

constexpr const char* kCrossing = R"(function [k, omega] = ardrone_lab_crossing(num, den, delay)
%ARDRONE_LAB_CROSSING Stability limit of 1 + k L(s) = 0, L(s) = num(s)/den(s) e^(-s delay),
%   k > 0: the smallest gain at which a root reaches the imaginary axis at s = j omega,
%   omega > 0, where L(j omega) is real and negative: k = -1 / L(j omega). Sign changes of
%   Im L(j omega) on a logarithmic grid 1e-3..1e4 rad/s bracket each omega, fzero refines it.
%   NaN, NaN when there is none.
L = @(w) polyval(num, 1i * w) ./ polyval(den, 1i * w) .* exp(-1i * w * delay);
w = logspace(-3, 4, 200001);
v = L(w);
s = imag(v);
candidates = find(s(1:end - 1) .* s(2:end) <= 0 & real(v(1:end - 1)) < 0);
k = NaN;
omega = NaN;
for i = candidates
  wi = fzero(@(x) imag(L(x)), [w(i), w(i + 1)], optimset('TolX', 1e-14));
  ki = -1 / real(L(wi));
  if ki > 0 && (isnan(k) || ki < k)
    k = ki;
    omega = wi;
  end
end
end
)";

} // namespace

const std::vector<FunctionFile>& functionFiles()
{
    static const std::vector<FunctionFile> files = {
        {"ardrone_lab_check.m", kCheck},
        {"ardrone_lab_has.m", kHas},
        {"ardrone_lab_tf_coefficients.m", kTfCoefficients},
        {"ardrone_lab_pade.m", kPade},
        {"ardrone_lab_step_characteristics.m", kStepCharacteristics},
        {"ardrone_lab_kit_loop.m", kKitLoop},
        {"ardrone_lab_breakaways.m", kBreakaways},
        {"ardrone_lab_crossing.m", kCrossing}};
    return files;
}

} // namespace ardrone::script
