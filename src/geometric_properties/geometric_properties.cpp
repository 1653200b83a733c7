#include "geometric_properties/geometric_properties.hpp"

#include "contracts/contracts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace flexb::geo {

namespace {

/// The outer b × h rectangle minus the inner (b − 2s) × (h − 2s) one (s = 0: solid).
Section rectangle_minus_hole(const double b, const double h, const double s) {
  const double bi = b - 2.0 * s;
  const double hi = h - 2.0 * s;
  FLEXB_ASSERT(bi >= 0.0 && hi >= 0.0);
  return {b * h - bi * hi, (b * h * h * h - bi * hi * hi * hi) / 12.0,
          (h * b * b * b - hi * bi * bi * bi) / 12.0};
}

/// The circle of diameter D minus the concentric one of diameter d.
Section circle_minus_hole(const double D, const double d) {
  constexpr double pi = std::numbers::pi;
  const double D2 = D * D;
  const double d2 = d * d;
  // D² − d² and D⁴ − d⁴ = (D² − d²)(D² + d²): the difference formed once, without cancellation
  // of the fourth powers.
  const double diff = (D - d) * (D + d);
  const double I = pi / 64.0 * diff * (D2 + d2);
  return {pi / 4.0 * diff, I, I};
}

}  // namespace

Section rectangle(const double width, const double thickness) {
  require_positive("rectangle", "width", width, "m");
  require_positive("rectangle", "thickness", thickness, "m");
  return {width * thickness, width * thickness * thickness * thickness / 12.0,
          thickness * width * width * width / 12.0};
}

Section solid_circle(const double diameter) {
  require_positive("solid_circle", "diameter", diameter, "m");
  return circle_minus_hole(diameter, 0.0);
}

Section hollow_circle(const double outer_diameter, const double inner_diameter) {
  require_positive("hollow_circle", "outer_diameter", outer_diameter, "m");
  require(std::isfinite(inner_diameter) && inner_diameter >= 0.0 &&
              inner_diameter < outer_diameter,
          "hollow_circle", "inner_diameter", inner_diameter,
          "a finite value in [0, outer_diameter = " + format_value(outer_diameter) + ") m");
  return circle_minus_hole(outer_diameter, inner_diameter);
}

Section hollow_rectangle(const double width, const double height, const double wall) {
  require_positive("hollow_rectangle", "width", width, "m");
  require_positive("hollow_rectangle", "height", height, "m");
  const double limit = 0.5 * std::min(width, height);
  require(std::isfinite(wall) && wall > 0.0 && wall < limit, "hollow_rectangle", "wall", wall,
          "a finite value in (0, min(width, height)/2 = " + format_value(limit) + ") m");
  return rectangle_minus_hole(width, height, wall);
}

}  // namespace flexb::geo
