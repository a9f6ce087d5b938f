// The function files of section 3.3 of the exported script (the identification), as text: the
// flights' windows, the kit's closed loop of a grey-box plant, the joint grey-box fit and the
// per-flight transfer-function fit, with only functions MATLAB and GNU Octave both have
// (fminsearch, expm, poly, filter); tfest only where ardrone_lab_has.m finds it.
#include "app/script/script_identification.h"

#include "app/script/script_text.h"
#include "core/ident/greybox_structures.h"
#include "core/sim/hover_simulation.h"

#include <cmath>

namespace ardrone::script {

namespace {

/// fminsearch's scale of a fitted coordinate: 0.1 for a logarithm, 0.01 (s) for 1/z and d.
constexpr double kLogScale = 0.1;
constexpr double kLinearScale = 0.01;
constexpr const char* kIdentFlight =
    R"m(function flight = ardrone_lab_ident_flight(file, window_start, window_end, kp, step_times, step_amplitudes)
%ARDRONE_LAB_IDENT_FLIGHT One flight's identification window, prepared as the workbench does
%   (ident::prepareFlight): S = load(file), t = S.states.time, h = S.states.signals.values(:, 9);
%   the samples with window_start <= t <= window_end; T = the median sample interval (the upper
%   middle one of the sorted intervals); the reference h_ref(t_k) = the sum of the step
%   amplitudes whose controller sample ceil(t_step / T) (1e-9 tolerance) is <= round(t_k / T).
%   loop_reference: the reference of the grey-box loop, which starts at rest at 0 on the window's
%   first sample k0 = round(t_1 / Ts): the steps after k0, at their samples relative to k0.
%   fresh: false where the navdata were stale (ident::staleSamples): every navdata column (the
%   angles, velocities and the height: all but the integrated positions x_e, y_e, columns 7-8)
%   equal to the previous sample's; the controller kept its last measurement there.
S = load(file);
t_all = S.states.time(:);
values = S.states.signals.values;
h_all = values(:, 9);
navdata = values(:, [1:6, 9:size(values, 2)]);
stale_all = [false; all(diff(navdata) == 0, 2)];
intervals = sort(diff(t_all));
T = intervals(floor(numel(intervals) / 2) + 1);
inside = t_all >= window_start & t_all <= window_end;
flight.t = t_all(inside);
flight.h = h_all(inside);
flight.fresh = ~stale_all(inside);
flight.T = T;
flight.kp = kp;
flight.step_times = step_times(:)';
flight.step_amplitudes = step_amplitudes(:)';
sample = round(flight.t / T);
flight.reference = zeros(size(flight.t));
for j = 1:numel(step_times)
  after = sample >= ardrone_lab_step_sample(step_times(j), T);
  flight.reference(after) = flight.reference(after) + step_amplitudes(j);
end
Ts = 0.065;
start = round(flight.t(1) / Ts);
flight.loop_reference = zeros(size(flight.t));
for j = 1:numel(step_times)
  k = ardrone_lab_step_sample(step_times(j), Ts) - start;
  if k > 0
    flight.loop_reference(k + 1:end) = flight.loop_reference(k + 1:end) + step_amplitudes(j);
  end
end
end
)m";

constexpr const char* kStepSample = R"m(function k = ardrone_lab_step_sample(time, period)
%ARDRONE_LAB_STEP_SAMPLE First sample k with k period >= time (1e-9 relative tolerance), as
%   sim::stepSampleIndex: k = max(0, ceil(r - 1e-9 max(1, r))), r = time / period.
r = time / period;
k = max(0, ceil(r - 1e-9 * max(1, r)));
end
)m";

constexpr const char* kZoh = R"m(function [Phi, Gamma] = ardrone_lab_zoh(A, B, duration)
%ARDRONE_LAB_ZOH The exact step of x' = A x + B u over DURATION with u held:
%   x(t + duration) = Phi x(t) + Gamma u,  [Phi, Gamma; 0, 1] = expm([A, B; 0, 0] duration).
n = size(A, 1);
E = expm([A, B; zeros(1, n + 1)] * duration);
Phi = E(1:n, 1:n);
Gamma = E(1:n, n + 1);
end
)m";

