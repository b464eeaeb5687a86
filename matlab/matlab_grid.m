% MATLAB_GRID  Hypothesis matlab_grid of the lg-avc ledger (figures/hypotheses.csv).
%   Tables 6.1 and 6.2 were read off Bode plots drawn on logspace(0, 2, 200) rad/s:
%   each printed number is the plotted extremum of the model as printed (Table 4.1,
%   eq. 4.13 and A.6), to the four digits of a data tip. This script prints Table 6.1
%   and the frequencies of Table 6.2, one line per cell: "<ledger key> <value>".
%   Run it from the project root or from this folder, in MATLAB (Control System
%   Toolbox) or GNU Octave (pkg load control).
addpath(fileparts(mfilename('fullpath')));
w = logspace(0, 2, 200);                     % rad/s
names = {'3bm', '5bm', '3bc'};
M1 = 10; M2 = 25;                            % kg, Table 4.1
k1 = [101.17, 249.82, 101.17];               % N/m, Table 4.1 as printed
k2 = [266.16, 657.98, 266.16];
k3 = [165.29, 408.16, 165.29];
c = [3.26, 5.113, 3.26];                     % N s/m
F = [75, 87.5, 212.5];                       % N, F1 = F2
for i = 1:3
  before = ss([0, 1; -k3(i)/M2, 0], [0; F(i)/M2], [1, 0], 0);    % eq. A.6, A.7
  [wf, db] = sampled_features(before, w);
  fprintf('table_6_1.%s.pole_frequency %.10g\n', names{i}, wf(1));
  fprintf('table_6_1.%s.pole_magnitude %.10g\n', names{i}, db(1));
  after = avc_z22(M1, M2, k1(i), k2(i), k3(i), c(i)*[1, -1; -1, 1], F(i));  % eq. 4.13
  wf = sampled_features(after, w);
  fprintf('table_6_2.%s.lm_pole_frequency %.10g\n', names{i}, wf(1));
  fprintf('table_6_2.%s.lg_zero_frequency %.10g\n', names{i}, wf(2));
  fprintf('table_6_2.%s.lg_pole_frequency %.10g\n', names{i}, wf(3));
end
