// Module: dynamic equations — assembly of the planar beam's system equations.
#include "dynamic_equations/beam_system.hpp"

#include "contracts/contracts.hpp"
#include "dynamic_equations/loads.hpp"
#include "element_matrices/element_matrices.hpp"
#include "rayleigh_damping/rayleigh_damping.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flexb::dyn {

namespace {

void zero(la::Matrix& a, const la::Index n) {
  a.resize(n, n);  // no reallocation when the size is unchanged
  a.setZero();
}

/// As zero(a, n) for an n×n a known to be zero where |i − j| > b: clears the band only.
void zero_band(la::Matrix& a, const la::Index b) {
  const la::Index n = a.rows();
  for (la::Index j = 0; j < n; ++j) {
    const la::Index first = std::max<la::Index>(0, j - b);
    const la::Index last = std::min<la::Index>(n - 1, j + b);
    double* col = a.col(j).data();
    for (la::Index i = first; i <= last; ++i) {  // a few entries: no call to memset
      col[i] = 0.0;
    }
  }
}

/// Clears M, C, K and F of sys for n DOFs: the band of an earlier forming of the same size
/// (sys.band ≥ 0) when it is under half of each column, otherwise everything (a dense clear of
/// a small matrix is one fast memset: 4 elements, n = 8, b = 3).
void clear(SystemMatrices& sys, const la::Index n) {
  if (sys.band >= 0 && 2 * (2 * sys.band + 1) < n && sys.M.rows() == n && sys.M.cols() == n && sys.C.rows() == n &&
      sys.C.cols() == n && sys.K.rows() == n && sys.K.cols() == n) {
    for (la::Matrix* a : {&sys.M, &sys.C, &sys.K}) {
      zero_band(*a, sys.band);
    }
  } else {
    zero(sys.M, n);
    zero(sys.C, n);
    zero(sys.K, n);
  }
  sys.band = -1;  // until this forming is done
  sys.F.resize(n);
  sys.F.setZero();
}

/// True when every natural frequency of the stationary model is exactly ∝ 1/L²: every element
/// length is a fixed fraction of L (length_offset = 0, length_per_L > 0) and there is no tip
/// mass. Then, with the slopes scaled by L (z = [y, Lθ] per node, a congruence that keeps the
/// eigenvalues), each element's m is ρA·l·m̂ and k is EI/l³·k̂ with constant m̂, k̂ (Hermite
/// cubics), so M_z(L) = L·M_z(1), K_z(L) = K_z(1)/L³ and ω_i(L)² = ω_i(1)²/L⁴.
bool frequencies_scale_with_length(const db::Model& model) {
  if (model.effects().tip_mass && model.spec().tip_mass != 0.0) {
    return false;
  }
  return std::ranges::all_of(model.regions(), [](const db::RegionSpec& r) {
    return r.length_offset == 0.0 && r.length_per_L > 0.0;
  });
}

/// K φ = ω² M φ at L; with_rotation: K gains the frozen rotation's −k3 + k5 (the rotating
/// frame's stiffness, Ch. 6).
struct StationaryMatrices {
  la::Matrix M;
  la::Matrix K;
};

StationaryMatrices stationary_matrices(const db::Model& model, const double L,
                                       const bool with_rotation) {
  require(std::isfinite(L) && L > 0.0, "natural_frequencies", "L", L, "a finite value > 0 m");
  const la::Index n = model.n_dofs();
  StationaryMatrices out{la::zeros(n, n), la::zeros(n, n)};
  la::Matrix& M = out.M;
  la::Matrix& K = out.K;
  const db::AxialState stationary{L, 0.0, 0.0};
  const bool rotation = with_rotation && model.effects().rotation;
  const db::RotationState frozen = model.frozen_rotation();
  elem::ElementMatrices em;
  elem::PlanarRotationTerms rt;
  for (int e = 0; e < model.n_elements(); ++e) {
    const db::Element& el = model.elements()[static_cast<std::size_t>(e)];
    std::array<la::Index, 4> dofs{};
    for (std::size_t j = 0; j < 4; ++j) {
      dofs[j] = model.free_dof(el.dofs[j]);
    }
    const elem::ElementKinematics kin = model.kinematics(e, stationary);
    const elem::ElementTerms terms = model.terms(e, 0.0);
    elem::element_matrices(kin, model.properties(e), terms, em);
    la::scatter_add(M, em.m, dofs);
    la::scatter_add(K, em.k, dofs);
    if (rotation) {
      elem::planar_rotation_terms(kin, model.properties(e), terms,
                                  model.planar_rotation(e, stationary, frozen), em.m, rt);
      const la::Matrix4 k_rot = rt.k5 - rt.k3;
      la::scatter_add(K, k_rot, dofs);
    }
  }
  return out;
}

/// ω = √λ of eigenvalues λ solved with status; a negative λ is numerical_issue.
ModalResult from_eigenvalues(const la::Status status, const la::Vector& lambda) {
  ModalResult r;
  r.status = status;
  if (status != la::Status::success) {
    return r;
  }
  if (lambda.size() > 0 && lambda(0) < 0.0) {
    r.status = la::Status::numerical_issue;
    return r;
  }
  r.omega = lambda.cwiseSqrt();
  return r;
}

ModalResult frequencies(const db::Model& model, const double L, const bool with_rotation) {
  const StationaryMatrices s = stationary_matrices(model, L, with_rotation);
  const la::SymmetricEigenResult eig = la::symmetric_generalized_eigen(s.K, s.M);
  ModalResult r = from_eigenvalues(eig.status, eig.eigenvalues);
  if (r.status == la::Status::success) {
    r.modes = eig.eigenvectors;
  }
  return r;
}

/// The stationary pencil without rotation terms in the scaled DOFs ψ = [y, l θ] per node (l: the
/// length of an element at the node; φ = diag(d) ψ, d = 1 for y, 1/l for θ): K_s = AᵀA with A
/// stacked from each element's factor R_e (k_s,e = R_eᵀR_e), and M_s. In these DOFs an element's
/// k_s is EI/l³ times a constant matrix (Hermite cubics), so its null space (the rigid-body
/// modes) is found to round-off. ok false when an element's k_s is not semi-definite or no
/// element has stiffness.
struct GramPencil {
  la::Matrix A;
  la::Matrix M;
  la::Vector d;
  bool ok = true;
};

GramPencil gram_pencil(const db::Model& model, const double L) {
  require(std::isfinite(L) && L > 0.0, "natural_frequencies", "L", L, "a finite value > 0 m");
  const la::Index n = model.n_dofs();
  const db::AxialState stationary{L, 0.0, 0.0};
  GramPencil p{la::zeros(4 * static_cast<la::Index>(model.n_elements()), n), la::zeros(n, n),
               la::Vector::Ones(n)};
  for (int e = 0; e < model.n_elements(); ++e) {
    const db::Element& el = model.elements()[static_cast<std::size_t>(e)];
    const double l = model.kinematics(e, stationary).l;
    for (const std::size_t j : {std::size_t{1}, std::size_t{3}}) {
      const la::Index dof = model.free_dof(el.dofs[j]);
      if (dof >= 0) {
        p.d(dof) = 1.0 / l;
      }
    }
  }
  la::Index rows = 0;
  elem::ElementMatrices em;
  for (int e = 0; e < model.n_elements() && p.ok; ++e) {
    const db::Element& el = model.elements()[static_cast<std::size_t>(e)];
    std::array<la::Index, 4> dofs{};
    la::Vector4 de = la::Vector4::Ones();
    for (std::size_t j = 0; j < 4; ++j) {
      dofs[j] = model.free_dof(el.dofs[j]);
      if (dofs[j] >= 0) {
        de(static_cast<la::Index>(j)) = p.d(dofs[j]);
      }
    }
    elem::element_matrices(model.kinematics(e, stationary), model.properties(e),
                           model.terms(e, 0.0), em);
    const la::Matrix4 ms = de.asDiagonal() * em.m * de.asDiagonal();
    la::scatter_add(p.M, ms, dofs);
    const la::SemidefiniteFactor f = la::semidefinite_factor(de.asDiagonal() * em.k * de.asDiagonal());
    p.ok = f.status == la::Status::success;
    for (la::Index q = 0; q < f.rank; ++q, ++rows) {
      for (std::size_t j = 0; j < 4; ++j) {
        if (dofs[j] >= 0) {
          p.A(rows, dofs[j]) = f.r(q, static_cast<la::Index>(j));
        }
      }
    }
  }
  p.ok = p.ok && rows > 0;
  p.A.conservativeResize(rows, n);
  return p;
}

/// The Rayleigh coefficients of the model at length L (4.2), (5.13); ω1, ω2 from the scaling
/// of the reference (ω ∝ 1/L², see frequencies_scale_with_length) when available, otherwise
/// from an eigen-solve at L.
FormedTerms damping_coefficients(const db::Model& model, const double L,
                                 const std::array<double, 3>& reference) {
  FormedTerms f;
  f.damping = true;
  double w1 = 0.0;
  double w2 = 0.0;
  if (reference[0] > 0.0) {
    const double s = (reference[0] / L) * (reference[0] / L);
    w1 = reference[1] * s;
    w2 = reference[2] * s;
  } else {
    // The damping is the material's: its modal ratios refer to the frequencies of the beam
    // at rest, without the rotating frame's stiffness.
    const ModalResult modes = frequencies(model, L, false);
    f.status = modes.status;
    if (modes.status != la::Status::success || modes.omega.size() < 2) {
      f.status = la::Status::numerical_issue;
      return f;
    }
    w1 = modes.omega(0);
    w2 = modes.omega(1);
  }
  const db::DampingSpec& d = model.spec().damping;
  damp::DampingRatios xi{d.xi1, d.xi2};
  if (d.kind == db::DampingKind::yuh_young) {
    xi = damp::yuh_young_ratios(L, w1, w2);
  }
  const damp::RayleighCoefficients c = damp::rayleigh_coefficients(xi.xi1, xi.xi2, w1, w2);
  f.alpha_c = c.alpha;
  f.beta_c = c.beta;
  return f;
}

/// global += element at dofs: one 4×4 block when the DOFs are consecutive and free (every
/// element but those at a constraint), else la::scatter_add.
void scatter(la::Matrix& global, const la::Matrix4& element, const std::array<la::Index, 4>& dofs) {
  const la::Index d0 = dofs[0];
  if (d0 >= 0 && dofs[1] == d0 + 1 && dofs[2] == d0 + 2 && dofs[3] == d0 + 3) {
    global.block<4, 4>(d0, d0) += element;
  } else {
    la::scatter_add(global, element, dofs);
  }
}
/// The same in band storage: each entry gains the same term, so the sums are the dense ones.
void scatter(la::BandMatrix& global, const la::Matrix4& element,
             const std::array<la::Index, 4>& dofs) {
  global.scatter_add(element, dofs);
}

/// Adds the rotation terms of one element (k_eq gains k5 − k3, F gains r_eq; Ch. 6 about Z)
/// into sys (SystemMatrices or BandedSystemMatrices).
template <class Sys>
void add_rotation(const db::Model& model, const int e, const db::AxialState& s,
                  const db::RotationState& r, const elem::ElementTerms& terms,
                  const la::Matrix4& m, const std::array<la::Index, 4>& dofs, Sys& sys) {
  elem::PlanarRotationTerms rt;
  elem::planar_rotation_terms(model.kinematics(e, s), model.properties(e), terms,
                              model.planar_rotation(e, s, r), m, rt);
  const la::Matrix4 k_rot = rt.k5 - rt.k3;
  scatter(sys.K, k_rot, dofs);
  for (std::size_t j = 0; j < 4; ++j) {
    if (dofs[j] >= 0) {
      sys.F(dofs[j]) += rt.r_eq(static_cast<la::Index>(j));
    }
  }
}

/// Counts what one element formed.
void count_terms(const elem::ElementTerms& terms, FormedTerms& formed) {
  ++formed.elements;
  formed.k2_elements += terms.axial_load ? 1 : 0;
  formed.tip_mass_elements +=
      (terms.tip_mass_at_right_node || (terms.axial_load && terms.tip_mass > 0.0)) ? 1 : 0;
}

/// The step's three matrices of every element into sys (SystemMatrices or
/// BandedSystemMatrices, cleared): elem::step_matrices per element (the general path's to
/// round-off, M bit for bit), a block add per element (speed, NFR-INT-1).
template <class Sys>
void assemble_into(const db::Model& model, const db::AxialState& s, const db::RotationState& r,
                   const std::vector<std::array<la::Index, 4>>& dofs, FormedTerms& formed,
                   Sys& sys) {
  const bool rotating = model.effects().rotation;
  elem::StepMatrices em;
  for (int e = 0; e < model.n_elements(); ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const elem::ElementTerms terms = model.terms(e, s.L_ddot);
    elem::step_matrices(model.kinematics(e, s), model.properties(e), terms, formed.alpha_c,
                        formed.beta_c, em);
    count_terms(terms, formed);
    scatter(sys.M, em.m, dofs[ue]);
    scatter(sys.C, em.c, dofs[ue]);
    scatter(sys.K, em.k_eq, dofs[ue]);
    if (rotating) {  // only when the scene rotates (a zero rotation forms nothing)
      add_rotation(model, e, s, r, terms, em.m, dofs[ue], sys);
      ++formed.rotation_elements;
    }
  }
}

void add_parts(const elem::ElementMatrices& em, const std::array<la::Index, 4>& dofs,
               SystemParts& parts) {
  la::scatter_add(parts.M, em.m, dofs);
  la::scatter_add(parts.K, em.k, dofs);
  la::scatter_add(parts.K1, em.k1, dofs);
  la::scatter_add(parts.K2, em.k2, dofs);
  la::scatter_add(parts.C2, em.c2, dofs);
  la::scatter_add(parts.M_dot, em.m_dot, dofs);
  la::scatter_add(parts.C2_dot, em.c2_dot, dofs);
}

}  // namespace

