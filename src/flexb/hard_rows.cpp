// The flexb command's own hard cases (hard_rows.hpp; requirements/functional/hard.md): each a
// class of defect the command once had, re-run in-process where the code allows it (the scene
// reader, the stability study of flexb stability, the run's output writer, the command line),
// and in a child process for the stop on a signal (a signal raised in this process would stop
// flexb verify itself).
#include "flexb/hard_rows.hpp"

#include "contracts/contracts.hpp"
#include "flexb/analyses.hpp"
#include "flexb/command.hpp"
#include "flexb/registry.hpp"
#include "output/output.hpp"
#include "problem_definition/scene.hpp"
#include "stability_analysis/stability_analysis.hpp"
#include "verification_catalogue/beam_data.hpp"
#include "verification_catalogue/beam_runs.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

extern char** environ;  // NOLINT: POSIX

namespace flexb::cli {

namespace {

namespace fs = std::filesystem;

/// 1 when the condition holds, else 0 (a criterion on a status as a check of 1 ± 0).
double holds(const bool condition) { return condition ? 1.0 : 0.0; }

/// The processor time of this process and of its waited-for children, s.
double cpu_with_children() {
  double total = static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
  rusage children{};
  if (::getrusage(RUSAGE_CHILDREN, &children) == 0) {
    total += static_cast<double>(children.ru_utime.tv_sec + children.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(children.ru_utime.tv_usec + children.ru_stime.tv_usec);
  }
  return total;
}

/// A row of the command's own (the verdict is the check's).
verify::HardCase command_row(verify::Check check, std::string criterion, std::string status) {
  verify::HardCase h;
  h.check = std::move(check);
  h.criterion = std::move(criterion);
  h.status = std::move(status);
  return h;
}

/// The text of a file ("" when it cannot be read).
std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A scratch directory of this process under the system's temporary directory, removed with
/// everything in it when the object goes.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("flexb-" + name + "-" + std::to_string(::getpid()))) {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
    fs::create_directories(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ScratchDir(ScratchDir&&) = delete;
  ScratchDir& operator=(ScratchDir&&) = delete;
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  [[nodiscard]] const fs::path& path() const noexcept { return path_; }
  /// Writes text into the file name of the directory; returns its path.
  [[nodiscard]] fs::path write(const std::string& name, const std::string& text) const {
    fs::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  fs::path path_;
};

/// Yuh & Young's beam (Table 4.1) with n elements, as a scene's [beam] table.
std::string beam_table(const int n) {
  return "[beam]\nrho_A = " + out::format_double(verify::kYuhYoungRhoA) +
         "\nEI = " + out::format_double(verify::kYuhYoungEI) +
         "\nelements = " + std::to_string(n) + "\n";
}

// ---- scene reader ---------------------------------------------------------------------------

/// Damping ratios [0.999, 0] on the 4-element beam of L = 0.525 m give mode 3 a negative ratio
/// (R-SCENE-10): the scene is refused naming damping.modal_ratios.
verify::HardCase negative_damping() {
  const std::string text = beam_table(4) +
                           "[axial]\nprofile = \"polynomial\"\nL0 = 0.525\nv = -0.1145\n"
                           "[damping]\nmodal_ratios = [0.999, 0.0]\n";
  std::string key;
  try {
    (void)scene::read_scene(text, "hard-case.toml");
  } catch (const scene::SceneError& e) {
    key = e.key();
  }
  return command_row(
      verify::compare("hard/negative-damping", "R-SCENE-10", "Sec. 4.1, Eqs. (4.1), (4.2)",
                      "1 if the scene is refused naming damping.modal_ratios, else 0", 1.0,
                      holds(key == "damping.modal_ratios"), 0.0, "a status"),
      "modal_ratios = [0.999, 0] (mode 3 would get ξ3 = −0.40) is refused",
      key.empty() ? "accepted" : "refused");
}

/// The scenes whose messages once named no file, line or key (the eigen-solver's "K: max
/// |entry| = inf", or a refusal further on): each is refused by the scene check that
/// scene-check and every command run, naming its key, the file and a line.
verify::HardCase messages_name_the_key() {
  const std::string beam = beam_table(4);
  const std::string polynomial = "[axial]\nprofile = \"polynomial\"\nL0 = 0.525\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"pipe.beta", "[pipe]\nsupports = \"clamped-free\"\nbeta = 0.0\nelements = 10\n"},
      {"time.start",
       beam + "[axial]\nprofile = \"parabolic\"\neta = 0.5\n[time]\nstart = 1e-300\nend = 4.0\n"},
      {"stability.frozen_L", beam + polynomial + "[stability]\nU_max = 10\nfrozen_L = 1e-300\n"},
      {"axial.L0",
       beam + "[axial]\nprofile = \"polynomial\"\nL0 = 1e-300\n[time]\nend = 0.01\n"},
      {"initial.tip_deflection",
       beam + polynomial + "[tip]\nsupport = \"pinned\"\n[initial]\ntip_deflection = 0.01\n"}};
  int named = 0;
  std::string missed;
  for (const auto& [key, text] : cases) {
    bool ok = false;
    try {
      (void)scene::read_scene(text, "hard-case.toml");
    } catch (const scene::SceneError& e) {
      const std::string what = e.what();
      ok = e.key() == key && e.file() == "hard-case.toml" && e.line() > 0 &&
           what.find("hard-case.toml:" + std::to_string(e.line()) + ": " + key) == 0;
    }
    named += ok ? 1 : 0;
    missed += ok ? "" : (missed.empty() ? "" : ", ") + key;
  }
  const auto n = static_cast<double>(cases.size());
  return command_row(
      verify::compare("hard/messages-name-the-key", "R-SCENE-3", "SRS Sec. 3.1, 3.4",
                      "scenes refused with \"file:line: key = …\" naming their key, of " +
                          std::to_string(cases.size()) +
                          (missed.empty() ? "" : " (not: " + missed + ")"),
                      n, static_cast<double>(named), 0.0, "a count: every one of them"),
      "pipe.beta = 0, a parabolic time.start = 1e-300, frozen_L = 1e-300, L0 = 1e-300 and a "
      "pinned tip with a tip deflection are refused by the scene check naming the key",
      std::to_string(named) + " of " + std::to_string(cases.size()) + " name their key");
}

/// An output path that names the scene file by another spelling is refused (R-INPUT-2).
verify::HardCase output_is_input() {
  const SceneInput in{"scenes/ch4-yuh-young-tc1.toml", {}};
  int refused = 0;
  for (const char* out :
       {"scenes/./ch4-yuh-young-tc1.toml", "scenes/../scenes/ch4-yuh-young-tc1.toml"}) {
    try {
      in.refuse_as_output(out, "--out");
    } catch (const InvalidArgument&) {
      ++refused;
    }
  }
  return command_row(
      verify::compare("hard/output-is-input", "R-INPUT-2", "SRS Sec. 3.4",
                      "1 if both spellings of the scene as an output are refused, else 0", 1.0,
                      holds(refused == 2), 0.0, "a status"),
      "an output naming the scene file (scenes/./x, scenes/../scenes/x) is refused",
      refused == 2 ? "refused" : "accepted");
}

// ---- stability ------------------------------------------------------------------------------

/// The Hopf crossing of eigenvalues 5, 6 (label U5,6) of a result; NaN when there is none.
double hopf_56(const stab::StabilityResult& r) {
  for (const stab::CriticalValue& e : r.critical) {
    if (e.type == stab::EventType::hopf && e.first == 5 && e.second == 6 && e.label == "U5,6") {
      return e.U;
    }
  }
  return NAN;
}

/// The cantilever pipe (Sec. 5.6.2, Gregory & Païdoussis 1966) of ten elements loses stability
/// by flutter of its third mode (eigenvalues 5, 6), which the default of flexb stability (two
/// modes followed) once missed: the study of flexb stability with the default --modes and
/// --step must find the Hopf crossing U5,6 that following every mode (--modes 0) finds. Full
/// form: 10 elements, β = 0.5 and 0.4 (U5,6 = 9.3268, 8.7817); short form: 6 elements, the
/// smallest mesh whose flutter is in the third mode (U5,6 = 9.3531 at β = 0.5; with 4 elements
/// it is U3,4, inside the modes followed), at a quarter of the cost of an eigen-solve.
verify::HardCase pipe_flutter_untracked(const verify::HardForm form) {
  const bool full = form == verify::HardForm::full;
  const std::vector<double> betas = full ? std::vector<double>{0.5, 0.4} : std::vector<double>{0.5};
  const int elements = full ? 10 : 6;
  constexpr double kStep = 0.25;  // flexb stability's default --step
  double worst = 0.0;
  std::string found;
  int default_modes = 0;
  for (const double beta : betas) {
    const scene::Scene s = scene::read_scene(
        "[pipe]\nsupports = \"clamped-free\"\nbeta = " + out::format_double(beta) +
            "\nelements = " + std::to_string(elements) + "\n[stability]\nU_max = 10\n",
        "hard-case.toml");
    const Study defaults = study_of(s, -1, kStep);
    default_modes = defaults.sweep.modes;
    const double U = hopf_56(stab::analyse(defaults.family, defaults.sweep));
    const Study all = study_of(s, 0, kStep);  // --modes 0: every mode followed
    const double U_all = hopf_56(stab::analyse(all.family, all.sweep));
    const double rel = std::abs(U / U_all - 1.0);
    worst = std::isfinite(rel) ? std::max(worst, rel) : HUGE_VAL;
    found += (found.empty() ? "" : ", ") + std::string("beta = ") + out::format_double(beta) +
             ": U5,6 = " + verify::significant(U, 8) + " (all modes " +
             verify::significant(U_all, 8) + ")";
  }
  verify::HardCase h = command_row(
      verify::compare("hard/pipe-flutter-untracked", "R-STAB-17", "Sec. 5.6.2, Table 5.14",
                      "max |U5,6(default) / U5,6(--modes 0) − 1|, Hopf, " +
                          std::to_string(elements) + " elements; " + found,
                      0.0, worst, 1e-10,
                      "R-STAB-17's bound: both root-find the same Re λ to 1e-12 relative"),
      "the cantilever pipe's flutter, a Hopf crossing of eigenvalues 5, 6 outside the " +
          std::to_string(default_modes) +
          " modes followed by default, is found at the U of --modes 0 with its label and type",
      found);
  h.steps = static_cast<long>(betas.size());
  return h;
}

// ---- the run's outputs ----------------------------------------------------------------------

/// "nan", "inf" in any case and sign: a number that is not one.
bool non_finite_text(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](const unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    s.erase(0, 1);
  }
  return s == "nan" || s == "inf" || s == "infinity";
}

/// Every cell of a CSV text (no quoted cells in a history) is a number or empty, none nan/inf.
bool csv_is_finite(const std::string& csv) {
  std::string cell;
  for (const char ch : csv) {
    if (ch == ',' || ch == '\n') {
      if (non_finite_text(cell)) {
        return false;
      }
      cell.clear();
    } else {
      cell += ch;
    }
  }
  return !non_finite_text(cell);
}

/// The text of the value of "key" in a pretty-printed JSON object ("" when absent).
std::string json_value_text(const std::string& json, const std::string& key) {
  const std::string quoted = "\"" + key + "\": ";
  const std::size_t at = json.find(quoted);
  if (at == std::string::npos) {
    return {};
  }
  const std::size_t from = at + quoted.size();
  return json.substr(from, json.find_first_of(",}\n", from) - from);
}

/// No value of a pretty-printed JSON text is a bare nan or inf.
bool json_is_finite(const std::string& json) {
  for (std::size_t at = json.find(": "); at != std::string::npos; at = json.find(": ", at + 2)) {
    const std::size_t from = at + 2;
    if (non_finite_text(json.substr(from, json.find_first_of(",}\n", from) - from))) {
      return false;
    }
  }
  return true;
}

bool is_integer_text(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](const char ch) { return ch >= '0' && ch <= '9'; });
}

