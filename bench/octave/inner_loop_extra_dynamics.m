% Issue 24's research on k_p 3.2, computed outside the workbench: does one extra linear element
% beside inner-loop:osc (v'' = wn^2 (K u - v) - 2 zeta wn v', h' = v) give a gain-independent
% plant that predicts the held-out flights better? Candidates, each beside the osc baseline:
%   meas-lag   a first-order lag tau on the height the controller and the recording see (the
%              drone's altitude estimator lagging the true height)
%   fwd-lag    a first-order lag tau on u before the osc (thrust / motor lag)
%   meas-delay a pure delay d on the seen height, whole 5 ms plant steps, linear interpolation
%              between two steps so d is continuous
%   par-mode   a second resonant mode in parallel, v = osc(u) + K2 w2^2/(s^2 + 2 zeta2 w2 s + w2^2) u
%              (two closed-loop pairs at k_p 3.2 and a faster ring in its small tail suggest a
%              second, weakly excited and lightly damped mode that the loop barely moves)
%   osc-zero   the speed through a zero, h' = v + c v' (inner-loop:osc,zero: the onboard PI
%              speed loop's zero; the real drone starts climbing faster after a step than osc)
%   par-mode-zero  par-mode with both speeds through the same zero
% CANDIDATES='[1 6 7]' in the environment runs only those rows of the table below.
% Same procedure as inner_loop_acceleration_limit.m: the CLI's auto windows (14.8 s to 0.2 s
% before the landing), the P loop at Ts = 0.065 s with ZOH, |u| <= 1, the controller's
% measurement held on stale navdata, 5 ms plant steps (the same semi-implicit Euler steps, here
% composed into one exact 13-step map per controller period since every candidate is linear),
% each flight's offset by least squares and its residuals weighted by its step. Each candidate
% is fitted jointly from several starts of its new parameters, then leave-one-flight-out from
% each distinct joint minimum (the lowest training cost kept). The closed-loop pairs are the
% eigenvalues of the linearised discrete loop (no stale samples) at k_p 2.4 and 3.2.
%
% usage (from the project root, flights exported once as for emulator_second_step_sensitivity.m):
%   octave --no-gui --quiet bench/octave/inner_loop_extra_dynamics.m /tmp/flights
1;

function x = oscStep(x, u, p)
  % one 5 ms step of inner-loop:osc on x = [h v a ...], p = [K wn zeta ...]
  dt = 0.005;
  x(3) = x(3) + dt * (p(2)^2 * (p(1) * u - x(2)) - 2 * p(3) * p(2) * x(3));
  x(2) = x(2) + dt * x(3);
  x(1) = x(1) + dt * x(2);
end

function x = measLagStep(x, u, p)
  % x(4) the lagged height, exact first-order step so any tau is stable
  x = oscStep(x, u, p);
  x(4) = x(4) + (1 - exp(-0.005 / p(4))) * (x(1) - x(4));
end

function x = fwdLagStep(x, u, p)
  % x(4) the lagged command driving the osc
  x(4) = x(4) + (1 - exp(-0.005 / p(4))) * (u - x(4));
  x = oscStep(x, x(4), p);
end

function x = delayStep(x, u, p)
  % x(3 + j) = the height j plant steps ago
  x(5:end) = x(4:end - 1);
  x(4) = x(1);
  x = oscStep(x, u, p);
end

function x = parallelModeStep(x, u, p)
  % x(4:5) the second mode's speed and its rate, p(4:6) = [K2 w2 zeta2]
  dt = 0.005;
  x(5) = x(5) + dt * (p(5)^2 * (p(4) * u - x(4)) - 2 * p(6) * p(5) * x(5));
  x(4) = x(4) + dt * x(5);
  x = oscStep(x, u, p);
  x(1) = x(1) + dt * x(4);
end

function x = oscZeroStep(x, u, p)
  % inner-loop:osc,zero: the speed through (1 + c s), h' = v + c v', p(4) = c
  dt = 0.005;
  x(3) = x(3) + dt * (p(2)^2 * (p(1) * u - x(2)) - 2 * p(3) * p(2) * x(3));
  x(2) = x(2) + dt * x(3);
  x(1) = x(1) + dt * (x(2) + p(4) * x(3));
end

function x = parallelModeZeroStep(x, u, p)
  % the parallel mode with both speeds through (1 + c s), p(7) = c
  dt = 0.005;
  x(5) = x(5) + dt * (p(5)^2 * (p(4) * u - x(4)) - 2 * p(6) * p(5) * x(5));
  x(4) = x(4) + dt * x(5);
  x(3) = x(3) + dt * (p(2)^2 * (p(1) * u - x(2)) - 2 * p(3) * p(2) * x(3));
  x(2) = x(2) + dt * x(3);
  x(1) = x(1) + dt * (x(2) + x(4) + p(7) * (x(3) + x(5)));
end

function [step, n, seen] = plant(name, p)
  % the 5 ms step, the state size and the row giving the height the controller sees
  switch name
    case 'osc'
      step = @(x, u) oscStep(x, u, p); n = 3; seen = [1 0 0];
    case 'meas-lag'
      step = @(x, u) measLagStep(x, u, p); n = 4; seen = [0 0 0 1];
    case 'fwd-lag'
      step = @(x, u) fwdLagStep(x, u, p); n = 4; seen = [1 0 0 0];
    case 'meas-delay'
      d = min(p(4), 0.4) / 0.005;
      steps = floor(d);
      n = 4 + steps;
      step = @(x, u) delayStep(x, u, p);
      ago = zeros(1, steps + 2);         % weight on the height 0, 1, ... steps ago
      ago(steps + 1) = 1 - (d - steps);
      ago(steps + 2) = d - steps;
      seen = [ago(1) 0 0 ago(2:end)];
    case 'par-mode'
      step = @(x, u) parallelModeStep(x, u, p); n = 5; seen = [1 0 0 0 0];
    case 'osc-zero'
      step = @(x, u) oscZeroStep(x, u, p); n = 3; seen = [1 0 0];
    case 'par-mode-zero'
      step = @(x, u) parallelModeZeroStep(x, u, p); n = 5; seen = [1 0 0 0 0];
  end
end

function [M, N, seen] = controllerPeriod(name, p)
  % x(k + 1) = M x(k) + N u(k) over the 13 plant steps of one controller period
  [step, n, seen] = plant(name, p);
  F = zeros(n);
  for j = 1:n
    F(:, j) = step(double((1:n)' == j), 0);
  end
  G = step(zeros(n, 1), 1);
  M = eye(n); N = zeros(n, 1);
  for j = 1:13
    M = F * M; N = F * N + G;
  end
end

function hs = simulate(name, p, kp, r, stale)
  % from rest; the height the controller sees, held on stale samples, as the recording shows it
  [M, N, seen] = controllerPeriod(name, p);
  x = zeros(size(M, 1), 1); h = 0;
  hs = zeros(numel(r), 1);
  for k = 1:numel(r)
    if ~stale(k)
      h = seen * x;
    end
    hs(k) = h;
    x = M * x + N * max(-1, min(1, kp * (r(k) - h)));
  end
end

function [r, fits] = residuals(name, p, windows, which)
  [r, fits] = weightedResiduals(@(w) simulate(name, p, w.kp, w.r, w.stale), windows, which);
end

function text = pairs(name, p, kp)
  % the closed-loop oscillatory pairs below 12 rad/s, slowest decay first, as "w/decay"
  [M, N, seen] = controllerPeriod(name, p);
  s = log(eig(M - kp * N * seen)) / 0.065;
  s = s(imag(s) > 1e-6 & imag(s) < 12);
  [~, order] = sort(-real(s));
  text = strjoin(arrayfun(@(z) sprintf('%.3f/%.2f', imag(z), -real(z)), s(order).', ...
                          'UniformOutput', false), ' ');
end

source(fullfile(fileparts(mfilename('fullpath')), 'inner_loop_fitting.m'));
windows = courseWindows(argv(){1});

% each candidate: the parameters from q (log for positive ones), their labels, and the starts
% (the osc part from the earlier fit, the new parameters over a grid)
osc0 = log([0.725 3.284 0.544])';
taus = log([0.02 0.05 0.1 0.2]);
[K2, w2, z2] = ndgrid([-0.1 0.1], log([2.5 3 3.5]), log([0.05 0.15]));
candidates = {
  'osc', @(q) exp(q'), 'K wn zeta', osc0
  'meas-lag', @(q) exp(q'), 'K wn zeta tau', [repmat(osc0, 1, 4); taus]
  'fwd-lag', @(q) exp(q'), 'K wn zeta tau', [repmat(osc0, 1, 4); taus]
  'meas-delay', @(q) exp(q'), 'K wn zeta d', [repmat(osc0, 1, 4); taus]
  'par-mode', @(q) [exp(q(1:3)') q(4) exp(q(5:6)')], 'K wn zeta K2 w2 zeta2', ...
      [repmat(osc0, 1, numel(K2)); K2(:)'; w2(:)'; z2(:)']
  'osc-zero', @(q) [exp(q(1:3)') q(4)], 'K wn zeta c', [repmat(osc0, 1, 3); [0 0.05 0.1]]
  'par-mode-zero', @(q) [exp(q(1:3)') q(4) exp(q(5:6)') q(7)], 'K wn zeta K2 w2 zeta2 c', ...
      [repmat(osc0, 1, 2 * numel(K2)); repmat([K2(:)'; w2(:)'; z2(:)'], 1, 2); ...
       kron([0 0.05], ones(1, numel(K2)))]};
only = str2num(getenv('CANDIDATES'));
if isempty(only)
  only = 1:rows(candidates);
end
for c = only
  [name, model, labels, starts] = candidates{c, :};
  tic;
  [minima, costs] = distinctMinima(columnwise(@(q) residuals(name, model(q), windows, 1:4)), starts);
  printf('%s (%s), %d start(s), %d distinct joint minimum/minima:\n', name, labels, ...
         columns(starts), columns(minima));
  for j = 1:columns(minima)
    [~, fits] = residuals(name, model(minima(:, j)), windows, 1:4);
    printf('    %s; cost %.5g; joint fit %s%%\n', sprintf('%.4g ', model(minima(:, j))), ...
           costs(j), sprintf('%.2f ', fits));
  end
  p = model(minima(:, 1));
  printf('    closed-loop pairs [rad/s / decay 1/s] k_p 2.4: %s; k_p 3.2: %s\n', ...
         pairs(name, p, 2.4), pairs(name, p, 3.2));
  heldOut = zeros(1, 4);
  for i = 1:4
    qi = bestFit(columnwise(@(q) residuals(name, model(q), windows, setdiff(1:4, i))), minima);
    [~, heldOut(i)] = residuals(name, model(qi), windows, i);
  end
  printf('    held out (k_p 0.5 1.0 2.4 3.2): %s%% (%.0f s)\n', sprintf('%.2f ', heldOut), toc);
end
