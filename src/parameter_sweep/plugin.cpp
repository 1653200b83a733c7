// Loading the MPI engine of the parameter sweep at run time: the plugin flexb_sweep_mpi (mpi.cpp)
// is opened with dlopen() only when a sweep runs under an MPI launcher, so that every other start
// of flexb maps none of Open MPI's libraries (NFR-CLI-1: they cost about 3 ms of CPU per start).
#include "parameter_sweep/engine.hpp"
#include "parameter_sweep/parameter_sweep.hpp"

#include <dlfcn.h>

#include <system_error>

namespace flexb::sweep {

namespace {

/// dlerror()'s text of the last failure ("no reason given" when it has none).
std::string last_dl_error() {
  const char* e = dlerror();  // NOLINT(concurrency-mt-unsafe): called before any thread starts
  return e != nullptr ? std::string(e) : std::string("no reason given");
}

}  // namespace

std::vector<std::filesystem::path> mpi_engine_paths() {
  std::vector<std::filesystem::path> paths;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    paths.push_back((program.parent_path() / ".." / "lib" / "flexb" / FLEXB_SWEEP_MPI_FILE_NAME)
                        .lexically_normal());
  }
  paths.emplace_back(FLEXB_SWEEP_MPI_BUILD_PATH);
  return paths;
}

namespace detail {

std::unique_ptr<MpiEngine> load_mpi_engine(const std::vector<std::filesystem::path>& paths) {
  std::string tried;
  for (const std::filesystem::path& path : paths) {
    // RTLD_GLOBAL: Open MPI's own components, which MPI_Init opens, resolve symbols of libmpi.
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    std::string reason;
    if (library == nullptr) {
      reason = last_dl_error();
    } else if (void* symbol = dlsym(library, kMpiEngineFactory); symbol == nullptr) {
      reason = last_dl_error();
      (void)dlclose(library);
    } else {
      // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): dlsym's function pointer
      const auto make = reinterpret_cast<MpiEngineFactory>(symbol);
      std::unique_ptr<MpiEngine> engine(make());
      if (engine) {
        return engine;  // the library stays loaded (no dlclose): MPI is finalised at exit
      }
      reason = std::string(kMpiEngineFactory) + "() made no engine";
    }
    const std::string prefix = path.string() + ": ";  // dlerror() names the file itself
    tried += "\n  " + prefix + (reason.starts_with(prefix) ? reason.substr(prefix.size()) : reason);
  }
  throw EngineUnavailable(
      "the MPI engine of flexb sweep could not be loaded (a sweep under mpirun or srun needs it); "
      "tried:" +
      tried +
      "\n  install flexb with `cmake --install` (the engine goes to <prefix>/lib/flexb/), or "
      "run the sweep without an MPI launcher (--jobs N)");
}

}  // namespace detail

}  // namespace flexb::sweep
