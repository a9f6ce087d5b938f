% How much the emulator's Table 1 measure (issue 24: the fit of the height change after 15 s
% against the real flight) depends on the state the first step leaves at 15 s, computed outside
% the workbench: the inner-loop:osc plant K wn^2/(s (s^2 + 2 zeta wn s + wn^2)) in the kit's P
% loop (ZOH at Ts = 0.065 s, |u| <= 1, no latency, as data/inner-loop-osc.json), no noise.
% Then the start that reproduces each real first step, and the ringing of the real k_p 2.4 and
% 3.2 flights (damped sinusoids) against the model's closed-loop pair: the phase that the first
% step leaves at 15 s follows from them.
%
% usage (from the project root, flights exported once):
%   for f in 0_5_1_0 1_0_0_5 2_4_0_25 3_2_0_2; do build/bin/ardrone-lab data \
%     --export-csv ../shared/flight-data/height_step_$f.mat --out /tmp/flights/$f.csv; done
%   octave --no-gui --quiet bench/octave/emulator_second_step_sensitivity.m /tmp/flights \
%     data/inner-loop-osc.json
1;

function h = pLoop(p, kp, t, r, x0)
  % x = [h; v; v'], v'' + 2 zeta wn v' + wn^2 v = K wn^2 u, h' = v; u = sat(kp (r - h)).
  Ts = 0.065;
  A = [0 1 0; 0 0 1; 0 -p.wn^2 -2*p.zeta*p.wn];
  B = [0; 0; p.K*p.wn^2];
  M = expm([A B; zeros(1, 4)] * Ts);
  x = x0;
  h = zeros(numel(t), 1);
  for k = 1:numel(t)
    h(k) = x(1);
    x = M(1:3, 1:3) * x + M(1:3, 4) * max(-1, min(1, kp * (r(k) - x(1))));
  end
end

function f = likeness(flight, t, h, windowEnd)
  % The change after 15 s from the mean of [14, 15) s, on the real samples (workbench's
  % emulator::secondStepLikeness); fit = 100 (1 - |y - yhat| / |y - mean y|).
  realLevel = mean(flight.h(flight.t >= 14 & flight.t < 15));
  ownLevel = mean(h(t >= 14 & t < 15));
  in = flight.t >= 15 & flight.t <= windowEnd;
  y = flight.h(in) - realLevel;
  yhat = interp1(t, h, flight.t(in)) - ownLevel;
  f = 100 * (1 - norm(y - yhat) / norm(y - mean(y)));
end

function fits = table1(p, flights, start)
  % start: [t0 h0 v0]; the P loop from t0 on, the reference 1 m then + the second step at 15 s;
  % h0 < 0: today's fly, hovering at 0.3 m from t = 0 and holding it until 5 s.
  fits = zeros(1, 4);
  for i = 1:4
    f = flights{i};
    if start(2) < 0
      t = (0:0.065:40)';
      r = 0.3 + 0.7 * (t >= 5) + f.step2 * (t >= 15);
      h = pLoop(p, f.kp, t, r, [0.3; 0; 0]);
    else
      t = (start(1):0.065:40)';
      r = 1.0 + f.step2 * (t >= 15);
      h = pLoop(p, f.kp, t, r, [start(2); start(3); 0]);
      t = [0; t];
      h = [start(2); h];
    end
    fits(i) = likeness(f, t, h, f.windowEnd);
  end
end

function e = firstStepMisfit(p, f, x0)
  % RMS of the model flown from x0 = [h; v; v'] at the first step's sample (5.005 s) against the
  % real first step (airborne samples before 14.8 s): the start that reproduces the real take-off.
  t = (5.005:0.065:14.8)';
  h = pLoop(p, f.kp, t, ones(size(t)), x0(:));
  in = f.t >= 5.0 & f.t < 14.8 & f.h > 0;
  e = sqrt(mean((interp1(t, h, f.t(in), 'linear', 'extrap') - f.h(in)).^2));
end

function r = dampedSine(q, t)
  % q = [level amplitude decay frequency phase]
  r = q(1) + q(2) * exp(-q(3) * (t - t(1))) .* cos(q(4) * (t - t(1)) + q(5));
end

function q = ringing(t, y)
  % The damped sinusoid closest to y (least squares, fminsearch from several phases).
  best = inf;
  for w0 = [2.4 2.9 3.3]
    for phase = [0 1.5 3 4.5]
      cost = @(q) sum((y - dampedSine(q, t)).^2);
      q0 = fminsearch(cost, [mean(y) 0.1 0.3 w0 phase], optimset('MaxFunEvals', 4000, 'MaxIter', 4000));
      if cost(q0) < best
        best = cost(q0);
        q = q0;
      end
    end
  end
end

function s = closedLoopPair(p, kp)
  % The dominant closed-loop pair (rad/s) of the sampled P loop around the plant.
  Ts = 0.065;
  A = [0 1 0; 0 0 1; 0 -p.wn^2 -2*p.zeta*p.wn];
  B = [0; 0; p.K*p.wn^2];
  M = expm([A B; zeros(1, 4)] * Ts);
  z = eig(M(1:3, 1:3) - kp * M(1:3, 4) * [1 0 0]);
  s = log(z) / Ts;
  [~, i] = max(imag(s));
  s = s(i);
end

args = argv();
folder = args{1};
model = jsondecode(fileread(args{2}));
p.K = model.parameters.K.value;
p.wn = model.parameters.wn.value;
p.zeta = model.parameters.zeta.value;
names = {'0_5_1_0', '1_0_0_5', '2_4_0_25', '3_2_0_2'};
kps = [0.5 1.0 2.4 3.2];
secondSteps = [1.0 0.5 0.25 0.2];
% The windows' ends (compare --json's window: 0.2 s before the landing).
windowEnds = [37.435 26.58 27.1 31.715];
flights = cell(1, 4);
for i = 1:4
  d = dlmread(fullfile(folder, [names{i} '.csv']), ',', 1, 0);
  flights{i} = struct('t', d(:, 1), 'h', d(:, 10), 'kp', kps(i), 'step2', secondSteps(i), ...
                      'windowEnd', windowEnds(i));
end

printf('k_p                                      0.5    1.0    2.4    3.2\n');
show = @(label, fits) printf('%-38s %s\n', label, sprintf('%6.1f ', fits));
show('fly today (0.3 m hover, hold to 5 s)', table1(p, flights, [0 -1 0]));
show('at rest at 1 m from 10 s', table1(p, flights, [10 1.0 0]));
show('from the floor at 5 s', table1(p, flights, [5 0 0]));
for h0 = [0.3 0.4 0.5]
  for v0 = [0 0.3 0.5]
    show(sprintf('from %.1f m climbing %.1f m/s at 5 s', h0, v0), table1(p, flights, [5 h0 v0]));
  end
end
% The best one can do with this plant and today's fly: K, wn, zeta chosen for the measure itself.
margin = @(q) -min([table1(struct('K', q(1), 'wn', q(2), 'zeta', q(3)), flights, [0 -1 0]) ...
                    - [85 85 85 80]]);
q = fminsearch(margin, [p.K p.wn p.zeta], optimset('MaxFunEvals', 300, 'TolX', 1e-4));
show(sprintf('fly today, K %.3f wn %.3f zeta %.3f', q), ...
     table1(struct('K', q(1), 'wn', q(2), 'zeta', q(3)), flights, [0 -1 0]));

% The start that reproduces each real first step (fitted to 5-14.8 s, not to the measure).
fits = zeros(1, 4);
for i = 1:4
  f = flights{i};
  x0 = fminsearch(@(x) firstStepMisfit(p, f, x), [0.3 0.5 0], optimset('MaxFunEvals', 2000));
  t = (5.005:0.065:40)';
  h = pLoop(p, f.kp, t, 1.0 + f.step2 * (t >= 15), x0(:));
  fits(i) = likeness(f, [0; t], [x0(1); h], f.windowEnd);
end
show('start fitted to the real first step', fits);

% Where the phase at 15 s comes from: the ringing of the real flights (damped sinusoid fitted to
% the first step's 6.5-14.9 s and the second step's 15.6 s-window end) against the model's
% closed-loop pair at that gain.
printf('\nringing [rad/s, 1/s]       first step (real)   second step (real)   model pair\n');
for i = 3:4
  f = flights{i};
  a = f.t >= 6.5 & f.t <= 14.9;
  b = f.t >= 15.6 & f.t <= f.windowEnd;
  q1 = ringing(f.t(a), f.h(a));
  q2 = ringing(f.t(b), f.h(b));
  s = closedLoopPair(p, f.kp);
  printf('k_p %.1f                    w %.3f decay %.3f   w %.3f decay %.3f    w %.3f decay %.3f\n', ...
         f.kp, q1(4), q1(3), q2(4), q2(3), imag(s), -real(s));
end
