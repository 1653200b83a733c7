// flexb verify [--json] [--report DIR] [--hard [--short]]: the thesis's published values against
// the computed ones (src/verification_catalogue), one line per check, and the hard-case suite
// (SRS Sec. 4.5, requirements/functional/hard.md), one row per case; exit 1 when any fails.
#include "flexb/command.hpp"
#include "flexb/hard_rows.hpp"
#include "contracts/contracts.hpp"
#include "output/output.hpp"
#include "verification_catalogue/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

namespace flexb::cli {

namespace {

struct VerifyOptions {
  bool json = false;
  std::string report;
  int chapter = 0;  // 0: every chapter
  bool hard = false;        // --hard: the hard-case suite only
  bool short_form = false;  // --short: the hard cases' short forms
  AnalysisOptions analysis;  // --plot only (no progress line)
};

struct Counts {
  int pass = 0;
  int fail = 0;
  int known = 0;
};

Counts count(const std::vector<verify::Check>& checks) {
  Counts c;
  for (const auto& k : checks) {
    switch (k.verdict) {
      case verify::Verdict::pass:
        ++c.pass;
        break;
      case verify::Verdict::fail:
        ++c.fail;
        break;
      case verify::Verdict::known_disagreement:
        ++c.known;
        break;
    }
  }
  return c;
}

std::string today_utc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  (void)gmtime_r(&now, &utc);
  std::array<char, 32> buffer{};
  const std::size_t n = std::strftime(buffer.data(), buffer.size(), "%Y-%m-%d %H:%M UTC", &utc);
  return {buffer.data(), n};
}

std::string summary_line(const std::size_t total, const Counts& c) {
  return std::to_string(total) + " checks: " + std::to_string(c.pass) + " pass, " +
         std::to_string(c.fail) + " fail, " + std::to_string(c.known) + " known disagreement" +
         (c.known == 1 ? "" : "s");
}

void print_table(const std::vector<verify::Check>& checks, std::ostream& o) {
  const std::array<std::string, 6> head{"case", "quantity", "published", "computed", "tolerance",
                                        "verdict"};
  std::vector<std::array<std::string, 6>> rows;
  rows.reserve(checks.size());
  for (const auto& k : checks) {
    rows.push_back({k.id, k.quantity, out::format_double(k.published),
                    out::format_double(k.computed), out::format_double(k.tolerance),
                    verify::to_string(k.verdict)});
  }
  std::array<std::size_t, 6> width{};
  for (std::size_t i = 0; i < head.size(); ++i) {
    width.at(i) = head.at(i).size();
    for (const auto& r : rows) {
      width.at(i) = std::max(width.at(i), r.at(i).size());
    }
  }
  const auto line = [&](const std::array<std::string, 6>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      o << r.at(i);
      if (i + 1 < r.size()) {
        o << std::string(width.at(i) - r.at(i).size() + 2, ' ');
      }
    }
    o << "\n";
  };
  line(head);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    line(rows[i]);
    if (checks[i].verdict == verify::Verdict::known_disagreement) {
      o << "    evidence: " << checks[i].evidence << "\n";
    }
    if (checks[i].expected && checks[i].verdict != verify::Verdict::pass) {
      const verify::Expectation& e = *checks[i].expected;
      o << "    expected from the evidence: " << out::format_double(e.value) << " ± "
        << out::format_double(e.tolerance) << " (" << e.reason << ")\n";
    }
  }
}

out::Json to_json(const std::vector<verify::Check>& checks, const out::Json* hard) {
  out::Json list = out::Json::Array{};
  for (const auto& k : checks) {
    out::Json j;
    j.set("id", k.id)
        .set("requirement", k.requirement)
        .set("source", k.source)
        .set("quantity", k.quantity)
        .set("published", k.published)
        .set("computed", k.computed)
        .set("tolerance", k.tolerance)
        .set("tolerance_reason", k.tolerance_reason)
        .set("verdict", verify::to_string(k.verdict));
    if (!k.evidence.empty()) {
      j.set("evidence", k.evidence);
    }
    if (k.expected) {
      out::Json e;
      e.set("value", k.expected->value)
          .set("tolerance", k.expected->tolerance)
          .set("reason", k.expected->reason);
      j.set("expected", std::move(e));
    }
    list.push(std::move(j));
  }
  const Counts c = count(checks);
  out::Json summary;
  summary.set("total", checks.size()).set("pass", c.pass).set("fail", c.fail).set(
      "known_disagreement", c.known);
  out::Json doc;
  doc.set("version", version()).set("checks", std::move(list)).set("summary", std::move(summary));
  if (hard != nullptr) {
    doc.set("hard", *hard);
  }
  return doc;
}