constexpr const char* kAdjugate = R"m(function V = ardrone_lab_adjugate(P, den, G)
%ARDRONE_LAB_ADJUGATE With det(zI - P) = z^n + den(2) z^(n-1) + ... + den(n+1) (den = poly(P)):
%   adj(zI - P) G = sum_k V_k z^(n-1-k), k = 0..n-1, by the Faddeev-LeVerrier recursion
%   V_0 = G, V_k = P V_(k-1) + den(k+1) G; V = [V_0, V_1, ..., V_(n-1)] (G one column), so
%   that e_i' (zI - P)^-1 G = V(i, :) [z^(n-1); ...; 1] / det(zI - P).
n = size(P, 1);
V = zeros(n, n);
V(:, 1) = G;
for k = 2:n
  V(:, k) = P * V(:, k - 1) + den(k) * G;
end
end
)m";

constexpr const char* kGreyboxModel = R"m(function model = ardrone_lab_greybox_model(theta, spec)
%ARDRONE_LAB_GREYBOX_MODEL The physical parameters of THETA (see ardrone_lab_greybox_spec), one
%   field per parameter of the structure (the workbench's names: K, tau, wn, zeta, K2, w2, zeta2,
%   zero_inverse, velocity_limit, tau2, kd_over_m, delay): exp(log_NAME), the others as they are.
model = struct('structure', spec.structure);
for j = 1:numel(spec.names)
  name = spec.names{j};
  if strncmp(name, 'log_', 4)
    model.(name(5:end)) = exp(theta(j));
  else
    model.(name) = theta(j);
  end
end
end
)m";

constexpr const char* kGreyboxPlant = R"m(function plant = ardrone_lab_greybox_plant(model)
%ARDRONE_LAB_GREYBOX_PLANT The grey-box plant from the command w to the height h as
%   x' = A x + B u, h = C x with u = min(max(gain w, -limit), limit) (limit Inf: none), from
%   the parameters the model has (core/ident/greybox_structures.h):
%   kd_over_m a:     h/u = a / (s (s + a)),                          gain 1   (scheme1)
%   tau [, tau2]:    h/u = 1 / (s (tau s + 1) [(tau2 s + 1)]),        gain K   (inner-loop)
%   wn, zeta:        h/u = wn^2 / (s (s^2 + 2 zeta wn s + wn^2)),     gain K   (inner-loop:osc)
%   K2, w2, zeta2:   plus (K2/K) w2^2 / (s (s^2 + 2 zeta2 w2 s + w2^2))           (osc,mode2)
%   times (zero_inverse s + 1) with a zero, velocity_limit v_max on K w with a limit; the
%   controllable companion form of num/den (the output does not depend on the realization).
if isfield(model, 'kd_over_m')
  num = model.kd_over_m;
  den = [1, model.kd_over_m, 0];
  plant.gain = 1;
else
  if isfield(model, 'wn')
    num = model.wn^2;
    den = [1, 2 * model.zeta * model.wn, model.wn^2];
    if isfield(model, 'K2')
      second = [1, 2 * model.zeta2 * model.w2, model.w2^2];
      num = conv(num, second) + model.K2 / model.K * model.w2^2 * den;
      den = conv(den, second);
    end
    den = conv(den, [1, 0]);
  else
    num = 1;
    den = [model.tau, 1, 0];
    if isfield(model, 'tau2')
      den = conv(den, [model.tau2, 1]);
    end
  end
  if isfield(model, 'zero_inverse')
    num = conv(num, [model.zero_inverse, 1]);
  end
  plant.gain = model.K;
end
% The kit-like structures keep the kit's rate transition (one controller period before the
% delay); the resonant ones (inner-loop:osc) are the drone's loop, their delay its whole latency.
plant.rate_transition = ~isfield(model, 'wn');
plant.limit = Inf;
if isfield(model, 'velocity_limit')
  plant.limit = model.velocity_limit;
end
num = num / den(1);
den = den / den(1);
n = numel(den) - 1;
plant.A = [zeros(n - 1, 1), eye(n - 1); -fliplr(den(2:end))];
plant.B = [zeros(n - 1, 1); 1];
plant.C = [fliplr(num), zeros(1, n - numel(num))];
end
)m";

