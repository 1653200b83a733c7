// Chapter 4 checks of the verification catalogue: the thesis's time-integration runs.
// chapter4_checks() (part of all_checks()) holds the checks that take well under a second in
// a release build and seconds in the coverage build; chapter4_long_checks() the ones that need
// whole damped runs (0.15 s release, minutes in the coverage build):
//  - App. C Table 1: jerk-adaptive step counts and Δt_min of test cases 1–4 and simulations
//    1, 3, 5, 7 (damped, as Sec. 4.1.1 says the runs were);
//  - Sec. 4.1.4: the similarity run's maximum tip deviation (exact FE solution, 4 and 10
//    elements);
//  - Sec. 4.4, Table 4.3: the late-amplitude reduction by the axial perturbation;
//  - the accuracy of Table 1's runs against a converged reference (R-RUN-8), with the undamped
//    step counts in the quantity;
//  - R-INT-5 with the thesis's 4-element mesh: energy conservation over 10⁴ steps.
// Each check states its source and why its tolerance is what it is. The runs' data (beam,
// profile, damping, initial deflection) are those of beam_runs.cpp.
#include "dynamic_equations/beam_system.hpp"
#include "stability_analysis/families.hpp"
#include "verification_catalogue/beam_runs.hpp"
#include "verification_catalogue/check.hpp"


#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace flexb::verify {