/// A Markdown table cell: '|' escaped, newlines as spaces.
std::string md_cell(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '|') {
      out += "\\|";
    } else if (ch == '\n' || ch == '\r') {
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out;
}

/// A number rounded to the digits that matter beside an absolute tolerance: one decimal more
/// than the tolerance's first significant digit (tolerance 0.01 → 3 decimals), so that
/// 83.60000000000001 reads 83.600; with a zero tolerance (counts, exact identities) the
/// shortest round-trip form.
std::string rounded(const double value, const double tolerance) {
  if (!std::isfinite(value) || !(tolerance > 0.0) || !std::isfinite(tolerance)) {
    return out::format_double(value);
  }
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(tolerance))), 0, 15);
  std::array<char, 64> buffer{};
  const double magnitude = std::abs(value);
  if (magnitude != 0.0 && (magnitude >= 1e7 || magnitude < 1e-4)) {
    const int significant =
        std::clamp(decimals + static_cast<int>(std::floor(std::log10(magnitude))) + 1, 1, 15);
    (void)std::snprintf(buffer.data(), buffer.size(), "%.*e", significant - 1, value);
  } else {
    (void)std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, value);
  }
  return buffer.data();
}

/// A tolerance with two significant digits.
std::string short_number(const double value) {
  std::array<char, 32> buffer{};
  (void)std::snprintf(buffer.data(), buffer.size(), "%.2g", value);
  return buffer.data();
}

/// The tolerance reasons as numbered footnotes, each distinct reason once.
class Footnotes {
 public:
  /// The footnote mark of a reason, "[^n]".
  std::string mark(const std::string& reason) {
    const auto found = std::find(reasons_.begin(), reasons_.end(), reason);
    const std::size_t n = static_cast<std::size_t>(found - reasons_.begin()) + 1;
    if (found == reasons_.end()) {
      reasons_.push_back(reason);
    }
    return "[^" + std::to_string(n) + "]";
  }
  void write(std::ostream& md) const {
    for (std::size_t i = 0; i < reasons_.size(); ++i) {
      md << "[^" << i + 1 << "]: " << md_cell(reasons_[i]) << "\n";
    }
  }

 private:
  std::vector<std::string> reasons_;
};

void write_checks_csv(const std::vector<verify::Check>& checks, const std::filesystem::path& path) {
  out::AtomicFile csv(path);
  out::CsvWriter w(csv.stream(), {"id", "verdict", "published", "computed", "tolerance",
                                  "error_over_tolerance"});
  for (const auto& k : checks) {
    const double err = std::abs(k.computed - k.published);
    const double ratio = k.tolerance > 0.0 ? err / k.tolerance : (err == 0.0 ? 0.0 : INFINITY);
    w.row({k.id, verify::to_string(k.verdict), k.published, k.computed, k.tolerance, ratio});
  }
  csv.commit();
}

/// One table of checks; each tolerance reason becomes a footnote.
void write_table(const std::vector<const verify::Check*>& rows, Footnotes& notes,
                 std::ostream& md) {
  md << "| Check | Requirement | Source | Quantity | Published | Computed | Tolerance | Verdict |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const verify::Check* k : rows) {
    md << "| " << md_cell(k->id) << " | " << md_cell(k->requirement) << " | " << md_cell(k->source)
       << " | " << md_cell(k->quantity) << " | " << rounded(k->published, k->tolerance) << " | "
       << rounded(k->computed, k->tolerance) << " | " << short_number(k->tolerance)
       << notes.mark(k->tolerance_reason) << " | "
       << (k->verdict == verify::Verdict::fail ? "**FAIL**" : verify::to_string(k->verdict))
       << " |\n";
  }
}

