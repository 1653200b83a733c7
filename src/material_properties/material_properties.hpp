// Module: material properties (behaviour-hiding module, see module-guide/MG.md).
// Secret: the named materials' data and its source.
//
// Named materials (SI units): typical handbook values, here the design values of the
// Eurocodes, one consistent and citable source for both:
//   "aluminium": E = 70 GPa,  ρ = 2700 kg/m³ — EN 1999-1-1:2007 (Eurocode 9), §3.2.5 (material
//                constants of structural aluminium alloys: E = 70 000 N/mm², ρ = 2700 kg/m³).
//   "steel":     E = 210 GPa, ρ = 7850 kg/m³ — E from EN 1993-1-1:2005 (Eurocode 3), §3.2.6
//                (E = 210 000 N/mm²); ρ the customary density of structural carbon steel
//                (EN 1991-1-1:2002, Table A.4, lists its unit weight as 77.0–78.5 kN/m³).
// The thesis gives no values for its aluminium beams (Fig. 4.21 and 6.13 are missing); its only
// steel data, Table 6.1 (E = 207 GPa, ρ = 7825 kg/m³, Tzou's link), describe one specimen and
// are entered as a user-defined material where needed.
// Interface specification: interfaces/material_properties.md.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace flexb::mat {

/// An isotropic linear-elastic material.
struct Material {
  double E;        ///< Young's modulus, Pa (> 0)
  double density;  ///< mass density ρ, kg/m³ (> 0)
  std::string name;  ///< "aluminium", "steel", or "user-defined"
};

/// The built-in names, in the order error messages list them: {"aluminium", "steel"}.
[[nodiscard]] std::span<const std::string_view> known_material_names();

/// The named material. Throws InvalidArgument for an unknown name, listing the known names.
[[nodiscard]] Material named_material(std::string_view name);

/// A user-defined material (name "user-defined"). Pre: E, density finite > 0.
[[nodiscard]] Material make_material(double E, double density);

}  // namespace flexb::mat
