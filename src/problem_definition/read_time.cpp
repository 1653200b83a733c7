// Problem definition: the reader of [time] (reader.hpp).
#include "problem_definition/reader.hpp"

#include <algorithm>
#include <cmath>

namespace flexb::scene::detail {

namespace {

/// time.start (required and > 0 for the parabolic profile) and time.end > time.start.
void read_interval(const TableReader& r, const toml::table& t, Time& tm) {
  const bool parabolic = r.scene().axial->profile == Profile::parabolic;
  if (parabolic && !t.contains("start")) {
    r.missing("time.start", line_of(t),
              "time.start > 0 s: the parabolic profile L = eta sqrt(t) is defined only for t > 0 "
              "(L(0) = 0)");
  }
  tm.start = r.number_in(t, "time", "start",
                         {0.0, kMaxTime, parabolic, false,
                          parabolic ? "s (the parabolic profile needs t > 0)" : "s"},
                         0.0);
  const std::optional<double> end = r.number(t, "time", "end");
  if (!end) {
    r.missing("time.end", line_of(t), "the end time of the run, s");
  }
  if (!(*end > tm.start) || *end > kMaxTime) {
    r.fail("time.end", *t.get("end"), shortest(*end),
           "a time after time.start = " + shortest(tm.start) + " s and at most " +
               shortest(kMaxTime) + " s");
  }
  tm.end = *end;
}

/// An integer key of [time] in [lo, hi] (default fallback); what names its unit.
long integer_in(const TableReader& r, const toml::table& t, const char* key, const double lo,
                const double hi, const long fallback, const std::string& what) {
  const double value = r.number_in(t, "time", key, {lo, hi, false, false, what},
                                   static_cast<double>(fallback));
  if (std::floor(value) != value) {
    r.fail(std::string("time.") + key, *t.get(key), shortest(value),
           "an integer number of " + what + " in [" + shortest(lo) + ", " + shortest(hi) + "]");
  }
  return static_cast<long>(value);
}

/// The run's budgets: time.max_steps (an integer ≥ 1), time.max_rows (an integer ≥ 0),
/// time.max_wall_seconds and time.max_growth (≥ 0; 0: none).
void read_budget(const TableReader& r, const toml::table& t, Time& tm) {
  tm.max_steps = integer_in(r, t, "max_steps", 1.0, 1e12, Time{}.max_steps, "steps");
  tm.max_rows = integer_in(r, t, "max_rows", 0.0, 1e12, Time{}.max_rows, "rows");
  tm.max_wall_seconds = r.number_in(t, "time", "max_wall_seconds",
                                    {0.0, 1e9, false, false, "s (0: no limit)"}, 0.0);
  tm.max_growth = r.number_in(t, "time", "max_growth",
                              {0.0, 1e300, false, false, "(0: no bound)"}, 0.0);
}

}  // namespace

void read_time(TableReader& r, const toml::table& t) {
  Time tm;
  read_interval(r, t, tm);
  const double span = tm.end - tm.start;
  tm.step = r.choice(t, "time", "step", kSteps).value_or(StepControl::adaptive);
  tm.dt = r.number_in(t, "time", "dt", {0.0, span, true, false, "s (at most time.end - time.start)"},
                      std::min(Time{}.dt, span));
  tm.jerk_critical =
      r.number_in(t, "time", "jerk_critical", positive(1.0, ""), Time{}.jerk_critical);
  tm.output_interval = r.number_in(t, "time", "output_interval",
                                   {0.0, span, false, false, "s (0: every step)"}, 0.0);
  tm.method = r.choice(t, "time", "method", kMethods).value_or(Method::newmark);
  // Keys that mean something only with one method or step control are refused elsewhere:
  // a value that would be silently ignored is a typo's twin.
  const auto only_with = [&](const char* key, const bool allowed, const char* condition) {
    if (!allowed && t.contains(key)) {
      r.fail(join("time", key), *t.get(key), show(*t.get(key)),
             std::string("no time.") + key + " unless " + condition);
    }
  };
  only_with("rho_inf", tm.method == Method::generalized_alpha,
            R"(time.method = "generalized-alpha")");
  only_with("tolerance", tm.step == StepControl::error, R"(time.step = "error")");
  if (tm.method == Method::radau_iia && tm.step == StepControl::adaptive) {
    r.fail("time.method", *t.get("method"), R"("radau-iia")",
           R"(time.step = "error" or "constant" with time.method = "radau-iia" (the jerk rule )"
           R"("adaptive", the default of time.step, is Newmark's))");
  }
  if (tm.method == Method::automatic && tm.step != StepControl::error) {
    r.fail("time.method", *t.get("method"), R"("auto")",
           R"(time.step = "error" with time.method = "auto" (time.tolerance is then the )"
           R"(tip-error target in m from which the method and its tolerance are chosen))");
  }
  only_with("dt_floor", tm.step != StepControl::constant,
            R"(time.step is "adaptive" or "error" (a constant step has no floor))");
  tm.rho_inf = r.number_in(t, "time", "rho_inf", {0.0, 1.0, false, false, ""}, Time{}.rho_inf);
  tm.tolerance = tm.method == Method::automatic
                     ? r.number_in(t, "time", "tolerance",
                                   {kMinErrorTarget, kMaxErrorTarget, false, false,
                                    "m (the tip-error target of time.method = \"auto\")"},
                                   Time{}.tolerance)
                     : r.number_in(t, "time", "tolerance", positive(1.0, "(relative)"),
                                   Time{}.tolerance);
  tm.dt_floor = r.number_in(t, "time", "dt_floor",
                            {0.0, tm.dt, false, true, "s (below time.dt; 0: 1e-12 (end - start))"},
                            0.0);
  read_budget(r, t, tm);
  r.scene().time = tm;
}

}  // namespace flexb::scene::detail
