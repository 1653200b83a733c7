// Module: Rayleigh damping (behaviour-hiding, see module-guide/MG.md).
// Secret: how the coefficients of the proportional damping matrix C_p = α_c M + β_c K (4.1),
// (4.2) follow from two modal damping ratios and two natural frequencies, and Yuh–Young's
// length-dependent ratios (5.13).
//
// A mode of C_p-damped M, K has the ratio ξ(ω) = α_c/(2ω) + β_c ω/2; requiring ξ(ω1) = ξ1 and
// ξ(ω2) = ξ2 gives
//   β_c = 2 (ξ2 ω2 − ξ1 ω1)/(ω2² − ω1²),   α_c = 2 ω1 ω2 (ξ1 ω2 − ξ2 ω1)/(ω2² − ω1²).
#pragma once

namespace flexb::damp {

/// α_c in 1/s (multiplies M), β_c in s (multiplies K).
struct RayleighCoefficients {
  double alpha = 0.0;
  double beta = 0.0;
};

/// Two modal damping ratios (dimensionless).
struct DampingRatios {
  double xi1 = 0.0;
  double xi2 = 0.0;
};

/// Yuh–Young's experimental constants of (5.13): ξ_i = c_i/(4 L² ω_i), c_i in m²/s.
/// (Model data of the damping law, Yuh and Young 1991 as quoted in Sec. 5.2.2.)
inline constexpr double kYuhYoungC1 = 0.4874;
inline constexpr double kYuhYoungC2 = 3.124;

/// α_c, β_c with ξ(ω1) = ξ1 and ξ(ω2) = ξ2.
/// Pre: ξ1, ξ2 finite ≥ 0; 0 < ω1 < ω2 finite, in rad/s (InvalidArgument).
[[nodiscard]] RayleighCoefficients rayleigh_coefficients(double xi1, double xi2, double omega1,
                                                         double omega2);

/// Yuh–Young's ratios (5.13) at length L (m) with the current first two natural frequencies
/// ω1, ω2 (rad/s) of the stationary cantilever of length L.
/// Pre: L, ω1, ω2 finite > 0 (InvalidArgument).
[[nodiscard]] DampingRatios yuh_young_ratios(double L, double omega1, double omega2);

}  // namespace flexb::damp
