// The flexb command: options shared by the subcommands.
#include "flexb/command.hpp"
#include "flexb/registry.hpp"

#include "output/output.hpp"

#include "flexb_build_commit.hpp"  // generated at build time (version.cmake)

#include "contracts/contracts.hpp"

#include <csignal>  // also POSIX sigaction (glibc's <signal.h>)
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <system_error>

namespace flexb::cli {

// ---- interruption -------------------------------------------------------------------------
// The one piece of global mutable state in flexb, and why it must be one: a POSIX signal
// handler may do nothing but set a `volatile std::sig_atomic_t` ([support.signal]); it cannot
// reach an object of the command. `flexb run`'s integration loop reads it through
// integ::Options::stop_requested, the other long commands through their computations'
// callbacks (throw_if_stopped), so no module sees it (interfaces/time_integration.md,
// src/flexb/README.md).
namespace {
volatile std::sig_atomic_t g_stop_signal = 0;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables): see above

extern "C" void on_stop_signal(const int signal_number) { g_stop_signal = signal_number; }
}  // namespace

struct StopSignals::Previous {
  struct sigaction on_int {};
  struct sigaction on_term {};
};

StopSignals::StopSignals() : previous_(std::make_unique<Previous>()) {
  g_stop_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  (void)sigaction(SIGINT, &action, &previous_->on_int);
  (void)sigaction(SIGTERM, &action, &previous_->on_term);
}

StopSignals::~StopSignals() {
  (void)sigaction(SIGINT, &previous_->on_int, nullptr);
  (void)sigaction(SIGTERM, &previous_->on_term, nullptr);
}

bool StopSignals::requested() noexcept { return g_stop_signal != 0; }
int StopSignals::signal_number() noexcept { return g_stop_signal; }

void throw_if_stopped(const std::string& command) {
  if (StopSignals::requested()) {
    throw Interrupted{command, StopSignals::signal_number()};
  }
}

void AnalysisOptions::add_to(CLI::App& command, const std::string& plot_help) {
  command.add_flag("-q,--quiet", quiet_,
                   "No progress line on standard error (otherwise: redrawn on a terminal, a plain "
                   "line every 10 s when standard error is a file)");
  add_plot_to(command, plot_help);
}

void AnalysisOptions::add_plot_to(CLI::App& command, const std::string& plot_help) {
  plot_option_ = command
                     .add_option("--plot", plot_file_,
                                 plot_help + "; the files written are printed (wrote FILE)")
                     ->type_name("[FILE]")
                     ->expected(0, 1);
}

std::filesystem::path AnalysisOptions::plot_target(const std::filesystem::path& out_dir,
                                                   const std::string& default_name) const {
  if (plot_file_.empty()) {
    return out_dir / default_name;
  }
  const std::filesystem::path file(plot_file_);
  return file.is_absolute() || out_dir.empty() ? file : out_dir / file;
}

bool AnalysisOptions::plot() const { return plot_option_ != nullptr && plot_option_->count() > 0; }

out::ProgressMode AnalysisOptions::progress() const { return out::Progress::mode_for(quiet_); }

void set_example(CLI::App& command, const std::string& example) {
  command.footer("\nExample:\n  " + example + "\n" + kDocumentsLine + "\n");
}

void add_scene_argument(CLI::App& command, SceneInput& scene, const std::string& description) {
  command.add_option("scene", scene.path, description + " (keys: docs/scenes.md)")->required();
  command.add_option("--set", scene.sets,
                     "Override a scene key, validated as in the file: --set table.key=value "
                     "(a TOML value; repeatable, the last wins)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

scene::Scene SceneInput::read() const {
  std::vector<scene::Override> overrides;
  overrides.reserve(sets.size());
  for (const std::string& text : sets) {
    overrides.push_back(scene::parse_override(text));
  }
  return scene::read_scene_file(path, overrides);
}

void SceneInput::refuse_as_output(const std::string& output, const std::string& option) const {
  if (output.empty()) {
    return;
  }
  std::error_code ec;
  const std::filesystem::path in = std::filesystem::weakly_canonical(path, ec);
  const std::filesystem::path out = std::filesystem::weakly_canonical(output, ec);
  if (in == out || std::filesystem::equivalent(path, output, ec)) {
    throw InvalidArgument("flexb", option, output,
                          "a file other than the scene " + path + " (an output never replaces "
                          "its input)");
  }
}

CLI::Validator non_empty_path() {
  return {[](const std::string& s) { return s.empty() ? std::string("an empty path") : std::string(); },
          "PATH", "non-empty"};
}

int print_result(const std::string& text) {
  std::cout << text << "\n";
  return kSuccess;
}

std::string plot_title(const scene::Scene& s) {
  return s.title.empty() ? std::filesystem::path(s.file).filename().string() : s.title;
}

void print_written(const std::filesystem::path& file, const bool json) {
  (json ? std::cerr : std::cout) << "wrote " << file.string() << "\n";
}

void add_options_of_named(const std::vector<Registration>& commands,
                          const std::vector<std::string>& words) {
  for (const Registration& c : commands) {
    if (std::find(words.begin(), words.end(), c.command->get_name()) != words.end()) {
      c.add_options();
    }
  }
}

std::string version() { return std::string("flexb ") + FLEXB_VERSION + " (" + kBuildCommit + ")"; }

}  // namespace flexb::cli