void write_disagreements(const std::vector<verify::Check>& checks, std::ostream& md) {
  md << "\n## Outside the tolerance, with evidence\n";
  for (const auto& k : checks) {
    if (k.verdict != verify::Verdict::known_disagreement || !k.expected) {
      continue;
    }
    const verify::Expectation& e = *k.expected;
    md << "\n### " << k.id << " (" << k.source << ")\n\nPublished " << k.quantity << " = "
       << rounded(k.published, k.tolerance) << "; computed " << rounded(k.computed, e.tolerance)
       << "; the evidence predicts " << rounded(e.value, e.tolerance) << " ± "
       << short_number(e.tolerance) << " (" << e.reason << ").\n\n"
       << k.evidence << "\n";
  }
}

const char* const kSources =
    "Table, section, equation, figure and appendix numbers (\"Table 5.1\", \"Sec. 4.2\", "
    "\"App. C\") refer to Stylianou, M. C., 1993, *Dynamics of a Flexible Extendible Beam*, PhD "
    "dissertation, University of Victoria. Other sources: Blevins, R. D., 1979, *Formulas for "
    "Natural Frequency and Mode Shape*, Van Nostrand Reinhold (Table 8-1, the roots of the "
    "uniform beam's frequency equations; Ch. 8, a cantilever with a tip mass); Gregory, R. W., "
    "Païdoussis, M. P., 1966, \"Unstable oscillation of tubular cantilevers conveying fluid I\", "
    "*Proc. R. Soc. Lond. A* 293, 512–527; Newmark, N. M., 1959, *J. Eng. Mech. Div. ASCE* "
    "85(EM3), 67–94; Wright, A. D., Smith, C. E., Thresher, R. W., Wang, J. L. C., 1982, "
    "\"Vibration modes of centrifugally stiffened beams\", *J. Appl. Mech.* 49, 197–202 "
    "(Table 1, the rotating cantilever). The beam data the text lacks and the known defects of "
    "the text are in requirements/SRS.md (Sec. 5.3.1, Sec. 9).\n";

/// The checks plot's title: the build.
out::PlotLabels checks_labels() {
  out::PlotLabels labels;
  labels.title = "Verification catalogue, " + version();
  return labels;
}

/// The checks plot of --plot outside a report: its data in a scratch file beside it, removed
/// after drawing. False (with a message) when no plot.
bool draw_checks(const std::vector<verify::Check>& checks, const std::filesystem::path& png) {
  std::filesystem::path data = png;
  data.replace_extension(".plot-data.csv");
  write_checks_csv(checks, data);
  const out::PlotResult p = out::plot(out::PlotKind::checks, data, png, checks_labels());
  std::error_code ignored;
  std::filesystem::remove(data, ignored);
  if (!p.ok) {
    std::cerr << "flexb verify: no plot (" << p.message << ")\n";
  }
  return p.ok;
}

// ---- the hard-case suite --------------------------------------------------------------------

/// The suite: the catalogue's hard cases (its stability rows from `catalogue` when it holds
/// them), then the command's own; SIGINT/SIGTERM stop it between cases.
std::vector<verify::HardCase> hard_suite(const bool short_form,
                                         const std::vector<verify::Check>& catalogue) {
  const verify::HardForm form = short_form ? verify::HardForm::short_form : verify::HardForm::full;
  std::vector<verify::HardCase> rows;
  for (const std::string& name : verify::hard_case_ids()) {
    throw_if_stopped("verify");
    std::vector<verify::HardCase> part = verify::hard_case(name, form, &catalogue);
    rows.insert(rows.end(), part.begin(), part.end());
  }
  for (const std::string& name : command_hard_case_ids()) {
    throw_if_stopped("verify");
    rows.push_back(command_hard_case(name, form));
  }
  return rows;
}

int hard_failures(const std::vector<verify::HardCase>& rows) {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const verify::HardCase& h) {
    return h.check.verdict == verify::Verdict::fail;
  }));
}

std::string hard_summary_line(const std::vector<verify::HardCase>& rows, const bool short_form) {
  const int fail = hard_failures(rows);
  return std::to_string(rows.size()) + " hard cases, " + (short_form ? "short" : "full") +
         " form: " + std::to_string(static_cast<int>(rows.size()) - fail) + " pass, " +
         std::to_string(fail) + " fail";
}

/// A figure of a row: "-" when the case has none (NaN).
std::string figure(const double x) { return std::isnan(x) ? "-" : out::format_double(x); }

/// A figure of the report: four significant digits, "-" when none.
std::string report_figure(const double x) {
  if (std::isnan(x)) {
    return "-";
  }
  std::array<char, 32> buffer{};
  (void)std::snprintf(buffer.data(), buffer.size(), "%.4g", x);
  return buffer.data();
}

