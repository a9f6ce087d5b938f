% Issue 24's research on k_p 3.2, computed outside the workbench: does a SMALL-swing
% nonlinearity beside inner-loop:osc (v'' = wn^2 (K u - v) - 2 zeta wn v', h' = v) give a
% gain-independent plant that predicts the held-out flights better? The k_p 3.2 flight's tail
% (after ~26 s, swings of a few mm) rings faster than its large-swing part, so each candidate
% acts only at small amplitude:
%   v-deadzone the drone's own vertical-speed feedback ignores |v| < v_dz:
%              v'' = wn^2 (K u - dz(v)) - 2 zeta wn v', dz(v) = sign(v) max(0, |v| - v_dz)
%   u-deadzone the command reaching the drone ignores |u| < u_dz: K dz(u) in place of K u, with
%              u_dz signed (u_dz < 0 is the opposite, a preload: sign(u) (|u| + |u_dz|), a
%              relay beside the linear path, so a loop gain that grows at small swings)
%   1mm-height the height the controller sees (and the recording shows) is the true height
%              rounded to the navdata's 1 mm (an int32 in mm), with the true height's unknown
%              sub-mm offset d from the 1 mm grid; d is fixed in each start and kept from the
%              start with the lowest training cost (the cost does not vary smoothly with it)
% and, not a small-swing element but a nonlinearity none of the other scripts tries:
%   asymmetric the drone climbs at K u and descends at a K u (u < 0), a > 0
% Same procedure as inner_loop_extra_dynamics.m and inner_loop_acceleration_limit.m: the CLI's
% auto windows (14.8 s to 0.2 s before the landing), the P loop at Ts = 0.065 s with ZOH,
% |u| <= 1, the controller's measurement held on stale navdata, 5 ms plant steps (the same
% semi-implicit Euler steps; composed into one exact 13-step map per controller period where
% the plant stays linear between two controller samples, stepped one by one for v-deadzone),
% each flight's offset by least squares and its residuals weighted by its step, the same
% Levenberg-Marquardt (here simulating all its Jacobian columns and four of its trial steps in
% one vectorised run: the same iterates). Each candidate is fitted jointly from several starts
% of its new parameter, then leave-one-flight-out from each distinct joint minimum (the lowest
% training cost kept). Then the ringing periods of the k_p 3.2 window: the intervals between
% upward crossings of (h - its mean over 27-31 s), linear interpolation between samples, both
% crossings inside 16-26 s (early) or 26-31.6 s (tail), real flight against the model with the
% joint parameters and with those fitted without k_p 3.2, and the tail's peak-to-peak swing.
%
% usage (from the project root, flights exported once as for emulator_second_step_sensitivity.m):
%   octave --no-gui --quiet bench/octave/inner_loop_small_swing.m /tmp/flights
1;

function [M, N] = oscMap(p)
  % x(k + 1) = M x(k) + N u(k) over the 13 plant steps of one controller period, x = [h v a]
  dt = 0.005;
  step = @(x, u) [x(1) + dt * (x(2) + dt * (x(3) + dt * (p(2)^2 * (p(1) * u - x(2)) ...
                                                       - 2 * p(3) * p(2) * x(3))));
                  x(2) + dt * (x(3) + dt * (p(2)^2 * (p(1) * u - x(2)) - 2 * p(3) * p(2) * x(3)));
                  x(3) + dt * (p(2)^2 * (p(1) * u - x(2)) - 2 * p(3) * p(2) * x(3))];
  F = [step([1; 0; 0], 0) step([0; 1; 0], 0) step([0; 0; 1], 0)];
  G = step([0; 0; 0], 1);
  M = eye(3); N = zeros(3, 1);
  for j = 1:13
    M = F * M; N = F * N + G;
  end
end

