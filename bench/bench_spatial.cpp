// Benchmarks of the spatial element (Ch. 6).
// Run: build/release/bench/bench_spatial --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
// BM_SpatialStep32/0 is one constant step of the undamped 32-DOF system, /1 with damping.
#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "data_base/nested.hpp"
#include "dynamic_equations/spatial_system.hpp"
#include "element_matrices/spatial_element.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "linear_algebra/linear_algebra.hpp"
#include "time_integration/time_integration.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <vector>

namespace {

using flexb::elem::RigidBodyMotion;
using flexb::elem::SpatialKinematics;
using flexb::elem::SpatialMatrices;

// A frame motion with every component non-zero: every term of the element is formed.
RigidBodyMotion full_motion() {
  RigidBodyMotion mo;
  mo.omega = {0.7, -0.4, 1.1};
  mo.omega_dot = {-0.2, 0.3, 0.5};
  mo.V = {0.2, -0.3, 0.5};
  mo.V_dot = {0.1, 0.4, -0.2};
  mo.a_x = 0.35;
  return mo;
}

// One spatial element's full set (m, k, k1–k8, c2, c3, ṁ, ċ2, ċ3, r1, r2, ṙ2, c_eq, k_eq, r_eq)
// with a tip mass and every rigid-body term.
void BM_SpatialElementFullSet(benchmark::State& state) {
  SpatialKinematics kin{0.1, 0.03, 0.04, 0.5, 0.2, 0.01, 0.4, 0.17, 0.3, 0.04};
  const flexb::elem::SpatialProperties props{0.0183, 0.061, 0.098};
  const RigidBodyMotion mo = full_motion();
  const flexb::elem::SpatialTerms terms{true, 0.002, true};
  SpatialMatrices out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kin);
    flexb::elem::spatial_element(kin, props, mo, terms, out);
    benchmark::DoNotOptimize(out);
  }
}

// The step's subset of the same element (m, c_eq, k_eq, r_eq: elem::spatial_step_matrices), the
// same instant, motion and tip mass: what one element costs a time step.
void BM_SpatialStepElement(benchmark::State& state) {
  SpatialKinematics kin{0.1, 0.03, 0.04, 0.5, 0.2, 0.01, 0.4, 0.17, 0.3, 0.04};
  const flexb::elem::SpatialProperties props{0.0183, 0.061, 0.098};
  const RigidBodyMotion mo = full_motion();
  const flexb::elem::SpatialTerms terms{true, 0.002, true};
  flexb::elem::SpatialStepMatrices out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kin);
    flexb::elem::spatial_step_matrices(kin, props, mo, terms, out);
    benchmark::DoNotOptimize(out);
  }
}

// The nested spatial beam of Sec. 6.7.3 (Table 6.4 layout: 4 nested, 4 extruding and 4 envelope
// elements, the envelope sharing the nested part's nodes; 9 nodes, root clamped: 32 DOFs):
// all 12 element sets formed and scatter-added into M, C_eq, K_eq, R_eq.
void BM_SpatialAssemble12(benchmark::State& state) {
  const double L = 0.6;
  const double L_dot = 0.4;
  const double L_ddot = 0.2;
  const double LE = 0.3;
  const double le = LE / 4;
  const RigidBodyMotion mo = full_motion();
  const flexb::elem::SpatialProperties beam{0.0183, 0.061, 0.098};
  const flexb::elem::SpatialProperties envelope{0.05, 0.9, 1.4};
  std::array<SpatialKinematics, 12> kin{};
  std::array<int, 12> left_node{};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto x = static_cast<double>(i);
    // nested part (6.70): constant length, material at L̇
    kin[i] = {le, 0.0, 0.0, L + LE - x * le, L_dot, L_ddot, x * le, 0.0, L_dot, L_ddot};
    left_node[i] = static_cast<int>(i);
    // extruding part (6.71): l = L/4, d = L(1 − i/4)
    const double f = 1.0 - x / 4.0;
    kin[4 + i] = {L / 4,         L_dot / 4,         L_ddot / 4, L * f, L_dot * f, L_ddot * f,
                  LE + L - L * f, L_dot - L_dot * f, L_dot,      L_ddot};
    left_node[4 + i] = static_cast<int>(4 + i);
    // envelope (6.72): stationary material, shares the nested part's nodes 0..4
    kin[8 + i] = {le, 0.0, 0.0, LE - x * le, 0.0, 0.0, x * le, 0.0, 0.0, 0.0};
    left_node[8 + i] = static_cast<int>(i);
  }
  const flexb::la::Index n_dof = 32;
  flexb::la::Matrix M = flexb::la::zeros(n_dof, n_dof);
  flexb::la::Matrix C = M;
  flexb::la::Matrix K = M;
  flexb::la::Vector R = flexb::la::zeros(n_dof);
  SpatialMatrices e;
  for (auto _ : state) {
    M.setZero();
    C.setZero();
    K.setZero();
    R.setZero();
    for (std::size_t i = 0; i < 12; ++i) {
      const bool tip = i == 7;
      flexb::elem::spatial_element(kin[i], i < 8 ? beam : envelope, mo,
                                   {i < 8, 0.0006436149, tip}, e);
      const flexb::la::Index base = 4 * left_node[i] - 4;  // node 0 is clamped
      for (flexb::la::Index r = 0; r < 8; ++r) {
        if (base + r < 0) {
          continue;
        }
        R(base + r) += e.r_eq(r);
        for (flexb::la::Index c = 0; c < 8; ++c) {
          if (base + c < 0) {
            continue;
          }
          M(base + r, base + c) += e.m(r, c);
          C(base + r, base + c) += e.c_eq(r, c);
          K(base + r, base + c) += e.k_eq(r, c);
        }
      }
    }
    benchmark::DoNotOptimize(K.data());
    benchmark::DoNotOptimize(R.data());
  }
}

