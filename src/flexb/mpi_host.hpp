// The flexb command: where a sweep under an MPI launcher runs. flexb itself loads no MPI library
// (NFR-CLI-1: the optimised flexb is linked statically and may not dlopen the MPI plugin); the
// dynamically linked flexb-mpi, built from the same sources, loads it. Kept free of CLI11.
#pragma once

#include <optional>
#include <string>

namespace flexb::cli {

/// Called by `flexb sweep` under an MPI launcher before anything is read or written. In flexb:
/// replaces this process by flexb-mpi with the same arguments and environment (execv: the
/// launcher's rank stays this process), trying `<dir of /proc/self/exe>/flexb-mpi` (an
/// installed flexb, `cmake --install`) and then the build tree's; returns only when none could
/// be started, with the message (every path tried and why). In flexb-mpi: returns nothing at
/// once (this process is the host: parameter_sweep loads the MPI engine).
[[nodiscard]] std::optional<std::string> run_in_mpi_host();

}  // namespace flexb::cli
