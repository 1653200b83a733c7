// flexb scene-check SCENE: validate a scene and print it resolved (every default, the derived
// quantities, the effects that will be modelled), then what a run of it would be (the modes with
// their damping ratios, L at the end, the largest U, the steps and the history's size) and, on
// standard error, warnings about values that are legal but likely mistakes. `--template` prints
// a complete annotated scene. Keys: docs/scenes.md.
#include "flexb/analyses.hpp"
#include "flexb/command.hpp"
#include "output/output.hpp"
#include "problem_definition/model.hpp"
#include "problem_definition/scene.hpp"

#include "contracts/contracts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace flexb::cli {

namespace {

/// A complete scene: every table and key, units, defaults, the equation each comes from. It
/// passes scene-check without a warning (tests/flexb/test_scene_check.cpp).
constexpr const char* kTemplate = R"(# A complete flexb scene: every table and key, with its unit and default. Keys that are
# commented out are alternatives or optional; uncomment what you need. Units are SI (m, kg, s,
# N, Pa). The reference of every key: docs/scenes.md. Check a scene: flexb scene-check FILE.
# This one: a 3 mm x 50 mm aluminium strip deployed from 0.5 m to 2 m in 10 s, then held.
title = "Aluminium strip deployed from 0.5 m to 2 m"   # shown in outputs and plots (default "")

[beam]                  # the moving beam: rho_A and EI, or a material and a section
material = "aluminium"  # "aluminium" (E 70 GPa, 2700 kg/m^3) | "steel" (210 GPa, 7850 kg/m^3)
# E = 70.0e9            # Pa, instead of material (with density); not GPa
# density = 2700.0      # kg/m^3, instead of material (with E); not g/cm^3
section = { shape = "rectangle", width = 0.05, thickness = 0.003 }   # m; bends through thickness
# section = { shape = "circle", diameter = 0.02 }                           # m
# section = { shape = "hollow-circle", diameter = 0.03, inner_diameter = 0.026 }   # m
# section = { shape = "hollow-rectangle", width = 0.04, height = 0.02, wall = 0.002 }   # m; bends through height
# rho_A = 0.405         # kg/m   } instead of material and section:
# EI = 7.875            # N m^2  } mass per length and flexural rigidity
# model = "planar"      # "planar" (default) | "spatial": the 8-DOF element of Ch. 6, deflections
                        # y and z (flexb run and scene-check only); then, instead of EI:
# EI_z = 7.875          # N m^2, spatial: bending in x-y (deflection y; the planar EI's role)
# EI_y = 0.7875         # N m^2, spatial: bending in x-z (deflection z); a section gives both
                        # (E I_z with its width along y, E I_y with its thickness along z)
elements = 4            # variable-domain elements on the protruding part (1 to 1000)
# length = 1.7          # m, L_B: total beam length (with a simply-supported [envelope] only)
# left_elements = 4     # elements of the retracting left part (simply-supported [envelope] only)

[axial]                 # the prescribed protruding length L(t)
profile = "smooth-ramp" # L = L0 + c/tau (t - tau/(2 pi) sin(2 pi t/tau))            Eq. (4.4)
L0 = 0.5                # m, L at t = 0
c = 1.5                 # m, the extension (negative: retraction)
tau = 10.0              # s, the duration of the ramp
hold = true             # L stays at L0 + c after tau (default false: the ramp goes on) Eq. (6.66)
cause = "root-force"    # "root-force" (default) | "acceleration-field": no k2 matrix   Sec. 2.1
# quasi_static = false # true: L from the profile, dL/dt = d2L/dt2 = 0 in the equations Sec. 6.7.2
# profile = "polynomial" : L = L0 + v t + a t^2/2                                     Eq. (4.3)
# v = -0.1145           # m/s (polynomial, perturbed; default 0)
# a = 0.0               # m/s^2 (polynomial; default 0)
# profile = "parabolic"  : L = eta sqrt(t), needs time.start > 0                      Eq. (4.8)
# eta = 2.0             # m/s^0.5
# profile = "perturbed"  : L = L0 (1 + epsilon sin(omega t)) + v t                     Eq. (4.16)
# epsilon = 0.0133      # relative amplitude, in (-1, 1)
# omega = 79.08         # rad/s

[tip]
support = "free"        # "free" (default) | "pinned" | "clamped"
mass = 0.0              # kg, a point mass at the tip (default 0; not grams)      Eq. (4.10)
# mass_ratio = 0.1      # instead of mass: m = mass_ratio rho_A L(t_start)
# at = "tip"            # "tip" (default) | "left-tip": the mass on the retracting left tip of a
                        # beam in a simply-supported [envelope] (Sec. 4.3; support "free";
                        # mass_ratio then of the left part, L_B - L(t_start) - L_E)

[damping]               # omit the table for no physical damping
modal_ratios = [0.01, 0.01]   # xi1, xi2 of modes 1 and 2: C_p = alpha_c M + beta_c K (Eq. 4.2),
                              # a Rayleigh fit, so higher modes get more damping
# model = "yuh-young"         # instead: xi_i = c_i/(4 L^2 omega_i) measured by Yuh & Young (Eq. 5.13)

[initial]
tip_deflection = 0.01   # m, the static shape of a tip load (default 0: at rest)
# shape = "similarity-1" # instead: the first similarity mode (parabolic profile only)
# tip_deflection_z = 0.01 # m, spatial only: the tip's z in the same static shape (default 0)

[time]                  # used by flexb run and flexb accuracy
start = 0.0             # s (default 0; > 0 for the parabolic profile)
end = 12.0              # s
step = "adaptive"       # "adaptive" (default: the jerk rule, App. C) | "constant" | "error"
dt = 1.0e-6             # s, the initial (adaptive, error) or fixed (constant) step; default min(1e-6, end - start)
jerk_critical = 1.0e-5  # J_cr of the jerk rule (default 1e-5)                  App. C, Eq. (48)
output_interval = 0.01  # s, a history row every 0.01 s (default 0: every step, see max_rows)
method = "newmark"      # "newmark" (default; alpha 1/4, delta 1/2) | "generalized-alpha" | "radau-iia" (step error|constant) | "auto" (step error)
# rho_inf = 0.8         # spectral radius at infinity, [0, 1] (generalized-alpha only; default 0.8)
# tolerance = 1.0e-4    # relative local error per step (step = "error" only; default 1e-4); with method = "auto" the tip-error target in m
dt_floor = 0.0          # s, a smaller step is a step collapse (default 0: 1e-12 (end - start))
max_steps = 10000000    # step attempts allowed (default 1e7)
max_rows = 10000        # output_interval = 0: at most one row per (end - start)/max_rows (0: every step)
max_wall_seconds = 0.0  # s of wall-clock time allowed (default 0: no limit)
max_growth = 0.0        # bound on max|Y|/|Y(start)| (default 0: no bound; growth is physics)

[stability]             # used by flexb stability
U_max = 20.0            # sweep U = v L sqrt(rho_A/EI) from 0 to U_max                  Eq. (5.12)
direction = "extrusion" # "extrusion" | "retraction" (default: the sign of v, or c for smooth-ramp)
frozen_L = 0.5          # m, the frozen length (default L0; 1 m for parabolic)

[field]                 # a uniform transverse acceleration field, as gravity acts  Sec. 4.3
y = 0.0                 # m/s^2 (default 0); -9.81 pulls every mass toward -y

[rotation]              # the wall frame's prescribed rotation                 Ch. 6
z = { profile = "constant", omega = 0.0 }   # rad/s about Z (0: no rotation)     Sec. 6.7.2
# z = { profile = "link", theta0 = 1.0, tau = 0.5 }       # rad, s                Eq. (6.62)
# z = { profile = "smooth-ramp", theta0 = 0.0, d = 1.0, tau = 1.0, hold = true }   Eq. (6.65)
# z = { profile = "linear", rate = 0.5, until = 2.0 }     # rad/s, s              Eq. (6.67)
# z = { profile = "spin-up", omega = 6.0, tau = 15.0 }    # rad/s, s  Kane, Ryan & Banerjee (1987)
# x = { profile = "constant", omega = 0.0 }   # about X: the spatial model only (zyx order)
# y = { profile = "constant", omega = 0.0 }   # about Y: the spatial model only
# [rotation.x]          # the keys of x = { ... }, y = { ... } and z = { ... }
# profile = "constant"  omega = 0.0  theta0 = 0.0  d = 0.0  tau = 1.0  hold = false
# rate = 0.0  until = 1.0
# [rotation.y]          # as [rotation.x]
# profile = "constant"  omega = 0.0  theta0 = 0.0  d = 0.0  tau = 1.0  hold = false
# rate = 0.0  until = 1.0
# [rotation.z]          # the keys of z = { ... } above
# profile = "constant"  omega = 0.0  theta0 = 0.0  d = 0.0  tau = 1.0  hold = false
# rate = 0.0  until = 1.0

# [[load]]              # a transverse nodal force, one table per force        Sec. 4.3
# on = "beam"           # "beam" (default) | "envelope"
# node = "tip"          # "tip" | "left-tip" | "root" | an integer counted from the root
# direction = "y"       # "y" (default)
# force = 1.0           # N, constant; or one value per time:
# time = [0.0, 0.1]     # s, with force = [0.0, 1.0]: piecewise linear, held outside

# [envelope]            # the beam slides through a flexible envelope beam      Secs. 4.3, 5.2.3
# support = "cantilever" # "cantilever" | "simply-supported" (then beam.length is required)
# length = 0.3          # m, L_E
# rho_A = 0.05          # kg/m, the envelope's
# EI = 1.5              # N m^2, the envelope's
# EI_z = 1.5            # N m^2 } spatial: instead of EI, the envelope's rigidities in x-y
# EI_y = 0.5            # N m^2 } and x-z (a spatial envelope is "cantilever")
# elements = 4          # elements of the envelope and of the nested part (default 4)

# [pipe]                # a pipe conveying fluid instead of a beam: only [pipe], [stability]
# supports = "pinned-pinned"   # "pinned-pinned" | "clamped-clamped" | "clamped-free"  Sec. 5.6
# beta = 0.1            # M/(M + m), in [0, 1)                                       Eq. (5.25)
# elements = 10
)";