void print_hard_table(const std::vector<verify::HardCase>& rows, std::ostream& o) {
  o << "case | requirement | steps | error estimate | t reached (s) | CPU (s) | status | "
       "measured | tolerance | verdict\n";
  for (const verify::HardCase& h : rows) {
    const verify::Check& k = h.check;
    o << k.id << " | " << k.requirement << " | " << h.steps << " | " << figure(h.error) << " | "
      << figure(h.t_reached) << " | " << short_number(h.cpu_seconds) << " | " << h.status
      << " | " << out::format_double(k.computed) << " (target " << out::format_double(k.published)
      << ") | " << out::format_double(k.tolerance) << " | " << verify::to_string(k.verdict)
      << "\n    checks: " << h.criterion << "; measured: " << k.quantity << "\n";
  }
}

out::Json finite_or_null(const double x) { return std::isfinite(x) ? out::Json(x) : out::Json(); }

out::Json hard_json(const std::vector<verify::HardCase>& rows, const bool short_form) {
  out::Json list = out::Json::Array{};
  for (const verify::HardCase& h : rows) {
    const verify::Check& k = h.check;
    out::Json j;
    j.set("id", k.id)
        .set("requirement", k.requirement)
        .set("criterion", h.criterion)
        .set("source", k.source)
        .set("quantity", k.quantity)
        .set("target", k.published)
        .set("computed", finite_or_null(k.computed))
        .set("tolerance", k.tolerance)
        .set("tolerance_reason", k.tolerance_reason)
        .set("steps", static_cast<std::int64_t>(h.steps))
        .set("error_estimate", finite_or_null(h.error))
        .set("t_reached", finite_or_null(h.t_reached))
        .set("cpu_seconds", h.cpu_seconds)
        .set("status", h.status)
        .set("verdict", verify::to_string(k.verdict));
    list.push(std::move(j));
  }
  const int fail = hard_failures(rows);
  out::Json summary;
  summary.set("form", short_form ? "short" : "full")
      .set("total", rows.size())
      .set("pass", static_cast<int>(rows.size()) - fail)
      .set("fail", fail);
  out::Json doc;
  doc.set("cases", std::move(list)).set("summary", std::move(summary));
  return doc;
}

void write_hard_csv(const std::vector<verify::HardCase>& rows, const std::filesystem::path& path) {
  out::AtomicFile csv(path);
  out::CsvWriter w(csv.stream(), {"id", "requirement", "verdict", "steps", "error_estimate",
                                  "t_reached", "cpu_seconds", "status", "computed", "target",
                                  "tolerance"});
  for (const verify::HardCase& h : rows) {
    const verify::Check& k = h.check;
    w.row({k.id, k.requirement, verify::to_string(k.verdict), static_cast<std::int64_t>(h.steps),
           h.error, h.t_reached, h.cpu_seconds, h.status, k.computed, k.published, k.tolerance});
  }
  csv.commit();
}

/// The report's section of the hard cases.
void write_hard_section(const std::vector<verify::HardCase>& rows, const bool short_form,
                        Footnotes& notes, std::ostream& md) {
  md << "\n## Hard cases\n\n**" << hard_summary_line(rows, short_form) << ".**\n\n"
     << "The cases that must stay numerically stable (requirements/SRS.md Sec. 4.5) and each "
        "class of numerical defect fixed before, re-run (requirements/functional/hard.md). "
        "Steps, error estimate and time reached are the run's (\"-\": no time integration; a "
        "stability row's steps count the critical values compared); the verdict is the "
        "criterion's: |measured - target| <= tolerance.\n\n"
     << "| Case | Requirement | Checks | Steps | Error estimate | t reached (s) | CPU (s) | "
        "Status | Measured | Target | Tolerance | Verdict |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const verify::HardCase& h : rows) {
    const verify::Check& k = h.check;
    md << "| " << md_cell(k.id) << " | " << md_cell(k.requirement) << " | "
       << md_cell(h.criterion) << " (" << md_cell(k.quantity) << ") | " << h.steps << " | "
       << report_figure(h.error) << " | " << report_figure(h.t_reached) << " | "
       << short_number(h.cpu_seconds)
       << " | " << md_cell(h.status) << " | " << rounded(k.computed, k.tolerance) << " | "
       << rounded(k.published, k.tolerance) << " | " << short_number(k.tolerance)
       << notes.mark(k.tolerance_reason) << " | "
       << (k.verdict == verify::Verdict::fail ? "**FAIL**" : verify::to_string(k.verdict))
       << " |\n";
  }
}