ModalResult natural_frequencies(const db::Model& model, const double L) {
  // The factored solve costs about 3× the dense one on small meshes, where the dense solve's
  // round-off (~ε n⁴ relative to ω1: 3.5e-11 at 20 elements) is far below the mesh error
  // (~h⁴: 1e-6 at 20 elements); it pays from a few tens of elements on.
  constexpr int kFactoredFromElements = 24;
  if (model.effects().rotation || model.n_elements() < kFactoredFromElements) {
    return frequencies(model, L, true);  // with rotation, k5 − k3 is not a sum of semi-definite
  }                                      // element terms
  const GramPencil p = gram_pencil(model, L);
  if (!p.ok) {
    return frequencies(model, L, true);
  }
  const la::SymmetricEigenResult eig = la::gram_generalized_eigen(p.A, p.M);
  ModalResult r = from_eigenvalues(eig.status, eig.eigenvalues);
  if (r.status == la::Status::success) {
    r.modes = p.d.asDiagonal() * eig.eigenvectors;
  }
  return r;
}

ModalResult natural_frequency_values(const db::Model& model, const double L) {
  const StationaryMatrices s = stationary_matrices(model, L, true);
  const la::SymmetricEigenvalues eig = la::banded_generalized_eigenvalues(s.K, s.M);
  return from_eigenvalues(eig.status, eig.eigenvalues);
}

