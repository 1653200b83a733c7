// Peer solvers: SUNDIALS CVODE and IDA on flexb's second-order system.
// See peer_solvers.hpp and interfaces/peer_solvers.md.
#include "peer_solvers/peer_solvers.hpp"

#include "contracts/contracts.hpp"
#include "linear_solvers/linear_solvers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <optional>
#include <string>
#include <utility>

#if defined(FLEXB_HAVE_SUNDIALS)
#include <cvode/cvode.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#endif

namespace flexb::peer {

namespace {

constexpr std::array<Solver, 2> kSolvers{Solver::cvode_bdf, Solver::ida};

}  // namespace

std::string_view to_string(const Solver solver) {
  switch (solver) {
    case Solver::cvode_bdf: return "cvode-bdf";
    case Solver::ida: return "ida";
  }
  return "?";
}

std::optional<Solver> solver_from_string(const std::string_view name) {
  for (const Solver s : kSolvers) {
    if (to_string(s) == name) {
      return s;
    }
  }
  return std::nullopt;
}

std::span<const Solver> all_solvers() { return kSolvers; }

std::string_view to_string(const Status status) {
  switch (status) {
    case Status::completed: return "completed";
    case Status::solver_failure: return "solver-failure";
    case Status::system_failure: return "system-failure";
    case Status::budget_exceeded: return "budget-exceeded";
    case Status::unavailable: return "unavailable";
  }
  return "?";
}

bool available() noexcept {
#if defined(FLEXB_HAVE_SUNDIALS)
  return true;
#else
  return false;
#endif
}

std::string description() {
#if defined(FLEXB_HAVE_SUNDIALS)
  return std::string("SUNDIALS ") + SUNDIALS_VERSION;
#else
  return "flexb was built without SUNDIALS (install the Debian package libsundials-dev and "
         "rebuild; CMake option FLEXB_WITH_SUNDIALS=ON)";
#endif
}

void check_run(const dyn::SecondOrderSystem& system, const la::Vector& y0, const la::Vector& v0,
               const Options& o, const std::span<const double> output_times) {
  constexpr const char* where = "peer::integrate";
  const la::Index n = system.n_dofs();
  require(y0.size() == n && y0.allFinite(), where, "y0.size()", static_cast<double>(y0.size()),
          "n_dofs = " + std::to_string(n) + " finite values");
  require(v0.size() == n && v0.allFinite(), where, "v0.size()", static_cast<double>(v0.size()),
          "n_dofs = " + std::to_string(n) + " finite values");
  require(std::isfinite(o.t_start), where, "t_start", o.t_start, "a finite time in s");
  require(std::isfinite(o.t_end) && o.t_end > o.t_start, where, "t_end", o.t_end,
          "a finite time > t_start = " + format_value(o.t_start) + " s");
  require(o.relative_tolerance >= 1e-14 && o.relative_tolerance < 1.0, where,
          "relative_tolerance", o.relative_tolerance, "a value in [1e-14, 1)");
  require(std::isfinite(o.absolute_tolerance_y) && o.absolute_tolerance_y > 0.0, where,
          "absolute_tolerance_y", o.absolute_tolerance_y, "a finite tolerance > 0");
  require(std::isfinite(o.absolute_tolerance_v) && o.absolute_tolerance_v > 0.0, where,
          "absolute_tolerance_v", o.absolute_tolerance_v, "a finite tolerance > 0");
  require(o.max_steps >= 1, where, "max_steps", static_cast<double>(o.max_steps), "at least 1");
  require(std::isfinite(o.initial_dt) && o.initial_dt >= 0.0, where, "initial_dt", o.initial_dt,
          "0 (the code's estimate) or a step > 0 s");
  for (std::size_t k = 0; k < output_times.size(); ++k) {
    const double t = output_times[k];
    require(t >= o.t_start && t <= o.t_end && (k == 0 || t > output_times[k - 1]), where,
            "output_times[" + std::to_string(k) + "]", t,
            "ascending times in [t_start, t_end] = [" + format_value(o.t_start) + ", " +
                format_value(o.t_end) + "] s");
  }
}

#if defined(FLEXB_HAVE_SUNDIALS)

namespace {

/// What the code's callbacks see: the system, its matrices at the last time formed, M's LU and
/// the state split into Y and Ẏ. Exceptions never cross the C code: a callback catches them,
/// keeps the message and returns −1 (unrecoverable).
struct Problem {
  explicit Problem(const dyn::SecondOrderSystem& s)
      : system(s), n(s.n_dofs()), y(la::zeros(n)), v(la::zeros(n)), r(la::zeros(n)),
        a(la::zeros(n)) {}
  const dyn::SecondOrderSystem& system;
  la::Index n;
  dyn::SystemMatrices m;
  std::optional<la::LuSolver> mass;
  double t_formed = NAN;
  long formations = 0;
  la::Vector y, v, r, a;
  std::string error;  ///< the first failure (of the system or reported by the code)
  bool system_failed = false;

