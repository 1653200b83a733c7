// Module: data base (behaviour-hiding, see module-guide/MG.md).
// Secret: how a beam model is represented — its regions of elements, how each element's
// length l_i and tip distance d_i (and their rates) follow from the protruding length L(t),
// its nodes, the DOF numbering and the constraints, the tip mass, the section properties,
// the cause of the axial motion, the damping specification and the set of effects.
//
// Two steps: a ModelSpec (plain numbers, built by the problem definition or by hand) is
// validated into an immutable Model. Every element's kinematics is affine in L (Ch. 3 and the
// nested regions (4.12)–(4.15) alike):
//   l   = length_offset + length_per_L·L                    (l̇ = length_per_L·L̇, l̈ = …·L̈)
//   d_j = distance_offset + distance_per_L·L − j·l,  j = 0 … n_region − 1 (local index)
//   ḋ_j = distance_per_L·L̇ − j·l̇ + material_speed        (d̈_j = distance_per_L·L̈ − j·l̈)
// so a protruding region of n elements has length_per_L = 1/n, distance_per_L = 1 (l = L/n,
// d_i = L(1 − (i−1)/n), (3.5)); a constant-length region has length_per_L = 0 (Ṅ = 0); a fluid
// region adds material_speed = v (Sec. 5.6).
//
// DOF numbering: node k has the unconstrained DOFs 2k (deflection y, m) and 2k+1 (slope θ,
// rad). Constrained DOFs are removed; the free DOFs keep their order (free_dof()).
#pragma once

#include "coordinate_transformation/coordinate_transformation.hpp"
#include "element_matrices/element_matrices.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace flexb::db {

/// The axial state of the beam at an instant: L in m, L̇ in m/s, L̈ in m/s² (the matrices do
/// not use L⃛). Converts implicitly from kin::AxialState (profile.at(t)).
struct AxialState {
  double L = 0.0;
  double L_dot = 0.0;
  double L_ddot = 0.0;

  constexpr AxialState() = default;
  constexpr AxialState(const double L_, const double L_dot_, const double L_ddot_)
      : L(L_), L_dot(L_dot_), L_ddot(L_ddot_) {}
  // NOLINTNEXTLINE(google-explicit-constructor,hicpp-explicit-conversions): a widening view
  constexpr AxialState(const kin::AxialState& s) : L(s.L), L_dot(s.L_dot), L_ddot(s.L_ddot) {}
};

/// The cause of the axial motion (Sec. 2.1, Eq. 2.7).
enum class Cause {
  root_force,          ///< a root-applied force: an axial load ρA(d − x)L̈ (+ m̂L̈) exists
  acceleration_field,  ///< a uniform acceleration field: no axial load, k2 ≡ 0
};

/// Support of the tip node (2.11) and Sec. 5.2.
enum class TipSupport { free, pinned, clamped };

/// Physical damping C_p = α_c M + β_c K (4.1), (4.2).
enum class DampingKind {
  none,             ///< C_p = 0
  constant_ratios,  ///< ξ1, ξ2 given (dimensionless)
  yuh_young,        ///< ξ1, ξ2 from Yuh–Young's length-dependent law (5.13), at each L
};

struct DampingSpec {
  DampingKind kind = DampingKind::none;
  double xi1 = 0.0;  ///< modal damping ratio of mode 1 (constant_ratios), ≥ 0
  double xi2 = 0.0;  ///< modal damping ratio of mode 2 (constant_ratios), ≥ 0
};

/// The effects a scene calls for (SRS Sec. 4.4). The model forms only their terms; an
/// effect with zero magnitude gives the same matrices as an absent one.
struct Effects {
  bool axial_load = false;        ///< k2 from a root-force axial acceleration (where L̈ ≠ 0)
  bool tip_mass = false;          ///< m̂ in m(2,2) of the tip element and in every k2
  bool tip_support = false;       ///< pinned / clamped tip constraints
  bool physical_damping = false;  ///< C_p
  bool transverse_loads = false;  ///< nodal loads in F (Sec. 4.3)
  bool transverse_field = false;  ///< a uniform transverse acceleration field in F (Sec. 4.3)
  bool rotation = false;          ///< prescribed rotation of the frame about Z (Ch. 6, planar)
};

/// The prescribed rigid-body rotation of the wall frame XYZ (Ch. 6). The frame's origin is the
/// root of the protruding beam (X = 0 at the wall, the tip at X = L, as (6.54) has it) and does
/// not translate (V = 0). The planar model takes a rotation about Z only: θ_X and θ_Y must not
/// rotate.
struct RotationSpec {
  frames::AngleProfiles angles;  ///< θ_X, θ_Y, θ_Z (t)
  double frozen_at = 0.0;        ///< s: the instant whose rate the frozen-instant analyses use
};