/// The dt cell of the last row of a history (NaN when there is none or it is empty).
double last_row_dt(const std::string& csv) {
  std::istringstream in(csv);
  std::string header;
  std::string line;
  std::string last;
  std::getline(in, header);
  while (std::getline(in, line)) {
    last = line;
  }
  const auto split = [](const std::string& text) {
    std::vector<std::string> parts;
    std::istringstream row(text);
    for (std::string c; std::getline(row, c, ',');) {
      parts.push_back(c);
    }
    return parts;
  };
  const std::vector<std::string> names = split(header);
  const std::vector<std::string> cells = split(last);
  const auto col = std::find(names.begin(), names.end(), "dt");
  const auto i = static_cast<std::size_t>(col - names.begin());
  return col != names.end() && i < cells.size() && !cells[i].empty()
             ? std::strtod(cells[i].c_str(), nullptr)
             : NAN;
}

/// flexb's command line refuses `run SCENE --out ""` (parsed in-process, as main parses it).
bool empty_out_refused(const fs::path& scene) {
  CLI::App app{"flexb", "flexb"};
  app.require_subcommand(1);
  const std::vector<Registration> commands = register_all(app);  // owns the options parsed into
  std::vector<std::string> reversed{"", "--out", scene.string(), "run"};  // CLI11's order
  add_options_of_named(commands, reversed);
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return std::string(e.what()).find("--out") != std::string::npos;
  }
  return false;
}

