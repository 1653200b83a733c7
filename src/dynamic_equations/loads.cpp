// Module: dynamic equations — the load vector (Sec. 4.3).
#include "dynamic_equations/loads.hpp"

#include "contracts/contracts.hpp"

#include <array>
#include <cmath>
#include <functional>

namespace flexb::dyn {

namespace {

void add_at(const db::Model& model, const la::Index unconstrained, const double value,
            la::Vector& F) {
  const la::Index k = model.free_dof(unconstrained);
  if (k >= 0) {
    F(k) += value;
  }
}

void add_field(const db::Model& model, const db::AxialState& s, la::Vector& F) {
  const double a = model.spec().field_y;
  for (int e = 0; e < model.n_elements(); ++e) {
    const double l = model.kinematics(e, s).l;
    require(std::isfinite(l) && l > 0.0, "add_load_vector", "l", l,
            "a finite element length > 0 m");
    const double q = model.properties(e).rho_A * a * l;  // N
    const std::array<double, 4> f{q / 2.0, q * l / 12.0, q / 2.0, -q * l / 12.0};
    const db::Element& el = model.elements()[static_cast<std::size_t>(e)];
    for (std::size_t j = 0; j < 4; ++j) {
      add_at(model, el.dofs[j], f[j], F);
    }
  }
  if (model.effects().tip_mass) {
    add_at(model, model.node_dof(model.tip_node(), 0), model.spec().tip_mass * a, F);
  }
}

/// ∫₀^l Nᵀ f(t, X0 + x) dx of one element by 4-point Gauss–Legendre (Abramowitz & Stegun
/// 25.4.30: nodes ±√((3 ∓ 2√(6/5))/7), weights (18 ± √30)/36 on [−1, 1]).
std::array<double, 4> consistent_load(const std::function<double(double, double)>& f,
                                      const double t, const double X0, const double l) {
  const double r = 2.0 * std::sqrt(6.0 / 5.0);
  const double inner = std::sqrt((3.0 - r) / 7.0);
  const double outer = std::sqrt((3.0 + r) / 7.0);
  const double w_inner = (18.0 + std::sqrt(30.0)) / 36.0;
  const double w_outer = (18.0 - std::sqrt(30.0)) / 36.0;
  const std::array<double, 4> nodes{-outer, -inner, inner, outer};
  const std::array<double, 4> weights{w_outer, w_inner, w_inner, w_outer};
  std::array<double, 4> out{0.0, 0.0, 0.0, 0.0};
  for (std::size_t g = 0; g < 4; ++g) {
    const double xi = 0.5 * (1.0 + nodes[g]);  // x / l
    const double q = f(t, X0 + xi * l) * weights[g] * 0.5 * l;
    const double xi2 = xi * xi;
    const double xi3 = xi2 * xi;
    out[0] += q * (1.0 - 3.0 * xi2 + 2.0 * xi3);  // the Hermite cubics (3.16)
    out[1] += q * l * (xi - 2.0 * xi2 + xi3);
    out[2] += q * (3.0 * xi2 - 2.0 * xi3);
    out[3] += q * l * (xi3 - xi2);
  }
  return out;
}

}  // namespace

bool accepts_distributed_load(const db::Model& model) noexcept {
  if (model.regions().size() != 1) {
    return false;
  }
  const db::RegionSpec& r = model.regions().front();
  constexpr double kRounding = 1e-12;  // (1/n)·n is 1 only to rounding (n = 49: 1 − 2⁻⁵³)
  return r.length_offset == 0.0 && std::abs(r.length_per_L * r.n_elements - 1.0) <= kRounding &&
         r.distance_offset == 0.0 && r.distance_per_L == 1.0 && r.material_speed == 0.0;
}

void add_distributed_load(const db::Model& model, const DistributedLoad& load, const double t,
                          const db::AxialState& s, la::Vector& F) {
  require(F.size() == model.n_dofs(), "add_distributed_load", "F.size()",
          static_cast<double>(F.size()), "n_dofs() of the model");
  require(accepts_distributed_load(model), "add_distributed_load", "regions",
          static_cast<double>(model.regions().size()),
          "1, the beam of equal elements from the rigid wall");
  if (load.per_length) {
    for (int e = 0; e < model.n_elements(); ++e) {
      const elem::ElementKinematics kin = model.kinematics(e, s);
      require(std::isfinite(kin.l) && kin.l > 0.0, "add_distributed_load", "l", kin.l,
              "a finite element length > 0 m");
      const std::array<double, 4> f = consistent_load(load.per_length, t, s.L - kin.d, kin.l);
      const db::Element& el = model.elements()[static_cast<std::size_t>(e)];
      for (std::size_t j = 0; j < 4; ++j) {
        add_at(model, el.dofs[j], f[j], F);
      }
    }
  }
  if (load.tip) {
    const TipLoad p = load.tip(t);
    add_at(model, model.node_dof(model.tip_node(), 0), p.force, F);
    add_at(model, model.node_dof(model.tip_node(), 1), p.moment, F);
  }
}

bool has_load_vector(const db::Model& model) noexcept {
  return model.effects().transverse_loads || model.effects().transverse_field;
}

void add_load_vector(const db::Model& model, const double t, const db::AxialState& s,
                     la::Vector& F) {
  require(F.size() == model.n_dofs(), "add_load_vector", "F.size()",
          static_cast<double>(F.size()), "n_dofs() of the model");
  if (model.effects().transverse_loads) {
    for (std::size_t k = 0; k < model.spec().loads.size(); ++k) {
      const db::NodalLoad& load = model.spec().loads[k];
      add_at(model, model.node_dof(load.node, load.dof), model.load_value(k, t), F);
    }
  }
  if (model.effects().transverse_field) {
    add_field(model, s, F);
  }
}

}  // namespace flexb::dyn
