% Shared by the inner-loop research scripts (inner_loop_acceleration_limit.m,
% inner_loop_extra_dynamics.m, inner_loop_small_swing.m), computed outside the workbench: the
% course's four identification windows (the CLI's auto windows, 14.8 s to 0.2 s before the
% landing, the second step at 15 s), each flight's weighted residuals, Levenberg-Marquardt on
% residual columns, the best fit and the distinct minima over several starts. A script loads them with
%   source(fullfile(fileparts(mfilename('fullpath')), 'inner_loop_fitting.m'));
% STALE=height in the environment takes every repeated height as stale (the controller held
% it), STALE=moving also a height alone repeating while it moves (>= 4 mm over the samples
% around it: every flight repeats its height at 15.405 and 16.185 s with the other channels
% fresh); by default a row is stale when every channel repeats.
1;

function windows = courseWindows(folder)
  % the four flights' windows from the CSV exports in folder: time t, height y from the
  % window's first sample, reference step r, stale navdata rows (every channel but the
  % integrated x_e, y_e equal to the previous row's), k_p and the step's size
  names = {'0_5_1_0', '1_0_0_5', '2_4_0_25', '3_2_0_2'};
  kps = [0.5 1.0 2.4 3.2];
  secondSteps = [1.0 0.5 0.25 0.2];
  windowEnds = [37.435 26.58 27.1 31.715];
  windows = cell(1, 4);
  for i = 1:4
    d = dlmread(fullfile(folder, [names{i} '.csv']), ',', 1, 0);
    if strcmp(getenv('STALE'), 'height')
      stale = [false; diff(d(:, 10)) == 0];   % the height alone repeats the previous sample's
    elseif strcmp(getenv('STALE'), 'moving')
      % also the height alone repeating while it moves (>= 4 mm over the two samples around)
      h = d(:, 10);
      moving = [false; diff(h) == 0] & abs([h(2:end); h(end)] - [h(1); h(1:end - 1)]) >= 0.004;
      stale = [false; all(diff(d(:, [2:6 10])) == 0, 2)] | moving;
    else
      stale = [false; all(diff(d(:, [2:6 10])) == 0, 2)];
    end
    in = d(:, 1) >= 14.8 & d(:, 1) <= windowEnds(i);
    t = d(in, 1); y = d(in, 10); s = stale(in); s(1) = false;
    windows{i} = struct('t', t, 'y', y - y(1), 'r', secondSteps(i) * (t >= 15.0), 'stale', s, ...
                        'kp', kps(i), 'step', secondSteps(i));
  end
end

function [r, fits] = weightedResiduals(simulateOne, windows, which)
  % the flights `which` simulated by simulateOne(window): residuals on fresh samples, each
  % flight's offset removed by least squares and weighted by its step; their fits [%]
  r = [];
  fits = zeros(1, numel(which));
  for j = 1:numel(which)
    w = windows{which(j)};
    use = ~w.stale;
    e = simulateOne(w)(use) - w.y(use);
    e = e - mean(e);
    fits(j) = 100 * (1 - norm(e) / norm(w.y(use) - mean(w.y(use))));
    r = [r; e / (w.step * sqrt(numel(e)))];
  end
end

function F = columnwise(fun)
  % a residual function of one parameter column, applied to each column of Q
  F = @(Q) cell2mat(arrayfun(@(j) fun(Q(:, j)), 1:columns(Q), 'UniformOutput', false));
end

function q = levenbergMarquardt(fun, q, free, fd)
  % fun maps parameter columns to residual columns (columnwise(f) for an f of one column); only
  % the parameters marked free move (default all); fd the relative finite-difference step of the
  % Jacobian (default 1e-6). The trial steps lambda, 4 lambda, ... (up to 1e8) are tried four at
  % a time in one call of fun; the first that lowers the cost is taken.
  q = q(:);
  if nargin < 3
    free = true(size(q));
  end
  if nargin < 4
    fd = 1e-6;
  end
  lambda = 1e-2;
  r = fun(q);
  c = r' * r;
  f = find(free(:));
  for iteration = 1:60
    dQ = repmat(q, 1, numel(f));
    for j = 1:numel(f)
      dQ(f(j), j) += fd * max(1, abs(q(f(j))));
    end
    J = (fun(dQ) - r) ./ (dQ(sub2ind(size(dQ), f', 1:numel(f))) - q(f)');
    H = J' * J + 1e-12 * eye(numel(f));
    g = J' * r;
    while true
      lambdas = lambda * 4.^(0:3);
      lambdas = lambdas([true lambdas(2:end) <= 1e8]);
      Q = repmat(q, 1, numel(lambdas));
      for j = 1:numel(lambdas)
        Q(f, j) = q(f) - (H + lambdas(j) * diag(diag(H))) \ g;
      end
      Rn = fun(Q);
      cn = sum(Rn.^2, 1);
      k = find(cn < c, 1);
      if ~isempty(k)
        qn = Q(:, k); rn = Rn(:, k); cn = cn(k); lambda = lambdas(k);
        break;
      end
      lambda = lambdas(end) * 4;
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

function [q, cost] = bestFit(fun, starts, varargin)
  % the lowest-cost fit over the starting points (columns of starts)
  [minima, costs] = distinctMinima(fun, starts, varargin{:});
  q = minima(:, 1); cost = costs(1);
end

function [minima, costs] = distinctMinima(fun, starts, varargin)
  % the distinct minima (columns) of Levenberg-Marquardt from each start, lowest cost first;
  % varargin: levenbergMarquardt's free and fd
  minima = zeros(rows(starts), 0); costs = [];
  for j = 1:columns(starts)
    q = levenbergMarquardt(fun, starts(:, j), varargin{:});
    r = fun(q);
    if all(abs(costs - r' * r) > 1e-6 * r' * r)
      minima(:, end + 1) = q; costs(end + 1) = r' * r;
    end
  end
  [costs, order] = sort(costs);
  minima = minima(:, order);
end
