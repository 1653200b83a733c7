// Module: Rayleigh damping — implementation.
#include "rayleigh_damping/rayleigh_damping.hpp"

#include "contracts/contracts.hpp"

#include <cmath>

namespace flexb::damp {

RayleighCoefficients rayleigh_coefficients(const double xi1, const double xi2,
                                           const double omega1, const double omega2) {
  constexpr const char* where = "rayleigh_coefficients";
  require(std::isfinite(xi1) && xi1 >= 0.0, where, "xi1", xi1, "a finite value >= 0");
  require(std::isfinite(xi2) && xi2 >= 0.0, where, "xi2", xi2, "a finite value >= 0");
  require(std::isfinite(omega1) && omega1 > 0.0, where, "omega1", omega1,
          "a finite value > 0 rad/s");
  require(std::isfinite(omega2) && omega2 > omega1, where, "omega2", omega2,
          "a finite value > omega1 rad/s");
  const double den = omega2 * omega2 - omega1 * omega1;
  return {2.0 * omega1 * omega2 * (xi1 * omega2 - xi2 * omega1) / den,
          2.0 * (xi2 * omega2 - xi1 * omega1) / den};
}

DampingRatios yuh_young_ratios(const double L, const double omega1, const double omega2) {
  constexpr const char* where = "yuh_young_ratios";
  require(std::isfinite(L) && L > 0.0, where, "L", L, "a finite value > 0 m");
  require(std::isfinite(omega1) && omega1 > 0.0, where, "omega1", omega1,
          "a finite value > 0 rad/s");
  require(std::isfinite(omega2) && omega2 > 0.0, where, "omega2", omega2,
          "a finite value > 0 rad/s");
  const double four_L2 = 4.0 * L * L;
  return {kYuhYoungC1 / (four_L2 * omega1), kYuhYoungC2 / (four_L2 * omega2)};
}

}  // namespace flexb::damp