function H = simulate(kind, P, W)
  % P: parameter sets as columns [K wn zeta extra]; W: flights stacked as columns (R, S: L x nf,
  % kp: 1 x nf). H(:, (j - 1) nf + i): the height the controller sees (held on stale samples, as
  % the recording shows it) for flight i under set j, from rest.
  m = columns(P); nf = columns(W.R); L = rows(W.R);
  set = kron(1:m, ones(1, nf)); fl = repmat(1:nf, 1, m);
  R = W.R(:, fl); S = W.S(:, fl); kp = W.kp(fl);
  x1 = zeros(1, nf * m); x2 = x1; x3 = x1; seen = x1;
  H = zeros(L, nf * m);
  if strcmp(kind, 'v-deadzone')
    dt = 0.005;
    K = P(1, set); w2 = P(2, set).^2; d2 = 2 * P(3, set) .* P(2, set); vdz = P(4, set);
    for k = 1:L
      upd = ~S(k, :);
      seen(upd) = x1(upd);
      H(k, :) = seen;
      Ku = K .* max(-1, min(1, kp .* (R(k, :) - seen)));
      for j = 1:13
        x3 = x3 + dt * (w2 .* (Ku - sign(x2) .* max(0, abs(x2) - vdz)) - d2 .* x3);
        x2 = x2 + dt * x3;
        x1 = x1 + dt * x2;
      end
    end
    return;
  end
  C = zeros(12, m);                          % the map's entries per set: M(:) then N
  for j = 1:m
    [M, N] = oscMap(P(:, j));
    C(:, j) = [M(:); N];
  end
  C = C(:, set);
  q = 0.001;
  for k = 1:L
    upd = ~S(k, :);
    switch kind
      case '1mm-height'
        seen(upd) = q * round((x1(upd) + P(4, set(upd))) / q);
      otherwise
        seen(upd) = x1(upd);
    end
    H(k, :) = seen;
    u = max(-1, min(1, kp .* (R(k, :) - seen)));
    if strcmp(kind, 'u-deadzone')
      u = sign(u) .* max(0, abs(u) - P(4, set));
    elseif strcmp(kind, 'asymmetric')
      u = u .* (1 + (P(4, set) - 1) .* (u < 0));  % K u climbing, a K u descending
    end
    y1 = C(1, :) .* x1 + C(4, :) .* x2 + C(7, :) .* x3 + C(10, :) .* u;
    y2 = C(2, :) .* x1 + C(5, :) .* x2 + C(8, :) .* x3 + C(11, :) .* u;
    x3 = C(3, :) .* x1 + C(6, :) .* x2 + C(9, :) .* x3 + C(12, :) .* u;
    x1 = y1; x2 = y2;
  end
end

function W = stack(windows, which)
  L = max(cellfun(@(w) numel(w.y), windows(which)));
  W.R = zeros(L, numel(which)); W.S = true(L, numel(which)); W.kp = zeros(1, numel(which));
  for j = 1:numel(which)
    w = windows{which(j)};
    n = numel(w.y);
    W.R(:, j) = [w.r(:); repmat(w.r(end), L - n, 1)];
    W.S(1:n, j) = w.stale;
    W.kp(j) = w.kp;
  end
end

function [r, fits] = residuals(kind, P, windows, which)
  % residual columns (one per parameter set) and the fits [%] of the flights in which
  H = simulate(kind, P, stack(windows, which));
  nf = numel(which); m = columns(P);
  r = []; fits = zeros(nf, m);
  for j = 1:nf
    w = windows{which(j)};
    use = ~w.stale;
    y = w.y(use);
    e = H(find(use), (0:m - 1) * nf + j) - y;
    e = e - mean(e, 1);
    fits(j, :) = 100 * (1 - sqrt(sum(e.^2, 1)) / norm(y - mean(y)));
    r = [r; e / (w.step * sqrt(rows(e)))];
  end
end

function p = periods(t, h, from, to)
  % intervals between upward crossings of h - mean(h over 27-31 s), both inside [from, to]
  c = h - mean(h(t >= 27 & t <= 31));
  k = find(c(1:end - 1) < 0 & c(2:end) >= 0);
  tc = t(k) - c(k) .* (t(k + 1) - t(k)) ./ (c(k + 1) - c(k));
  tc = tc(tc >= from & tc <= to);
  p = diff(tc)';
end

function text = periodText(t, h)
  % the periods, and the tail's peak-to-peak swing
  tail = h(t >= 26 & t <= 31.6);
  text = sprintf('early %s| tail %s(swing %.1f mm)', sprintf('%.2f ', periods(t, h, 16, 26)), ...
                 sprintf('%.2f ', periods(t, h, 26, 31.6)), 1000 * (max(tail) - min(tail)));
end

clock0 = tic;
source(fullfile(fileparts(mfilename('fullpath')), 'inner_loop_fitting.m'));
windows = courseWindows(argv(){1});
w4 = windows{4};
printf('real k_p 3.2 periods [s]: %s\n', periodText(w4.t, w4.y));

