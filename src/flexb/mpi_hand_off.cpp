// The flexb command: where a sweep under an MPI launcher runs (mpi_host.hpp), in flexb, which
// loads no MPI library: it hands the sweep to flexb-mpi (execv). flexb-mpi, the host itself,
// compiles mpi_host.cpp instead; two files, not one with two configurations, so that each
// source has one line-coverage record (gcov). See src/flexb/CMakeLists.txt.
#include "flexb/mpi_host.hpp"

#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

namespace flexb::cli {

namespace {

/// This process's arguments, argv[0] first (/proc/self/cmdline: NUL-terminated strings).
std::vector<std::string> own_arguments() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> arguments;
  std::string::size_type begin = 0;
  while (begin < text.size()) {
    const std::string::size_type end = text.find('\0', begin);
    const std::string::size_type stop = end == std::string::npos ? text.size() : end;
    arguments.push_back(text.substr(begin, stop - begin));
    begin = stop + 1;
  }
  return arguments;
}

/// Where flexb-mpi is looked for, in this order.
std::vector<std::filesystem::path> host_paths() {
  std::vector<std::filesystem::path> paths;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    paths.push_back(program.parent_path() / FLEXB_MPI_HOST_FILE_NAME);
  }
  const std::filesystem::path built(FLEXB_MPI_HOST_BUILD_PATH);
  if (paths.empty() || paths.front() != built) {  // a flexb of the build tree: one path
    paths.push_back(built);
  }
  return paths;
}

}  // namespace

std::optional<std::string> run_in_mpi_host() {
  std::vector<std::string> arguments = own_arguments();
  if (arguments.empty()) {
    return std::string("flexb-mpi, which runs a sweep under an MPI launcher, was not started: "
                       "the arguments of this process could not be read (/proc/self/cmdline)");
  }
  std::string tried;
  for (const std::filesystem::path& path : host_paths()) {
    arguments.front() = path.string();
    std::vector<char*> argv;
    argv.reserve(arguments.size() + 1);
    for (std::string& a : arguments) {
      argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    (void)execv(path.c_str(), argv.data());  // returns only when it failed
    tried += "\n  " + path.string() + ": " + std::generic_category().message(errno);
  }
  return "flexb-mpi, the flexb that runs a sweep under mpirun or srun (this flexb loads no MPI "
         "library), could not be started; tried:" +
         tried +
         "\n  install flexb with `cmake --install` (flexb-mpi goes beside bin/flexb), or run the "
         "sweep without an MPI launcher (--jobs N)";
}

}  // namespace flexb::cli
