// The flexb command: the hard cases of the command's own (requirements/functional/hard.md,
// R-HARD-1), the defect classes that need the scene reader, the command line, the run's output
// writer or a child process — which the verification catalogue's hard.cpp cannot reach. flexb
// verify appends them to the catalogue's cases (cmd_verify.cpp). Defined in hard_rows.cpp.
#pragma once

#include "verification_catalogue/check.hpp"

#include <string>
#include <vector>

namespace flexb::cli {

/// The names of the command's hard cases, in the suite's order.
[[nodiscard]] std::vector<std::string> command_hard_case_ids();

/// The rows of one of them in the given form (each a row; hard/signals starts this executable,
/// /proc/self/exe, as a child process). Throws InvalidArgument for an unknown name.
[[nodiscard]] verify::HardCase command_hard_case(const std::string& name, verify::HardForm form);

}  // namespace flexb::cli