/// The rotation about Z at an instant: ω_z (rad/s), ω̇_z (rad/s²).
struct RotationState {
  double omega = 0.0;
  double omega_dot = 0.0;
};

/// One region of elements (see the header comment for the affine kinematics).
struct RegionSpec {
  std::string name = "protruding";
  int n_elements = 1;             ///< ≥ 1
  double length_offset = 0.0;     ///< m
  double length_per_L = 1.0;      ///< dimensionless
  double distance_offset = 0.0;   ///< m
  double distance_per_L = 1.0;    ///< dimensionless
  double material_speed = 0.0;    ///< m/s, added to ḋ (fluid flow)
  double rho_A = 0.0;             ///< kg/m, > 0
  double EI = 0.0;                ///< N·m², ≥ 0 (0 only for a fluid region)
  bool carries_axial_load = true; ///< k2 is formed here (when the axial_load effect is on)
  /// The region's n_elements + 1 global node indices, left to right. Empty: the region
  /// continues from the last node of the previous region (node 0 for the first region).
  std::vector<int> nodes;
};

/// A constraint of one nodal DOF.
struct DofConstraint {
  int node = 0;
  int dof = 0;  ///< 0: deflection y, 1: slope θ
};

/// A transverse nodal load (Sec. 4.3): a force in y (dof 0, N) or a moment (dof 1, N·m) at a
/// node, constant (time empty, one value) or piecewise linear in time (value[k] at time[k],
/// ascending times; held at the end values outside [time.front(), time.back()]).
struct NodalLoad {
  int node = 0;
  int dof = 0;
  std::vector<double> time;   ///< s
  std::vector<double> value;  ///< N or N·m
};

/// The plain parameters of a model (validated by Model's constructor).
struct ModelSpec {
  std::vector<RegionSpec> regions;
  Cause cause = Cause::acceleration_field;
  int root_node = 0;            ///< the wall end of the protruding region
  bool root_clamped = true;     ///< Y = Y_X = 0 at the root (2.10); false for a nested beam
                                ///< whose supports are extra_constraints (Sec. 4.3)
  int tip_node = -1;            ///< the free end; −1: the last node
  TipSupport tip = TipSupport::free;
  double tip_mass = 0.0;        ///< m̂, kg, ≥ 0
  DampingSpec damping;
  std::vector<DofConstraint> extra_constraints;  ///< e.g. envelope supports (Sec. 4.3)
  std::vector<NodalLoad> loads;  ///< transverse nodal loads (effect transverse_loads)
  /// a_Y, m/s²: a uniform transverse acceleration field acting as gravity does (force ρA a_Y per
  /// unit length on every element, m̂ a_Y on the tip mass); effect transverse_field.
  double field_y = 0.0;
  Effects effects;
  std::optional<kin::AxialProfile> profile;  ///< L(t); empty for frozen-instant use
  /// The quasi-static formulation of Sec. 6.7.2: L(t) from the profile, L̇ = L̈ = 0 in the
  /// equations (the time dependence of X dropped, as Wang & Wei 1987 and Kim & Gibson 1991 do).
  bool quasi_static = false;
  /// The frame's prescribed rotation (effect rotation); empty: the frame does not rotate.
  std::optional<RotationSpec> rotation;
};

/// The spec of a beam of n equal variable-domain elements protruding from a rigid wall
/// (Ch. 3): one region, root clamped, tip free, no effects, no motion. Pre: n ≥ 1,
/// rho_A > 0, EI > 0 (InvalidArgument).
[[nodiscard]] ModelSpec protruding_beam_spec(int n_elements, double rho_A, double EI);

/// The effects a spec's values imply: axial_load ⇔ cause is root_force; tip_mass ⇔ m̂ > 0;
/// tip_support ⇔ tip ≠ free; physical_damping ⇔ damping.kind ≠ none; transverse_loads ⇔ a
/// load is listed; transverse_field ⇔ field_y ≠ 0; rotation ⇔ a rotation whose θ_Z rotates
/// (frames::AngleProfile::rotates()).
[[nodiscard]] Effects implied_effects(const ModelSpec& spec);

/// One element of the model.
struct Element {
  int region = 0;               ///< index into regions()
  int local_index = 0;          ///< j within its region (0 at the region's left end)
  std::array<int, 2> nodes{};   ///< left, right node
  std::array<la::Index, 4> dofs{};  ///< unconstrained DOFs [y1, θ1, y2, θ2]
  bool is_tip_element = false;  ///< its right node is the tip node (carries m̂, (4.10))
  /// Its left node is the tip node and no element ends there (a left free end, Sec. 4.3): m̂
  /// enters m(0,0) of this one element.
  bool is_left_tip_element = false;
};

