// The flexb command (main program): parses the command line with CLI11, runs the chosen
// subcommand and maps every outcome to an exit status (0 success, 1 the analysis says no,
// 2 bad input). Nothing escapes main: every exception becomes a message and a status.
#include "contracts/contracts.hpp"
#include "flexb/command.hpp"
#include "flexb/registry.hpp"
#include "output/output.hpp"
#include "problem_definition/scene.hpp"

#include <exception>
#include <iostream>
#include <new>

namespace {

int run(const int argc, char** argv) {
  CLI::App app{"flexb: dynamics and stability of flexible extendible beams (after Stylianou 1993)",
               "flexb"};
  app.set_version_flag("--version", flexb::cli::version());
  app.require_subcommand(1);
  app.footer("\nExample:\n  flexb scene-check scenes/example-retraction.toml\n"
             "Run 'flexb <command> --help' for the options and an example of each command.");
  const std::vector<flexb::cli::Registration> commands = flexb::cli::register_all(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the error
    return code == 0 ? flexb::cli::kSuccess : flexb::cli::kBadInput;
  }
  for (const auto& c : commands) {
    if (c.command->parsed()) {
      return c.action();
    }
  }
  return flexb::cli::kBadInput;  // unreachable: require_subcommand(1)
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const flexb::scene::SceneError& e) {
    std::cerr << "flexb: bad scene: " << e.what() << "\n";
    return flexb::cli::kBadInput;
  } catch (const flexb::InvalidArgument& e) {
    std::cerr << "flexb: invalid input: " << e.what() << "\n";
    return flexb::cli::kBadInput;
  } catch (const flexb::out::OutputError& e) {
    std::cerr << "flexb: cannot write output: " << e.what() << "\n";
    return flexb::cli::kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "flexb: out of memory\n";
    return flexb::cli::kAnalysisSaysNo;
  } catch (const std::exception& e) {
    std::cerr << "flexb: internal error: " << e.what() << "\n";
    return flexb::cli::kAnalysisSaysNo;
  } catch (...) {
    std::cerr << "flexb: internal error (unknown exception)\n";
    return flexb::cli::kAnalysisSaysNo;
  }
}
