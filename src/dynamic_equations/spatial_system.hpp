// Module: dynamic equations — the spatial beam's system equations (6.59)–(6.61).
// Secret (the module's): how the element matrices are assembled into M, C_eq, K_eq, F at an
// instant and which terms are formed for the model's effects.
//
//   M χ̈ + C_eq χ̇ + K_eq χ = R_eq                                          (6.61)
// assembled from the 8-DOF spatial element (elem::spatial_element, (6.6)) over the regions and
// kinematics of a db::Model: node k has the unconstrained DOFs 4k + {0: y, 1: z, 2: Θ, 3: Φ}
// (Φ = −z_x, (6.3)). A planar constraint of a node's deflection (dof 0) constrains y and z, one of
// its slope (dof 1) Θ and Φ. EI_z (bending in the x–y plane, deflection y) is the region's EI,
// EI_y (x–z plane, deflection z) is given per region. The frame motion is the model's rotation
// about Z (db::Model::rotation_state), or a spatial rotation θ_X, θ_Y, θ_Z(t) given to the
// system (frames::frame_motion, zyx order, Sec. 6.2), about the model's root node; the origin
// does not translate (V = 0).
// Regions: each either moves with the beam's tip (distance_per_L = 1: a protruding beam, the
// nested and extruding parts of Sec. 6.7.3, (6.70), (6.71)) or is stationary and starts at the
// root (length_per_L = distance_per_L = 0, no axial load: the envelope, (6.72)). A moving element
// has X0 = X_t − d with X_t the moving beam's tip (d of the moving element at the root) and the
// material's axial speed Ẋ_t = L̇; a stationary element has X0 = j l, Ẋ0 = 0, no axial speed, d
// its distance to the envelope's free end (X_t = n l in k5 of (6.54): its own centrifugal
// tension) and no tip mass.
// Physical damping (Sec. 4.1.1, as Sec. 6.7.3 models it): each plane's Rayleigh C_p = α M + β K
// of the planar model of that plane (the y plane with EI_z, the z plane with EI_y: its own ω1,
// ω2 and ratios), placed in the plane's DOFs (Φ = −z_x).
// Only the spatial model forms this element: the planar BeamSystem never does.
#pragma once

#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/system.hpp"
#include "element_matrices/spatial_element.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <array>
#include <optional>
#include <vector>

namespace flexb::dyn {

/// The spatial beam of a Model as a SecondOrderSystem (free DOFs only).
class SpatialBeamSystem final : public SecondOrderSystem {
public:
  /// EI_y (N·m², one per region, each finite ≥ 0); rotation: θ_X, θ_Y, θ_Z(t) of the frame
  /// (empty: the model's own rotation about Z, if any). Pre (InvalidArgument): EI_y.size()
  /// equals the number of regions; the model has no transverse loads or field and no left tip
  /// mass (terms the spatial assembly does not form yet); every region
  /// moves with the tip or is stationary from the root (header comment); not both a rotation
  /// and the model's rotation effect.
  SpatialBeamSystem(db::Model model, std::vector<double> EI_y,
                    std::optional<frames::AngleProfiles> rotation = std::nullopt);

  [[nodiscard]] const db::Model& model() const noexcept { return model_; }
  [[nodiscard]] la::Index n_dofs() const override { return n_free_; }
  /// The largest distance |i − j| of two free DOFs of one element: M, C_eq, K_eq and each
  /// plane's C_p (α M + β K of the planar model, element by element) are zero outside it.
  [[nodiscard]] la::Index bandwidth() const override { return bandwidth_; }
  /// Unconstrained DOF of node's component c (0: y, 1: z, 2: Θ, 3: Φ), 4·node + c.
  [[nodiscard]] static la::Index node_dof(int node, int component);
  /// Free index of an unconstrained DOF, or −1 when constrained.
  [[nodiscard]] la::Index free_dof(la::Index unconstrained) const;
  /// M, C_eq (+C_p), K_eq, R_eq at t (axial state and rotation from the model or the given
  /// rotation). Pre: the model has a motion (InvalidArgument). FormStatus::numerical_failure
  /// when the eigen-solve behind a plane's C_p fails.
  [[nodiscard]] FormResult matrices(double t, SystemMatrices& out) const override;
  /// The same at a given axial state and rotation about Z (a frozen instant).
  [[nodiscard]] FormResult assemble(const db::AxialState& s, const db::RotationState& r,
                                    SystemMatrices& out) const;
  /// The same at a given axial state and frame motion (ω, ω̇ in XYZ components; V = 0).
  [[nodiscard]] FormResult assemble(const db::AxialState& s, const elem::RigidBodyMotion& motion,
                                    SystemMatrices& out) const;
  /// The static load shape a run starts from (Sec. 6.7.3: the tip given y and z and released):
  /// dyn::tip_load_shape of the y plane (EI_z) with tip deflection y_tip and of the z plane
  /// (EI_y) with z_tip (m), over this system's free DOFs (Φ = −z_x). Pre: as tip_load_shape;
  /// an empty vector when either plane's stiffness is singular.
  [[nodiscard]] la::Vector tip_load_shape(double L, double y_tip, double z_tip) const;

private:
  /// Element e's kinematics at s; root: the kinematics of root_element_ at s (X_t = d(root)).
  [[nodiscard]] elem::SpatialKinematics spatial_kinematics(
      int e, const db::AxialState& s, const elem::ElementKinematics& root) const;
  /// Adds each plane's C_p at s to out.C (physical damping only).
  [[nodiscard]] FormResult add_damping(const db::AxialState& s, SystemMatrices& out) const;
  static void scatter(const std::array<la::Index, 8>& d, const elem::SpatialStepMatrices& em,
                      SystemMatrices& out);

  db::Model model_;
  std::vector<double> EI_y_;
  std::optional<frames::AngleProfiles> rotation_;
  std::vector<bool> stationary_;                 // per region: the envelope (header comment)
  int root_element_ = -1;                        // the moving element whose left node is the root
  // Physical damping: the planar model of each plane (y: EI_z, z: EI_y), and for each planar
  // free DOF its free spatial DOF in the y and the z plane and the z plane's sign (Φ = −z_x).
  std::optional<BeamSystem> plane_y_;
  std::optional<BeamSystem> plane_z_;
  std::vector<std::array<la::Index, 2>> plane_dof_;
  std::vector<double> z_sign_;
  std::vector<la::Index> free_of_;               // unconstrained → free (−1: constrained)
  std::vector<std::array<la::Index, 8>> dofs_;   // per element, free indices (−1: constrained)
  la::Index n_free_ = 0;
  la::Index bandwidth_ = 0;                      // max |i − j| over each element's free DOFs
};

}  // namespace flexb::dyn
