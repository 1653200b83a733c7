// The flexb command (main program): how a subcommand plugs in. See src/flexb/README.md.
//
// Each subcommand lives in its own file src/flexb/cmd_<name>.cpp and defines
//
//   namespace flexb::cli { Registration register_<name>(CLI::App& app); }
//
// which adds the subcommand to app (its name and description) and returns what adds its options,
// help text and example (only when the subcommand is on the command line) and the action to run
// when it was chosen. src/flexb/CMakeLists.txt finds every cmd_*.cpp and generates the list
// of registrations; the action's return value is the exit status.
#pragma once

#include "flexb/registration.hpp"
#include "output/output.hpp"
#include "problem_definition/scene.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace flexb::cli {

/// Exit statuses (SRS Sec. 3.4): success; the analysis ran but a check or the physics says no;
/// bad input (scene or arguments).
inline constexpr int kSuccess = 0;
inline constexpr int kAnalysisSaysNo = 1;
inline constexpr int kBadInput = 2;

/// The options every analysis command takes: --quiet (no progress line) and --plot[=FILE]
/// (PNG plots beside the outputs, or to FILE).
class AnalysisOptions {
public:
  /// Adds --quiet and --plot to command, plot_help saying where the command's plots go; the
  /// object must outlive parsing (own it with the action, e.g. in a std::shared_ptr captured by
  /// the action).
  void add_to(CLI::App& command, const std::string& plot_help);
  /// Adds --plot alone (a command without a progress line: verify).
  void add_plot_to(CLI::App& command, const std::string& plot_help);
  [[nodiscard]] bool quiet() const noexcept { return quiet_; }
  [[nodiscard]] bool plot() const;
  /// The file named with --plot=FILE, empty for plain --plot (plots beside the outputs).
  [[nodiscard]] const std::string& plot_file() const noexcept { return plot_file_; }
  /// Where the plot goes (the one convention of every command that plots): --plot=FILE gives
  /// FILE, relative to out_dir (the command's --out, or the directory of its output file) when
  /// FILE is relative and out_dir is not empty; plain --plot gives out_dir / default_name.
  [[nodiscard]] std::filesystem::path plot_target(const std::filesystem::path& out_dir,
                                                  const std::string& default_name) const;
  /// How the progress line is shown: off with --quiet, redrawn in place when stderr is a
  /// terminal, a plain line every 10 s otherwise.
  [[nodiscard]] out::ProgressMode progress() const;

private:
  bool quiet_ = false;
  std::string plot_file_;
  CLI::Option* plot_option_ = nullptr;
};

/// Where a user reads what the scene keys and the outputs mean (the last line of every --help).
inline constexpr const char* kDocumentsLine =
    "Scene keys (units, defaults, allowed values): docs/scenes.md; outputs: docs/outputs.md";

/// Adds a "Example:" footer and the documents line to the subcommand's --help.
void set_example(CLI::App& command, const std::string& example);

/// The scene a command reads: the file and the overrides of its keys given with --set.
struct SceneInput {
  std::string path;
  std::vector<std::string> sets;  ///< "table.key=value", in the order given
  /// The scene with the overrides applied, validated. Throws scene::SceneError.
  [[nodiscard]] scene::Scene read() const;
  /// Throws InvalidArgument (exit 2) when output (the value of option) names the scene file
  /// itself: an output must never replace its input. An empty output is no output.
  void refuse_as_output(const std::string& output, const std::string& option) const;
};

/// A CLI11 check that refuses an empty path (--out "" would write into the current directory).
[[nodiscard]] CLI::Validator non_empty_path();

/// Adds the required positional argument `scene` (the scene file) and the repeatable option
/// `--set table.key=value` to command.
void add_scene_argument(CLI::App& command, SceneInput& scene,
                        const std::string& description = "The scene file (TOML)");

/// Prints text and a newline on standard output; returns kSuccess (the end of every printing
/// action).
int print_result(const std::string& text);

/// The title of a scene's plots: its title, else the scene file's name.
[[nodiscard]] std::string plot_title(const scene::Scene& s);

/// Names a file the command wrote: "wrote FILE" on standard output, on standard error when
/// standard output carries one JSON object (--json).
void print_written(const std::filesystem::path& file, bool json = false);

/// The registration every subcommand writes, once: adds the subcommand `name` with its
/// description and returns the action `run(const Options&)` and what adds its options
/// (Registration::add_options): add_options(CLI::App&, Options&) declaring them on an Options
/// object owned by the action (so it outlives parsing), then the example. Options must be
/// default-constructible.
template <class Options, class AddOptionsTo, class Run>
[[nodiscard]] Registration make_registration(CLI::App& app, const std::string& name,
                                             const std::string& description,
                                             const std::string& example,
                                             const AddOptionsTo& add_options, const Run& run) {
  CLI::App* command = app.add_subcommand(name, description);
  auto options = std::make_shared<Options>();
  return {command, [options, run] { return run(*options); },
          [command, options, add_options, example] {
            add_options(*command, *options);
            set_example(*command, example);
          }};
}

// ---- interruption (SIGINT, SIGTERM) --------------------------------------------------------

/// Installs a handler for SIGINT and SIGTERM for the lifetime of the object (one per long
/// command: run, stability, accuracy, verify) and restores the previous handlers afterwards.
/// The handler only records the signal; the command polls requested() where it can stop.
class StopSignals {
public:
  StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  StopSignals(StopSignals&&) = delete;
  StopSignals& operator=(StopSignals&&) = delete;
  ~StopSignals();
  [[nodiscard]] static bool requested() noexcept;
  [[nodiscard]] static int signal_number() noexcept;

private:
  struct Previous;
  std::unique_ptr<Previous> previous_;
};

/// What a command that cannot keep a partial result throws (from a callback of its computation,
/// through throw_if_stopped) when a stop was requested: main prints "flexb <command>:
/// interrupted by signal N before its outputs were written; nothing was written" and exits 1.
/// Every output is written atomically after the computation, so none is partial.
class Interrupted : public std::runtime_error {
public:
  Interrupted(std::string command, const int signal_number)
      : std::runtime_error("interrupted"), command_(std::move(command)),
        signal_number_(signal_number) {}
  [[nodiscard]] const std::string& command() const noexcept { return command_; }
  [[nodiscard]] int signal_number() const noexcept { return signal_number_; }

private:
  std::string command_;
  int signal_number_;
};

/// Throws Interrupted{command, signal} when StopSignals::requested().
void throw_if_stopped(const std::string& command);

/// The version line: "flexb 0.1.0 (<git commit>)".
[[nodiscard]] std::string version();

}  // namespace flexb::cli