constexpr const char* kGreyboxDiscrete =
    R"m(function loop = ardrone_lab_greybox_discrete(plant, delay_steps)
%ARDRONE_LAB_GREYBOX_DISCRETE The plant of ardrone_lab_greybox_plant over one controller interval
%   (13 plant steps of h = 0.005 s) behind a delay of D = 13 q + r plant steps (see
%   ardrone_lab_greybox_loop; q = -1 for a structure without the rate transition): Phi = Phi(13),
%   M_a = Phi(13 - r) Gamma(r), M_b = Gamma(13 - r),
%   and the loop's open-loop transfer function from c to y as num(z^-1) / den(z^-1):
%   den = det(zI - Phi) z^-n, num = gain (C adj(zI - Phi) M_b z^-(q+1) + C adj(zI - Phi) M_a
%   z^-(q+2)) z^-n (the adjugates by ardrone_lab_adjugate).
h = 0.005;
ratio = 13;
q = floor(delay_steps / ratio);
r = delay_steps - ratio * q;
n = size(plant.A, 1);
[Phi_a, Gamma_a] = ardrone_lab_zoh(plant.A, plant.B, r * h);
[Phi_b, Gamma_b] = ardrone_lab_zoh(plant.A, plant.B, (ratio - r) * h);
loop.q = q;
loop.Phi = Phi_b * Phi_a;
loop.M_a = Phi_b * Gamma_a;
loop.M_b = Gamma_b;
loop.C = plant.C;
loop.gain = plant.gain;
loop.limit = plant.limit;
base = poly(loop.Phi);
V_b = ardrone_lab_adjugate(loop.Phi, base, loop.M_b);
V_a = ardrone_lab_adjugate(loop.Phi, base, loop.M_a);
loop.num = zeros(1, n + q + 3);
loop.num(q + 2 + (1:n)) = plant.gain * plant.C * V_b;
loop.num(q + 3 + (1:n)) = loop.num(q + 3 + (1:n)) + plant.gain * plant.C * V_a;
loop.den = [base, zeros(1, q + 2)];
end
)m";

constexpr const char* kGreyboxLoop =
    R"m(function [y, c] = ardrone_lab_greybox_loop(loop, kp, reference, fresh)
%ARDRONE_LAB_GREYBOX_LOOP The kit's loop (sim::SampledLoop) from rest at h = 0, on the
%   controller grid t_k = k Ts (Ts = 0.065 s = 13 plant steps of 0.005 s), the plant stepped per
%   interval by LOOP (ardrone_lab_greybox_discrete):
%   y_k = C x_k;  m_k = y_k where FRESH(k) (and at k = 1), else m_(k-1): the controller keeps
%   its last measurement where the navdata were stale;  c_k = kp (reference_k - m_k);
%   w(c) = min(max(c, -1), 1);  u(c) = min(max(gain w(c), -limit), limit) (the plant's input);
%   the rate transition holds c_(k-1) over [t_k, t_k+1) and the delay of D = 13 q + r plant
%   steps shifts it by D steps: the plant gets u(c_(k-q-2)) for r steps, then u(c_(k-q-1))
%   (c_j = 0 for j < 0), exactly:  x_k+1 = Phi x_k + M_a u(c_(k-q-2)) + M_b u(c_(k-q-1)).
%   Where nothing saturates (max |c| <= 1 and gain max |c| <= limit) the loop is linear: with
%   G the open loop's impulse response matrix (y = G c, LOOP's num/den) and m = G(last, :) c,
%   last(k) the latest fresh sample <= k, (I + kp G(last, :)) c = kp reference (triangular);
%   without stale samples y = filter(kp num, den + kp num, reference). The same numbers to
%   rounding as the explicit loop below, 30 times faster in Octave.
reference = reference(:);
count = numel(reference);
fresh = logical(fresh(:));
fresh(1) = true;
if all(fresh)
  y = filter(kp * loop.num, loop.den + kp * loop.num, reference);
  c = kp * (reference - y);
