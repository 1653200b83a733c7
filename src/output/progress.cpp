// Output: the progress line on a terminal (interfaces/output.md).
#include "output/output.hpp"

#include <array>
#include <cstdio>
#include <ostream>

#include <unistd.h>

namespace flexb::out {

namespace {
constexpr double kQuietSeconds = 1.0;    // runs shorter than this print nothing
constexpr double kRedrawSeconds = 0.2;   // at most five redraws per second

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

Progress::Progress(const bool enabled, std::ostream& err)
    : Progress(enabled, err, steady_seconds) {}

Progress::Progress(const bool enabled, std::ostream& err, Clock clock)
    : enabled_(enabled), err_(err), clock_(std::move(clock)), started_(clock_()) {}

Progress::~Progress() { finish(); }

bool Progress::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void Progress::update(const double t, const double L, const double dt, const std::int64_t steps) {
  if (!enabled_ || finished_) {
    return;
  }
  const double now = clock_();
  if (now - started_ < kQuietSeconds || (last_ >= 0.0 && now - last_ < kRedrawSeconds)) {
    return;
  }
  std::array<char, 160> line{};
  (void)std::snprintf(line.data(), line.size(), "t = %.6g s  L = %.6g m  dt = %.3g s  steps = %lld",
                      t, L, dt, static_cast<long long>(steps));
  update(std::string_view(line.data()));
}

void Progress::update(const std::string_view text) {
  if (!enabled_ || finished_) {
    return;
  }
  const double now = clock_();
  if (now - started_ < kQuietSeconds || (last_ >= 0.0 && now - last_ < kRedrawSeconds)) {
    return;
  }
  last_ = now;
  err_ << '\r' << text << "   " << std::flush;
  printed_ = true;
}

void Progress::finish() {
  if (printed_ && !finished_) {
    err_ << '\n' << std::flush;
  }
  finished_ = true;
}

}  // namespace flexb::out
