// The flexb command: where a sweep under an MPI launcher runs (mpi_host.hpp), in flexb-mpi, the
// host itself: parameter_sweep loads the MPI engine in this process. flexb compiles
// mpi_hand_off.cpp instead (the hand-off to this program). See src/flexb/CMakeLists.txt.
// tidy-units: alone (run_in_mpi_host is defined in mpi_hand_off.cpp too, for flexb).
#include "flexb/mpi_host.hpp"

namespace flexb::cli {

std::optional<std::string> run_in_mpi_host() { return std::nullopt; }

}  // namespace flexb::cli
