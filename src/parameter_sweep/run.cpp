// Running a sweep: the pending points (resume), the streamed sweep.csv, sweep.json
// (interfaces/parameter_sweep.md).
#include "contracts/contracts.hpp"
#include "output/output.hpp"
#include "parameter_sweep/engine.hpp"
#include "parameter_sweep/parameter_sweep.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

namespace flexb::sweep {

namespace {

std::vector<std::string> header_of(const Grid& grid, const std::vector<std::string>& columns) {
  std::vector<std::string> h;
  for (const Axis& a : grid.axes()) {
    h.push_back(a.name());
  }
  h.emplace_back("point");
  h.emplace_back("status");
  h.insert(h.end(), columns.begin(), columns.end());
  return h;
}

std::string join(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    s += (i == 0 ? "" : ",") + cells[i];
  }
  return s;
}

/// A status as one CSV cell: no comma, quote or line break (they become ';', '\'', ' ').
std::string clean_status(std::string s) {
  for (char& c : s) {
    c = c == ',' ? ';' : c == '"' ? '\'' : (c == '\n' || c == '\r') ? ' ' : c;
  }
  return s.empty() ? std::string("error") : s;
}

double thread_cpu_seconds() {
  timespec t{};
  (void)clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The base scene parsed once per concurrent computation, not once per point: a point leases a
/// parsed copy (made at the first need, so at most as many as threads run at once) and gives it
/// back, restored, when it is done.
class ParsedPool {
public:
  explicit ParsedPool(const scene::SceneDocument& document) : document_(document) {}
  class Lease {
  public:
    explicit Lease(ParsedPool& pool) : pool_(pool), scene_(pool.take()) {}
    ~Lease() { pool_.give(std::move(scene_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Lease(Lease&&) = delete;
    Lease& operator=(Lease&&) = delete;
    [[nodiscard]] scene::ParsedScene& scene() { return *scene_; }

  private:
    ParsedPool& pool_;
    std::unique_ptr<scene::ParsedScene> scene_;
  };

private:
  std::unique_ptr<scene::ParsedScene> take() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        std::unique_ptr<scene::ParsedScene> s = std::move(free_.back());
        free_.pop_back();
        return s;
      }
    }
    return std::make_unique<scene::ParsedScene>(document_);  // parsed outside the lock
  }
  void give(std::unique_ptr<scene::ParsedScene> s) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    try {
      free_.push_back(std::move(s));
    } catch (...) {  // (no memory for the pointer: the copy is dropped, a later point parses)
    }
  }
  const scene::SceneDocument& document_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<scene::ParsedScene>> free_;
};

/// The rows of one point, as text (the swept values, point, status, the result cells).
detail::Computed compute_point(const Grid& grid, const BaseScene& base,
                               scene::ParsedScene& parsed, const std::size_t n_cells,
                               const Evaluate& evaluate, const std::int64_t p) {
  const double cpu0 = thread_cpu_seconds();
  PointResult r;
  try {
    r = evaluate(scene_at(base, parsed, grid, p));
    if (r.cells.size() != n_cells) {
      r = {"error: the analysis gave " + std::to_string(r.cells.size()) + " cells, not " +
               std::to_string(n_cells),
           {}};
    }
  } catch (const std::exception& e) {
    r = {std::string("error: ") + e.what(), {}};
  }
  if (r.cells.empty()) {
    r.cells.assign(n_cells, "");  // no result: empty cells (no "nan" in a CSV)
  }
  std::vector<std::string> cells;
  for (const double v : grid.values(p)) {
    cells.push_back(out::format_double(v));
  }
  cells.push_back(std::to_string(p));
  cells.push_back(clean_status(r.status));
  cells.insert(cells.end(), r.cells.begin(), r.cells.end());
  return {join(cells), thread_cpu_seconds() - cpu0};
}

struct Failure {
  std::int64_t point = 0;
  std::string status;
};

/// What an existing sweep.csv holds: the points done and the failures among them. A last line
/// without its line break (an interrupted write) is cut off the file.
struct Existing {
  std::vector<bool> done;
  std::int64_t rows = 0;
  std::vector<Failure> failures;
};

Existing read_existing(const std::filesystem::path& csv, const Grid& grid,
                       const std::vector<std::string>& header) {
  Existing e;
  e.done.assign(static_cast<std::size_t>(grid.n_points()), false);
  std::ifstream in(csv, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  std::istringstream lines(text.substr(0, complete));
  std::string line;
  const std::size_t n_axes = grid.axes().size();
  const std::string refuse = "a sweep.csv written by the same sweep (grid and --what), or no "
                             "--resume";
  if (!std::getline(lines, line) || line != join(header)) {
    throw InvalidArgument("flexb sweep", "--resume", csv.string() + " header \"" + line + "\"",
                          refuse + ": the header \"" + join(header) + "\"");
  }
  while (std::getline(lines, line)) {
    const std::vector<std::string> cells = detail::split_csv_line(line);
    bool ok = cells.size() == header.size();
    std::int64_t p = -1;
    if (ok) {
      char* end = nullptr;
      p = std::strtoll(cells[n_axes].c_str(), &end, 10);
      ok = end != cells[n_axes].c_str() && *end == '\0' && p >= 0 && p < grid.n_points() &&
           !e.done[static_cast<std::size_t>(p)];
    }
    if (ok) {
      const std::vector<double> v = grid.values(p);
      for (std::size_t j = 0; j < n_axes; ++j) {
        ok = ok && cells[j] == out::format_double(v[j]);
      }
    }
    if (!ok) {
      throw InvalidArgument("flexb sweep", "--resume", csv.string() + " row \"" + line + "\"",
                            refuse + ": every row a point of this grid, once");
    }
    e.done[static_cast<std::size_t>(p)] = true;
    ++e.rows;
    if (cells[n_axes + 1] != "ok") {
      e.failures.push_back({p, cells[n_axes + 1]});
    }
  }
  if (complete != text.size()) {
    std::filesystem::resize_file(csv, complete);
  }
  return e;
}

out::Json json_of(const Grid& grid, const Options& o, const Totals& t,
                  std::vector<Failure> failures) {
  out::Json j;
  j.set("scene", o.scene_file).set("what", o.what);
  out::Json axes{out::Json::Array{}};
  for (const Axis& a : grid.axes()) {
    out::Json ax;
    ax.set("key", a.name()).set("keys", out::Json::strings(a.keys));
    ax.set("first", a.first).set("last", a.last).set("n", a.n);
    ax.set("spacing", a.spacing == Spacing::logarithmic ? "logarithmic" : "linear");
    std::vector<double> values(static_cast<std::size_t>(a.n));
    for (int i = 0; i < a.n; ++i) {
      values[static_cast<std::size_t>(i)] = a.value(i);
    }
    ax.set("values", out::Json::numbers(values));
    axes.push(std::move(ax));
  }
  j.set("grid", std::move(axes));
  j.set("points", t.points).set("computed", t.computed).set("resumed", t.resumed);
  j.set("failed", t.failed).set("ranks", t.ranks).set("jobs", t.jobs);
  j.set("cpu_seconds", t.cpu_seconds).set("wall_seconds", t.wall_seconds);
  j.set("points_per_second",
        t.wall_seconds > 0.0 ? static_cast<double>(t.computed) / t.wall_seconds : 0.0);
  std::sort(failures.begin(), failures.end(),
            [](const Failure& a, const Failure& b) { return a.point < b.point; });
  out::Json f{out::Json::Array{}};
  for (const Failure& x : failures) {
    out::Json one;
    one.set("point", x.point).set("values", out::Json::numbers(grid.values(x.point)));
    one.set("status", x.status);
    f.push(std::move(one));
  }
  j.set("failures", std::move(f));
  return j;
}

/// The writer of sweep.csv: rows appended and flushed one by one (a reader, or a resume after
/// a kill, sees every finished point).
class Table {
public:
  Table(const std::filesystem::path& csv, const std::vector<std::string>& header,
        const bool append)
      : path_(csv), out_(csv, append ? std::ios::app | std::ios::binary : std::ios::binary) {
    if (!out_) {
      throw out::OutputError(csv.string() + ": cannot open for writing");
    }
    if (!append) {
      write_line(join(header));
    }
  }
  void write_line(const std::string& line) {
    out_ << line << '\n';
    out_.flush();
    if (!out_) {
      throw out::OutputError(path_.string() + ": write failed");
    }
  }

private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace

namespace detail {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') {
      quoted = !quoted;
      cells.back() += c;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace detail

bool under_mpi_launcher() {
  constexpr std::array<const char*, 3> kLauncherVariables{"OMPI_COMM_WORLD_SIZE", "PMI_SIZE",
                                                          "PMIX_RANK"};
  return std::any_of(kLauncherVariables.begin(), kLauncherVariables.end(), [](const char* v) {
    return std::getenv(v) != nullptr;  // NOLINT(concurrency-mt-unsafe): read before any thread
  });
}

Totals run(const Grid& grid, const BaseScene& base, const std::vector<std::string>& columns,
           const Evaluate& evaluate, const Options& options) {
  require(!columns.empty(), "sweep::run", "columns (count)", 0.0, "at least one result column");
  require(options.jobs >= 1, "sweep::run", "jobs", options.jobs, ">= 1");
  validate_all(base, grid);  // a bad point is refused before anything runs
  const auto start = std::chrono::steady_clock::now();
  // The MPI engine is loaded only under a launcher; it finalises MPI when run returns.
  const std::unique_ptr<detail::MpiEngine> mpi =
      under_mpi_launcher() ? detail::load_mpi_engine(mpi_engine_paths()) : nullptr;
  Totals t;
  t.points = grid.n_points();
  t.jobs = options.jobs;
  t.ranks = mpi ? mpi->size() : 1;
  t.writer = !mpi || mpi->rank() == 0;
  t.csv = options.dir / "sweep.csv";
  t.json = options.dir / "sweep.json";
  const std::vector<std::string> header = header_of(grid, columns);
  ParsedPool parsed(base.document);
  const detail::Compute compute = [&](const std::int64_t p) {
    ParsedPool::Lease lease(parsed);
    return compute_point(grid, base, lease.scene(), columns.size(), evaluate, p);
  };
  if (!t.writer) {
    mpi->distribute({}, compute, {});
    return t;
  }
  try {
    std::filesystem::create_directories(options.dir);
    const bool append = options.resume && std::filesystem::exists(t.csv);
    Existing e;
    if (append) {
      e = read_existing(t.csv, grid, header);
    } else {
      e.done.assign(static_cast<std::size_t>(grid.n_points()), false);
    }
    std::vector<std::int64_t> pending;
    for (std::int64_t p = 0; p < grid.n_points(); ++p) {
      if (!e.done[static_cast<std::size_t>(p)]) {
        pending.push_back(p);
      }
    }
    t.resumed = e.rows;
    std::vector<Failure> failures = e.failures;
    Table table(t.csv, header, append);
    const std::size_t status_at = grid.axes().size() + 1;
    const detail::Write write = [&](const detail::Computed& c) {
      table.write_line(c.row);
      ++t.computed;
      t.cpu_seconds += c.cpu_seconds;
      const std::vector<std::string> cells = detail::split_csv_line(c.row);
      if (cells[status_at] != "ok") {
        failures.push_back({std::stoll(cells[status_at - 1]), cells[status_at]});
      }
      if (options.on_row) {
        options.on_row(t.resumed + t.computed, t.points);
      }
    };
    if (mpi && mpi->size() > 1) {
      mpi->distribute(pending, compute, write);
    } else {
      detail::run_threads(pending, options.jobs, compute, write);
    }
    t.failed = static_cast<std::int64_t>(failures.size());
    t.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out::write_file_atomically(t.json, json_of(grid, options, t, std::move(failures)).dump() + "\n");
  } catch (...) {
    if (mpi && mpi->size() > 1) {
      mpi->abort(2);  // the workers would wait for points forever
    }
    throw;
  }
  return t;
}

}  // namespace flexb::sweep