/// The hard cases a report holds, if any.
struct HardRows {
  const std::vector<verify::HardCase>* rows = nullptr;  ///< null: the suite did not run
  bool short_form = false;
};

/// Writes the report into dir; returns the files written (report.md, checks.csv, checks.png,
/// hard-cases.csv with the hard cases).
std::vector<std::filesystem::path> write_report(const std::vector<verify::Check>& checks,
                                                const HardRows& hard,
                                                const std::filesystem::path& dir) {
  write_checks_csv(checks, dir / "checks.csv");
  std::vector<std::filesystem::path> written{dir / "report.md", dir / "checks.csv"};
  if (hard.rows != nullptr) {
    write_hard_csv(*hard.rows, dir / "hard-cases.csv");
    written.push_back(dir / "hard-cases.csv");
  }
  const int hard_fail = hard.rows != nullptr ? hard_failures(*hard.rows) : 0;
  std::string plot_note;
  if (!checks.empty()) {
    const out::PlotResult p = out::plot(out::PlotKind::checks, dir / "checks.csv",
                                        dir / "checks.png", checks_labels());
    if (p.ok) {
      written.push_back(dir / "checks.png");
    }
    plot_note = p.ok ? "![|computed - published| / tolerance for every check](checks.png)\n\n"
                     : "(plot unavailable: " + p.message + ")\n\n";
  }
  const Counts c = count(checks);
  std::vector<const verify::Check*> published;
  std::vector<const verify::Check*> internal;
  for (const auto& k : checks) {
    (k.published == 0.0 ? internal : published).push_back(&k);
  }
  std::ostringstream md;
  md << "# flexb verification report\n\n"
     << "**" << c.pass << " within tolerance; " << c.known
     << " outside with evidence (listed below)"
     << (c.fail > 0 ? "; " + std::to_string(c.fail) + " FAILED" : std::string())
     << (hard_fail > 0 ? "; " + std::to_string(hard_fail) + " hard cases FAILED" : std::string())
     << ".**\n\n"
     << "- Build: " << version() << "\n"
     << "- Date: " << today_utc() << "\n"
     << "- Summary: " << summary_line(checks.size(), c) << "\n"
     << (hard.rows != nullptr ? "- Hard cases: " + hard_summary_line(*hard.rows, hard.short_form) + "\n"
                              : std::string())
     << "- Verdict: "
     << (c.fail == 0 && hard_fail == 0
             ? "every check passes or is a documented disagreement with the thesis"
             : "FAILED: at least one check is outside its tolerance")
     << "\n\n"
     << "Each check compares a value the thesis (or the literature) publishes with the value "
        "flexb computes; it passes when |computed - published| <= tolerance. A check outside the "
        "tolerance is a known disagreement only when the evidence explains it and the computed "
        "value is where the evidence predicts (else it fails). Numbers are rounded to one digit "
        "beyond the tolerance; the reason for each tolerance is its footnote.\n\n"
     << plot_note;
  Footnotes notes;
  if (checks.empty() && hard.rows == nullptr) {
    md << "No verification checks are built yet.\n";
  } else if (!checks.empty()) {
    md << "## Published values (" << published.size() << " checks)\n\n";
    write_table(published, notes, md);
    md << "\n## Internal criteria (" << internal.size()
       << " checks: no published value, the criterion is 0 within the tolerance)\n\n";
    write_table(internal, notes, md);
  }
  if (hard.rows != nullptr) {
    write_hard_section(*hard.rows, hard.short_form, notes, md);
  }
  if (c.known > 0) {
    write_disagreements(checks, md);
  }
  md << "\n## Sources\n\n" << kSources << "\n## Tolerance reasons\n\n";
  notes.write(md);
  out::write_file_atomically(dir / "report.md", md.str());
  return written;
}


/// The catalogue's checks of the chapters asked for: none with --hard, one chapter with
/// --chapter, else all.
std::vector<verify::Check> catalogue_checks(const VerifyOptions& o) {
  std::vector<verify::Check> checks;
  if (o.hard) {
    return checks;
  }
  const std::vector<int> chapters =
      o.chapter == 0 ? std::vector<int>{3, 4, 5, 6} : std::vector<int>{o.chapter};
  for (const int chapter : chapters) {
    throw_if_stopped("verify");
    std::vector<verify::Check> part = verify::checks_of_chapter(chapter);
    checks.insert(checks.end(), part.begin(), part.end());
  }
  return checks;
}

