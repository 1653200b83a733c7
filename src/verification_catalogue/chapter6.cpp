// Chapter 6 checks of the verification catalogue: the beam in a rotating frame (R-ROT-1,
// R-ROT-2, R-ROT-3). The rotating cantilever's frequencies against Wright, Smith, Thresher &
// Wang (1982, J. Appl. Mech. 49, Table 1); the rotating Yuh–Young runs of Sec. 6.7.2 against
// App. C Table 1 (steps, Δt_min of test cases 5, 6 and simulations 2, 4, 6, 8) and the text's
// "y_tip/L reaching 0.6" for simulation 8. The entries flexb does not reproduce (test cases 5
// and 6's Δt_min, simulation 6's steps, simulation 8's Δt_min) are known disagreements with
// their evidence (R-ROT-2); the others are checks of R-ROT-3.
#include "coordinate_transformation/coordinate_transformation.hpp"
#include "data_base/data_base.hpp"
#include "dynamic_equations/beam_system.hpp"
#include "dynamic_equations/static_shape.hpp"
#include "invariants/invariants.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "time_integration/time_integration.hpp"
#include "verification_catalogue/beam_data.hpp"
#include "verification_catalogue/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flexb::verify {

namespace {

/// Wright et al.'s (1982) Table 1, first flapwise mode ω L²√(ρA/EI) at Ω L²√(ρA/EI) = 1, 5, 10;
/// the axially rigid beam's in-plane frequency is √(ω² − Ω²).
void rotating_cantilever(std::vector<Check>& out) {
  constexpr std::array<std::pair<double, double>, 3> kTable{{{1.0, 3.6816}, {5.0, 6.4495},
                                                             {10.0, 11.2023}}};
  for (const auto& [spin, flap] : kTable) {
    db::ModelSpec spec = db::protruding_beam_spec(12, 1.0, 1.0);
    const frames::AngleProfile still = frames::constant_rate(0.0, 0.0);
    spec.rotation = db::RotationSpec{{still, still, frames::constant_rate(0.0, spin)}, 0.0};
    spec.effects = db::implied_effects(spec);
    const dyn::ModalResult m = dyn::natural_frequencies(db::Model(spec), 1.0);
    const double computed = m.status == la::Status::success ? m.omega(0) : std::nan("");
    const double published = std::sqrt(flap * flap - spin * spin);
    const std::string omega = std::to_string(static_cast<int>(spin));
    out.push_back(compare(
        "W1982/Omega" + omega + "/in-plane1", "R-ROT-1",
        "Wright et al. (1982) Table 1, Omega = " + omega + ", mode 1, by w_in^2 = w^2 - Omega^2",
        "first in-plane frequency w L^2 sqrt(rho_A/EI), 12 elements", published, computed,
        2e-4 * published,
        "the table's rounding (5e-5 on w, propagated) plus the 12-element h^4 error "
        "(below 5e-5 relative for mode 1), with room"));
  }
}

struct RotatingRun {
  long steps = 0;
  double dt_min = 0.0;        ///< after the start-up ramp, s
  double max_tip_ratio = 0.0; ///< max |y_tip|/L over the run
};

/// A Sec. 6.7.2 run: Yuh & Young's beam, 4 elements, root force, Yuh–Young damping (5.13), the
/// static tip-load shape with 0.024 m at the tip, the jerk rule of App. C over [0, t_end].
RotatingRun run(const kin::AxialProfile& length, const frames::AngleProfile& theta_z,
                const double t_end) {
  db::ModelSpec spec = db::protruding_beam_spec(4, kYuhYoungRhoA, kYuhYoungEI);
  spec.cause = db::Cause::root_force;
  spec.damping.kind = db::DampingKind::yuh_young;
  spec.profile = length;
  const frames::AngleProfile still = frames::constant_rate(0.0, 0.0);
  spec.rotation = db::RotationSpec{{still, still, theta_z}, 0.0};
  spec.effects = db::implied_effects(spec);
  const dyn::BeamSystem sys{db::Model(spec)};
  const db::Model& model = sys.model();
  integ::Options o;
  o.control = integ::StepControl::jerk;
  o.dt = 1e-6;
  o.jerk_critical = 1e-5;
  o.t_end = t_end;
  RotatingRun r;
  const integ::Sink sink = [&](const integ::Sample& x) {
    r.max_tip_ratio = std::max(r.max_tip_ratio, std::abs(inv::tip_deflection(model, x.state.y)) /
                                                    model.axial_state(x.state.t).L);
  };
  const la::Vector y0 = dyn::tip_load_shape(model, length.at(0.0).L, 0.024);
  const integ::Summary s = integ::integrate(sys, y0, la::zeros(model.n_dofs()), o, sink);
  r.steps = s.status == integ::Status::completed ? s.steps : 0;
  r.dt_min = s.dt_min_after_start;
  return r;
}

/// A known disagreement of one App. C Table 1 entry: flexb's value, its tolerance and reason,
/// and the evidence.
struct KnownEntry {
  double value = 0.0;
  double tolerance = 0.0;  ///< relative
  const char* reason = "";
  const char* evidence = "";
};

/// One rotating row of App. C Table 1: the run (Tables 6.2, 6.3) and its printed values.
struct RotatingRow {
  const char* id;      ///< "TC5", "SIM2", ...
  const char* source;  ///< "test case 5 (Table 6.2)", ...
  kin::AxialProfile length;
  frames::AngleProfile theta_z;
  double t_end;        ///< s
  double steps;        ///< Table 1, number of steps (variable time-step size)
  double dt_min;       ///< Table 1, Δt_min, s
  std::optional<KnownEntry> steps_known;
  std::optional<KnownEntry> dt_min_known;
};

constexpr const char* kInferred =
    "+-10 %: the beam data, end time and initial shape are inferred (SRS Sec. 5.3.1; "
    "Sec. 6.7.2), not printed with the table";
constexpr const char* kDigits =
    "+-2 %: printed to 3 digits; the start step depends on the inferred beam data";
constexpr const char* kStartRamp =
    "flexb's fourth step, the first the jerk rule sets after the x4 ramp 1e-6, 4e-6, 1.6e-5 s; "
    "+-2 %, as the published rows whose Delta t_min is that step (test cases 1-4, R-RUN-5)";
constexpr const char* kTinyStart =
    "App. C Table 1's constant-step count equals 1.2 s / Delta t_min (1.2/611,933 = 1.96e-6 s; "
    "1.2/752,823 = 1.59e-6 s), so the thesis's run did take a step that small. It lies between "
    "the second and third steps of the x4 start ramp from 1e-6 s; for it the rule must have "
    "limited the first increase to x2 (x1.6), i.e. a first jerk J_1 = J_cr/8 (J_cr/4): an "
    "acceleration change of about 1e6 in the first microsecond. flexb's first jerk is below "
    "J_cr/64 (its first increase is the full x4), as in the planar test cases 1-4, whose "
    "Delta t_min (the fourth step, 4.75e-5 ... 2.94e-5 s) Table 1 prints and flexb reproduces "
    "within 2 %; a steady rotation at 2.6 rad/s (Table 6.2) adds loads of order "
    "omega_z^2 y = 0.16 m/s^2, no jump. The text gives no cause for the thesis's tiny step";

std::vector<RotatingRow> rotating_rows() {
  const frames::AngleProfile spin = frames::constant_rate(0.0, 2.6);  // Sec. 6.7.2
  std::vector<RotatingRow> rows;
  rows.push_back({"TC5", "test case 5 (Table 6.2)", kin::polynomial(0.51, -0.072, 0.0), spin, 1.2,
                  1197.0, 0.0020e-3, std::nullopt,
                  KnownEntry{4.458e-5, 0.02, kStartRamp, kTinyStart}});
  rows.push_back({"TC6", "test case 6 (Table 6.2)", kin::polynomial(0.40, 0.035, 0.0), spin, 1.2,
                  1437.0, 0.0016e-3, std::nullopt,
                  KnownEntry{2.559e-5, 0.02, kStartRamp, kTinyStart}});
  const auto ramp = [](const double L0, const double c, const double tau) {
    return kin::smooth_ramp(L0, c, tau, false);  // (6.64)
  };
  const auto turn = [](const double d, const double tau) {
    return frames::smooth_ramp(0.0, d, tau, false);  // (6.65), Theta_o = 0
  };
  rows.push_back({"SIM2", "simulation 2 (Table 6.3)", ramp(0.35, 0.7, 1.2), turn(1.57, 1.2), 1.2,
                  1077.0, 0.0188e-3, std::nullopt, std::nullopt});
  rows.push_back({"SIM4", "simulation 4 (Table 6.3)", ramp(1.05, -0.7, 1.2), turn(1.57, 1.2), 1.2,
                  1065.0, 0.2410e-3, std::nullopt, std::nullopt});
  rows.push_back(
      {"SIM6", "simulation 6 (Table 6.3)", ramp(0.35, 0.7, 0.2), turn(1.57, 0.2), 0.2, 328.0,
       0.0188e-3,
       KnownEntry{382.0, 0.03,
                  "flexb's count (measured); +-3 % (11 steps): room for a few steps' change "
                  "with the platform's round-off, a larger drift fails",
                  "Table 1 prints 328 steps, 3 fewer than the non-rotating simulation 5 (331; "
                  "flexb 325, within 2 %): the thesis's rotating run took the non-rotating "
                  "run's steps. In flexb the turn of 1.57 rad in 0.2 s (6.65), peak base "
                  "acceleration 2 pi d/tau^2 = 247 rad/s^2, drives the tip to 0.85 m "
                  "(|y_tip|/L = 0.8; simulation 5: 0.026 m), and the jerk rule, absolute in "
                  "the acceleration (47), takes 93 of the 382 steps in 0.1-0.2 s against 44 "
                  "of simulation 5's. Its Delta t_min (the start ramp's, 1.88e-5 s) is the "
                  "table's. The thesis's Fig. 6.8 is missing from the text, so its amplitude "
                  "cannot be compared"},
       std::nullopt});
  rows.push_back(
      {"SIM8", "simulation 8 (Table 6.3)", ramp(1.05, -0.7, 0.2), turn(0.5, 0.2), 0.2, 435.0,
       0.2410e-3, std::nullopt,
       KnownEntry{1.579e-4, 0.02,
                  "flexb's smallest step after the ramp; +-2 % as the published Delta t_min",
                  "Table 1's 0.2410e-3 s is the value printed for simulations 3, 4 and 7 (all "
                  "start at L0 = 1.05 m), the start ramp's: flexb's fifth step is 2.413e-4 s, "
                  "0.1 % from it. flexb's smallest step, 1.579e-4 s, comes at t = 0.193 s, "
                  "L = 0.35 m, |y_tip| = 0.124 m: the frequencies of the retracted beam are 9x "
                  "those at 1.05 m and the rotation has raised the amplitude 5x (Sec. 6.7.2: "
                  "|y_tip|/L reaches 0.6; flexb 0.54). Without the rotation (simulation 7) the "
                  "late amplitude is 0.016 m and the smallest step is the ramp's"}});
  return rows;
}

/// One Table 1 entry: a compare, or a compare_known when the entry is a known disagreement.
Check table_entry(const RotatingRow& row, const std::string& what, const std::string& quantity,
                  const double published, const double computed, const double tolerance,
                  const char* reason, const std::optional<KnownEntry>& known) {
  std::string id = std::string("TableC1/") + row.id + "/" + what;
  std::string src = std::string("App. C Table 1, ") + row.source;
  if (!known) {
    return compare(std::move(id), "R-ROT-3", std::move(src), quantity, published, computed,
                   tolerance, reason);
  }
  return compare_known(std::move(id), "R-ROT-2", std::move(src), quantity, published, computed,
                       tolerance, reason,
                       {known->value, known->tolerance * known->value, known->reason},
                       known->evidence);
}

void yuh_young_rotating(std::vector<Check>& out) {
  for (const RotatingRow& row : rotating_rows()) {
    const RotatingRun r = run(row.length, row.theta_z, row.t_end);
    out.push_back(table_entry(row, "steps", "number of steps (jerk rule)", row.steps,
                              static_cast<double>(r.steps), 0.10 * row.steps, kInferred,
                              row.steps_known));
    out.push_back(table_entry(row, "dt_min", "dt_min after the x4 start-up ramp (s)", row.dt_min,
                              r.dt_min, 0.02 * row.dt_min, kDigits, row.dt_min_known));
    if (std::string(row.id) == "SIM8") {
      out.push_back(compare("S6.7.2/SIM8/tip-ratio", "R-ROT-3",
                            "Sec. 6.7.2, simulation 8: \"y_tip/L(t) reaching 0.6\"",
                            "max |y_tip|/L(t) over the run", 0.6, r.max_tip_ratio, 0.1,
                            "one significant digit in the text, and the beam data inferred"));
    }
  }
}

}  // namespace

std::vector<Check> chapter6_checks() {
  std::vector<Check> checks;
  rotating_cantilever(checks);
  yuh_young_rotating(checks);
  return checks;
}

}  // namespace flexb::verify
