// The MPI engine's loader of a program that loads none: flexb, linked statically in the optimised
// build (NFR-CLI-1), where dlopen is not safe (a static program must not use the C library's
// dynamic loading). It hands a sweep under an MPI launcher to the dynamically linked flexb-mpi
// (src/flexb/mpi_hand_off.cpp) before run is called; run reaching the loader here is refused.
// tidy-units: alone (mpi_engine_paths and load_mpi_engine are defined in plugin.cpp too).
#include "parameter_sweep/engine.hpp"
#include "parameter_sweep/parameter_sweep.hpp"

namespace flexb::sweep {

std::vector<std::filesystem::path> mpi_engine_paths() { return {}; }

namespace detail {

std::unique_ptr<MpiEngine> load_mpi_engine(const std::vector<std::filesystem::path>& /*paths*/) {
  throw EngineUnavailable(
      "this program loads no MPI engine (flexb, linked statically, does not dlopen the plugin "
      "flexb_sweep_mpi); a sweep under mpirun or srun runs in flexb-mpi, the dynamically linked "
      "flexb that `flexb sweep` starts in its place");
}

}  // namespace detail

}  // namespace flexb::sweep
