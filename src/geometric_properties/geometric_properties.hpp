// Module: geometric properties (behaviour-hiding module, see module-guide/MG.md).
// Secret: the cross-section formulas.
//
// Section axes: the beam axis is X; the cross-section lies in the (y, z) plane with its
// centroid at the origin. I_y = ∫ z² dA is the second moment about the y axis (bending in the
// X–z plane, deflection along z), I_z = ∫ y² dA the one about the z axis (deflection along y).
// For a rectangle of `width` along y and `thickness` along z, I_y = width·thickness³/12 is the
// bending stiffness in the thin direction: the I of the planar beam of Ch. 2–5 (a strip bending
// through its thickness; EI = E·I_y). Ch. 6 uses both (Fig. 6.13).
// Units: lengths in m, A in m², I in m⁴. Interface specification: interfaces/geometric_properties.md.
#pragma once

namespace flexb::geo {

/// Cross-section properties.
struct Section {
  double A;    ///< area, m²
  double I_y;  ///< second moment of area about y (∫ z² dA), m⁴
  double I_z;  ///< second moment of area about z (∫ y² dA), m⁴
};

/// Solid rectangle, width along y, thickness along z: A = b t, I_y = b t³/12, I_z = t b³/12.
/// Pre: width, thickness finite > 0.
[[nodiscard]] Section rectangle(double width, double thickness);

/// Solid circle of diameter D: A = πD²/4, I_y = I_z = πD⁴/64. Pre: diameter finite > 0.
[[nodiscard]] Section solid_circle(double diameter);

/// Circular tube: A = π(D² − d²)/4, I_y = I_z = π(D⁴ − d⁴)/64.
/// Pre: outer_diameter finite > 0; inner_diameter finite, 0 ≤ d < D (d = 0: solid circle).
[[nodiscard]] Section hollow_circle(double outer_diameter, double inner_diameter);

/// Rectangular tube of outer width b (along y), outer height h (along z) and uniform wall s:
/// A = b h − (b − 2s)(h − 2s), I_y = (b h³ − (b − 2s)(h − 2s)³)/12,
/// I_z = (h b³ − (h − 2s)(b − 2s)³)/12. Pre: width, height, wall finite > 0, 2·wall < min(b, h).
[[nodiscard]] Section hollow_rectangle(double width, double height, double wall);

}  // namespace flexb::geo
