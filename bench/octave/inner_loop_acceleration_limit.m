% Issue 24's research on k_p 3.2, computed outside the workbench: does an acceleration limit in
% the drone's vertical-speed loop (v'' = wn^2 (K u - v) - 2 zeta wn v', |v'| <= a_max; a limit
% acts at large swings, so it lengthens the period there, as the k_p 3.2 flight shows) predict
% the held-out flights better than inner-loop:osc? Joint fit and leave-one-flight-out on the
% CLI's auto windows (14.8 s to 0.2 s before the landing), the P loop at Ts = 0.065 s with ZOH,
% |u| <= 1, the controller's measurement held on stale navdata, 5 ms plant steps, each flight's
% offset by least squares and its residuals weighted by its step.
%
% usage (from the project root, flights exported once as for emulator_second_step_sensitivity.m):
%   octave --no-gui --quiet bench/octave/inner_loop_acceleration_limit.m /tmp/flights
1;

function hs = simulate(p, kp, r, stale)
  % p = [K wn zeta a_max], from rest; the controller every 13 plant steps of 5 ms.
  dt = 0.005;
  h = 0; v = 0; a = 0; seen = 0;
  hs = zeros(numel(r), 1);
  for k = 1:numel(r)
    if ~stale(k)
      seen = h;
    end
    hs(k) = seen;
    u = max(-1, min(1, kp * (r(k) - seen)));
    for j = 1:13
      a = max(-p(4), min(p(4), a + dt * (p(2)^2 * (p(1) * u - v) - 2 * p(3) * p(2) * a)));
      v = v + dt * a;
      h = h + dt * v;
    end
  end
end

function [r, fits] = residuals(p, windows, which)
  r = [];
  fits = zeros(1, numel(which));
  for j = 1:numel(which)
    w = windows{which(j)};
    use = ~w.stale;
    e = simulate(p, w.kp, w.r, w.stale)(use) - w.y(use);
    e = e - mean(e);
    fits(j) = 100 * (1 - norm(e) / norm(w.y(use) - mean(w.y(use))));
    r = [r; e / (w.step * sqrt(numel(e)))];
  end
end

function q = levenbergMarquardt(fun, q)
  q = q(:);
  lambda = 1e-2;
  r = fun(q);
  c = r' * r;
  for iteration = 1:60
    J = zeros(numel(r), numel(q));
    for j = 1:numel(q)
      dq = q;
      dq(j) += 1e-6 * max(1, abs(q(j)));
      J(:, j) = (fun(dq) - r) / (dq(j) - q(j));
    end
    H = J' * J + 1e-12 * eye(numel(q));
    while true
      qn = q - (H + lambda * diag(diag(H))) \ (J' * r);
      rn = fun(qn);
      cn = rn' * rn;
      if cn < c
        break;
      end
      lambda *= 4;
      if lambda > 1e8
        return;
      end
    end
    done = abs(c - cn) < 1e-10 * c;
    q = qn; r = rn; c = cn; lambda = max(lambda / 3, 1e-9);
    if done
      break;
    end
  end
end

folder = argv(){1};
names = {'0_5_1_0', '1_0_0_5', '2_4_0_25', '3_2_0_2'};
kps = [0.5 1.0 2.4 3.2];
secondSteps = [1.0 0.5 0.25 0.2];
windowEnds = [37.435 26.58 27.1 31.715];
windows = cell(1, 4);
for i = 1:4
  d = dlmread(fullfile(folder, [names{i} '.csv']), ',', 1, 0);
  stale = [false; all(diff(d(:, [2:6 10])) == 0, 2)];
  in = d(:, 1) >= 14.8 & d(:, 1) <= windowEnds(i);
  t = d(in, 1); y = d(in, 10); s = stale(in); s(1) = false;
  windows{i} = struct('y', y - y(1), 'r', secondSteps(i) * (t >= 15.0), 'stale', s, ...
                      'kp', kps(i), 'step', secondSteps(i));
end

% a_max fixed out of reach (the linear inner-loop:osc), then free from 0.5 m/s^2 (from 1 m/s^2
% up the limit never acts in these windows and the fit cannot move it).
labels = {'inner-loop:osc', 'with the limit'};
for start = [1e3 0.5]
  free = start < 100;
  model = @(q) [exp(q(1:3)') (free * exp(q(end)) + ~free * start)];
  q0 = log([0.725 3.284 0.544 start](1:3 + free));
  q = levenbergMarquardt(@(q) residuals(model(q), windows, 1:4), q0);
  [~, fits] = residuals(model(q), windows, 1:4);
  printf('%s: K %.4f wn %.4f zeta %.4f a_max %.3g; joint fit %s %%\n', ...
         labels{1 + free}, model(q), sprintf('%.2f ', fits));
  heldOut = zeros(1, 4);
  for i = 1:4
    qi = levenbergMarquardt(@(q) residuals(model(q), windows, setdiff(1:4, i)), q);
    [~, heldOut(i)] = residuals(model(qi), windows, i);
  end
  printf('    held out (k_p 0.5 1.0 2.4 3.2): %s %%\n', sprintf('%.2f ', heldOut));
end