BeamSystem::BeamSystem(db::Model model) : BeamSystem(std::move(model), DistributedLoad{}) {}

BeamSystem::BeamSystem(db::Model model, DistributedLoad load)
    : model_(std::move(model)), load_(std::move(load)) {
  require(!load_.present() || accepts_distributed_load(model_), "BeamSystem", "regions",
          static_cast<double>(model_.regions().size()),
          "1, the beam of equal elements from the rigid wall (a distributed load acts on it)");
  free_dofs_.reserve(static_cast<std::size_t>(model_.n_elements()));
  all_dofs_.reserve(static_cast<std::size_t>(model_.n_elements()));
  for (const db::Element& el : model_.elements()) {
    std::array<la::Index, 4> dofs{};
    for (std::size_t j = 0; j < 4; ++j) {
      dofs[j] = model_.free_dof(el.dofs[j]);
    }
    free_dofs_.push_back(dofs);
    all_dofs_.push_back(el.dofs);
    for (const la::Index a : dofs) {
      for (const la::Index b : dofs) {
        if (a >= 0 && b >= 0) {
          bandwidth_ = std::max(bandwidth_, a > b ? a - b : b - a);
        }
      }
    }
  }
  // Speed (NFR-INT-1): when ω ∝ 1/L² holds exactly, one eigen-solve here replaces one per
  // assembly; the frequencies then agree with a direct solve at L to round-off (tested).
  if (model_.effects().physical_damping && frequencies_scale_with_length(model_)) {
    constexpr double kReferenceLength = 1.0;  // m; every element length > 0 there
    const ModalResult modes = frequencies(model_, kReferenceLength, false);
    if (modes.status == la::Status::success && modes.omega.size() >= 2) {
      omega_reference_ = {kReferenceLength, modes.omega(0), modes.omega(1)};
    }
  }
}