namespace {

/// Two significant digits (for a quantity's text).
std::string short_value(const double x) { return significant(x, 2); }

/// Max tip error of a run against the reference, plus the reference's own error estimate (so
/// that an unconverged reference cannot make a run look accurate).
double run_error(const TipSamples& run, const TipReference& reference) {
  return max_difference(run.tip, reference.tip) + reference.error_estimate;
}

void table_one(std::vector<Check>& out) {
  struct Row {
    bool simulation;
    int k;
    double steps;
    double dt_min;  // s
  };
  // App. C, Table 1: number of steps (variable time-step size) and Δt_min (10⁻³ s).
  constexpr std::array<Row, 8> kTable{{{false, 1, 1331, 0.0475e-3},
                                       {false, 2, 1329, 0.0294e-3},
                                       {false, 3, 1194, 0.0468e-3},
                                       {false, 4, 1333, 0.0317e-3},
                                       {true, 1, 1059, 0.0188e-3},
                                       {true, 3, 836, 0.2410e-3},
                                       {true, 5, 331, 0.0188e-3},
                                       {true, 7, 297, 0.2410e-3}}};
  for (const Row& row : kTable) {
    const BeamCase c = row.simulation ? yuh_young_simulation(row.k, true)
                                      : yuh_young_test_case(row.k, true);
    const RunResult r = run_case(c, thesis_options(c));
    const std::string id = "TableC1/" + c.id;
    const std::string source = std::string("App. C Table 1, ") +
                               (row.simulation ? "simulation " : "test case ") +
                               std::to_string(row.k);
    out.push_back(compare(id + "/steps", "R-RUN-5", source, "number of steps (jerk rule)",
                          row.steps, static_cast<double>(r.summary.steps), 0.10 * row.steps,
                          "±10 %: the beam data, end time and initial shape are inferred "
                          "(SRS Sec. 5.3.1; Sec. 6.7.2), not printed with the table"));
    out.push_back(compare(id + "/dt_min", "R-RUN-5", source,
                          "Δt_min after the ×4 start-up ramp (s)", row.dt_min,
                          r.summary.dt_min_after_start, 0.02 * row.dt_min,
                          "±2 %: printed to 3 digits; the start step depends on the inferred "
                          "beam data"));
  }
}

/// R-RUN-8: the accuracy of Table 1's jerk-adaptive runs against a converged reference, and
/// the step count of the same run without damping (reported in the check's quantity).
void table_one_accuracy(std::vector<Check>& out) {
  constexpr double kInterval = 0.01;  // s, tip samples
  const std::array<std::pair<bool, int>, 8> kRows{{{false, 1}, {false, 2}, {false, 3}, {false, 4},
                                                   {true, 1}, {true, 3}, {true, 5}, {true, 7}}};
  for (const auto& [simulation, k] : kRows) {
    const BeamCase c = simulation ? yuh_young_simulation(k, true) : yuh_young_test_case(k, true);
    const BeamCase free = simulation ? yuh_young_simulation(k, false)
                                     : yuh_young_test_case(k, false);
    // Richardson reference from constant steps 5e-4/2.5e-4/1.25e-4 s (estimate ≤ 2.5e-6 m, a
    // few % of the errors, measured).
    const TipReference reference = converged_tip_reference(c, 2.5e-4, kInterval);
    const TipSamples run = sampled_tip(c, thesis_options(c), kInterval);
    double amplitude = 0.0;
    for (const double y : reference.tip) {
      amplitude = std::max(amplitude, std::abs(y));
    }
    const RunResult undamped = run_case(free, thesis_options(free));
    const std::string id = "TableC1/" + c.id + "/tip_error";
    out.push_back(compare(
        id, "R-RUN-8",
        std::string("App. C Table 1, ") + (simulation ? "simulation " : "test case ") +
            std::to_string(k) + " (accuracy, not printed)",
        "max |tip − converged reference| of the damped jerk run, " +
            std::to_string(run.summary.steps) + " steps (reference estimate " +
            short_value(reference.error_estimate) + " m; without damping the rule takes " +
            std::to_string(undamped.summary.steps) + " steps) (m)",
        0.0, run.summary.status == integ::Status::completed ? run_error(run, reference) : HUGE_VAL,
        0.02 * amplitude,
        "2 % of the run's largest |tip|: the Ch. 4 figures resolve about 1 % of full scale"));
  }
}

/// R-INT-5 on the beam with the thesis's mesh: a constant-length (L = 0.6 m) undamped 4-element
/// beam conserves the energy (4.5) over 10⁴ constant and ≥ 10⁴ jerk-varied steps.
void energy_conservation(std::vector<Check>& out) {
  BeamCase c;
  c.id = "ConstantLength";
  c.profile = kin::polynomial(0.6, 0.0, 0.0);
  c.cause = db::Cause::acceleration_field;
  c.t_end = 1.0;
  for (const auto control : {integ::StepControl::constant, integ::StepControl::jerk}) {
    integ::Options o = thesis_options(c);
    o.control = control;
    o.dt = 1e-4;
    o.jerk_critical = 3e-6;  // ≥ 10⁴ variable steps with 4 elements (measured 1.6e4)
    double e0 = -1.0;
    double worst = 0.0;
    const RunResult r = run_case(c, o, [&](const RunRow& row) {
      if (e0 < 0.0) {
        e0 = row.energy;
      }
      worst = std::max(worst, std::abs(row.energy - e0) / e0);
    });
    const std::string name(integ::to_string(control));
    out.push_back(compare("R-INT-5/n4/" + name + "/energy_drift", "R-INT-5",
                          "App. C (average acceleration); Newmark (1959)",
                          "max |E − E0|/E0 over " + std::to_string(r.summary.steps) + " " + name +
                              " steps, L = 0.6 m, undamped",
                          0.0, r.summary.steps >= 10000 ? worst : HUGE_VAL, 1e-8,
                          "exact in exact arithmetic; 1e-8 leaves room for 10⁴ steps of round-off"));
  }
}

void similarity(std::vector<Check>& out) {
  const std::array<int, 2> kElements{4, 10};
  const std::array<double, 2> kDeviation{0.09, 0.01};  // Sec. 4.1.4, m
  for (std::size_t i = 0; i < 2; ++i) {
    const int n = kElements[i];
    const stab::SimilarityPair p = stab::first_similarity_pair(n, kYuhYoungRhoA, kYuhYoungEI);
    const double eta = stab::similarity_eta(p.U, kYuhYoungRhoA, kYuhYoungEI);
    const SimilarityExact e = similarity_exact(n, kYuhYoungRhoA, kYuhYoungEI, eta, 1.0, p.S);
    std::vector<double> Ls;
    for (int k = 0; k <= 2000; ++k) {
      Ls.push_back(std::exp(std::log(38.8) * k / 2000.0));
    }
    const std::vector<double> tips = similarity_exact_tip(e, Ls);
    double deviation = 0.0;
    for (const double t : tips) {
      deviation = std::max(deviation, std::abs(t - tips.front()));
    }
    out.push_back(compare("S4.1.4/n" + std::to_string(n) + "/tip_deviation", "R-RUN-3",
                          "Sec. 4.1.4, " + std::to_string(n) + " elements",
                          "max tip deviation 1 m → 38.8 m, S_1 max component 1 (m)",
                          kDeviation[i], deviation, 0.005,
                          "half a unit of the printed digit (0.09, 0.01 m)"));
  }
}

/// Max |tip| over the last 20 % of a run (the "final stages" of Sec. 4.4).
double late_amplitude(const BeamCase& c) {
  double a = 0.0;
  (void)run_case(c, thesis_options(c), [&](const RunRow& row) {
    if (row.sample.state.t >= c.t_start + 0.8 * (c.t_end - c.t_start)) {
      a = std::max(a, std::abs(row.tip_y));
    }
  });
  return a;
}

void perturbation(std::vector<Check>& out) {
  // Table 4.3: ε and the (garbled) heading "ω1/√(2ω̂)" = 2.3452, read literally:
  // ω̂ = ω1²/(2·2.3452²) with ω1 the fundamental frequency at L0 (rad/s); this gives the
  // "high-frequency" perturbation the text describes (ω̂ ≈ 2.7 ω1 for test case 1), with
  // εL0 ≈ 7 mm as (4.17) says.
  const std::array<double, 2> kEpsilon{0.0133, 0.0165};
  const std::array<double, 2> kReduction{34.0, 43.0};  // % (Sec. 4.4)
  // % : what flexb computes with the literal reading (the evidence below).
  const std::array<double, 2> kLiteralReading{-13.2, 0.2};
  const std::array<std::string, 2> kEvidence{
      "with the literal reading of Table 4.3 (ω̂ = ω1²/(2·2.3452²) = 79 rad/s) the late "
      "amplitude of test case 1 grows by 13 %; a scan of ω̂ over 5…190 rad/s at ε = 0.0133 "
      "reduces it by at most 11 % (at 189 rad/s). The heading and (4.17) are garbled (SRS Sec. 9, "
      "known defects), so ω̂ cannot be recovered from the text",
      "with the literal reading (ω̂ = 183 rad/s) the late amplitude of test case 2 falls by "
      "0.2 %; a scan of ω̂ over 5…190 rad/s at ε = 0.0165 reduces it by at most 6 % (71 rad/s). "
      "The heading and (4.17) are garbled, so ω̂ cannot be recovered from the text"};
  for (int k = 1; k <= 2; ++k) {
    const auto i = static_cast<std::size_t>(k - 1);
    const BeamCase plain = yuh_young_test_case(k, true);
    const db::Model model = make_model(plain);
    const dyn::ModalResult modes = dyn::natural_frequencies(model, plain.profile.at(0.0).L);
    const double w1 = modes.omega(0);
    const auto& p = std::get<kin::Polynomial>(plain.profile.parameters());
    BeamCase perturbed = plain;
    perturbed.profile =
        kin::perturbed(p.L0, p.v, kEpsilon[i], w1 * w1 / (2.0 * 2.3452 * 2.3452));
    const double reduction = 100.0 * (1.0 - late_amplitude(perturbed) / late_amplitude(plain));
    out.push_back(compare_known("T4.3/TC" + std::to_string(k) + "/reduction", "R-RUN-4",
                                "Sec. 4.4, Table 4.3, test case " + std::to_string(k),
                                "late-amplitude reduction by the perturbation (%)",
                                kReduction[i], reduction, 5.0,
                                "5 %-points: read off Figs. 4.25, 4.26",
                                {kLiteralReading[i], 2.0,
                                 "flexb's value with the literal reading of Table 4.3; each late "
                                 "amplitude is within 1 % of its converged value (the thesis's "
                                 "runs' tip error, R-RUN-8: at most 1.0 % of the amplitude), so "
                                 "their ratio is within 2 %-points"},
                                kEvidence[i]));
  }
}

}  // namespace

std::vector<Check> chapter4_checks() {
  std::vector<Check> checks;
  similarity(checks);
  return checks;
}

std::vector<Check> chapter4_long_checks() {
  std::vector<Check> checks;
  table_one(checks);
  table_one_accuracy(checks);
  energy_conservation(checks);
  perturbation(checks);
  return checks;
}

}  // namespace flexb::verify