struct SceneCheckOptions {
  SceneInput scene;
  bool json = false;
  bool quiet = false;  ///< accepted as every analysis command accepts it (no progress line)
  bool print_template = false;
};

/// What a run of the scene would be: the profile sampled over [time.start, time.end].
struct Outlook {
  double L_end = 0.0;
  double L_min = 0.0;
  double L_max = 0.0;
  double t_L_min = 0.0;
  double U_max_abs = 0.0;  ///< max |U| = max |L L̇| √(ρA/EI) over the samples
  double t_U_max = 0.0;
  double steps = 0.0;      ///< exact for a constant step, else the lower estimate below
  double steps_high = 0.0; ///< adaptive: the higher estimate (0: constant step)
  bool steps_exact = false;
  double rows = 0.0;       ///< history.csv rows
};

/// The checks of a beam scene: the modes at L(t_start) and at the shortest length of the run.
struct Checks {
  ModalTable modes;
  double T1_start = 0.0;  ///< s, first period at L(t_start) (0: unknown)
  double T1_min = 0.0;    ///< s, first period at the shortest length over the run
  double T_high_min = 0.0;  ///< s, the period of the mesh's highest mode at the shortest length
  std::optional<Outlook> run;
  std::optional<RunEstimate> estimate;  ///< with [time]: the probe's estimate (run_estimate.cpp)
  std::vector<std::string> warnings;
};