FormResult BeamSystem::matrices(const double t, SystemMatrices& out) const {
  return form(t, &out, nullptr);
}

FormResult BeamSystem::banded_matrices(const double t, BandedSystemMatrices& out) const {
  return form(t, nullptr, &out);
}

FormResult BeamSystem::form(const double t, SystemMatrices* dense,
                            BandedSystemMatrices* banded) const {
  FLEXB_ASSERT((dense == nullptr) != (banded == nullptr));  // one of the two, from the callers
  const db::AxialState state = model_.axial_state(t);
  for (const db::RegionSpec& r : model_.regions()) {
    // A region shortening as L grows (a nested beam's left part, L_B − L − L_E, (4.12)) has no
    // elements left once L passes its reach: a status, not a broken precondition of the
    // element matrices.
    if (!(r.length_offset + r.length_per_L * state.L > 0.0)) {
      return {FormStatus::numerical_failure,
              "an element length reached 0: L(t) passed the nested beam's reach (the left "
              "part's length L_B - L - L_E, Eq. (4.12), fell to 0)"};
    }
  }
  const db::RotationState rotation = model_.rotation_state(t);
  const FormedTerms f = dense != nullptr
                            ? assemble_impl(state, rotation, true, dense, nullptr)
                            : assemble_banded(state, rotation, *banded);
  if (f.status != la::Status::success) {
    return {FormStatus::numerical_failure,
            "the eigen-solve for the Rayleigh damping C_p (omega_1, omega_2 at L(t)) failed"};
  }
  la::Vector& F = dense != nullptr ? dense->F : banded->F;
  if (has_load_vector(model_)) {
    add_load_vector(model_, t, state, F);  // Sec. 4.3: loads and fields, when present
  }
  if (load_.present()) {
    add_distributed_load(model_, load_, t, state, F);  // the caller's, when given
  }
  return {};
}

