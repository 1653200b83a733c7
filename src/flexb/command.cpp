// The flexb command: options shared by the subcommands.
#include "flexb/command.hpp"

#include "output/output.hpp"

#include "flexb_build_commit.hpp"  // generated at build time (version.cmake)

#include <iostream>

namespace flexb::cli {

void AnalysisOptions::add_to(CLI::App& command) {
  command.add_flag("-q,--quiet", quiet_, "No progress line on standard error");
  plot_option_ = command
                     .add_option("--plot", plot_file_,
                                 "Draw PNG plots beside the outputs (or to the file named)")
                     ->expected(0, 1);
}

bool AnalysisOptions::plot() const { return plot_option_ != nullptr && plot_option_->count() > 0; }

bool AnalysisOptions::progress() const { return !quiet_ && out::Progress::stderr_is_terminal(); }

void set_example(CLI::App& command, const std::string& example) {
  command.footer("\nExample:\n  " + example + "\n");
}

void add_scene_argument(CLI::App& command, std::string& scene) {
  command.add_option("scene", scene, "The scene file (TOML)")->required();
}

Registration register_scene_json(CLI::App& app, const CommandText& text,
                                 const std::function<int(const SceneJsonOptions&)>& run) {
  return make_registration<SceneJsonOptions>(
      app, text.name, text.description, text.example,
      [&text](CLI::App& cmd, SceneJsonOptions& opts) {
        add_scene_argument(cmd, opts.scene);
        cmd.add_flag("--json", opts.json, text.json_help);
      },
      run);
}

int print_result(const std::string& text) {
  std::cout << text << "\n";
  return kSuccess;
}

std::string version() { return std::string("flexb ") + FLEXB_VERSION + " (" + kBuildCommit + ")"; }

}  // namespace flexb::cli
