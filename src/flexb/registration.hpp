// The flexb command (main program): what a subcommand hands to the command when it is added —
// the CLI11 subcommand (its name and description), what adds its options when it is on the
// command line, and the action to run when it was chosen. See src/flexb/README.md.
// Kept apart from command.hpp so that the generated list of subcommands (registry.cpp)
// compiles without the CLI11 headers (NFR-CI-2: CLI11 is the costliest header of the build).
#pragma once

#include <functional>

namespace CLI {
class App;
}  // namespace CLI

namespace flexb::cli {

/// What a subcommand does when chosen; returns the exit status. It may throw
/// scene::SceneError or InvalidArgument (exit 2, message printed by main) — anything else is
/// reported as an internal error (exit 1).
using Action = std::function<int()>;

/// Adds the subcommand's options, help footer and example to it (its name and description are
/// added at registration). Called once, before the command line is parsed, only for a
/// subcommand named on it (NFR-CLI-1: a start builds the options of the one command it runs;
/// `flexb --help` lists the subcommands by name and description only).
using AddOptions = std::function<void()>;

struct Registration {
  CLI::App* command = nullptr;
  Action action;
  AddOptions add_options;
};

}  // namespace flexb::cli
