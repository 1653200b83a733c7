// Module: payload properties (behaviour-hiding module, see module-guide/MG.md).
// Secret: how a tip mass is specified.
//
// The payload of the planar model is a point mass m̂ at the tip: its translational inertia
// enters m(3,3) of the tip element (4.10) and the k2 of every element (4.11) (Sec. 4.2). The
// thesis specifies it as a fraction of the mass of the protruding part at time zero
// ("a 10% tip mass has a mass equal to 10% of the mass of the beam at time zero", Sec. 5.2.4;
// Table 6.4): m̂ = ratio · ρA · L(0).
// Units: m̂ in kg, ρA in kg/m, L(0) in m; the ratio is dimensionless.
// Interface specification: interfaces/payload_properties.md.
#pragma once

namespace flexb::pay {

/// An absolute tip mass m̂ (kg), checked. Pre: mass finite ≥ 0 (0: no payload).
[[nodiscard]] double tip_mass(double mass);

/// m̂ = ratio · ρA · L0. Pre: ratio finite ≥ 0; rho_A finite > 0 (kg/m); L0 finite > 0 (m).
[[nodiscard]] double tip_mass_from_ratio(double ratio, double rho_A, double L0);

/// The ratio m̂ / (ρA · L0). Pre: mass finite ≥ 0; rho_A, L0 finite > 0.
[[nodiscard]] double mass_ratio(double mass, double rho_A, double L0);

}  // namespace flexb::pay