constexpr long kProbeAttempts = 2000;  // the estimate's probe: milliseconds for a small mesh

constexpr int kProfileSamples = 2000;   // the profile is smooth: 2000 samples locate its extremes
constexpr double kCellBytes = 18.0;     // a CSV cell: a shortest round-trip double and a comma
constexpr int kHistoryColumns = 6;      // t, L, tip_y, energy, dt, error_estimate

double first_period(const ModalTable& t) {
  return t.ok && !t.omega.empty() && t.omega[0] > 0.0 ? 2.0 * std::numbers::pi / t.omega[0] : 0.0;
}

double highest_period(const ModalTable& t) {
  return t.ok && !t.omega.empty() ? 2.0 * std::numbers::pi / t.omega.back() : 0.0;
}

Outlook outlook(const scene::Scene& s, const db::Model& model, const Checks& c) {
  const scene::Time& tm = *s.time;
  Outlook o;
  o.L_min = s.derived.L;
  o.L_max = s.derived.L;
  o.t_L_min = tm.start;
  const double root = std::sqrt(s.beam->rho_A / s.beam->EI);
  for (int k = 0; k <= kProfileSamples; ++k) {
    const double t = tm.start + (tm.end - tm.start) * k / kProfileSamples;
    const db::AxialState a = model.axial_state(t);
    o.L_max = std::max(o.L_max, a.L);
    if (a.L < o.L_min) {
      o.L_min = a.L;
      o.t_L_min = t;
    }
    if (const double U = std::abs(a.L * a.L_dot) * root; U > o.U_max_abs) {
      o.U_max_abs = U;
      o.t_U_max = t;
    }
  }
  o.L_end = model.axial_state(tm.end).L;
  const double span = tm.end - tm.start;
  o.steps_exact = tm.step == scene::StepControl::constant;
  // An adaptive count is known only after the run; the jerk rule's steps fell between these two
  // on the shipped examples (T1/20: a step that follows mode 1; T_n/10: one that follows the
  // mesh's highest mode, which damping or a smooth start leave unexcited).
  const auto steps_of = [&](const double step) { return step > 0.0 ? std::ceil(span / step) : 0.0; };
  o.steps = o.steps_exact ? integ::estimated_steps(integration_options(tm)) : steps_of(c.T1_min / 20.0);
  o.steps_high = o.steps_exact ? 0.0 : steps_of(c.T_high_min / 10.0);
  o.rows = tm.output_interval > 0.0 ? std::floor(span / tm.output_interval) + 2.0 : o.steps + 1.0;
  if (tm.output_interval <= 0.0 && tm.max_rows > 0) {
    o.rows = std::min(o.rows, static_cast<double>(tm.max_rows) + 2.0);
  }
  return o;
}

