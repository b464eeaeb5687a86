"""The core: parameter tables and their validation, the 2-DOF AVC model (eq. 4.1-4.17,
Appendix A), its modes (eq. 4.18-4.45) and the frequency tools (grids, responses, the
resonance-resolving grid, dB)."""