% each candidate: its label, the simulation, the parameters from q (log for positive ones),
% their labels, the starts (the osc part from the earlier fit, the new parameter over a grid),
% which parameters the fit moves and the relative finite-difference step of the Jacobian (the
% cost of 1mm-height is a staircase in K wn zeta: at 1e-6 its Jacobian is zero, at 1e-3 the
% leave-one-out fits stop near their start; 1e-2 moves h by ~1 mm, the rounding's scale;
% FD_1MM=... in the environment overrides it)
osc0 = log([0.725 3.284 0.544])';
vdz = [0.002 0.005 0.01 0.02];
udz = [0.002 0.005 0.01 0.02];
offsets = [-0.375 -0.125 0.125 0.375] * 1e-3;
fd = str2double(getenv('FD_1MM'));
if isnan(fd)
  fd = 1e-2;
end
candidates = {
  'osc', 'osc', @(q) [exp(q); zeros(1, columns(q))], 'K wn zeta', osc0, [1 1 1], 1e-6
  'v-deadzone', 'v-deadzone', @(q) exp(q), 'K wn zeta v_dz', ...
      [repmat(osc0, 1, 4); log(vdz)], [1 1 1 1], 1e-6
  'u-deadzone', 'u-deadzone', @(q) [exp(q(1:3, :)); q(4, :)], 'K wn zeta u_dz', ...
      [repmat(osc0, 1, 8); [udz -udz]], [1 1 1 1], 1e-6
  '1mm-height', '1mm-height', @(q) [exp(q(1:3, :)); q(4, :)], 'K wn zeta d', ...
      [repmat(osc0, 1, 4); offsets], [1 1 1 0], fd
  'asymmetric', 'asymmetric', @(q) exp(q), 'K wn zeta a', ...
      [repmat(osc0, 1, 3); log([0.8 1 1.25])], [1 1 1 1], 1e-6};
% what the mechanisms do where the free fit does not go: the new parameter held at each value
% (K wn zeta fitted), one probe per value, same joint and leave-one-out procedure
for v = vdz
  candidates(end + 1, :) = {sprintf('v-deadzone held at %g', v), 'v-deadzone', @(q) exp(q), ...
                            'K wn zeta v_dz', [osc0; log(v)], [1 1 1 0], 1e-6};
end
for u = -[0.002 0.005 0.01]
  candidates(end + 1, :) = {sprintf('u-deadzone held at %g (preload)', u), 'u-deadzone', ...
                            @(q) [exp(q(1:3, :)); q(4, :)], 'K wn zeta u_dz', [osc0; u], ...
                            [1 1 1 0], 1e-6};
end
only = str2num(getenv('CANDIDATES'));
if isempty(only)
  only = 1:rows(candidates);
end
for c = only
  [label, kind, model, labels, starts, free, fd] = candidates{c, :};
  tic;
  fun = @(Q, which) residuals(kind, model(Q), windows, which);
  [minima, costs] = distinctMinima(@(Q) fun(Q, 1:4), starts, free, fd);
  printf('%s (%s), %d start(s), %d distinct joint minimum/minima:\n', label, labels, ...
         columns(starts), columns(minima));
  for j = 1:columns(minima)
    [~, fits] = fun(minima(:, j), 1:4);
    printf('    %s; cost %.5g; joint fit %s%%\n', sprintf('%.4g ', model(minima(:, j))), ...
           costs(j), sprintf('%.2f ', fits));
  end
  heldOut = zeros(1, 4);
  for i = 1:4
    qi = bestFit(@(Q) fun(Q, setdiff(1:4, i)), minima, free, fd);
    [~, heldOut(i)] = fun(qi, i);
    if i == 4
      p4 = model(qi);
    end
  end
  printf('    held out (k_p 0.5 1.0 2.4 3.2): %s%% (%.0f s)\n', sprintf('%.2f ', heldOut), toc);
  printf('    fitted without k_p 3.2: %s\n', sprintf('%.4g ', p4));
  joint = simulate(kind, model(minima(:, 1)), stack(windows, 4));
  without = simulate(kind, p4, stack(windows, 4));
  n = numel(w4.y);
  printf('    k_p 3.2 periods [s], joint: %s\n', periodText(w4.t, joint(1:n)));
  printf('    k_p 3.2 periods [s], without k_p 3.2: %s\n', periodText(w4.t, without(1:n)));
end
printf('total %.0f s\n', toc(clock0));