else
  index = (1:count)';
  index(~fresh) = 0;
  last = cummax(index);
  g = filter(loop.num, loop.den, [1; zeros(count - 1, 1)]);
  G = toeplitz(g, [g(1), zeros(1, count - 1)]);
  c = (eye(count) + kp * G(last, :)) \ (kp * reference);
  y = G * c;
end
if max(abs(c)) <= 1 && loop.gain * max(abs(c)) <= loop.limit
  return;
end
q = loop.q;
Phi = loop.Phi;
M_a = loop.M_a;
M_b = loop.M_b;
C = loop.C;
gain = loop.gain;
limit = loop.limit;
x = zeros(size(Phi, 1), 1);
y = zeros(count, 1);
c = zeros(count, 1);
u = zeros(count + q + 2, 1); % u(j + q + 3) = the plant input of controller output c_j
measured = 0;
for k = 1:count
  y(k) = C * x;
  if fresh(k)
    measured = y(k);
  end
  c(k) = kp * (reference(k) - measured);
  w = c(k); % the two clamps as if-statements: a third faster than min/max in Octave
  if w > 1
    w = 1;
  elseif w < -1
    w = -1;
  end
  w = gain * w;
  if w > limit
    w = limit;
  elseif w < -limit
    w = -limit;
  end
  u(k + q + 2) = w;
  x = Phi * x + M_a * u(k) + M_b * u(k + 1);
end
end
)m";

constexpr const char* kGreyboxResponse =
    R"m(function [responses, max_command, saturated] = ardrone_lab_greybox_response(model, flights)
%ARDRONE_LAB_GREYBOX_RESPONSE The closed loop's height response (without the offset h0) at each
%   flight's samples, as ident::simulateWindow: from rest at 0 at the window's first sample,
%   the steps after it (flight.loop_reference, ardrone_lab_ident_flight), the measurement held
%   where the navdata were stale (flight.fresh false); a delay between two
%   plant steps (h = 0.005 s) interpolated linearly between the neighbouring whole steps:
%   D = delay / h, y = (1 - (D - floor D)) y(floor D) + (D - floor D) y(floor D + 1).
%   MAX_COMMAND: max |c_k|, SATURATED: samples with |c_k| > 1, per flight (the larger of the two).
h = 0.005;
plant = ardrone_lab_greybox_plant(model);
steps = model.delay / h;
below = floor(steps);
weight = steps - below;
responses = cell(numel(flights), 1);
max_command = zeros(numel(flights), 1);
saturated = zeros(numel(flights), 1);
for i = 1:numel(flights)
  responses{i} = zeros(numel(flights{i}.t), 1);
end
for side = 0:1
  w = (1 - weight) * (side == 0) + weight * (side == 1);
  if w <= 0
    continue;
  end
  % without the rate transition the command acts one controller period (13 steps) sooner
  loop = ardrone_lab_greybox_discrete(plant, below + side - 13 * ~plant.rate_transition);
  for i = 1:numel(flights)
    [y, c] = ardrone_lab_greybox_loop(loop, flights{i}.kp, flights{i}.loop_reference, ...
                                      flights{i}.fresh);
    responses{i} = responses{i} + w * y;
    max_command(i) = max(max_command(i), max(abs(c)));
    saturated(i) = max(saturated(i), sum(abs(c) > 1));
  end
end
end
)m";

constexpr const char* kGreyboxCost =
    R"m(function [cost, residuals] = ardrone_lab_greybox_cost(theta, spec, flights, weights, max_delay)
%ARDRONE_LAB_GREYBOX_COST sum_i w_i^2 ||h_i - h0_i - y_i(theta)||^2 over the fresh samples
%   (flights{i}.fresh: a stale sample is no measurement) with h0_i = mean(h_i - y_i) there;
%   Inf outside the bounds spec.lower <= theta <= spec.upper, 0 <= delay <= max_delay.
%   RESIDUALS{i} = h_i - h0_i - y_i at the fresh samples (unweighted).
residuals = cell(numel(flights), 1);
if any(theta < spec.lower) || any(theta > spec.upper) || theta(end) > max_delay
  cost = Inf;
  return;
