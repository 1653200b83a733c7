#include "material_properties/material_properties.hpp"

#include "contracts/contracts.hpp"

#include <array>

namespace flexb::mat {

namespace {

struct NamedMaterial {
  std::string_view name;
  double E;        // Pa
  double density;  // kg/m³
};

// Sources: see the header (EN 1999-1-1 §3.2.5; EN 1993-1-1 §3.2.6 and EN 1991-1-1 Table A.4).
constexpr std::array<NamedMaterial, 2> kMaterials{{
    {"aluminium", 70.0e9, 2700.0},
    {"steel", 210.0e9, 7850.0},
}};

constexpr std::array<std::string_view, kMaterials.size()> kNames{kMaterials[0].name,
                                                                 kMaterials[1].name};

}  // namespace

std::span<const std::string_view> known_material_names() { return kNames; }

Material named_material(const std::string_view name) {
  for (const NamedMaterial& m : kMaterials) {
    if (m.name == name) {
      return {m.E, m.density, std::string(m.name)};
    }
  }
  std::string expected = "one of";
  for (const std::string_view known : kNames) {
    expected += expected.back() == 'f' ? " \"" : ", \"";
    expected += known;
    expected += '"';
  }
  throw InvalidArgument("named_material", "name", "\"" + std::string(name) + "\"", expected);
}

Material make_material(const double E, const double density) {
  require_positive("make_material", "E", E, "Pa");
  require_positive("make_material", "density", density, "kg/m^3");
  return {E, density, "user-defined"};
}

}  // namespace flexb::mat