std::string text(const double x) { return out::format_double(x); }

/// A value with four significant digits, for the summary lines.
std::string short_text(const double x) {
  std::array<char, 32> b{};
  (void)std::snprintf(b.data(), b.size(), "%.4g", x);
  return b.data();
}

/// The beam key that sets its stiffness, for a warning about it.
std::string stiffness_key(const scene::Beam& b) {
  if (b.source == scene::BeamSource::direct) {
    return "beam.EI = " + text(b.EI);
  }
  return b.material == "custom" ? "beam.E = " + text(b.E) : "beam.section";
}

/// Warnings about the material and the section (legal values, likely unit mistakes).
void beam_warnings(const scene::Scene& s, const double L_min, std::vector<std::string>& w) {
  const scene::Beam& b = *s.beam;
  if (b.source != scene::BeamSource::material_and_section) {
    return;
  }
  if (b.material == "custom" && (b.E < 1e8 || b.E > 1.2e12)) {
    w.push_back("beam.E = " + text(b.E) + " Pa is outside 1e8 to 1.2e12 Pa, the range of "
                "solid engineering materials (E in GPa or MPa instead of Pa? 70 GPa is 70e9)");
  }
  if (b.material == "custom" && (b.density < 100.0 || b.density > 2.3e4)) {
    w.push_back("beam.density = " + text(b.density) + " kg/m^3 is outside 100 to 23000 kg/m^3 "
                "(g/cm^3 instead of kg/m^3? 2.7 g/cm^3 is 2700 kg/m^3)");
  }
  const scene::Section& sec = b.section;
  const double depth = std::max({sec.thickness, sec.diameter, sec.height});
  if (depth > L_min / 10.0) {
    w.push_back("beam.section: its depth " + short_text(depth) + " m is above L/10 = " +
                short_text(L_min / 10.0) + " m at the shortest length of the scene; the "
                "Euler-Bernoulli beam (Sec. 2.1) needs a slender beam (mm entered as m?)");
  }
}