int run_verify(const VerifyOptions& o) {
  // SIGINT/SIGTERM: the catalogue stops after the chapter (the suite after the hard case) being
  // checked (Interrupted, exit 1); nothing is printed or written before all asked for is checked.
  const StopSignals signals;
  const std::vector<verify::Check> checks = catalogue_checks(o);
  // The hard cases: with --hard, and in a report of the whole catalogue.
  const bool with_hard = o.hard || (!o.report.empty() && o.chapter == 0);
  const std::vector<verify::HardCase> hard =
      with_hard ? hard_suite(o.short_form, checks) : std::vector<verify::HardCase>{};
  throw_if_stopped("verify");
  if (o.json) {
    const out::Json hard_doc = hard_json(hard, o.short_form);
    std::cout << to_json(checks, with_hard ? &hard_doc : nullptr).dump() << "\n";
  } else {
    if (!o.hard) {
      print_table(checks, std::cout);
      std::cout << summary_line(checks.size(), count(checks)) << "\n";
    }
    if (with_hard) {
      print_hard_table(hard, std::cout);
      std::cout << hard_summary_line(hard, o.short_form) << "\n";
    }
  }
  std::vector<std::filesystem::path> written;
  if (!o.report.empty()) {
    written = write_report(checks, {with_hard ? &hard : nullptr, o.short_form}, o.report);
  }
  if (o.analysis.plot() && !checks.empty()) {
    // --plot: the report's own checks.png, or the plot where --plot=FILE says.
    const std::filesystem::path png = o.analysis.plot_target(o.report, "checks.png");
    if ((o.report.empty() || png != std::filesystem::path(o.report) / "checks.png") &&
        draw_checks(checks, png)) {
      written.push_back(png);
    }
  }
  for (const std::filesystem::path& f : written) {
    print_written(f, o.json);
  }
  return count(checks).fail == 0 && hard_failures(hard) == 0 ? kSuccess : kAnalysisSaysNo;
}

}  // namespace

Registration register_verify(CLI::App& app) {
  return make_registration<VerifyOptions>(
      app, "verify",
      "Reproduce the thesis's published values: one line per check (case, quantity, published, "
      "computed, tolerance, verdict); --hard: the hard-case suite, one row per case (case, "
      "requirement, steps, error estimate, time reached, status, measured, verdict); exit "
      "status 1 if any check or case fails",
      "flexb verify --report out/verification",
      [](CLI::App& cmd, VerifyOptions& opts) {
        cmd.add_flag("--json", opts.json, "Print the checks as one JSON object");
        cmd.add_option("--report", opts.report,
                       "Write a Markdown verification report with its plot into this directory "
                       "(without --chapter: with the hard-case suite, its section and hard-cases.csv)");
        auto* chapter = cmd.add_option("--chapter", opts.chapter,
                        "Only the checks of this chapter of the thesis: 3 (element, frequencies), 4 "
                        "(time integration runs, App. C), 5 (stability tables, App. F, G), 6 (the rotating "
                        "beam)")
            ->check(CLI::IsMember({3, 4, 5, 6}));
        auto* hard = cmd.add_flag(
            "--hard", opts.hard,
            "Only the hard-case suite (requirements/SRS.md Sec. 4.5): the cases that must stay "
            "numerically stable and each numerical defect class fixed before, one row each: case, "
            "requirement, what is checked, the run's steps, error estimate, time reached and status, "
            "the measured value against its target and tolerance, pass/FAIL (exit 1 on a FAIL); "
            "--report without --chapter includes the suite too");
        cmd.add_flag("--short", opts.short_form,
                     "The hard cases' short forms (fewer elements, shorter spans: seconds under the "
                     "sanitizers), with --hard or --report");
        hard->excludes(chapter);
        opts.analysis.add_plot_to(
            cmd, "Draw |computed - published| / tolerance of every check: checks.png in --report "
                  "(the report's own; drawn with --report anyway), else in the working directory; "
                  "--plot=FILE: into FILE (relative to --report unless absolute)");
      },
      run_verify);
}

}  // namespace flexb::cli
