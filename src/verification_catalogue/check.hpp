// Module: verification catalogue (software-decision module beyond the thesis's thirteen; see
// module-guide/MG.md). Secret: which published values of the thesis are compared, with which
// tolerance and why, and which disagreements with the text are known and explained.
//
// The published numbers of the thesis live here and in the tests only ("derive, don't
// transcribe"). `flexb verify` prints these checks; verification/ asserts them.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace flexb::verify {

enum class Verdict {
  pass,                ///< |computed − published| ≤ tolerance
  fail,                ///< outside the tolerance, and not where the evidence puts it
  known_disagreement,  ///< outside the tolerance, within the tolerance of the evidence's value
};

/// What the evidence of a known disagreement predicts: the value flexb must compute (the exact
/// solution, a converged value, another table's entry, flexb's independently checked value),
/// its tolerance (absolute, ≥ 0) and the reason for that tolerance.
struct Expectation {
  double value = 0.0;
  double tolerance = 0.0;
  std::string reason;
};

struct Check {
  std::string id;           ///< unique, e.g. "T5.1/n10/U1"
  std::string requirement;  ///< the SRS requirement it verifies, e.g. "R-STAB-4"
  std::string source;       ///< where in the thesis, e.g. "Table 5.1, 10 elements"
  std::string quantity;     ///< what is compared, e.g. "U1"
  double published = 0.0;
  double computed = 0.0;
  double tolerance = 0.0;         ///< absolute
  std::string tolerance_reason;   ///< e.g. "one unit of the last printed digit"
  Verdict verdict = Verdict::fail;
  std::string evidence;           ///< for a check with an expectation: why; otherwise empty
  /// For a check made by compare_known: what its evidence predicts (the published value stays
  /// beside it for the report); for compare: absent.
  std::optional<Expectation> expected;
};

/// A check whose verdict follows from |computed − published| ≤ tolerance.
/// Pre: tolerance ≥ 0 and finite (InvalidArgument otherwise).
[[nodiscard]] Check compare(std::string id, std::string requirement, std::string source,
                            std::string quantity, double published, double computed,
                            double tolerance, std::string tolerance_reason);

/// A check against a published value that the evidence says is wrong. The verdict is pass when
/// |computed − published| ≤ tolerance; otherwise known_disagreement when |computed −
/// expected.value| ≤ expected.tolerance (the computed value is where the evidence puts it), and
/// fail when it is neither (a drift of the computation fails in both directions).
/// Pre: both tolerances ≥ 0 and finite, expected.value finite, expected.reason and evidence not
/// empty (InvalidArgument otherwise).
[[nodiscard]] Check compare_known(std::string id, std::string requirement, std::string source,
                                  std::string quantity, double published, double computed,
                                  double tolerance, std::string tolerance_reason,
                                  Expectation expected, std::string evidence);

[[nodiscard]] const char* to_string(Verdict verdict);

// The catalogue, one function per chapter; each file chapterN.cpp holds the checks of
// that analysis. A chapter whose analysis is not yet built returns an empty list.
[[nodiscard]] std::vector<Check> chapter3_checks();  ///< element, frequencies (Ch. 3, Sec. 4.2)
[[nodiscard]] std::vector<Check> chapter4_checks();  ///< time integration runs (Ch. 4, App. C)
[[nodiscard]] std::vector<Check> chapter5_checks();  ///< stability tables (Ch. 5, App. F, G)
[[nodiscard]] std::vector<Check> chapter6_checks();  ///< the rotating beam (Ch. 6, App. C)

/// All chapters in order: chapter 3, chapter 4 (with its long runs, chapter4_long_checks()),
/// chapter 5, chapter 6.
[[nodiscard]] std::vector<Check> all_checks();

/// The size of a hard case: `full`, the case as the SRS names it (Sec. 4.5); `short_form`, the
/// same criterion on fewer elements or a shorter span, for the instrumented CI build.
enum class HardForm { full, short_form };

/// One row of the hard-case suite (`flexb verify --hard`, requirements/functional/hard.md): the
/// check (id, requirement, source, the measured quantity against its target and tolerance, the
/// verdict), the fit criterion in words and the figures the run or analysis produced.
struct HardCase {
  Check check;
  std::string criterion;   ///< what is checked, in words
  long steps = 0;          ///< accepted time steps (stability rows: critical values compared)
  double error = std::numeric_limits<double>::quiet_NaN();  ///< the run's error estimate
                                                            ///< (Σ‖e_n‖∞/S); NaN: no run
  double t_reached = std::numeric_limits<double>::quiet_NaN();  ///< s; NaN: no run
  double cpu_seconds = 0.0;  ///< processor time of the case
  std::string status;        ///< the run's status (integ::to_string: "completed", …) or the
                             ///< analysis's
};

/// The names of the hard cases, in the suite's order (each gives one or more rows).
[[nodiscard]] std::vector<std::string> hard_case_ids();

/// The rows of one hard case. A case made of catalogue checks (the stability tables) takes them
/// from `catalogue` when it holds them (all_checks() or checks_of_chapter(5), computed already),
/// and computes them otherwise. Pre: name is one of hard_case_ids() (InvalidArgument).
[[nodiscard]] std::vector<HardCase> hard_case(const std::string& name, HardForm form,
                                              const std::vector<Check>* catalogue = nullptr);

/// Every hard case in order (hard_case of each of hard_case_ids()).
[[nodiscard]] std::vector<HardCase> hard_cases(HardForm form,
                                               const std::vector<Check>* catalogue = nullptr);

/// The checks of one chapter (3, 4 with its long runs, 5 or 6). Pre: chapter in {3, 4, 5, 6}
/// (InvalidArgument).
[[nodiscard]] std::vector<Check> checks_of_chapter(int chapter);

}  // namespace flexb::verify