end
model = ardrone_lab_greybox_model(theta, spec);
responses = ardrone_lab_greybox_response(model, flights);
cost = 0;
for i = 1:numel(flights)
  fresh = flights{i}.fresh;
  difference = flights{i}.h(fresh) - responses{i}(fresh);
  residuals{i} = difference - mean(difference);
  cost = cost + weights(i)^2 * sum(residuals{i} .^ 2);
end
end
)m";

constexpr const char* kGreyboxFit =
    R"m(function [model, fit, offset, evaluations] = ardrone_lab_greybox_fit(structure, flights, max_delay)
%ARDRONE_LAB_GREYBOX_FIT The joint grey-box fit of one plant to all flights (ident::fitGreyBox):
%   minimise sum_i w_i^2 sum_k (h_ik - h0_i - y_ik(theta))^2 over the fresh samples k, theta the
%   structure's parameters (ardrone_lab_greybox_spec: the logarithms of the positive ones) and
%   the delay d in [0, max_delay], h0_i = mean(h_i - y_i) (least squares). The start: the spec's
%   values (the kit's ssH where the structure has its parameters) and the best delay of
%   0:0.05:max_delay. Pass 1: w_i = 1/||h_i - mean h_i||; pass 2 from its result:
%   w_i = 1 / rms(residual_i) (one noise level per flight). Each pass: fminsearch over
%   z = 1 + (theta - theta_start) ./ scale (log parameters 0.1, 1/z and d 0.01 s; z starts at 1:
%   MATLAB's first simplex is 5 % of it, Octave's about 1); outside the spec's bounds the cost
%   is Inf.
spec = ardrone_lab_greybox_spec(structure);
theta = spec.start;
scan = min((0:floor(max_delay / 0.05)) * 0.05, max_delay);
weights = zeros(numel(flights), 1);
for i = 1:numel(flights)
  h = flights{i}.h(flights{i}.fresh);
  weights(i) = 1 / norm(h - mean(h));
end
best = Inf;
for d = scan
  theta(end) = d;
  cost = ardrone_lab_greybox_cost(theta, spec, flights, weights, max_delay);
  if cost < best
    best = cost;
    start_delay = d;
  end
end
theta(end) = start_delay;
evaluations = numel(scan);
options = optimset('Display', 'off', 'TolX', 1e-6, 'TolFun', 1e-10, 'MaxFunEvals', 4000, ...
                   'MaxIter', 4000);
for pass = 1:2
  reference_cost = ardrone_lab_greybox_cost(theta, spec, flights, weights, max_delay);
  objective = @(z) ardrone_lab_greybox_cost(theta + spec.scale .* (z - 1), spec, flights, weights, ...
                                            max_delay) / reference_cost;
  [z, ~, ~, out] = fminsearch(objective, ones(size(theta)), options);
  evaluations = evaluations + out.funcCount;
  theta = theta + spec.scale .* (z - 1);
  [~, residuals] = ardrone_lab_greybox_cost(theta, spec, flights, weights, max_delay);
  for i = 1:numel(flights)
    weights(i) = 1 / sqrt(mean(residuals{i} .^ 2));
  end
end
model = ardrone_lab_greybox_model(theta, spec);
fit = zeros(numel(flights), 1);
offset = zeros(numel(flights), 1);
responses = ardrone_lab_greybox_response(model, flights);
for i = 1:numel(flights)
  fresh = flights{i}.fresh;
  h = flights{i}.h(fresh);
  offset(i) = mean(h - responses{i}(fresh));
  simulated = responses{i}(fresh) + offset(i);
  fit(i) = 100 * (1 - norm(h - simulated) / norm(h - mean(h)));
end
end
)m";

constexpr const char* kIsStable = R"m(function stable = ardrone_lab_is_stable(den)
%ARDRONE_LAB_IS_STABLE All roots of the polynomial DEN (descending, monic) in Re s < 0:
%   degree 1, 2: all coefficients > 0 (Routh); higher: by roots.
if ~all(isfinite(den))
  stable = false;
elseif numel(den) <= 3
  stable = all(den(2:end) > 0);
else
  stable = all(real(roots(den)) < 0);
end
end
)m";

constexpr const char* kTfRegressors =
    R"m(function X = ardrone_lab_tf_regressors(den, delay, u, T, num_zeros)
