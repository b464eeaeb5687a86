function p = table_4_1()
% TABLE_4_1  The simulation parameters of Table 4.1 as printed, for 3BM, 5BM and 3BC.
%   p = table_4_1() returns a struct: p.names (case names as in the ledger keys),
%   p.M1, p.M2 (kg), and per case p.k1, p.k2, p.k3 (N/m), p.c (N s/m) and p.F (N,
%   F1 = F2, the impact force).
p.names = {'3bm', '5bm', '3bc'};
p.M1 = 10;
p.M2 = 25;
p.k1 = [101.17, 249.82, 101.17];
p.k2 = [266.16, 657.98, 266.16];
p.k3 = [165.29, 408.16, 165.29];
p.c = [3.26, 5.113, 3.26];
p.F = [75, 87.5, 212.5];
end
