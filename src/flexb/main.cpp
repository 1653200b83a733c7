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
#include <optional>
#include <string>
#include <vector>

namespace {

/// The names of the subcommands, "a, b, c".
std::string command_names(const std::vector<flexb::cli::Registration>& commands) {
  std::string names;
  for (const auto& c : commands) {
    names += (names.empty() ? "" : ", ") + c.command->get_name();
  }
  return names;
}

/// The subcommand called word, nullptr when there is none.
const CLI::App* find_command(const std::vector<flexb::cli::Registration>& commands,
                             const std::string& word) {
  for (const auto& c : commands) {
    if (c.command->get_name() == word) {
      return c.command;
    }
  }
  return nullptr;
}

/// What the first word argv[1] decides before parsing: `flexb help` prints what `flexb --help`
/// prints, `flexb help <command>` what `flexb <command> --help` prints (exit 0); an unknown
/// command (or `flexb help <unknown>`) is named with the list of commands (exit 2). Empty: a
/// known command, to be parsed.
std::optional<int> command_word(const CLI::App& app,
                                const std::vector<flexb::cli::Registration>& commands,
                                const int argc, char** argv) {
  const std::string word(argv[1]);
  const bool help = word == "help";
  if (help && (argc == 2 || argv[2][0] == '-')) {  // flexb help, flexb help --help
    std::cout << app.help();
    return flexb::cli::kSuccess;
  }
  const std::string name = help ? std::string(argv[2]) : word;
  const CLI::App* command = find_command(commands, name);
  if (command == nullptr) {
    std::cerr << "flexb: unknown command \"" << name << "\"; expected one of "
              << command_names(commands) << " (flexb --help)\n";
    return flexb::cli::kBadInput;
  }
  if (help) {
    if (argc > 3) {
      std::cerr << "flexb help: one command at most (flexb help " << name << ")\n";
      return flexb::cli::kBadInput;
    }
    std::cout << command->help(app.get_name());
    return flexb::cli::kSuccess;
  }
  return std::nullopt;
}

int run(const int argc, char** argv) {
  CLI::App app{"flexb: dynamics and stability of flexible extendible beams (after Stylianou 1993)",
               "flexb"};
  app.set_version_flag("--version", flexb::cli::version());
  app.require_subcommand(1);
  app.footer("\nExample:\n  flexb scene-check scenes/example-retraction.toml\n"
             "Run 'flexb help <command>' (or 'flexb <command> --help') for the options and an example "
             "of each command.\n" +
             std::string(flexb::cli::kDocumentsLine));
  const std::vector<flexb::cli::Registration> commands = flexb::cli::register_all(app);
  // Only the subcommand named on the command line gets its options (NFR-CLI-1).
  flexb::cli::add_options_of_named(commands, std::vector<std::string>(argv + 1, argv + argc));
  if (argc > 1 && argv[1][0] != '-') {  // a command word: help, or one of the subcommands
    if (const std::optional<int> status = command_word(app, commands, argc, argv)) {
      return *status;
    }
  }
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
  } catch (const flexb::cli::Interrupted& e) {
    std::cerr << "flexb " << e.command() << ": interrupted by signal " << e.signal_number()
              << " before its outputs were written; nothing was written\n";
    return flexb::cli::kAnalysisSaysNo;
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
