// The flexb command (main program): how a subcommand plugs in. See src/flexb/README.md.
//
// Each subcommand lives in its own file src/flexb/cmd_<name>.cpp and defines
//
//   namespace flexb::cli { Registration register_<name>(CLI::App& app); }
//
// which adds the subcommand to app (options, help text, an example) and returns the action to
// run when it was chosen. src/flexb/CMakeLists.txt finds every cmd_*.cpp and generates the list
// of registrations; the action's return value is the exit status.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

namespace flexb::cli {

/// Exit statuses (SCENES.md): success; the analysis ran but a check or the physics says no;
/// bad input (scene or arguments).
inline constexpr int kSuccess = 0;
inline constexpr int kAnalysisSaysNo = 1;
inline constexpr int kBadInput = 2;

/// What a subcommand does when chosen; returns the exit status. It may throw
/// scene::SceneError or InvalidArgument (exit 2, message printed by main) — anything else is
/// reported as an internal error (exit 1).
using Action = std::function<int()>;

struct Registration {
  CLI::App* command = nullptr;
  Action action;
};

/// The options every analysis command takes: --quiet (no progress line) and --plot[=FILE]
/// (PNG plots beside the outputs, or to FILE).
class AnalysisOptions {
public:
  /// Adds --quiet and --plot to command; the object must outlive parsing (own it with the
  /// action, e.g. in a std::shared_ptr captured by the action).
  void add_to(CLI::App& command);
  [[nodiscard]] bool quiet() const noexcept { return quiet_; }
  [[nodiscard]] bool plot() const;
  /// The file named with --plot=FILE, empty for plain --plot (plots beside the outputs).
  [[nodiscard]] const std::string& plot_file() const noexcept { return plot_file_; }
  /// True when the progress line should be drawn: not --quiet and stderr is a terminal.
  [[nodiscard]] bool progress() const;

private:
  bool quiet_ = false;
  std::string plot_file_;
  CLI::Option* plot_option_ = nullptr;
};

/// Adds a "Example:" footer to the subcommand's --help.
void set_example(CLI::App& command, const std::string& example);

/// Adds the required positional argument `scene` (the scene file) to command.
void add_scene_argument(CLI::App& command, std::string& scene);

/// The options of a command that reads one scene and prints text or, with --json, one JSON
/// object (scene-check, modes).
struct SceneJsonOptions {
  std::string scene;
  bool json = false;
};

/// What --help says about a subcommand.
struct CommandText {
  std::string name;
  std::string description;
  std::string example;
  std::string json_help;  ///< the --json flag's help (scene-and-JSON commands)
};

/// Registers a scene-and-JSON command: the positional scene, --json, the example; the action
/// is run(options).
[[nodiscard]] Registration register_scene_json(CLI::App& app, const CommandText& text,
                                               const std::function<int(const SceneJsonOptions&)>& run);

/// Prints text and a newline on standard output; returns kSuccess (the end of every printing
/// action).
int print_result(const std::string& text);

/// The registration every subcommand writes, once: adds the subcommand `name` with its
/// description, lets add_options(CLI::App&, Options&) declare its options on an Options object
/// owned by the action (so it outlives parsing), adds the example, and returns the action
/// `run(const Options&)`. Options must be default-constructible.
template <class Options, class AddOptions, class Run>
[[nodiscard]] Registration make_registration(CLI::App& app, const std::string& name,
                                             const std::string& description,
                                             const std::string& example,
                                             const AddOptions& add_options, const Run& run) {
  CLI::App* command = app.add_subcommand(name, description);
  auto options = std::make_shared<Options>();
  add_options(*command, *options);
  set_example(*command, example);
  return {command, [options, run] { return run(*options); }};
}

/// The version line: "flexb 0.1.0 (<git commit>)".
[[nodiscard]] std::string version();

}  // namespace flexb::cli