/// The nested spatial beam of Sec. 6.7.3 as scenes/ch6-spatial-nested-tip-mass.toml gives it
/// (Table 6.4; the inferred sections of that scene): 12 elements, 32 DOFs, L(t) of (6.66), the
/// tip mass, θ_X, θ_Y, θ_Z of (6.67)–(6.69); with or without the damping of Sec. 4.1.1.
flexb::dyn::SpatialBeamSystem nested_spatial(const bool damped) {
  flexb::db::NestedSpec n;
  n.support = flexb::db::EnvelopeSupport::cantilever;
  n.beam = {0.018389, 0.74492};
  n.envelope = {0.0216, 2.32167};
  n.envelope_length = 0.3;
  flexb::db::ModelSpec s = flexb::db::nested_beam_spec(n);
  s.cause = flexb::db::Cause::root_force;
  s.tip_mass = 643.6149e-6;
  s.profile = flexb::kin::smooth_ramp(0.35, 0.7, 2.4, true);
  if (damped) {
    s.damping.kind = flexb::db::DampingKind::yuh_young;
  }
  s.effects = flexb::db::implied_effects(s);
  const flexb::db::Model m(s);
  std::vector<double> EI_y;
  for (const flexb::db::RegionSpec& r : m.regions()) {
    EI_y.push_back(r.name == "envelope" ? 0.711667 : 0.098288);
  }
  namespace frames = flexb::frames;
  const frames::AngleProfiles rotation{frames::linear_then_hold(1.0, 2.4),
                                       frames::smooth_ramp(0.0, 1.57, 2.4, true),
                                       frames::smooth_ramp(0.0, 1.57, 2.4, true)};
  return {m, EI_y, rotation};
}

// One constant Newmark step of the 32-DOF nested spatial beam (12 elements) of `flexb run
// scenes/ch6-spatial-nested-tip-mass.toml`: forming M, C_eq, K_eq, R_eq (every rotation term,
// the tip mass; with range(0) = 1 each plane's Rayleigh C_p, an eigen-solve of each plane's
// 16-DOF model per step), the effective matrix, its LU factorisation, the solve, the update.
// 100 steps of 1 ms from the tip-load shape per iteration; counter "step" = time per step.
void BM_SpatialStep32(benchmark::State& state) {
  const flexb::dyn::SpatialBeamSystem system = nested_spatial(state.range(0) == 1);
  const flexb::la::Vector y0 = system.tip_load_shape(0.35, 0.01, 0.01);
  const flexb::la::Vector v0 = flexb::la::zeros(system.n_dofs());
  flexb::integ::Options o;
  o.control = flexb::integ::StepControl::constant;
  o.dt = 1e-3;
  o.t_end = 0.1;
  o.output_interval = o.t_end;
  long steps = 0;
  for (auto _ : state) {
    const flexb::integ::Summary r = flexb::integ::integrate(system, y0, v0, o);
    steps += r.steps;
    benchmark::DoNotOptimize(r.final_state.y.data());
  }
  state.counters["step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

// @req NFR-SPAT-1
BENCHMARK(BM_SpatialElementFullSet);
// @req NFR-SPAT-3
BENCHMARK(BM_SpatialStepElement);
// @req NFR-SPAT-2
BENCHMARK(BM_SpatialAssemble12);
// @req NFR-SPAT-3
BENCHMARK(BM_SpatialStep32)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
