#include "payload_properties/payload_properties.hpp"

#include "contracts/contracts.hpp"

namespace flexb::pay {

double tip_mass(const double mass) {
  require_non_negative("tip_mass", "mass", mass, "kg");
  return mass;
}

double tip_mass_from_ratio(const double ratio, const double rho_A, const double L0) {
  require_non_negative("tip_mass_from_ratio", "ratio", ratio);
  require_positive("tip_mass_from_ratio", "rho_A", rho_A, "kg/m");
  require_positive("tip_mass_from_ratio", "L0", L0, "m");
  return ratio * rho_A * L0;
}

double mass_ratio(const double mass, const double rho_A, const double L0) {
  require_non_negative("mass_ratio", "mass", mass, "kg");
  require_positive("mass_ratio", "rho_A", rho_A, "kg/m");
  require_positive("mass_ratio", "L0", L0, "m");
  return mass / (rho_A * L0);
}

}  // namespace flexb::pay