/// A run stopped early by its budget (time.max_steps = 50; the run of flexb run, in-process,
/// through its writer write_run) leaves no nan or inf in history.csv or summary.json, its last
/// row carries the step that reached it, summary.json's counts are integers, and `--out ""`
/// is refused. (Counts of 10⁶ and more, once written 1e+06, are the output module's test.)
verify::HardCase outputs_clean() {
  const ScratchDir dir("outputs-clean");
  const fs::path scene = dir.write(
      "scene.toml", beam_table(4) +
                        "[axial]\nprofile = \"polynomial\"\nL0 = 0.525\nv = -0.1145\n"
                        "[initial]\ntip_deflection = 0.01\n"
                        "[time]\nend = 1.4\nmax_steps = 50\nmax_rows = 0\n");
  const scene::Scene s = scene::read_scene_file(scene);
  integ::Options options = integration_options(*s.time);
  options.stop_requested = [] { return StopSignals::requested(); };
  const integ::Summary r = write_run(s, options, {dir.path() / "run"});
  const std::string history = slurp(dir.path() / "run" / "history.csv");
  const std::string summary = slurp(dir.path() / "run" / "summary.json");
  const bool stopped = r.status == integ::Status::budget_exceeded && r.steps > 0;
  const bool history_ok = !history.empty() && csv_is_finite(history) && last_row_dt(history) > 0.0;
  constexpr std::array<const char*, 4> kCounts{"steps", "rejected_steps", "history_rows",
                                               "elements"};
  const bool counts = std::all_of(kCounts.begin(), kCounts.end(), [&](const char* key) {
    return is_integer_text(json_value_text(summary, key));
  });
  const bool summary_ok = !summary.empty() && json_is_finite(summary) && counts;
  const bool refused = empty_out_refused(scene);
  const int passed = (stopped ? 1 : 0) + (history_ok ? 1 : 0) + (summary_ok ? 1 : 0) + (refused ? 1 : 0);
  verify::HardCase h = command_row(
      verify::compare("hard/outputs-clean", "R-CLI-12", "App. C; SRS Sec. 3.4",
                      "of 4: budget-exceeded (" + std::string(integ::to_string(r.status)) +
                          "), history.csv finite with dt > 0 in its last row, summary.json "
                          "finite with integer counts, --out \"\" refused",
                      4.0, static_cast<double>(passed), 0.0, "a count: every one of them"),
      "an early-stopped run (time.max_steps = 50) writes no nan or inf, integer counts and a "
      "last row with its step; --out \"\" is refused",
      std::string(integ::to_string(r.status)));
  h.steps = r.steps;
  h.error = r.error_estimate;
  h.t_reached = r.t_reached;
  return h;
}

