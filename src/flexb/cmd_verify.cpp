// flexb verify [--json] [--report DIR]: the thesis's published values against the computed ones
// (src/verification_catalogue), one line per check; exit 1 when any check fails.
#include "flexb/command.hpp"
#include "output/output.hpp"
#include "verification_catalogue/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <iostream>
#include <memory>
#include <sstream>

namespace flexb::cli {

namespace {

struct VerifyOptions {
  bool json = false;
  std::string report;
  int chapter = 0;  // 0: every chapter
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
  }
}

out::Json to_json(const std::vector<verify::Check>& checks) {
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
    list.push(std::move(j));
  }
  const Counts c = count(checks);
  out::Json summary;
  summary.set("total", checks.size()).set("pass", c.pass).set("fail", c.fail).set(
      "known_disagreement", c.known);
  out::Json doc;
  doc.set("version", version()).set("checks", std::move(list)).set("summary", std::move(summary));
  return doc;
}

/// A Markdown table cell: '|' escaped, newlines as spaces.
std::string cell(const std::string& s) {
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

void write_report(const std::vector<verify::Check>& checks, const std::filesystem::path& dir) {
  // The plot's data: how far each check is from its published value, in tolerances.
  {
    out::AtomicFile csv(dir / "checks.csv");
    out::CsvWriter w(csv.stream(), {"id", "verdict", "published", "computed", "tolerance",
                                    "error_over_tolerance"});
    for (const auto& k : checks) {
      const double err = std::abs(k.computed - k.published);
      const double ratio = k.tolerance > 0.0 ? err / k.tolerance : (err == 0.0 ? 0.0 : INFINITY);
      w.row({k.id, verify::to_string(k.verdict), k.published, k.computed, k.tolerance, ratio});
    }
    csv.commit();
  }
  std::string plot_note;
  if (!checks.empty()) {
    const out::PlotResult p = out::plot(out::PlotKind::checks, dir / "checks.csv",
                                        dir / "checks.png");
    plot_note = p.ok ? "![|computed - published| / tolerance for every check](checks.png)\n\n"
                     : "(plot unavailable: " + p.message + ")\n\n";
  }
  const Counts c = count(checks);
  std::ostringstream md;
  md << "# flexb verification report\n\n"
     << "- Build: " << version() << "\n"
     << "- Date: " << today_utc() << "\n"
     << "- Summary: " << summary_line(checks.size(), c) << "\n"
     << "- Verdict: "
     << (c.fail == 0 ? "every check passes or is a documented disagreement with the thesis"
                     : "FAILED: at least one check is outside its tolerance")
     << "\n\n"
     << "Each check compares a value the thesis publishes with the value flexb computes; it "
        "passes when |computed - published| <= tolerance. A known disagreement is outside the "
        "tolerance with evidence that the text is wrong; it is listed, not failed.\n\n"
     << plot_note;
  if (checks.empty()) {
    md << "No verification checks are built yet.\n";
  } else {
    md << "| # | Check | Requirement | Source | Quantity | Published | Computed | Tolerance | "
          "Tolerance reason | Verdict |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const auto& k = checks[i];
      md << "| " << i + 1 << " | " << cell(k.id) << " | " << cell(k.requirement) << " | "
         << cell(k.source) << " | " << cell(k.quantity) << " | "
         << out::format_double(k.published) << " | " << out::format_double(k.computed) << " | "
         << out::format_double(k.tolerance) << " | " << cell(k.tolerance_reason) << " | "
         << (k.verdict == verify::Verdict::fail ? "**FAIL**" : verify::to_string(k.verdict))
         << " |\n";
    }
  }
  if (c.known > 0) {
    md << "\n## Known disagreements with the thesis\n";
    for (const auto& k : checks) {
      if (k.verdict == verify::Verdict::known_disagreement) {
        md << "\n### " << k.id << " (" << k.source << ")\n\nPublished " << k.quantity << " = "
           << out::format_double(k.published) << ", computed " << out::format_double(k.computed)
           << ".\n\n" << k.evidence << "\n";
      }
    }
  }
  out::write_file_atomically(dir / "report.md", md.str());
}

int run_verify(const VerifyOptions& o) {
  const std::vector<verify::Check> checks =
      o.chapter == 0 ? verify::all_checks() : verify::checks_of_chapter(o.chapter);
  if (o.json) {
    std::cout << to_json(checks).dump() << "\n";
  } else {
    print_table(checks, std::cout);
    std::cout << summary_line(checks.size(), count(checks)) << "\n";
  }
  if (!o.report.empty()) {
    write_report(checks, o.report);
    std::cerr << "flexb verify: report written to "
              << (std::filesystem::path(o.report) / "report.md").string() << "\n";
  }
  return count(checks).fail == 0 ? kSuccess : kAnalysisSaysNo;
}

}  // namespace

Registration register_verify(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "verify",
      "Reproduce the thesis's published values: one line per check (case, quantity, published, "
      "computed, tolerance, verdict); exit status 1 if any check fails");
  auto opts = std::make_shared<VerifyOptions>();
  cmd->add_flag("--json", opts->json, "Print the checks as one JSON object");
  cmd->add_option("--report", opts->report,
                  "Write a Markdown verification report with its plot into this directory");
  cmd->add_option("--chapter", opts->chapter,
                  "Only the checks of this chapter of the thesis: 3 (element, frequencies), 4 "
                  "(time integration runs, App. C), 5 (stability tables, App. F, G)")
      ->check(CLI::IsMember({3, 4, 5}));
  set_example(*cmd, "flexb verify --report out/verification");
  return {cmd, [opts] { return run_verify(*opts); }};
}

}  // namespace flexb::cli