%ARDRONE_LAB_TF_REGRESSORS The output-error regressors of y = B(s)/A(s) e^(-s delay) u + free
%   response (ident::fitTransferFunction): A = den (monic, degree n), u held between samples
%   and at u(1) before the first, the states xi^(p) of the companion form of 1/A under the ZOH
%   with the delay d = kd T + f: x_k+1 = Phi x_k + G0 u_(k-kd) + G1 u_(k-kd-1),
%   f = 0: Phi = e^(A T), G0 = Gamma(T), G1 = 0;  else Phi = e^(A (T-f)) e^(A f),
%   G0 = Gamma(T - f), G1 = e^(A (T-f)) Gamma(f); starting at the rest of u(1), xi = u(1)/a_n.
%   Columns: xi^(m) .. xi (m = num_zeros; xi^(n) = u(t - d) - sum a_(n-p) xi^(p)), then the n
%   free-response columns e_1' Phi^k. Each column by filter from its transfer function
%   e_i' (zI - Phi)^-1 G and z e_1' (zI - Phi)^-1 e_i (ardrone_lab_adjugate).
n = numel(den) - 1;
u = u(:);
count = numel(u);
A = [zeros(n - 1, 1), eye(n - 1); -fliplr(den(2:end))];
B = [zeros(n - 1, 1); 1];
ratio = delay / T;
whole = floor(ratio + 1e-9);
fraction = (ratio - whole) * T;
if fraction < 1e-9 * T
  fraction = 0;
end
if fraction > (1 - 1e-9) * T
  whole = whole + 1;
  fraction = 0;
end
if fraction == 0
  [Phi, G0] = ardrone_lab_zoh(A, B, T);
  G1 = zeros(n, 1);
else
  [Phi_rest, G0] = ardrone_lab_zoh(A, B, T - fraction);
  [Phi_part, Gamma_part] = ardrone_lab_zoh(A, B, fraction);
  Phi = Phi_rest * Phi_part;
  G1 = Phi_rest * Gamma_part;
end
before = u(1);
rest = zeros(1, n);
if den(end) ~= 0
  rest(1) = before / den(end);
end
deviation = u - before;
base = poly(Phi);
V0 = ardrone_lab_adjugate(Phi, base, G0);
V1 = ardrone_lab_adjugate(Phi, base, G1);
W = ardrone_lab_adjugate(Phi', base, [1; zeros(n - 1, 1)]);
states = zeros(count, n);
free = zeros(count, n);
impulse = [1; zeros(count - 1, 1)];
den_z = [base, zeros(1, whole + 1)];
for i = 1:n
  num = [zeros(1, whole + 1), V0(i, :), 0] + [zeros(1, whole + 2), V1(i, :)];
  states(:, i) = rest(i) + filter(num, den_z, deviation);
  free(:, i) = filter(W(i, :), base, impulse);
end
X = zeros(count, num_zeros + 1);
for power = 0:num_zeros
  if power < n
    X(:, num_zeros + 1 - power) = states(:, power + 1);
  else
    shift = whole + (fraction > 0);
    delayed = [before * ones(shift, 1); u(1:count - shift)];
    X(:, 1) = delayed - states * fliplr(den(2:end))';
  end
end
X = [X, free];
end
)m";

constexpr const char* kTfFit =
    R"m(function [num, den, delay, fit, simulated] = ardrone_lab_tf_fit(flight, num_poles, num_zeros, estimate_delay, max_delay)
