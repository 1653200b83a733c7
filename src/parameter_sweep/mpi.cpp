// The MPI engine of the parameter sweep (Open MPI): rank 0 is the dispatcher and the writer;
// ranks 1 … N−1 ask for a point, compute it, send its row back with the next request (dynamic
// load balancing: a rank busy with an expensive point simply asks later). Rank 0 polls for
// messages with a short sleep between probes, so on an oversubscribed machine it leaves the
// cores to the workers. Built as the plugin flexb_sweep_mpi (a CMake MODULE library), which the
// sweep loads only under an MPI launcher (plugin.cpp): a flexb that runs no such sweep maps no MPI
// library.
#include "parameter_sweep/engine.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace flexb::sweep::detail {

namespace {

constexpr int kTagResult = 1;  // worker → rank 0: [cpu seconds (double)][row text]
constexpr int kTagWork = 2;    // rank 0 → worker: the point (int64)
constexpr int kTagStop = 3;    // rank 0 → worker: no more points
/// Rank 0's pause between probes: short against a point (≥ 1 ms), long against a probe.
constexpr auto kPollPause = std::chrono::microseconds(100);

void worker(const Compute& compute) {
  std::vector<char> message(sizeof(double), 0);  // the first request carries no row
  while (true) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagResult,
             MPI_COMM_WORLD);
    std::int64_t p = 0;
    MPI_Status status;
    MPI_Recv(&p, 1, MPI_INT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) {
      return;
    }
    const Computed c = compute(p);
    message.resize(sizeof(double) + c.row.size());
    std::memcpy(message.data(), &c.cpu_seconds, sizeof(double));
    std::memcpy(message.data() + sizeof(double), c.row.data(), c.row.size());
  }
}

void dispatcher(const std::vector<std::int64_t>& pending, const int size, const Write& write) {
  std::size_t next = 0;
  int active = size - 1;
  std::vector<char> message;
  while (active > 0) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &arrived, &status);
    if (arrived == 0) {
      std::this_thread::sleep_for(kPollPause);
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    message.resize(static_cast<std::size_t>(bytes));
    MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (message.size() > sizeof(double)) {
      Computed c;
      std::memcpy(&c.cpu_seconds, message.data(), sizeof(double));
      c.row.assign(message.data() + sizeof(double), message.size() - sizeof(double));
      write(c);
    }
    if (next < pending.size()) {
      MPI_Send(&pending[next], 1, MPI_INT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
      ++next;
    } else {
      const std::int64_t none = -1;
      MPI_Send(&none, 1, MPI_INT64_T, status.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
      --active;
    }
  }
}

/// The engine: MPI initialised on construction, finalised on destruction.
class MpiSession final : public MpiEngine {
public:
  MpiSession() {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  MpiSession(MpiSession&&) = delete;
  MpiSession& operator=(MpiSession&&) = delete;
  ~MpiSession() override { MPI_Finalize(); }
  [[nodiscard]] int rank() const noexcept override { return rank_; }
  [[nodiscard]] int size() const noexcept override { return size_; }
  void distribute(const std::vector<std::int64_t>& pending, const Compute& compute,
                  const Write& write) const override {
    if (rank_ == 0) {
      dispatcher(pending, size_, write);
    } else {
      worker(compute);
    }
  }
  [[noreturn]] void abort(const int status) const override {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::abort();  // MPI_Abort does not return; this is for [[noreturn]]
  }

private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace

}  // namespace flexb::sweep::detail

// The plugin's factory (engine.hpp: MpiEngineFactory), found by name with dlsym.
extern "C" flexb::sweep::detail::MpiEngine* flexb_sweep_mpi_engine() {
  try {
    return new flexb::sweep::detail::MpiSession();  // NOLINT(cppcoreguidelines-owning-memory): the loader owns it
  } catch (...) {  // (no memory: the loader reports that no engine was made)
    return nullptr;
  }
}
