% MATLAB_GRID  Hypothesis matlab_grid of the lg-avc ledger (figures/hypotheses.csv).
%   Tables 6.1 and 6.2 were read off Bode plots drawn on logspace(0, 2, 200) rad/s:
%   each printed number is the plotted extremum of the model as printed (Table 4.1,
%   eq. 4.13 and A.6), to the four digits of a data tip. This script prints Table 6.1
%   and the frequencies of Table 6.2, one line per cell: "<ledger key> <value>".
%   Run it from the project root or from this folder, in MATLAB (Control System
%   Toolbox) or GNU Octave (pkg load control).
addpath(fileparts(mfilename('fullpath')));
w = logspace(0, 2, 200);                     % rad/s
p = table_4_1();                             % Table 4.1 as printed
for i = 1:3
  before = ss([0, 1; -p.k3(i)/p.M2, 0], [0; p.F(i)/p.M2], [1, 0], 0);    % eq. A.6, A.7
  [wf, db] = sampled_features(before, w);
  fprintf('table_6_1.%s.pole_frequency %.10g\n', p.names{i}, wf(1));
  fprintf('table_6_1.%s.pole_magnitude %.10g\n', p.names{i}, db(1));
  C = p.c(i)*[1, -1; -1, 1];                                             % eq. 4.5
  wf = sampled_features(avc_z22(p.M1, p.M2, p.k1(i), p.k2(i), p.k3(i), C, p.F(i)), w);
  fprintf('table_6_2.%s.lm_pole_frequency %.10g\n', p.names{i}, wf(1));
  fprintf('table_6_2.%s.lg_zero_frequency %.10g\n', p.names{i}, wf(2));
  fprintf('table_6_2.%s.lg_pole_frequency %.10g\n', p.names{i}, wf(3));
end