FormedTerms BeamSystem::assemble(const db::AxialState& s, SystemMatrices& out) const {
  return assemble_impl(s, model_.frozen_rotation(), true, &out, nullptr);
}

FormedTerms BeamSystem::assemble(const db::AxialState& s, const db::RotationState& r,
                                 SystemMatrices& out) const {
  return assemble_impl(s, r, true, &out, nullptr);
}

FormedTerms BeamSystem::assemble_unconstrained(const db::AxialState& s,
                                               SystemMatrices& out) const {
  return assemble_impl(s, model_.frozen_rotation(), false, &out, nullptr);
}

FormedTerms BeamSystem::assemble_parts(const db::AxialState& s, const bool constrained,
                                       SystemParts& out) const {
  return assemble_impl(s, model_.frozen_rotation(), constrained, nullptr, &out);
}

void BeamSystem::assemble_system(const db::AxialState& s, const db::RotationState& r,
                                 const std::vector<std::array<la::Index, 4>>& dofs,
                                 FormedTerms& formed, SystemMatrices& sys) const {
  assemble_into(model_, s, r, dofs, formed, sys);
}

FormedTerms BeamSystem::assemble_banded(const db::AxialState& s, const db::RotationState& r,
                                        BandedSystemMatrices& out) const {
  require_finite("BeamSystem::assemble", "L", s.L);
  require_finite("BeamSystem::assemble", "L_dot", s.L_dot);
  require_finite("BeamSystem::assemble", "L_ddot", s.L_ddot);
  const la::Index n = model_.n_dofs();
  for (la::BandMatrix* a : {&out.M, &out.C, &out.K}) {
    if (a->size() == n && a->bandwidth() == bandwidth_) {
      a->set_zero();  // (2b + 1)·n doubles, contiguous
    } else {
      a->resize(n, bandwidth_);
    }
  }
  out.F.resize(n);
  out.F.setZero();
  FormedTerms formed;
  if (model_.effects().physical_damping) {
    formed = damping_coefficients(model_, s.L, omega_reference_);
    if (formed.status != la::Status::success) {
      return formed;
    }
  }
  assemble_into(model_, s, r, free_dofs_, formed, out);
  return formed;
}