/// Warnings that need the modes or the run (a step, an end time, a tip mass).
void run_warnings(const scene::Scene& s, const Checks& c, std::vector<std::string>& w) {
  const double beam_mass = s.beam->rho_A * s.derived.L;
  if (s.derived.tip_mass > 10.0 * beam_mass) {
    w.push_back("tip.mass = " + text(s.derived.tip_mass) + " kg is above 10 times the beam's " +
                short_text(beam_mass) + " kg at L(t_start) (grams instead of kg?)");
  }
  if (c.T1_start > 0.0 && 1.0 / c.T1_start < 0.1) {
    w.push_back(stiffness_key(*s.beam) + ": the first natural frequency " +
                short_text(1.0 / c.T1_start) + " Hz at L(t_start) is below 0.1 Hz (EI in N mm^2, "
                "E in GPa, or a density in g/cm^3?)");
  }
  if (!c.run) {
    return;
  }
  const scene::Time& tm = *s.time;
  const Outlook& o = *c.run;
  if (c.T1_min > 0.0 && tm.dt > c.T1_min / 20.0) {
    w.push_back("time.dt = " + text(tm.dt) + " s is above a twentieth of the first period (" +
                short_text(c.T1_min) + " s at L = " + short_text(o.L_min) + " m): " +
                (tm.step == scene::StepControl::constant ? "the fixed step" : "the first step") +
                " cannot follow mode 1");
  }
  if (c.T1_start > 0.0 && tm.end - tm.start > 1e4 * c.T1_start) {
    w.push_back("time.end = " + text(tm.end) + " s spans " +
                short_text((tm.end - tm.start) / c.T1_start) +
                " first periods, above 10^4 (a time in ms entered as s?)");
  }
  if (o.L_min < s.derived.L / 20.0) {
    w.push_back("time.end = " + text(tm.end) + " s: the retraction takes L down to " +
                short_text(o.L_min) + " m at t = " + short_text(o.t_L_min) + " s, below L(t_start)/20 = " +
                short_text(s.derived.L / 20.0) + " m; frequencies grow as 1/L^2 and the step and "
                "the run's cost with them (is time.end meant to be that late?)");
  }
}

Checks checks_of(const scene::Scene& s) {
  Checks c;
  const db::Model model(scene::model_spec(s));
  c.modes = modal_table(s, model, s.derived.L);
  c.T1_start = first_period(c.modes);
  c.T1_min = c.T1_start;
  c.T_high_min = highest_period(c.modes);
  if (s.time) {
    c.run = outlook(s, model, c);
    if (c.run->L_min < s.derived.L) {
      const ModalTable shortest = modal_table(s, model, c.run->L_min);
      c.T1_min = first_period(shortest);
      c.T_high_min = highest_period(shortest);
      c.run = outlook(s, model, c);  // the step estimate with the shortest periods
    }
    c.estimate = estimate_run(s, kProbeAttempts);
    if (c.estimate->steps > 0.0 && s.time->output_interval <= 0.0) {
      c.run->rows = c.estimate->steps + 1.0;
      if (s.time->max_rows > 0) {
        c.run->rows = std::min(c.run->rows, static_cast<double>(s.time->max_rows) + 2.0);
      }
    }
    for (std::string& w : budget_warnings(s, *c.estimate)) {
      c.warnings.push_back(std::move(w));
    }
  }
  beam_warnings(s, c.run ? c.run->L_min : s.derived.L, c.warnings);
  run_warnings(s, c, c.warnings);
  return c;
}

