% TABLE_6_2_MODEL  Hypothesis table_6_2_model of the lg-avc ledger (figures/hypotheses.csv).
%   The model behind Table 6.2 had k2 = k1 + k3, no c z1'/M2 term in the LG row of
%   the state matrix (eq. 4.13), and c = 2 (0.02) sqrt(k2 M2) rounded to 3 digits,
%   read on the grid of hypothesis matlab_grid, logspace(0, 2, 200) rad/s. This script
%   prints Table 6.2, one line per cell: "<ledger key> <value>".
%   Run it from the project root or from this folder, in MATLAB (Control System
%   Toolbox) or GNU Octave (pkg load control).
addpath(fileparts(mfilename('fullpath')));
w = logspace(0, 2, 200);                     % rad/s
p = table_4_1();                             % Table 4.1 as printed
cells = {'lm_pole', 'lg_zero', 'lg_pole'};
for i = 1:3
  k2 = p.k1(i) + p.k3(i);                    % "k1 and k3 in parallel" (section 4.1.1)
  x = 2*0.02*sqrt(k2*p.M2);                  % c = 2 zeta sqrt(k2 M2), zeta = 2 %
  d = 2 - floor(log10(x));
  c = round(x*10^d)/10^d;                    % to 3 significant digits
  C = c*[1, -1; 0, 1];                       % the c z1'/M2 term left out of A
  [wf, db] = sampled_features(avc_z22(p.M1, p.M2, p.k1(i), k2, p.k3(i), C, p.F(i)), w);
  for j = 1:3
    fprintf('table_6_2.%s.%s_frequency %.10g\n', p.names{i}, cells{j}, wf(j));
    fprintf('table_6_2.%s.%s_magnitude %.10g\n', p.names{i}, cells{j}, db(j));
  end
end