%ARDRONE_LAB_TF_FIT Output-error fit of h = B(s)/A(s) e^(-s d) h_ref + free response to one flight
%   (ident::fitTransferFunction, MATLAB's tfest with the initial condition estimated), by
%   variable projection: for given A (monic, stable) and d, B and the free response are the
%   least-squares solution (columns scaled to unit norm) of ardrone_lab_tf_regressors; cost
%   ||h - X X^+ h||^2. Start: the best of the pole patterns w = 0.2..30 rad/s (14, log spaced) x
%   zeta in {0.15 0.35 0.6 0.85 1.2 2 3.5} (n/2 pairs s^2 + 2 zeta w s + w^2, and s + w for n
%   odd) at each delay of 0:T/2:max_delay (or d = 0), the three best local minima over the
%   delay refined by fminsearch over [a_1..a_n, d] = start + (z - 1) max(|start|, T) from z = 1
%   (Inf when unstable or d outside [0, max_delay]), the best kept. fit = 100 (1 - ||h - yhat|| / ||h - mean h||).
%   Where tfest exists (MATLAB, System Identification Toolbox) it estimates B, A and d instead,
%   and the fit is computed as above with the free response refitted by least squares.
T = flight.T;
y = flight.h(:);
u = flight.reference(:);
if ardrone_lab_has('tfest') && ardrone_lab_has('iddata')
  data = iddata(y, u, T);
  options = tfestOptions('InitialCondition', 'estimate');
  if estimate_delay
    sys = tfest(data, num_poles, num_zeros, NaN, options);
  else
    sys = tfest(data, num_poles, num_zeros, options);
  end
  [num, den] = tfdata(sys, 'v');
  num = num(end - num_zeros:end) / den(1);
  den = den / den(1);
  delay = sys.IODelay;
  X = ardrone_lab_tf_regressors(den, delay, u, T, num_zeros);
  forced = X(:, 1:num_zeros + 1) * num(:);
  free = X(:, num_zeros + 2:end);
  simulated = forced + free * scaled_solve(free, y - forced);
  fit = 100 * (1 - norm(y - simulated) / norm(y - mean(y)));
  return;
end
patterns = {};
omegas = 0.2 * (30 / 0.2) .^ ((0:13) / 13);
for w = omegas
  for zeta = [0.15, 0.35, 0.6, 0.85, 1.2, 2.0, 3.5]
    p = 1;
    for k = 1:floor(num_poles / 2)
      p = conv(p, [1, 2 * zeta * w, w^2]);
    end
    if mod(num_poles, 2) == 1
      p = conv(p, [1, w]);
    end
    patterns{end + 1} = p;
    if num_poles == 1
      break;
    end
  end
end
if estimate_delay
  delays = (0:floor((max_delay + 1e-12) / (0.5 * T))) * 0.5 * T;
else
  delays = 0;
end
cost = @(den, d) projected_cost(den, d, u, y, T, num_zeros, max_delay);
profile = Inf(size(delays));
best_den = cell(size(delays));
for j = 1:numel(delays)
  for i = 1:numel(patterns)
    c = cost(patterns{i}, delays(j));
    if c < profile(j)
      profile(j) = c;
      best_den{j} = patterns{i};
    end
  end
end
left = [Inf, profile(1:end - 1)];
right = [profile(2:end), Inf];
minima = find(isfinite(profile) & left >= profile & right > profile);
[~, order] = sort(profile(minima));
minima = minima(order(1:min(3, numel(order))));
options = optimset('Display', 'off', 'TolX', 1e-8, 'TolFun', 1e-12, 'MaxFunEvals', 4000, ...
                   'MaxIter', 4000);
best = Inf;
for j = minima
  start = best_den{j}(2:end);
  if estimate_delay
    start = [start, delays(j)];
  end
  scale = max(abs(start), T);
  c0 = cost(best_den{j}, delays(j));
  objective = @(z) parameter_cost(start + scale .* (z - 1), num_poles, estimate_delay, cost) / c0;
  [z, value] = fminsearch(objective, ones(size(start)), options);
  if value * c0 < best
    best = value * c0;
    p = start + scale .* (z - 1);
  end
end
den = [1, p(1:num_poles)];
delay = 0;
if estimate_delay
  delay = p(end);
end
X = ardrone_lab_tf_regressors(den, delay, u, T, num_zeros);
coefficients = scaled_solve(X, y);
num = coefficients(1:num_zeros + 1)';
simulated = X * coefficients;
fit = 100 * (1 - norm(y - simulated) / norm(y - mean(y)));
end

function c = parameter_cost(p, num_poles, estimate_delay, cost)
d = 0;
if estimate_delay
  d = p(end);
end
c = cost([1, p(1:num_poles)], d);
end

function c = projected_cost(den, d, u, y, T, num_zeros, max_delay)
if ~ardrone_lab_is_stable(den) || d < 0 || d > max_delay + 1e-12
  c = Inf;
  return;
end
X = ardrone_lab_tf_regressors(den, d, u, T, num_zeros);
if ~all(isfinite(X(:)))
  c = Inf;
  return;
end
r = y - X * scaled_solve(X, y);
c = sum(r .^ 2);
end

function coefficients = scaled_solve(X, y)
scale = sqrt(sum(X .^ 2, 1));
scale(~(scale > 0)) = 1;
coefficients = ((X ./ scale) \ y) ./ scale';
end
)m";

