// The thread engine of the parameter sweep: the calling thread and jobs − 1 std::jthreads take
// the pending points one at a time from an atomic counter, so a thread that finishes a cheap
// point takes the next one (dynamic balancing of points whose cost differs by 100×, as a
// parallel loop with grain 1 and TBB's simple partitioner did; no library beyond the standard
// one is loaded at a start of flexb, NFR-CLI-1).
#include "parameter_sweep/engine.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

namespace flexb::sweep::detail {

void run_threads(const std::vector<std::int64_t>& pending, const int jobs, const Compute& compute,
                 const Write& write) {
  if (jobs == 1) {
    for (const std::int64_t p : pending) {
      write(compute(p));
    }
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex writing;           // one write at a time; guards failure
  std::exception_ptr failure;   // the first exception of any thread
  // Called with `writing` held: the first failure is kept, and no further point is handed out.
  const auto fail = [&]() {
    if (!failure) {
      failure = std::current_exception();
    }
    next.store(pending.size());
  };
  const auto work = [&]() noexcept {
    for (std::size_t i = next.fetch_add(1); i < pending.size(); i = next.fetch_add(1)) {
      std::optional<Computed> c;
      try {
        c.emplace(compute(pending[i]));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(writing);
        fail();
        continue;
      }
      // A failed write is recorded before the lock is released, so that no other thread writes
      // a row after it: a thread that waited for the lock, or took it again while the failed
      // one was not yet scheduled, finds the failure and writes nothing.
      const std::lock_guard<std::mutex> lock(writing);
      if (failure) {
        return;
      }
      try {
        write(*c);
      } catch (...) {
        fail();
      }
    }
  };
  {
    const std::size_t threads = std::min(static_cast<std::size_t>(jobs), pending.size());
    std::vector<std::jthread> workers;
    workers.reserve(threads);
    for (std::size_t k = 1; k < threads; ++k) {
      try {
        workers.emplace_back(work);
      } catch (const std::system_error&) {
        break;  // no more threads to be had: the points run on those started
      }
    }
    work();
  }  // the workers are joined here
  if (failure) {
    std::rethrow_exception(failure);
  }
}

}  // namespace flexb::sweep::detail
