function sys = avc_z22(M1, M2, k1, k2, k3, C, F2)
% AVC_Z22  LG displacement z2 per unit input F2 after AVC (eq. 4.10-4.17 of the thesis).
%   sys = avc_z22(M1, M2, k1, k2, k3, C, F2) builds the state space of eq. 4.13 with
%   states [z1 z1' z2 z2'], the damping matrix C (2 x 2, N s/m; eq. 4.5 has
%   c*[1 -1; -1 1]) and the force amplitude F2 in the input matrix (the thesis's
%   scaling: a unit input is the Table 4.1 force), output z2.
K = [k1 + k2, -k2; -k2, k2 + k3];
A = [0, 1, 0, 0;
     -K(1,1)/M1, -C(1,1)/M1, -K(1,2)/M1, -C(1,2)/M1;
     0, 0, 0, 1;
     -K(2,1)/M2, -C(2,1)/M2, -K(2,2)/M2, -C(2,2)/M2];
sys = ss(A, [0; 0; 0; F2/M2], [0, 0, 1, 0], 0);
end
