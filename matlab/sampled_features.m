function [wf, db] = sampled_features(sys, w)
% SAMPLED_FEATURES  The extrema of |sys| that a Bode plot on the grid w (rad/s) shows.
%   [wf, db] = sampled_features(sys, w) returns the frequency (rad/s) and magnitude
%   (dB) of the grid point a data tip would snap to: for one resonance its peak; for
%   two resonances and a zero, the first peak (LM), the dip (LG zero) and the second
%   peak (LG). Each feature is looked for in its own band, split at the geometric
%   means of neighbouring |pole| and |zero|.
[mag, ~] = bode(sys, w);
mag = mag(:);
w = w(:);
p = pole(sys);
wp = sort(abs(p(imag(p) > 0)));
if numel(wp) == 1
  bands = [wp/4, 4*wp];
  kinds = 1;
else
  z = zero(sys);
  wz = min(abs(z(imag(z) > 0)));
  s1 = sqrt(wp(1)*wz);
  s2 = sqrt(wz*wp(2));
  bands = [wp(1)/4, s1; s1, s2; s2, 4*wp(2)];
  kinds = [1, -1, 1];                       % peak, dip, peak
end
wf = zeros(1, numel(kinds));
db = zeros(1, numel(kinds));
for j = 1:numel(kinds)
  in = find(w >= bands(j, 1) & w <= bands(j, 2));
  [~, k] = max(kinds(j)*mag(in));
  wf(j) = w(in(k));
  db(j) = 20*log10(mag(in(k)));
end
end
