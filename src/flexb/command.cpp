// The flexb command: options shared by the subcommands.
#include "flexb/command.hpp"

#include "output/output.hpp"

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

std::string version() { return std::string("flexb ") + FLEXB_VERSION + " (" + FLEXB_COMMIT + ")"; }

}  // namespace flexb::cli