/// A validated, immutable model.
class Model {
public:
  /// Validates spec. InvalidArgument (naming the field and its value) when: no region;
  /// a region with n_elements < 1, rho_A ≤ 0, EI < 0, non-finite coefficients, a node list of
  /// the wrong length or with an index < 0; an element with equal nodes; tip_mass < 0; damping
  /// ratios < 0; root or tip node out of range; an effect inconsistent with the values
  /// (axial_load with cause acceleration_field; tip_mass > 0 without the tip_mass effect;
  /// tip_support ≠ (tip ≠ free); physical_damping ≠ (damping.kind ≠ none); loads without the
  /// transverse_loads effect; field_y ≠ 0 without transverse_field); a load at a node or DOF
  /// out of range or constrained, with non-finite values, sizes that differ or times not
  /// strictly ascending; a non-finite field_y.
  explicit Model(ModelSpec spec);

  [[nodiscard]] const ModelSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] const Effects& effects() const noexcept { return spec_.effects; }
  [[nodiscard]] const std::vector<RegionSpec>& regions() const noexcept { return spec_.regions; }
  [[nodiscard]] const std::vector<Element>& elements() const noexcept { return elements_; }
  [[nodiscard]] int n_elements() const noexcept { return static_cast<int>(elements_.size()); }
  [[nodiscard]] int n_nodes() const noexcept { return n_nodes_; }
  [[nodiscard]] int tip_node() const noexcept { return tip_node_; }
  /// 2·n_nodes().
  [[nodiscard]] la::Index n_unconstrained_dofs() const noexcept { return 2 * la::Index{n_nodes_}; }
  /// Number of free (unconstrained) DOFs.
  [[nodiscard]] la::Index n_dofs() const noexcept { return n_free_; }
  /// Free index of an unconstrained DOF, or −1 when it is constrained. Pre: 0 ≤ dof < 2·n_nodes.
  [[nodiscard]] la::Index free_dof(la::Index unconstrained_dof) const;
  /// Unconstrained DOF of a node's y (dof 0) or θ (dof 1). Pre: node, dof in range.
  [[nodiscard]] la::Index node_dof(int node, int dof) const;
  /// The unconstrained DOFs that are constrained, ascending.
  [[nodiscard]] const std::vector<la::Index>& constrained_dofs() const noexcept {
    return constrained_;
  }
  /// The element's kinematics at the axial state s (header comment). Pre: element in range;
  /// the resulting l > 0 is checked by the element matrices.
  [[nodiscard]] elem::ElementKinematics kinematics(int element, const AxialState& s) const;
  /// The element's section properties.
  [[nodiscard]] elem::ElementProperties properties(int element) const;
  /// The terms element e forms at L̈ (k2 only for the axial_load effect in a region carrying
  /// axial load and L̈ ≠ 0; m̂ only for the tip_mass effect).
  [[nodiscard]] elem::ElementTerms terms(int element, double L_ddot) const;
  /// The axial state at t (the profile's L, L̇, L̈; with quasi_static the profile's L and
  /// L̇ = L̈ = 0). Pre: the spec has a profile, and t is in its domain (InvalidArgument
  /// otherwise, from the profile).
  [[nodiscard]] AxialState axial_state(double t) const;
  [[nodiscard]] bool has_motion() const noexcept { return spec_.profile.has_value(); }
  /// The value (N or N·m) of loads()[k] at t (s): constant, or linear between its points.
  /// Pre: k in range (assertion).
  [[nodiscard]] double load_value(std::size_t k, double t) const;
  /// ω_z, ω̇_z at t (rotation.cpp): zero without the rotation effect. For a rotation about one
  /// axis ω_z = θ̇_Z exactly (Sec. 6.2). Pre: t finite ≥ 0 (InvalidArgument from the profile).
  [[nodiscard]] RotationState rotation_state(double t) const;
  /// The rate the frozen-instant analyses use (modes, stability: frequencies in the rotating
  /// frame): ω_z at rotation.frozen_at, ω̇_z = 0; zero without the rotation effect.
  [[nodiscard]] RotationState frozen_rotation() const;
  /// The rotation seen by element e at axial state s and rotation r: its left node's
  /// X0 = X_t − d (X_t = L, the tip's X), Ẋ0 and the material's axial speed L̇.
  [[nodiscard]] elem::PlanarRotation planar_rotation(int element, const AxialState& s,
                                                     const RotationState& r) const;

private:
  ModelSpec spec_;
  std::vector<Element> elements_;
  std::vector<la::Index> free_of_;  // unconstrained → free (−1: constrained)
  std::vector<la::Index> constrained_;
  int n_nodes_ = 0;
  int tip_node_ = 0;
  la::Index n_free_ = 0;
};

}  // namespace flexb::db
