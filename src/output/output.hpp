// Module: output (software-decision module beyond the thesis's thirteen; see
// module-guide/MG.md and interfaces/output.md). Secret: how results reach the file system — the
// atomic write (temporary name, then rename), the CSV and JSON text formats, the progress line
// on a terminal and how plots are drawn (tools/plot.py, matplotlib).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace flexb::out {

/// A file could not be written. what() names the file and the reason.
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Shortest decimal text that reads back (strtod) to the same double; "nan", "inf", "-inf" for
/// non-finite values.
[[nodiscard]] std::string format_double(double x);

// ---- atomic files ---------------------------------------------------------------------------

/// A file written under a temporary name in the target's directory and renamed to the target
/// by commit(). Until commit() the target is untouched; destroying an uncommitted AtomicFile
/// removes the temporary, so a failed run leaves no file under the target's name.
class AtomicFile {
public:
  /// Creates the target's directory if needed and opens the temporary
  /// "<dir>/.<name>.tmp-<pid>". Throws OutputError when it cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&&) = delete;
  AtomicFile& operator=(AtomicFile&&) = delete;
  ~AtomicFile();

  [[nodiscard]] std::ostream& stream() { return stream_; }
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  [[nodiscard]] const std::filesystem::path& temporary() const noexcept { return temporary_; }
  /// Flushes, closes and renames the temporary to the target (replacing it). Throws
  /// OutputError when a write failed or the rename fails. Pre: not yet committed.
  void commit();

private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

/// Writes content to path atomically (AtomicFile). Throws OutputError.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Before a command writes the files names into dir again: removes each dir/name that is a
/// regular file (what an earlier run wrote, so that none is left stale beside the new ones)
/// and every temporary "<dir>/.<name>.tmp-<pid>" of a process that no longer runs (left by a
/// run killed outright). Returns the paths removed; nothing when dir does not exist. Throws
/// OutputError when a file cannot be removed.
[[nodiscard]] std::vector<std::filesystem::path> clear_outputs(
    const std::filesystem::path& dir, const std::vector<std::string>& names);

// ---- CSV ------------------------------------------------------------------------------------

/// One CSV cell: a number (written by format_double; a non-finite number — a value that is
/// not defined for the row — as an empty cell), an integer (a count: all its digits, never
/// 1e+06) or a text (quoted when it needs it).
class CsvCell {
public:
  CsvCell(const double x) : value_(x) {}
  CsvCell(const int x) : value_(std::int64_t{x}) {}
  CsvCell(const std::int64_t x) : value_(x) {}
  CsvCell(const std::string_view s) : value_(s) {}
  CsvCell(const char* s) : value_(std::string_view(s)) {}
  CsvCell(const std::string& s) : value_(std::string_view(s)) {}
  void write(std::ostream& out) const;
  /// Appends the cell's text (as write() writes it) to line.
  void append(std::string& line) const;
  /// The most characters write_to writes for this cell.
  [[nodiscard]] std::size_t max_length() const noexcept;
  /// Writes the cell's text at p (room for max_length() chars) and returns its end: numbers
  /// formatted in place, no stream formatting (CsvWriter::row, NFR-OUT-1).
  char* write_to(char* p) const;
  /// Characters of the longest count: 19 digits and a sign.
  static constexpr std::size_t kCountMax = 20;

private:
  std::variant<double, std::int64_t, std::string_view> value_;
};

/// A streaming CSV writer (RFC 4180): the header row at construction, then one row per call,
/// written straight to the stream; nothing is kept, so memory does not grow with the rows.
class CsvWriter {
public:
  /// Writes the header. Pre: at least one column (InvalidArgument).
  CsvWriter(std::ostream& out, std::vector<std::string> columns);
  /// Writes one row. Pre: cells.size() == number of columns (InvalidArgument).
  void row(std::span<const CsvCell> cells);
  void row(std::initializer_list<CsvCell> cells) { row(std::span(cells.begin(), cells.size())); }
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  [[nodiscard]] std::size_t columns() const noexcept { return columns_.size(); }

private:
  std::ostream& out_;
  std::vector<std::string> columns_;
  /// Forms the cells' line in line_ and hands it to the stream in one write.
  void write_line(std::span<const CsvCell> cells);
  std::string line_;  // the buffer the row is formed in (its size the room, not the row's length)
  std::size_t rows_ = 0;
};

// ---- JSON -----------------------------------------------------------------------------------

/// A JSON value (RFC 8259): null, boolean, number (double), string, array or object. Objects
/// keep their keys in insertion order. Non-finite numbers are written as null.
class Json {
public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default;  ///< null
  Json(std::nullptr_t) {}
  Json(const bool b) : value_(b) {}
  Json(const double x) : value_(x) {}
  /// An integer (a count) keeps all its digits: 1000000, not 1e+06 (a double's shortest form).
  Json(const int x) : value_(std::int64_t{x}) {}
  Json(const std::int64_t x) : value_(x) {}
  Json(const std::size_t x) : value_(static_cast<std::int64_t>(x)) {}
  Json(std::string s) : value_(std::move(s)) {}
  Json(const char* s) : value_(std::string(s)) {}
  Json(Array a) : value_(std::move(a)) {}
  Json(Object o) : value_(std::move(o)) {}

  /// An array of numbers.
  [[nodiscard]] static Json numbers(std::span<const double> xs);
  /// An array of strings.
  [[nodiscard]] static Json strings(std::span<const std::string> xs);

  /// Appends key: value to an object (a null value becomes an empty object first).
  /// Pre: this is an object or null (InvalidArgument).
  Json& set(std::string key, Json value);
  /// Appends to an array (null becomes an empty array first). Pre: array or null.
  Json& push(Json value);