  /// M, C, K, F and M's LU at t (cached: the code asks several times at one t).
  bool form(const double t) {
    if (t == t_formed) {
      return true;
    }
    t_formed = NAN;
    const dyn::FormResult f = system.matrices(t, m);
    if (!f.formed()) {
      return fail(std::string("the matrices at t = ") + format_value(t) + " s: " + f.reason);
    }
    if (!mass) {
      mass.emplace(m.M);
    } else {
      mass->factor(m.M);
    }
    if (mass->pivot_status() != la::Status::success) {
      return fail("M is numerically singular at t = " + format_value(t) + " s");
    }
    ++formations;
    t_formed = t;
    return true;
  }
  bool fail(std::string why) {
    if (error.empty()) {
      error = std::move(why);
    }
    system_failed = true;
    return false;
  }
  /// y, v from the first and second halves of x.
  void split(N_Vector x) {
    const double* p = N_VGetArrayPointer(x);
    for (la::Index i = 0; i < n; ++i) {
      y(i) = p[i];
      v(i) = p[n + i];
    }
  }
};

Problem& problem_of(void* user_data) { return *static_cast<Problem*>(user_data); }

/// Runs f, turning an exception into a failure of the problem (−1).
template <class F>
int guarded(Problem& p, F&& f) {
  try {
    return f() ? 0 : -1;
  } catch (const std::exception& e) {
    (void)p.fail(e.what());
    return -1;
  }
}

/// CVODE's right-hand side ẋ = [Ẏ, M⁻¹(F − C Ẏ − K Y)].
int cvode_rhs(const sunrealtype t, N_Vector x, N_Vector xdot, void* user_data) {
  Problem& p = problem_of(user_data);
  return guarded(p, [&] {
    if (!p.form(t)) {
      return false;
    }
    p.split(x);
    p.r = p.m.F - p.m.C * p.v - p.m.K * p.y;
    p.mass->solve(p.r, p.a);
    double* d = N_VGetArrayPointer(xdot);
    for (la::Index i = 0; i < p.n; ++i) {
      d[i] = p.v(i);
      d[p.n + i] = p.a(i);
    }
    return true;
  });
}

/// CVODE's Jacobian [0, I; −M⁻¹K, −M⁻¹C] (dense, column-major).
int cvode_jacobian(const sunrealtype t, N_Vector /*x*/, N_Vector /*fx*/, SUNMatrix jac,
                   void* user_data, N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  Problem& p = problem_of(user_data);
  return guarded(p, [&] {
    if (!p.form(t)) {
      return false;
    }
    const la::Matrix mk = p.mass->solve(p.m.K);
    const la::Matrix mc = p.mass->solve(p.m.C);
    const la::Index n = p.n;
    double* d = SUNDenseMatrix_Data(jac);
    const la::Index ld = 2 * n;
    for (la::Index j = 0; j < n; ++j) {
      for (la::Index i = 0; i < n; ++i) {
        d[j * ld + i] = 0.0;                        // ∂Ẏ/∂Y
        d[(n + j) * ld + i] = i == j ? 1.0 : 0.0;   // ∂Ẏ/∂Ẏ
        d[j * ld + n + i] = -mk(i, j);              // ∂Ÿ/∂Y
        d[(n + j) * ld + n + i] = -mc(i, j);        // ∂Ÿ/∂Ẏ
      }
    }
    return true;
  });
}

/// IDA's residual G = [Ẏ' − Ẏ, M Ẏ' + C Ẏ + K Y − F].
int ida_residual(const sunrealtype t, N_Vector x, N_Vector xp, N_Vector res, void* user_data) {
  Problem& p = problem_of(user_data);
  return guarded(p, [&] {
    if (!p.form(t)) {
      return false;
    }
    p.split(x);
    const double* dp = N_VGetArrayPointer(xp);
    for (la::Index i = 0; i < p.n; ++i) {
      p.a(i) = dp[p.n + i];
    }
    p.r = p.m.M * p.a + p.m.C * p.v + p.m.K * p.y - p.m.F;
    double* d = N_VGetArrayPointer(res);
    for (la::Index i = 0; i < p.n; ++i) {
      d[i] = dp[i] - p.v(i);
      d[p.n + i] = p.r(i);
    }
    return true;
  });
}

/// IDA's iteration matrix ∂G/∂x + c_j ∂G/∂ẋ = [c_j I, −I; K, c_j M + C].
int ida_jacobian(const sunrealtype t, const sunrealtype cj, N_Vector /*x*/, N_Vector /*xp*/,
                 N_Vector /*res*/, SUNMatrix jac, void* user_data, N_Vector /*tmp1*/,
                 N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  Problem& p = problem_of(user_data);
  return guarded(p, [&] {
    if (!p.form(t)) {
      return false;
    }
    const la::Index n = p.n;
    double* d = SUNDenseMatrix_Data(jac);
    const la::Index ld = 2 * n;
    for (la::Index j = 0; j < n; ++j) {
      for (la::Index i = 0; i < n; ++i) {
        d[j * ld + i] = i == j ? cj : 0.0;
        d[(n + j) * ld + i] = i == j ? -1.0 : 0.0;
        d[j * ld + n + i] = p.m.K(i, j);
        d[(n + j) * ld + n + i] = cj * p.m.M(i, j) + p.m.C(i, j);
      }
    }
    return true;
  });
}

/// The code's own error messages go to the problem (not to standard error).
void error_handler(const int /*code*/, const char* module, const char* function, char* msg,
                   void* user_data) {
  Problem& p = problem_of(user_data);
  if (p.error.empty()) {
    p.error = std::string(module) + " " + function + ": " + msg;
  }
}

/// The library objects of one run, freed in reverse order.
struct Library {
  SUNContext context = nullptr;
  N_Vector x = nullptr;
  N_Vector xp = nullptr;
  N_Vector atol = nullptr;
  N_Vector out = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  Solver solver = Solver::cvode_bdf;
  Library(const Solver s, const sunindextype size) : solver(s) {
    if (SUNContext_Create(nullptr, &context) != 0) {
      context = nullptr;
      return;
    }
    x = N_VNew_Serial(size, context);
    xp = N_VNew_Serial(size, context);
    atol = N_VNew_Serial(size, context);
    out = N_VNew_Serial(size, context);
    jac = SUNDenseMatrix(size, size, context);
    ls = x != nullptr && jac != nullptr ? SUNLinSol_Dense(x, jac, context) : nullptr;
    mem = s == Solver::cvode_bdf ? CVodeCreate(CV_BDF, context) : IDACreate(context);
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  Library(Library&&) = delete;
  Library& operator=(Library&&) = delete;
  ~Library() {
    if (mem != nullptr) {
      if (solver == Solver::cvode_bdf) {
        CVodeFree(&mem);
      } else {
        IDAFree(&mem);
      }
    }
    if (ls != nullptr) {
      (void)SUNLinSolFree(ls);
    }
    if (jac != nullptr) {
      SUNMatDestroy(jac);
    }
    for (N_Vector w : {out, atol, xp, x}) {
      if (w != nullptr) {
        N_VDestroy(w);
      }
    }
    if (context != nullptr) {
      (void)SUNContext_Free(&context);
    }
  }
  [[nodiscard]] bool ok() const {
    return context != nullptr && x != nullptr && xp != nullptr && atol != nullptr &&
           out != nullptr && jac != nullptr && ls != nullptr && mem != nullptr;
  }
};

/// x = [y0, v0]; atol = [atol_y…, atol_v…].
void initial_vectors(const Library& lib, const la::Vector& y0, const la::Vector& v0,
                     const Options& o) {
  const la::Index n = y0.size();
  double* x = N_VGetArrayPointer(lib.x);
  double* w = N_VGetArrayPointer(lib.atol);
  for (la::Index i = 0; i < n; ++i) {
    x[i] = y0(i);
    x[n + i] = v0(i);
    w[i] = o.absolute_tolerance_y;
    w[n + i] = o.absolute_tolerance_v;
  }
}

/// CVODE's set-up: BDF, dense Newton with the exact Jacobian, tolerances, stop at t_end.
/// 0 on success, else the first failing call's flag.
int setup_cvode(const Library& lib, Problem& p, const Options& o) {
  void* mem = lib.mem;
  int flag = CVodeInit(mem, cvode_rhs, o.t_start, lib.x);
  flag = flag != 0 ? flag : CVodeSetUserData(mem, &p);
  flag = flag != 0 ? flag : CVodeSetErrHandlerFn(mem, error_handler, &p);
  flag = flag != 0 ? flag : CVodeSVtolerances(mem, o.relative_tolerance, lib.atol);
  flag = flag != 0 ? flag : CVodeSetLinearSolver(mem, lib.ls, lib.jac);
  flag = flag != 0 ? flag : CVodeSetJacFn(mem, cvode_jacobian);
  flag = flag != 0 ? flag : CVodeSetStopTime(mem, o.t_end);
  flag = flag != 0 ? flag : CVodeSetMaxNumSteps(mem, o.max_steps);
  if (flag == 0 && o.initial_dt > 0.0) {
    flag = CVodeSetInitStep(mem, o.initial_dt);
  }
  return flag;
}

/// IDA's set-up: xp = [v0, M⁻¹(F − C v0 − K y0)] at t_start (consistent), then as CVODE's.
int setup_ida(const Library& lib, Problem& p, const Options& o) {
  if (cvode_rhs(o.t_start, lib.x, lib.xp, &p) != 0) {
    return -1;
  }
  void* mem = lib.mem;
  int flag = IDAInit(mem, ida_residual, o.t_start, lib.x, lib.xp);
  flag = flag != 0 ? flag : IDASetUserData(mem, &p);
  flag = flag != 0 ? flag : IDASetErrHandlerFn(mem, error_handler, &p);
  flag = flag != 0 ? flag : IDASVtolerances(mem, o.relative_tolerance, lib.atol);
  flag = flag != 0 ? flag : IDASetLinearSolver(mem, lib.ls, lib.jac);
  flag = flag != 0 ? flag : IDASetJacFn(mem, ida_jacobian);
  flag = flag != 0 ? flag : IDASetStopTime(mem, o.t_end);
  flag = flag != 0 ? flag : IDASetMaxNumSteps(mem, o.max_steps);
  if (flag == 0 && o.initial_dt > 0.0) {
    flag = IDASetInitStep(mem, o.initial_dt);
  }
  return flag;
}

/// One step of the code (ONE_STEP mode towards t_end); t the code's new time. The flag:
/// < 0 failure, 1 the stop time t_end was reached, 0 otherwise.
int one_step(const Library& lib, const double t_end, double& t) {
  sunrealtype tret = t;
  const int flag = lib.solver == Solver::cvode_bdf
                       ? CVode(lib.mem, t_end, lib.x, &tret, CV_ONE_STEP)
                       : IDASolve(lib.mem, t_end, &tret, lib.x, lib.xp, IDA_ONE_STEP);
  t = tret;
  if (flag < 0) {
    return flag;
  }
  return flag == CV_TSTOP_RETURN || flag == IDA_TSTOP_RETURN ? 1 : 0;
}

double last_step(const Library& lib) {
  sunrealtype h = 0.0;
  (void)(lib.solver == Solver::cvode_bdf ? CVodeGetLastStep(lib.mem, &h)
                                         : IDAGetLastStep(lib.mem, &h));
  return h;
}

/// The interpolated state at t into p.y, p.v (the code's dense output of its last step).
bool interpolate(const Library& lib, Problem& p, const double t) {
  const int flag = lib.solver == Solver::cvode_bdf ? CVodeGetDky(lib.mem, t, 0, lib.out)
                                                   : IDAGetDky(lib.mem, t, 0, lib.out);
  if (flag != 0) {
    return false;
  }
  p.split(lib.out);
  return true;
}

/// The code's counters into the summary.
void read_counters(const Library& lib, Summary& s) {
  long steps = 0;
  long etf = 0;
  long ncf = 0;
  long nfe = 0;
  long nje = 0;
  int order = 0;
  if (lib.solver == Solver::cvode_bdf) {
    (void)CVodeGetNumSteps(lib.mem, &steps);
    (void)CVodeGetNumErrTestFails(lib.mem, &etf);
    (void)CVodeGetNumNonlinSolvConvFails(lib.mem, &ncf);
    (void)CVodeGetNumRhsEvals(lib.mem, &nfe);
    (void)CVodeGetNumJacEvals(lib.mem, &nje);
    (void)CVodeGetLastOrder(lib.mem, &order);
  } else {
    (void)IDAGetNumSteps(lib.mem, &steps);
    (void)IDAGetNumErrTestFails(lib.mem, &etf);
    (void)IDAGetNumNonlinSolvConvFails(lib.mem, &ncf);
    (void)IDAGetNumResEvals(lib.mem, &nfe);
    (void)IDAGetNumJacEvals(lib.mem, &nje);
    (void)IDAGetLastOrder(lib.mem, &order);
  }
  s.steps = steps;
  s.rejected = etf + ncf;
  s.function_evaluations = nfe;
  s.jacobian_evaluations = nje;
  s.last_order = order;
}

/// The failure of a run: the system's (system_failure) or the code's (solver_failure).
void failed(Summary& s, const Problem& p, const int flag, const std::string_view code) {
  s.status = p.system_failed ? Status::system_failure : Status::solver_failure;
  s.message = std::string(code) + " stopped (flag " + std::to_string(flag) + ")" +
              (p.error.empty() ? std::string() : ": " + p.error);
}

/// The step loop: one step at a time to t_end, the output times each step passed read from
/// the code's interpolant.
void march(const Library& lib, Problem& p, const Options& o,
           const std::span<const double> times, const Sink& sink, Summary& s) {
  const std::string_view code = to_string(lib.solver);
  const double eps = 1e-12 * std::max(1.0, std::abs(o.t_end - o.t_start));
  std::size_t next = 0;
  double t = o.t_start;
  long steps = 0;
  for (int stop = 0; stop == 0;) {
    if (steps >= o.max_steps) {
      s.status = Status::budget_exceeded;
      s.message = std::string(code) + ": max_steps = " + std::to_string(o.max_steps) +
                  " steps used up at t = " + format_value(t) + " s";
      break;
    }
    stop = one_step(lib, o.t_end, t);
    if (stop < 0) {
      failed(s, p, stop, code);
      break;
    }
    ++steps;
    const double h = std::abs(last_step(lib));
    s.dt_min = s.dt_min == 0.0 ? h : std::min(s.dt_min, h);
    s.dt_max = std::max(s.dt_max, h);
    while (next < times.size() && times[next] <= t + eps) {
      if (!interpolate(lib, p, std::min(times[next], t))) {
        failed(s, p, -1, code);
        return;
      }
      if (sink) {
        sink(times[next], p.y, p.v);
      }
      ++next;
    }
  }
  s.t_reached = t;
}

}  // namespace

Summary integrate(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                  const la::Vector& v0, const Options& o, const std::span<const double> times,
                  const Sink& sink) {
  check_run(system, y0, v0, o, times);
  const std::clock_t cpu_start = std::clock();
  Summary s;
  s.t_reached = o.t_start;
  Problem p(system);
  const Library lib(o.solver, 2 * system.n_dofs());
  if (!lib.ok()) {
    s.status = Status::solver_failure;
    s.message = std::string(to_string(o.solver)) + ": the library's objects were not created";
    return s;
  }
  // The output times at t_start are the initial state.
  std::size_t first = 0;
  while (first < times.size() && times[first] <= o.t_start) {
    if (sink) {
      sink(times[first], y0, v0);
    }
    ++first;
  }
  initial_vectors(lib, y0, v0, o);
  const int flag = o.solver == Solver::cvode_bdf ? setup_cvode(lib, p, o) : setup_ida(lib, p, o);
  if (flag != 0) {
    failed(s, p, flag, to_string(o.solver));
    s.formations = p.formations;
    s.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    return s;
  }
  march(lib, p, o, times.subspan(first), sink, s);
  read_counters(lib, s);
  s.formations = p.formations;
  s.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return s;
}

#else

Summary integrate(const dyn::SecondOrderSystem& system, const la::Vector& y0,
                  const la::Vector& v0, const Options& o, const std::span<const double> times,
                  const Sink& /*sink*/) {
  check_run(system, y0, v0, o, times);
  Summary s;
  s.status = Status::unavailable;
  s.message = description();
  s.t_reached = o.t_start;
  return s;
}

#endif

}  // namespace flexb::peer