/// The probe's estimate of the run's steps and CPU time, as comment lines.
std::string estimate_text(const RunEstimate& e) {
  if (e.steps <= 0.0) {
    return "#   estimate: none (the probe stopped after " + std::to_string(e.probe_attempts) +
           " steps at t = " + short_text(e.probe_t) + " s: " +
           std::string(integ::to_string(e.probe_status)) + ")\n";
  }
  const std::string how =
      e.exact ? (e.probe_t > 0.0 && e.probe_attempts == static_cast<long>(e.steps)
                     ? "the probe ran the whole scene"
                     : "constant step")
              : "a probe of " + std::to_string(e.probe_attempts) + " steps to t = " +
                    short_text(e.probe_t) + " s, extrapolated by the integral of 1/L^2";
  return "#   estimate: " + short_text(std::round(e.steps)) + " steps (" + how +
         "), about " + short_text(e.cpu_seconds) + " s of CPU for the integration\n";
}

/// The columns of the scene's history.csv without --invariants: a spatial scene adds tip_z.
int history_columns(const scene::Scene& s) { return kHistoryColumns + (s.is_spatial() ? 1 : 0); }

/// The checks as comments after the resolved scene (which stays a scene).
std::string checks_text(const scene::Scene& s, const Checks& c) {
  std::string t = "\n# checks:\n";
  if (c.modes.ok) {
    t += "#   modes of the stationary beam at L(t_start) = " + short_text(s.derived.L) + " m" +
         (s.is_spatial() ? " (the x-y plane, EI_z; those of the x-z plane follow from EI_y)"
                         : "") +
         ":\n";
    t += modal_table_text(c.modes, "#   ");
  } else {
    t += "#   modes: the eigen-solve failed at L(t_start)\n";
  }
  if (!c.run) {
    return t + "#   no [time]: flexb run needs it\n";
  }
  const Outlook& o = *c.run;
  const scene::Time& tm = *s.time;
  t += "#   at time.end = " + short_text(tm.end) + " s: L = " + short_text(o.L_end) +
       " m; over the run L is in [" + short_text(o.L_min) + ", " + short_text(o.L_max) + "] m\n";
  t += "#   largest |U| = |L dL/dt| sqrt(rho_A/EI) over the run: " + short_text(o.U_max_abs) +
       " at t = " + short_text(o.t_U_max) + " s\n";
  if (o.steps_exact) {
    t += "#   steps: " + short_text(o.steps) + " (constant step)\n";
  } else if (o.steps > 0.0) {
    t += "#   steps: known after the run (the step adapts); expect about " + short_text(o.steps) +
         " (steps of a twentieth of the shortest first period, " + short_text(c.T1_min) +
         " s) to " + short_text(o.steps_high) + " (a tenth of the mesh's highest period, " +
         short_text(c.T_high_min) + " s); time.max_steps = " + std::to_string(tm.max_steps) +
         "\n";
  }
  if (c.estimate) {
    t += estimate_text(*c.estimate);
    if (tm.method == scene::Method::automatic) {
      t += "#   time.method = \"auto\" (tip-error target " + short_text(tm.tolerance) +
           " m): " + std::string(integ::to_string(c.estimate->method)) +
           ", step \"error\", relative tolerance " + short_text(c.estimate->tolerance) +
           " (target / S, S = " + short_text(c.estimate->error_scale) +
           " m the error rule's scale at the start), checked against a run at it / sqrt(10)\n";
    }
  }
  const int columns = history_columns(s);
  t += "#   history.csv: about " + short_text(o.rows) + " rows, " +
       short_text(o.rows * columns * kCellBytes / 1e6) + " MB (" + std::to_string(columns) +
       (s.is_spatial() ? " columns)\n" : " columns; more with --invariants)\n");
  return t;
}