  /// The text: compact when indent = 0, else pretty-printed with indent spaces per level.
  [[nodiscard]] std::string dump(int indent = 2) const;

private:
  void write(std::string& out, int indent, int depth) const;
  std::variant<std::nullptr_t, bool, double, std::int64_t, std::string, Array, Object> value_{
      nullptr};
};

/// A JSON string literal with the escapes of RFC 8259 (", \, control characters).
[[nodiscard]] std::string json_quote(std::string_view s);

// ---- progress line --------------------------------------------------------------------------

/// How progress is shown on standard error: not at all (--quiet), a line redrawn in place (a
/// terminal), or a plain line every kPlainSeconds (a log file, a batch job).
enum class ProgressMode { off, terminal, plain };

/// A progress line: "t = 0.512 s of 1.4 s (36.6 %)  L = 0.466 m  dt = 1.2e-05 s  steps = 12034
/// ETA 3 s". On a terminal it is redrawn in place at most every 0.2 s, first only after the run
/// has taken 1 s (short runs print nothing); in plain mode one line ends with a newline every
/// 10 s. The percentage and ETA appear once set_span has given the span. Off: nothing is ever
/// written.
class Progress {
public:
  using Clock = std::function<double()>;  ///< seconds since an arbitrary origin
  /// enabled: normally `!quiet && stderr_is_terminal()` (terminal mode, or off).
  Progress(bool enabled, std::ostream& err);
  /// As above with an injected clock (tests).
  Progress(bool enabled, std::ostream& err, Clock clock);
  /// The mode given (mode_for(quiet) picks it); clock: empty for the steady clock.
  Progress(ProgressMode mode, std::ostream& err, Clock clock = {});
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  Progress(Progress&&) = delete;
  Progress& operator=(Progress&&) = delete;
  ~Progress();

  /// The span [t_start, t_end] s of the simulated time, for the percentage and the ETA (the
  /// elapsed wall time scaled by the fraction of the span still to go). Pre: t_end > t_start.
  void set_span(double t_start, double t_end);
  /// Reports the state after a step (t s, L m, dt s, steps so far).
  void update(double t, double L, double dt, std::int64_t steps);
  /// Reports a free text instead (a study of many runs: "run 12 of 120: …"); same throttling.
  void update(std::string_view text);
  /// Ends the line (a newline) if a terminal line was drawn; idempotent.
  void finish();
  [[nodiscard]] bool printed() const noexcept { return printed_; }

  [[nodiscard]] static bool stderr_is_terminal();
  /// off when quiet, terminal when standard error is one, plain otherwise.
  [[nodiscard]] static ProgressMode mode_for(bool quiet);

private:
  ProgressMode mode_;
  std::ostream& err_;
  Clock clock_;
  double started_;
  double last_ = -1.0;
  double span_start_ = 0.0;
  double span_end_ = 0.0;  ///< equal to span_start_: no span given
  bool printed_ = false;
  bool finished_ = false;
};

// ---- plots ----------------------------------------------------------------------------------

enum class PlotKind {
  history,         ///< tip deflection and L against time (history.csv: t, L, tip_y)
  energy,          ///< energy against time (history.csv: t, energy)
  loci,            ///< eigenvalue loci: real and imaginary parts against U (loci CSV)
  work_precision,  ///< error against CPU time, log–log, one curve per method
  checks,          ///< verification: |computed − published| / tolerance per check
  run,             ///< one figure of a run: tip deflection, L and energy against time, and the
                   ///< balances when history.csv has their columns (flexb run --plot=FILE)
  balances,        ///< both sides of (4.7), (4.6), (2.42) against time (history.csv with
                   ///< dP_dt, shear_root, root_reaction, dQ_dt, Q_rhs, dH_dt, H_rhs)
  sweep_curves,    ///< a sweep over one key: each quantity against it (key, quantities …)
  sweep_map,       ///< a sweep over two keys: a heat map of each quantity (key1, key2, …)
  snapshots,       ///< the deflected beam y(X) at six instants (field.csv: t, node, X, y, slope)
  animation,       ///< the deflected beam as an animated GIF (field.csv; the target ends in .gif)
};

[[nodiscard]] const char* to_string(PlotKind kind);

struct PlotResult {
  bool ok = false;
  std::string message;  ///< why not, when !ok (the plotter's standard error)
};

struct PlotJob {
  PlotKind kind = PlotKind::history;
  std::filesystem::path csv;
  std::filesystem::path png;
};

/// What the plots of one call carry beside their data (each empty: none, or the kind's own).
struct PlotLabels {
  std::string title;            ///< drawn above every plot (the scene's title)
  std::filesystem::path marks;  ///< loci: a CSV (label, U, type) of critical values to mark
  std::string x_label;          ///< loci: the U axis's label with its unit
  std::string y_unit;           ///< loci: the eigenvalues' unit
};

/// Draws each job's csv into its png (written atomically by the script) with tools/plot.py, in
/// one Python process (matplotlib's start-up takes seconds), with labels on every plot. The
/// interpreter is FLEXB_PYTHON from the environment, else the one found at configure time. A
/// failure is returned, never thrown: a missing plot does not invalidate a result. Pre: jobs
/// not empty.
[[nodiscard]] PlotResult plot(std::span<const PlotJob> jobs, const PlotLabels& labels = {});
/// One plot.
[[nodiscard]] PlotResult plot(PlotKind kind, const std::filesystem::path& csv,
                              const std::filesystem::path& png, const PlotLabels& labels = {});

}  // namespace flexb::out