/// ardrone_lab_greybox_spec.m from the workbench's table of grey-box structures: one case per
/// structure, its parameters with their start values, bounds and fminsearch scales.
std::string greyboxSpecText()
{
    const auto number = [](double v) {
        return std::isinf(v) ? std::string(v > 0 ? "Inf" : "-Inf") : literal(v);
    };
    const auto line = [&](const ident::PlantParameter& p) {
        if (p.logarithmic)
            return "    spec = add(spec, 'log_" + p.name + "', log(" + number(p.start) + "), log(" +
                   number(p.lower) + "), log(" + number(p.upper) + "), " + literal(kLogScale) +
                   ");\n";
        return "    spec = add(spec, '" + p.name + "', " + number(p.start) + ", " +
               number(p.lower) + ", " + number(p.upper) + ", " + literal(kLinearScale) + ");\n";
    };
    std::string text =
        "function spec = ardrone_lab_greybox_spec(structure)\n"
        "%ARDRONE_LAB_GREYBOX_SPEC The fitted parameters of a grey-box structure (the "
        "workbench's table of\n"
        "%   structures, core/ident/greybox_structures.cpp): their names, start values, bounds "
        "and search\n"
        "%   scales (see ardrone_lab_greybox_fit), the delay last; a positive parameter is "
        "fitted as its\n"
        "%   logarithm log_NAME.\n"
        "spec.structure = structure;\nspec.names = {};\nspec.start = [];\nspec.lower = [];\n"
        "spec.upper = [];\nspec.scale = [];\nswitch structure\n";
    for (const ident::GreyBoxStructure& s : ident::greyBoxStructures()) {
        text += "  case '" + s.name + "'\n";
        for (const ident::PlantParameter& p : s.parameters)
            text += line(p);
    }
    text += "  otherwise\n    error('ardrone_lab_greybox_spec: no grey-box structure %s', "
            "structure);\nend\n";
    ident::PlantParameter delay = ident::delayParameter();
    delay.start = sim::kKitTransportDelay;
    return text + line(delay) +
           "end\n\nfunction spec = add(spec, name, start, lower, upper, scale)\n"
           "spec.names{end + 1} = name;\nspec.start(end + 1) = start;\n"
           "spec.lower(end + 1) = lower;\nspec.upper(end + 1) = upper;\n"
           "spec.scale(end + 1) = scale;\nend\n";
}

} // namespace

const std::vector<FunctionFile>& identificationFunctionFiles()
{
    static const std::vector<FunctionFile> files = {
        {"ardrone_lab_ident_flight.m", kIdentFlight},
        {"ardrone_lab_step_sample.m", kStepSample},
        {"ardrone_lab_zoh.m", kZoh},
        {"ardrone_lab_adjugate.m", kAdjugate},
        {"ardrone_lab_greybox_spec.m", greyboxSpecText()},
        {"ardrone_lab_greybox_model.m", kGreyboxModel},
        {"ardrone_lab_greybox_plant.m", kGreyboxPlant},
        {"ardrone_lab_greybox_discrete.m", kGreyboxDiscrete},
        {"ardrone_lab_greybox_loop.m", kGreyboxLoop},
        {"ardrone_lab_greybox_response.m", kGreyboxResponse},
        {"ardrone_lab_greybox_cost.m", kGreyboxCost},
        {"ardrone_lab_greybox_fit.m", kGreyboxFit},
        {"ardrone_lab_is_stable.m", kIsStable},
        {"ardrone_lab_tf_regressors.m", kTfRegressors},
        {"ardrone_lab_tf_fit.m", kTfFit}};
    return files;
}

} // namespace ardrone::script