out::Json checks_json(const Checks& c, const int columns) {
  out::Json j;
  if (c.modes.ok) {
    j.set("frequencies_hz", out::Json::numbers(c.modes.hz));
    if (!c.modes.xi.empty()) {
      j.set("damping_ratios", out::Json::numbers(c.modes.xi));
    }
  }
  if (c.run) {
    j.set("L_end", c.run->L_end).set("L_min", c.run->L_min).set("U_max_abs", c.run->U_max_abs);
    if (c.run->steps_exact) {
      j.set("steps", c.run->steps);
    } else {
      j.set("steps_low", c.run->steps).set("steps_high", c.run->steps_high);
    }
    j.set("history_rows", c.run->rows);
    j.set("history_bytes", c.run->rows * columns * kCellBytes);
  }
  if (c.estimate) {
    j.set("steps_estimate", c.estimate->steps)
        .set("steps_estimate_exact", c.estimate->exact)
        .set("cpu_seconds_estimate", c.estimate->cpu_seconds);
    if (c.estimate->error_scale > 0.0) {  // time.method = "auto": the choice (R-INT-23)
      j.set("auto_method", std::string(integ::to_string(c.estimate->method)))
          .set("auto_tolerance", c.estimate->tolerance)
          .set("auto_error_scale", c.estimate->error_scale);
    }
  }
  j.set("warnings", out::Json::strings(c.warnings));
  return j;
}

out::Json derived_json(const scene::Scene& s) {
  const scene::Derived& d = s.derived;
  out::Json derived;
  derived.set("t_start", d.t_start)
      .set("L", d.L)
      .set("L_dot", d.L_dot)
      .set("L_ddot", d.L_ddot)
      .set("rho_A", s.beam->rho_A)
      .set("EI", s.beam->EI)
      .set("U", d.U)
      .set("element_length", d.element_length)
      .set("tip_mass", d.tip_mass)
      .set("tip_mass_ratio", d.tip_mass_ratio);
  return derived;
}

int scene_check(const SceneCheckOptions& o) {
  if (o.print_template) {
    std::cout << kTemplate;
    return kSuccess;
  }
  if (o.scene.path.empty()) {
    throw InvalidArgument("flexb scene-check", "scene", "(missing)",
                          "a scene file, or --template for a complete annotated scene");
  }
  const scene::Scene s = o.scene.read();
  const std::optional<Checks> c = s.is_pipe() ? std::nullopt : std::optional(checks_of(s));
  if (c) {
    for (const std::string& w : c->warnings) {
      std::cerr << "flexb scene-check: warning: " << w << "\n";
    }
  }
  if (!o.json) {
    std::cout << scene::resolved_toml(s) << (c ? checks_text(s, *c) : std::string());
    return kSuccess;
  }
  out::Json j;
  j.set("file", s.file).set("title", s.title).set("effects", out::Json::strings(s.effects.names()));
  if (c) {
    j.set("derived", derived_json(s));
    j.set("checks", checks_json(*c, history_columns(s)));
  }
  return print_result(j.dump());
}

}  // namespace

Registration register_scene_check(CLI::App& app) {
  return make_registration<SceneCheckOptions>(
      app, "scene-check",
      "Validate a scene and print it resolved: every default filled in, the derived quantities "
      "(rho_A, EI, tip mass, U at the start), the effects that will be modelled, the modes with "
      "their damping ratios, L at the end, the largest U, the steps and the history's size; "
      "warnings on standard error for legal values that are likely mistakes (exit status 0)",
      "flexb scene-check scenes/example-retraction.toml   (flexb scene-check --template > my.toml)",
      [](CLI::App& cmd, SceneCheckOptions& opts) {
        add_scene_argument(cmd, opts.scene);
        cmd.get_option("scene")->required(false);
        cmd.add_flag("--template", opts.print_template,
                     "Print a complete annotated scene (every table and key, units, defaults) "
                     "to start from; it passes scene-check");
        cmd.add_flag("--json", opts.json,
                     "Print the derived quantities, effects, checks and warnings as JSON");
        cmd.add_flag("-q,--quiet", opts.quiet, "No progress line on standard error (none is drawn)");
      },
      scene_check);
}

}  // namespace flexb::cli