FormedTerms BeamSystem::assemble_impl(const db::AxialState& s, const db::RotationState& r,
                                      const bool constrained, SystemMatrices* sys,
                                      SystemParts* parts) const {
  FLEXB_ASSERT((sys == nullptr) != (parts == nullptr));  // one of the two, from the callers
  require_finite("BeamSystem::assemble", "L", s.L);
  require_finite("BeamSystem::assemble", "L_dot", s.L_dot);
  require_finite("BeamSystem::assemble", "L_ddot", s.L_ddot);
  const la::Index n = constrained ? model_.n_dofs() : model_.n_unconstrained_dofs();
  if (sys != nullptr) {
    clear(*sys, n);
  }
  if (parts != nullptr) {
    for (la::Matrix* a : {&parts->M, &parts->K, &parts->K1, &parts->K2, &parts->C2,
                          &parts->M_dot, &parts->C2_dot, &parts->C_p}) {
      zero(*a, n);
    }
  }

  FormedTerms formed;
  if (model_.effects().physical_damping) {
    formed = damping_coefficients(model_, s.L, omega_reference_);
    if (formed.status != la::Status::success) {
      return formed;
    }
  }

  if (parts == nullptr) {
    assemble_system(s, r, dofs_of(constrained), formed, *sys);
    // The band of the free DOFs (bandwidth()); over all DOFs nothing is claimed.
    sys->band = constrained ? bandwidth_ : -1;
    return formed;
  }
  elem::ElementMatrices em;  // the parts: every term on its own (sys is not asked for here)
  for (int e = 0; e < model_.n_elements(); ++e) {
    const elem::ElementTerms terms = model_.terms(e, s.L_ddot);
    elem::element_matrices(model_.kinematics(e, s), model_.properties(e), terms, em);
    count_terms(terms, formed);
    add_parts(em, dofs_of(constrained)[static_cast<std::size_t>(e)], *parts);
  }
  if (formed.damping) {
    parts->C_p = formed.alpha_c * parts->M + formed.beta_c * parts->K;
  }
  return formed;
}

}  // namespace flexb::dyn
