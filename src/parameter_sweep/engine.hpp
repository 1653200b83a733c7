// Internal to the parameter sweep module: the engines that compute the pending points (threads
// of the standard library; processes with MPI, a plugin loaded at run time). Not part of the
// interface.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace flexb::sweep::detail {

/// The cells of one line of sweep.csv, split at the commas outside quotes (the quotes kept:
/// the cells are compared and copied as text).
[[nodiscard]] std::vector<std::string> split_csv_line(const std::string& line);

/// Computes point p: its CSV row (no line break) and the CPU seconds it took.
struct Computed {
  std::string row;
  double cpu_seconds = 0.0;
};
using Compute = std::function<Computed(std::int64_t)>;
/// Writes one finished row (called by one thread at a time, on the writing process only).
using Write = std::function<void(const Computed&)>;

/// Computes every pending point on jobs threads (the caller and jobs − 1 std::jthreads, each
/// taking the next pending point from an atomic counter; jobs = 1: a plain loop in the order
/// given) and hands each row to write as it finishes, one thread at a time. The first exception
/// of any thread stops the handing out of points and is rethrown once every thread has ended.
void run_threads(const std::vector<std::int64_t>& pending, int jobs, const Compute& compute,
                 const Write& write);

/// The MPI engine: the plugin flexb_sweep_mpi (mpi.cpp, the only code that sees MPI), loaded by
/// load_mpi_engine only under an MPI launcher, so that a start of flexb maps no MPI library.
/// Created by the plugin's factory, which initialises MPI; destroying it finalises MPI (once per
/// process).
class MpiEngine {
public:
  MpiEngine() = default;
  MpiEngine(const MpiEngine&) = delete;
  MpiEngine& operator=(const MpiEngine&) = delete;
  MpiEngine(MpiEngine&&) = delete;
  MpiEngine& operator=(MpiEngine&&) = delete;
  virtual ~MpiEngine() = default;
  [[nodiscard]] virtual int rank() const noexcept = 0;
  [[nodiscard]] virtual int size() const noexcept = 0;
  /// Rank 0 hands the pending points out one at a time to ranks 1 … size−1 as they ask for
  /// work and writes their rows; the other ranks compute. Pre: size() ≥ 2.
  virtual void distribute(const std::vector<std::int64_t>& pending, const Compute& compute,
                          const Write& write) const = 0;
  /// Ends every process of the job (an error on one rank must not leave the others waiting).
  [[noreturn]] virtual void abort(int status) const = 0;
};

/// The plugin's one exported symbol: a new engine (MPI initialised), or null when none could be
/// made. The caller owns it.
using MpiEngineFactory = MpiEngine* (*)();
inline constexpr const char* kMpiEngineFactory = "flexb_sweep_mpi_engine";

/// Loads the MPI engine from the first of paths that dlopen() opens and that exports
/// kMpiEngineFactory, and makes the engine. Throws EngineUnavailable naming every path tried
/// and dlerror()'s reason for each. The library stays loaded to the end of the process (Open MPI
/// keeps state in it past MPI_Finalize).
[[nodiscard]] std::unique_ptr<MpiEngine> load_mpi_engine(
    const std::vector<std::filesystem::path>& paths);

}  // namespace flexb::sweep::detail