// ---- signals --------------------------------------------------------------------------------

/// The longest a child of hard/signals may take to install its handler, and then to stop.
constexpr std::chrono::seconds kChildTimeout{30};

/// Whether process pid catches SIGINT (bit SIGINT − 1 of SigCgt in /proc/pid/status): its
/// StopSignals is installed, so its computation has started.
bool catches_sigint(const pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return ((mask >> static_cast<unsigned>(SIGINT - 1)) & 1ULL) != 0;
    }
  }
  return false;
}

/// Starts this executable with the arguments args, standard output and error into files of
/// dir (stdout, stderr); the child's pid, −1 when it could not start.
pid_t spawn_self(const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> argv{fs::read_symlink("/proc/self/exe").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> pointers;
  pointers.reserve(argv.size() + 1);
  for (std::string& a : argv) {
    pointers.push_back(a.data());
  }
  pointers.push_back(nullptr);
  const std::string out = (dir / "stdout").string();
  const std::string err = (dir / "stderr").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int spawned = ::posix_spawn(&pid, pointers[0], &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return spawned == 0 ? pid : -1;
}

/// What became of a child sent SIGINT once it had started computing.
struct ChildStop {
  bool started = false;  ///< it installed its handler (and was sent SIGINT)
  int exit_status = -1;  ///< its exit status; −1 when it did not exit (killed, or a crash)
  double seconds = NAN;  ///< from the signal to its exit, s
};

/// Waits (polling every millisecond) until the child ends or, when `until` is given, until
/// until() holds or the deadline passes; true when it ended (status then set).
template <class Until>
bool wait_child(const pid_t pid, const std::chrono::steady_clock::time_point deadline,
                const Until& until, int& status) {
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      return true;
    }
    if (until()) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

/// Runs this executable with args, sends it SIGINT once it catches the signal, waits for its
/// exit (killed after kChildTimeout: it can never hang the suite).
ChildStop interrupt_child(const std::vector<std::string>& args, const fs::path& dir) {
  ChildStop c;
  const pid_t pid = spawn_self(args, dir);
  if (pid < 0) {
    return c;
  }
  using Clock = std::chrono::steady_clock;
  int status = 0;
  bool ended = wait_child(pid, Clock::now() + kChildTimeout, [pid] { return catches_sigint(pid); },
                          status);
  if (!ended) {
    c.started = catches_sigint(pid);
    const Clock::time_point sent = Clock::now();
    (void)::kill(pid, SIGINT);
    ended = wait_child(pid, sent + kChildTimeout, [] { return false; }, status);
    c.seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  }
  if (!ended) {
    (void)::kill(pid, SIGKILL);
    (void)::waitpid(pid, &status, 0);
  } else if (WIFEXITED(status)) {
    c.exit_status = WEXITSTATUS(status);
  }
  return c;
}

/// The names of the entries of dir, sorted.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// flexb stability on a 40-element full-spectrum sweep (seconds), sent SIGINT once computing:
/// exit 1, the message, no loci file and no temporary of it (R-CLI-13: nothing is written).
bool stability_stops(const ScratchDir& dir, double& seconds) {
  const fs::path scene = dir.write("stability.toml", beam_table(40) +
                                                         "[axial]\nprofile = \"polynomial\"\nL0 = 1.0\nv = 1.0\n"
                                                         "[stability]\nU_max = 200\n");
  const fs::path out = dir.path() / "stability";
  fs::create_directories(out);
  const ChildStop c = interrupt_child(
      {"stability", scene.string(), "--modes", "0", "--quiet", "--loci", (out / "loci.csv").string()},
      out);
  seconds = c.seconds;
  const std::string err = slurp(out / "stderr");
  return c.started && c.exit_status == 1 &&
         err.find("flexb stability: interrupted by signal " + std::to_string(SIGINT)) !=
             std::string::npos &&
         listing(out) == std::vector<std::string>{"stderr", "stdout"};
}

/// flexb run with 5·10⁶ constant steps, sent SIGINT once computing: exit 1, history.csv and
/// summary.json committed (and nothing else), the summary marked "interrupted" with the signal.
bool run_stops(const ScratchDir& dir, double& seconds) {
  const fs::path scene = dir.write(
      "run.toml", beam_table(4) +
                      "[axial]\nprofile = \"polynomial\"\nL0 = 0.525\nv = -0.1145\n"
                      "[initial]\ntip_deflection = 0.01\n"
                      "[time]\nend = 0.5\nstep = \"constant\"\ndt = 1.0e-7\n");
  const fs::path logs = dir.path() / "run-logs";
  const fs::path out = dir.path() / "run";
  fs::create_directories(logs);
  const ChildStop c = interrupt_child({"run", scene.string(), "--out", out.string(), "--quiet"}, logs);
  seconds = c.seconds;
  const std::string summary = slurp(out / "summary.json");
  return c.started && c.exit_status == 1 &&
         json_value_text(summary, "status") == "\"interrupted\"" &&
         json_value_text(summary, "signal") == std::to_string(SIGINT) &&
         listing(out) == std::vector<std::string>{"history.csv", "summary.json"};
}

/// Every long command stops cleanly on SIGINT (R-CLI-13, R-CLI-9): a child process of this
/// executable is sent SIGINT once its handler is installed (its computation has begun).
verify::HardCase stops_on_sigint(const verify::HardForm form) {
  const ScratchDir dir("signals");
  double stability_seconds = NAN;
  double run_seconds = NAN;
  const bool full = form == verify::HardForm::full;
  const int commands = full ? 2 : 1;
  const int stopped = (stability_stops(dir, stability_seconds) ? 1 : 0) +
                      (full && run_stops(dir, run_seconds) ? 1 : 0);
  std::string figures = "stability: " + verify::significant(stability_seconds, 3) + " s";
  if (full) {
    figures += ", run: " + verify::significant(run_seconds, 3) + " s";
  }
  return command_row(
      verify::compare("hard/signals", "R-CLI-13",
                      "SRS Sec. 3.4; POSIX.1-2017 sigaction",
                      "commands that exit 1 on SIGINT with their outputs as R-CLI-13/R-CLI-9 "
                      "state, of " + std::to_string(commands) + " (signal to exit: " + figures + ")",
                      static_cast<double>(commands), static_cast<double>(stopped), 0.0,
                      "a count: every one of them"),
      full ? "flexb stability (writes nothing) and flexb run (history.csv, summary.json marked "
            "interrupted), each a child sent SIGINT while computing, exit 1"
          : "flexb stability, a child sent SIGINT while computing, exits 1 with its message and "
            "writes nothing",
      "exit after " + figures);
}

}  // namespace

std::vector<std::string> command_hard_case_ids() {
  return {"negative-damping", "output-is-input", "messages-name-the-key",
          "pipe-flutter-untracked", "outputs-clean", "signals"};
}

verify::HardCase command_hard_case(const std::string& name, const verify::HardForm form) {
  const double start = cpu_with_children();
  verify::HardCase h;
  if (name == "negative-damping") {
    h = negative_damping();
  } else if (name == "output-is-input") {
    h = output_is_input();
  } else if (name == "messages-name-the-key") {
    h = messages_name_the_key();
  } else if (name == "pipe-flutter-untracked") {
    h = pipe_flutter_untracked(form);
  } else if (name == "outputs-clean") {
    h = outputs_clean();
  } else if (name == "signals") {
    h = stops_on_sigint(form);
  } else {
    throw InvalidArgument("cli::command_hard_case", "name", name, "one of command_hard_case_ids()");
  }
  h.cpu_seconds = cpu_with_children() - start;
  return h;
}

}  // namespace flexb::cli
