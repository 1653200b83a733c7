// The manufactured solution of the moving-domain PDE (2.5) (Roache 1998; Oberkampf & Roy 2010,
// Ch. 6): a chosen Y(t, X), the source f(t, X) and tip loads that make it the exact solution,
// and the initial state of the finite-element model taken from it.
//
//   Y(t, X) = ε s(t) ψ(ξ),  ξ = X / L(t),  s(t) = sin(ω t + φ0),  ψ(ξ) = 1 − cos(κ ξ)
//
// X from the wall (inertial), Y in the wall's frame (Sec. 2.1, Fig. 2.1). ψ(0) = ψ'(0) = 0: the
// root conditions (2.10) hold; the tip conditions (2.11) do not (ψ''(1), ψ'''(1) ≠ 0 for κ = 2),
// so the tip carries the force and moment of the natural conditions (2.6) with a tip load:
// P = −EI Y_XXX(t, L), Q = EI Y_XX(t, L). The source is (2.5)'s operator applied to Y,
//   f = ρA (Y_tt + 2L̇ Y_tX + L̇² Y_XX + L̈ Y_X) + EI Y_XXXX + ρA a [(L − X) Y_XX − Y_X],
// a = L̈ for the root-force cause, 0 for the acceleration field (2.7, SRS A:axialCause), with
// the partial derivatives by the chain rule through ξ (ξ_t = −ξ L̇/L, ∂_X ξ_t = −L̇/L²,
// ξ_tt = ξ (2 (L̇/L)² − L̈/L)); ManufacturedSolution.DerivativesAgreeWithFiniteDifferences
// checks each against central differences of Y. The nodal DOFs of the model are Y and Y_X at
// the moving nodes X_k = k L/n, so their rates are Y_t + Ẋ_k Y_X and Y_tX + Ẋ_k Y_XX with
// Ẋ_k = (X_k/L) L̇ (Sec. 3.1: the nodes move with the element boundaries, the material crosses
// them).
#pragma once

#include "data_base/data_base.hpp"
#include "dynamic_equations/loads.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <cmath>

namespace flexb::mms {

/// Y and the partial derivatives the PDE and the initial state need, at one (t, X).
struct Partials {
  double Y = 0.0, Y_t = 0.0, Y_tt = 0.0, Y_X = 0.0, Y_tX = 0.0;
  double Y_XX = 0.0, Y_XXX = 0.0, Y_XXXX = 0.0;
};

/// The parameters of the manufactured Y (m, rad/s, rad, —).
struct Shape {
  double epsilon = 0.01;  ///< amplitude, m (small against L: A:smallDeflections)
  double omega = 10.0;    ///< rad/s, near the first frequency of the 1 m beam (8.13 rad/s)
  double phase = 0.6;     ///< rad: Y and Ẏ both nonzero at t = 0
  double kappa = 2.0;     ///< ψ = 1 − cos(κ ξ): curvature and shear at the tip nonzero
};

class ManufacturedSolution {
public:
  ManufacturedSolution(kin::AxialProfile profile, const db::Cause cause, const double rho_A,
                       const double EI, const Shape shape = {})
      : profile_(profile), cause_(cause), rho_A_(rho_A), EI_(EI), c_(shape) {}

  [[nodiscard]] Partials at(const double t, const double X) const {
    const kin::AxialState a = profile_.at(t);
    const double L = a.L;
    const double r = a.L_dot / L;
    const double xi = X / L;
    const double xi_t = -xi * r;
    const double xi_tt = xi * (2.0 * r * r - a.L_ddot / L);
    const double xi_tX = -r / L;
    const double ph = c_.omega * t + c_.phase;
    const double s = std::sin(ph);
    const double s_t = c_.omega * std::cos(ph);
    const double s_tt = -c_.omega * c_.omega * s;
    const double k = c_.kappa;
    const double p0 = 1.0 - std::cos(k * xi);  // ψ and its ξ-derivatives
    const double p1 = k * std::sin(k * xi);
    const double p2 = k * k * std::cos(k * xi);
    const double p3 = -k * k * k * std::sin(k * xi);
    const double p4 = -k * k * k * k * std::cos(k * xi);
    const double e = c_.epsilon;
    Partials d;
    d.Y = e * s * p0;
    d.Y_t = e * (s_t * p0 + s * p1 * xi_t);
    d.Y_tt = e * (s_tt * p0 + 2.0 * s_t * p1 * xi_t + s * (p2 * xi_t * xi_t + p1 * xi_tt));
    d.Y_X = e * s * p1 / L;
    d.Y_tX = e * (s_t * p1 + s * p2 * xi_t) / L + e * s * p1 * xi_tX;
    d.Y_XX = e * s * p2 / (L * L);
    d.Y_XXX = e * s * p3 / (L * L * L);
    d.Y_XXXX = e * s * p4 / (L * L * L * L);
    return d;
  }

  /// f(t, X) of the header comment, N/m.
  [[nodiscard]] double source(const double t, const double X) const {
    const kin::AxialState a = profile_.at(t);
    const Partials d = at(t, X);
    const double axial = cause_ == db::Cause::root_force ? a.L_ddot : 0.0;  // a of (2.7)
    const double inertia =
        d.Y_tt + 2.0 * a.L_dot * d.Y_tX + a.L_dot * a.L_dot * d.Y_XX + a.L_ddot * d.Y_X;
    return rho_A_ * inertia + EI_ * d.Y_XXXX +
           rho_A_ * axial * ((a.L - X) * d.Y_XX - d.Y_X);
  }

  /// The tip force and moment of the natural conditions (2.6) at t.
  [[nodiscard]] dyn::TipLoad tip(const double t) const {
    const Partials d = at(t, profile_.at(t).L);
    return {-EI_ * d.Y_XXX, EI_ * d.Y_XX};
  }

  [[nodiscard]] dyn::DistributedLoad load() const {
    const ManufacturedSolution self = *this;
    return {[self](const double t, const double X) { return self.source(t, X); },
            [self](const double t) { return self.tip(t); }};
  }

  /// The free nodal DOFs (Y, Y_X at X_k = k L/n) of model at t, or their rates (rates = true).
  [[nodiscard]] la::Vector nodal(const db::Model& model, const double t, const bool rates) const {
    const kin::AxialState a = profile_.at(t);
    const int n = model.n_elements();
    la::Vector q = la::Vector::Zero(model.n_dofs());
    for (int k = 0; k <= n; ++k) {
      const double X = a.L * k / n;
      const double X_dot = a.L_dot * k / n;
      const Partials d = at(t, X);
      const double y = rates ? d.Y_t + X_dot * d.Y_X : d.Y;
      const double theta = rates ? d.Y_tX + X_dot * d.Y_XX : d.Y_X;
      for (const int c : {0, 1}) {
        const la::Index f = model.free_dof(model.node_dof(k, c));
        if (f >= 0) {
          q(f) = c == 0 ? y : theta;
        }
      }
    }
    return q;
  }

  [[nodiscard]] const kin::AxialProfile& profile() const noexcept { return profile_; }
  [[nodiscard]] db::Cause cause() const noexcept { return cause_; }

private:
  kin::AxialProfile profile_;
  db::Cause cause_;
  double rho_A_;
  double EI_;
  Shape c_;
};

}  // namespace flexb::mms
