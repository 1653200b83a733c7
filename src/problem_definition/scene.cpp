// Problem definition: reading, validating and resolving a scene (interfaces/problem_definition.md).
#include "problem_definition/scene.hpp"

#include "contracts/contracts.hpp"
#include "kinematic_parameters/kinematic_parameters.hpp"
#include "material_properties/material_properties.hpp"
#include "payload_properties/payload_properties.hpp"
#include "problem_definition/scene_resolve.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>
#include <utility>

namespace flexb::scene {

namespace {

// ---- formatting of values in messages ------------------------------------------------------

/// Shortest round-trip text ("nan", "inf" for non-finite values), as contracts formats values.
std::string shortest(const double x) { return format_value(x); }

/// Four significant digits, for times and lengths in messages ("4.585").
std::string digits4(const double x) {
  std::array<char, 32> buffer{};
  const int n = std::snprintf(buffer.data(), buffer.size(), "%.4g", x);
  return {buffer.data(), static_cast<std::size_t>(n > 0 ? n : 0)};
}

/// A string value as a message shows it: quoted, control characters escaped, at most 40 chars.
std::string quote_value(const std::string_view s) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "\"";
  std::size_t shown = 0;
  for (const char ch : s) {
    if (shown == kMaxShown) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20U || u == 0x7fU) {
      std::array<char, 8> esc{};
      (void)std::snprintf(esc.data(), esc.size(), "\\x%02x", static_cast<unsigned>(u));
      out += esc.data();
    } else if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else {
      out += ch;
    }
    ++shown;
  }
  out += '"';
  return out;
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

/// The value of a node as a message shows it.
std::string show(const toml::node& n) {
  if (const auto* s = n.as_string()) {
    return quote_value(s->get());
  }
  if (const auto* i = n.as_integer()) {
    return std::to_string(i->get());
  }
  if (const auto* f = n.as_floating_point()) {
    return shortest(f->get());
  }
  if (const auto* b = n.as_boolean()) {
    return b->get() ? "true" : "false";
  }
  return std::string("(") + type_name(n) + ")";
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::string join(const std::string_view table, const std::string_view key) {
  return table.empty() ? std::string(key) : std::string(table) + "." + std::string(key);
}

template <class Enum, std::size_t N>
struct Names {
  std::array<std::pair<std::string_view, Enum>, N> entries;

  [[nodiscard]] std::optional<Enum> find(const std::string_view s) const {
    for (const auto& [name, e] : entries) {
      if (name == s) {
        return e;
      }
    }
    return std::nullopt;
  }
  [[nodiscard]] std::string_view name(const Enum e) const {
    for (const auto& [name, v] : entries) {
      if (v == e) {
        return name;
      }
    }
    return "?";
  }
  [[nodiscard]] std::string choices() const {
    std::string out = "one of ";
    for (std::size_t i = 0; i < N; ++i) {
      out += (i == 0 ? "\"" : ", \"");
      out += entries[i].first;
      out += '"';
    }
    return out;
  }
};

constexpr Names<Profile, 4> kProfiles{{{{"polynomial", Profile::polynomial},
                                         {"smooth-ramp", Profile::smooth_ramp},
                                         {"parabolic", Profile::parabolic},
                                         {"perturbed", Profile::perturbed}}}};
constexpr Names<Cause, 2> kCauses{
    {{{"root-force", Cause::root_force}, {"acceleration-field", Cause::acceleration_field}}}};
constexpr Names<Support, 3> kSupports{
    {{{"free", Support::free}, {"pinned", Support::pinned}, {"clamped", Support::clamped}}}};
constexpr Names<DampingModel, 1> kDampingModels{{{{"yuh-young", DampingModel::yuh_young}}}};
constexpr Names<InitialShape, 1> kShapes{{{{"similarity-1", InitialShape::similarity_1}}}};
constexpr Names<StepControl, 3> kSteps{{{{"adaptive", StepControl::adaptive},
                                          {"constant", StepControl::constant},
                                          {"error", StepControl::error}}}};
constexpr Names<Method, 2> kMethods{
    {{{"newmark", Method::newmark}, {"generalized-alpha", Method::generalized_alpha}}}};
constexpr Names<Direction, 2> kDirections{
    {{{"extrusion", Direction::extrusion}, {"retraction", Direction::retraction}}}};
constexpr Names<PipeSupports, 3> kPipeSupports{{{{"pinned-pinned", PipeSupports::pinned_pinned},
                                                 {"clamped-clamped", PipeSupports::clamped_clamped},
                                                 {"clamped-free", PipeSupports::clamped_free}}}};
constexpr Names<SectionShape, 4> kShapesOfSection{
    {{{"rectangle", SectionShape::rectangle},
      {"circle", SectionShape::circle},
      {"hollow-circle", SectionShape::hollow_circle},
      {"hollow-rectangle", SectionShape::hollow_rectangle}}}};

/// The keys each table may hold (SCENES.md v1, plus time.start, time.method, time.rho_inf,
/// time.tolerance, time.dt_floor).
struct Schema {
  std::string_view table;
  std::vector<std::string_view> keys;
};

const std::vector<Schema>& schemas() {
  static const std::vector<Schema> all{
      {"", {"title", "beam", "axial", "tip", "damping", "initial", "time", "stability", "pipe"}},
      {"beam", {"rho_A", "EI", "material", "E", "density", "section", "elements"}},
      {"beam.section",
       {"shape", "width", "thickness", "height", "diameter", "inner_diameter", "wall"}},
      {"axial", {"profile", "L0", "v", "a", "c", "tau", "hold", "eta", "epsilon", "omega", "cause"}},
      {"tip", {"support", "mass", "mass_ratio"}},
      {"damping", {"modal_ratios", "model"}},
      {"initial", {"tip_deflection", "shape"}},
      {"time",
       {"start", "end", "step", "dt", "jerk_critical", "output_interval", "method", "rho_inf",
        "tolerance", "dt_floor"}},
      {"stability", {"U_max", "direction", "frozen_L"}},
      {"pipe", {"supports", "beta", "elements"}},
  };
  return all;
}

const Schema* schema_of(const std::string_view table) {
  for (const auto& s : schemas()) {
    if (s.table == table) {
      return &s;
    }
  }
  return nullptr;
}

std::string list_keys(const std::vector<std::string_view>& keys) {
  std::string out;
  for (const auto& k : keys) {
    out += out.empty() ? "" : ", ";
    out += k;
  }
  return out;
}

/// Levenshtein distance, for "did you mean" hints on unknown keys.
std::size_t distance(const std::string_view a, const std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0U : 1U)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// ---- the reader ---------------------------------------------------------------------------

/// A numeric range [lo, hi] with open/closed ends and a unit, for checks and their messages.
struct Range {
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
  std::string_view unit;

  [[nodiscard]] bool contains(const double x) const {
    return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  [[nodiscard]] std::string text() const {
    std::string out = "a finite number in ";
    out += lo_open ? "(" : "[";
    out += shortest(lo) + ", " + shortest(hi);
    out += hi_open ? ")" : "]";
    if (!unit.empty()) {
      out += " ";
      out += unit;
    }
    return out;
  }
};

constexpr Range positive(const double hi, const std::string_view unit) {
  return {0.0, hi, true, false, unit};
}
constexpr Range symmetric(const double bound, const std::string_view unit) {
  return {-bound, bound, false, false, unit};
}

// Plausible ranges (interfaces/problem_definition.md, "Data constraints").
constexpr double kMaxLength = 1.0e4;     // m: longer than any deployable structure
constexpr double kMaxSpeed = 1.0e4;      // m/s
constexpr double kMaxAccel = 1.0e6;      // m/s²
constexpr double kMaxTime = 1.0e6;       // s: 11.6 days of simulated time
constexpr double kMaxSection = 10.0;     // m
constexpr double kMaxU = 1.0e4;          // non-dimensional velocity
constexpr double kMaxRhoA = 1.0e5;       // kg/m
constexpr double kMaxEI = 1.0e12;        // N m²
constexpr double kMaxE = 1.0e13;         // Pa (diamond: 1.2e12)
constexpr double kMaxDensity = 1.0e5;    // kg/m³ (osmium: 2.26e4)
constexpr double kMaxTipMass = 1.0e6;    // kg
constexpr double kMaxMassRatio = 1.0e4;  // tip mass / beam mass
constexpr double kMaxOmega = 1.0e6;      // rad/s

class Reader {
public:
  Reader(std::string file, const toml::table& root) : file_(std::move(file)), root_(root) {}

  Scene read() {
    scene_.file = file_;
    check_unknown(root_, "");
    if (const auto* t = root_.get("title")) {
      const auto* s = t->as_string();
      if (s == nullptr) {
        fail("title", *t, show(*t) + " (" + type_name(*t) + ")", "a string");
      }
      scene_.title = s->get();
      scene_.lines["title"] = line_of(*t);
    }
    const toml::table* pipe = table("pipe");
    if (pipe != nullptr) {
      for (const char* other : {"beam", "axial", "tip", "damping", "initial", "time"}) {
        if (const auto* node = root_.get(other)) {
          fail(other, *node, "a table",
               "no [" + std::string(other) +
                   "] in a pipe scene (a pipe scene is [pipe] and [stability] only)");
        }
      }
      read_pipe(*pipe);
      if (const toml::table* st = table("stability")) {
        read_stability(*st);
      }
    } else {
      const toml::table* beam = table("beam");
      const toml::table* axial = table("axial");
      if (beam == nullptr) {
        missing("beam", 0, "a [beam] table (or a [pipe] table for a pipe scene)");
      }
      if (axial == nullptr) {
        missing("axial", 0, "an [axial] table: the prescribed length L(t)");
      }
      read_beam(*beam);
      read_axial(*axial);
      // [time] and [stability] come before [tip]: the instant t_start (and with it L(t_start),
      // the base of mass_ratio) depends on them.
      if (const toml::table* tt = table("time")) {
        read_time(*tt);
      }
      if (const toml::table* st = table("stability")) {
        read_stability(*st);
      }
      resolve_start();
      if (const toml::table* tp = table("tip")) {
        read_tip(*tp);
      }
      if (const toml::table* dp = table("damping")) {
        read_damping(*dp);
      }
      if (const toml::table* in = table("initial")) {
        read_initial(*in);
      }
      resolve_derived();
    }
    scene_.effects = effects_of(scene_);
    return scene_;
  }

private:
  // -- errors --
  [[noreturn]] void fail(const std::string_view key, const toml::node& at, std::string value,
                         std::string expected) const {
    throw SceneError(file_, line_of(at), std::string(key), std::move(value), std::move(expected));
  }
  [[noreturn]] void missing(const std::string_view key, const int line,
                            std::string expected) const {
    throw SceneError(file_, line, std::string(key), "(missing)", std::move(expected));
  }
  [[noreturn]] void fail_key(const std::string_view key, const std::string& value,
                             const std::string& expected) const {
    throw scene_.error(key, value, expected);
  }

  // -- structure --
  void check_unknown(const toml::table& t, const std::string_view name) {
    const Schema* schema = schema_of(name);
    FLEXB_ASSERT(schema != nullptr);
    for (auto&& [k, node] : t) {
      const std::string_view key = k.str();
      const std::string full = join(name, key);
      bool known = false;
      for (const auto& allowed : schema->keys) {
        known = known || allowed == key;
      }
      if (!known) {
        std::string expected = name.empty() ? "one of the tables and keys " : "a key of [" +
                                                                                  std::string(name) +
                                                                                  "]: ";
        expected += list_keys(schema->keys);
        std::string_view best;
        std::size_t best_d = 3;  // suggest only close matches (≤ 2 edits)
        for (const auto& allowed : schema->keys) {
          const std::size_t d = distance(key, allowed);
          if (d < best_d) {
            best_d = d;
            best = allowed;
          }
        }
        if (!best.empty()) {
          expected += " (did you mean \"" + join(name, best) + "\"?)";
        }
        throw SceneError(file_, static_cast<int>(k.source().begin.line), full,
                         node.is_table() ? "a table" : show(node), "no unknown key; " + expected);
      }
      scene_.lines[full] = line_of(node);
      if (const auto* sub = node.as_table(); sub != nullptr && schema_of(full) != nullptr) {
        check_unknown(*sub, full);
      }
    }
  }

  const toml::table* table(const std::string_view name) {
    const toml::node* n = root_.get(name);
    if (n == nullptr) {
      return nullptr;
    }
    const auto* t = n->as_table();
    if (t == nullptr) {
      fail(name, *n, show(*n), "a table [" + std::string(name) + "]");
    }
    return t;
  }

  // -- typed values --
  [[nodiscard]] std::optional<double> number(const toml::table& t, const std::string_view tname,
                               const std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    double x = 0.0;
    if (const auto* i = n->as_integer()) {
      x = static_cast<double>(i->get());
    } else if (const auto* f = n->as_floating_point()) {
      x = f->get();
    } else {
      fail(join(tname, key), *n, show(*n), "a number");
    }
    if (!std::isfinite(x)) {
      fail(join(tname, key), *n, show(*n), "a finite number");
    }
    return x;
  }

  [[nodiscard]] double number_in(const toml::table& t, const std::string_view tname, const std::string_view key,
                   const Range& range, const std::optional<double> fallback) const {
    const std::optional<double> x = number(t, tname, key);
    if (!x) {
      if (fallback) {
        return *fallback;
      }
      missing(join(tname, key), line_of(t), range.text());
    }
    if (!range.contains(*x)) {
      fail(join(tname, key), *t.get(key), shortest(*x), range.text());
    }
    return *x;
  }

  [[nodiscard]] int count(const toml::table& t, const std::string_view tname, const std::string_view key) const {
    const toml::node* n = t.get(key);
    const std::string expected = "an integer in [1, " + std::to_string(kMaxElements) + "]";
    if (n == nullptr) {
      missing(join(tname, key), line_of(t), expected);
    }
    const auto* i = n->as_integer();
    if (i == nullptr) {
      fail(join(tname, key), *n, show(*n), expected);
    }
    if (i->get() < 1 || i->get() > kMaxElements) {
      fail(join(tname, key), *n, show(*n), expected);
    }
    return static_cast<int>(i->get());
  }

  [[nodiscard]] std::optional<std::string> text(const toml::table& t, const std::string_view tname,
                                  const std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto* s = n->as_string();
    if (s == nullptr) {
      fail(join(tname, key), *n, show(*n), "a string");
    }
    return s->get();
  }

  template <class Enum, std::size_t N>
  [[nodiscard]] std::optional<Enum> choice(const toml::table& t, const std::string_view tname,
                             const std::string_view key, const Names<Enum, N>& names) const {
    const std::optional<std::string> s = text(t, tname, key);
    if (!s) {
      return std::nullopt;
    }
    const std::optional<Enum> e = names.find(*s);
    if (!e) {
      fail(join(tname, key), *t.get(key), quote_value(*s), names.choices());
    }
    return e;
  }

  [[nodiscard]] std::optional<bool> flag(const toml::table& t, const std::string_view tname,
                           const std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto* b = n->as_boolean();
    if (b == nullptr) {
      fail(join(tname, key), *n, show(*n), "true or false");
    }
    return b->get();
  }

  /// Refuses every key of t that is present but not in `used` (keys of another variant).
  void only(const toml::table& t, const std::string_view tname,
            const std::vector<std::string_view>& used, const std::string& why) const {
    for (auto&& [k, node] : t) {
      bool ok = false;
      for (const auto& u : used) {
        ok = ok || u == k.str();
      }
      if (!ok) {
        fail(join(tname, k.str()), node, node.is_table() ? "a table" : show(node),
             "no " + join(tname, k.str()) + " " + why + " (its keys: " + list_keys(used) + ")");
      }
    }
  }

  // -- tables --
  void read_beam(const toml::table& t) {
    Beam beam;
    const bool direct = t.contains("rho_A") || t.contains("EI");
    const bool material = t.contains("material") || t.contains("E") || t.contains("density") ||
                          t.contains("section");
    if (direct && material) {
      const std::string_view k = t.contains("material") ? "material"
                                 : t.contains("E")      ? "E"
                                 : t.contains("density") ? "density"
                                                         : "section";
      fail(join("beam", k), *t.get(k), show(*t.get(k)),
           "either beam.rho_A and beam.EI, or beam.material (or E and density) and beam.section, "
           "not both");
    }
    if (!direct && !material) {
      missing("beam.rho_A", line_of(t),
              "beam.rho_A and beam.EI, or beam.material and beam.section");
    }
    if (direct) {
      beam.source = BeamSource::direct;
      beam.rho_A = number_in(t, "beam", "rho_A", positive(kMaxRhoA, "kg/m"), std::nullopt);
      beam.EI = number_in(t, "beam", "EI", positive(kMaxEI, "N m^2"), std::nullopt);
    } else {
      beam.source = BeamSource::material_and_section;
      const std::optional<std::string> name = text(t, "beam", "material");
      if (name) {
        const auto known = mat::known_material_names();
        if (std::find(known.begin(), known.end(), *name) == known.end()) {
          std::string choices = "one of ";
          for (std::size_t i = 0; i < known.size(); ++i) {
            choices += (i == 0 ? "\"" : ", \"") + std::string(known[i]) + "\"";
          }
          fail("beam.material", *t.get("material"), quote_value(*name),
               choices + " (or E = ..., density = ... instead of material)");
        }
        for (const char* k : {"E", "density"}) {
          if (const auto* n = t.get(k)) {
            fail(join("beam", k), *n, show(*n),
                 "no beam." + std::string(k) + " with beam.material = " + quote_value(*name) +
                     " (a built-in material has its own E and density)");
          }
        }
        beam.material = *name;
      } else {
        beam.material = "custom";
        beam.E = number_in(t, "beam", "E", positive(kMaxE, "Pa"), std::nullopt);
        beam.density = number_in(t, "beam", "density", positive(kMaxDensity, "kg/m^3"),
                                 std::nullopt);
      }
      const toml::node* s = t.get("section");
      if (s == nullptr) {
        missing("beam.section", line_of(t),
                "a section, e.g. section = { shape = \"rectangle\", width = 0.0127, thickness = "
                "0.0015875 }");
      }
      if (!s->is_table()) {
        fail("beam.section", *s, show(*s), "a table { shape = ..., ... }");
      }
      beam.section = read_section(*s->as_table());
      resolve_beam(beam);
    }
    beam.elements = count(t, "beam", "elements");
    scene_.beam = beam;
  }

  [[nodiscard]] Section read_section(const toml::table& t) const {
    Section s;
    const auto shape = choice(t, "beam.section", "shape", kShapesOfSection);
    if (!shape) {
      missing("beam.section.shape", line_of(t), kShapesOfSection.choices());
    }
    s.shape = *shape;
    const Range dim = positive(kMaxSection, "m");
    const std::string why = "for shape = \"" + std::string(kShapesOfSection.name(s.shape)) + "\"";
    switch (s.shape) {
      case SectionShape::rectangle:
        only(t, "beam.section", {"shape", "width", "thickness"}, why);
        s.width = number_in(t, "beam.section", "width", dim, std::nullopt);
        s.thickness = number_in(t, "beam.section", "thickness", dim, std::nullopt);
        break;
      case SectionShape::circle:
        only(t, "beam.section", {"shape", "diameter"}, why);
        s.diameter = number_in(t, "beam.section", "diameter", dim, std::nullopt);
        break;
      case SectionShape::hollow_circle:
        only(t, "beam.section", {"shape", "diameter", "inner_diameter"}, why);
        s.diameter = number_in(t, "beam.section", "diameter", dim, std::nullopt);
        s.inner_diameter = number_in(
            t, "beam.section", "inner_diameter",
            {0.0, s.diameter, false, true, "m (below beam.section.diameter)"}, std::nullopt);
        break;
      case SectionShape::hollow_rectangle:
        only(t, "beam.section", {"shape", "width", "height", "wall"}, why);
        s.width = number_in(t, "beam.section", "width", dim, std::nullopt);
        s.height = number_in(t, "beam.section", "height", dim, std::nullopt);
        s.wall = number_in(t, "beam.section", "wall",
                           {0.0, 0.5 * std::min(s.width, s.height), true, true,
                            "m (below half the smaller outer dimension)"},
                           std::nullopt);
        break;
    }
    return s;
  }

  void read_axial(const toml::table& t) {
    Axial ax;
    const auto profile = choice(t, "axial", "profile", kProfiles);
    if (!profile) {
      missing("axial.profile", line_of(t), kProfiles.choices());
    }
    ax.profile = *profile;
    ax.cause = choice(t, "axial", "cause", kCauses).value_or(Cause::root_force);
    const std::string why =
        "for profile = \"" + std::string(kProfiles.name(ax.profile)) + "\"";
    const Range length = positive(kMaxLength, "m");
    const Range speed = symmetric(kMaxSpeed, "m/s");
    switch (ax.profile) {
      case Profile::polynomial:
        only(t, "axial", {"profile", "cause", "L0", "v", "a"}, why);
        ax.L0 = number_in(t, "axial", "L0", length, std::nullopt);
        ax.v = number_in(t, "axial", "v", speed, 0.0);
        ax.a = number_in(t, "axial", "a", symmetric(kMaxAccel, "m/s^2"), 0.0);
        break;
      case Profile::smooth_ramp:
        only(t, "axial", {"profile", "cause", "L0", "c", "tau", "hold"}, why);
        ax.L0 = number_in(t, "axial", "L0", length, std::nullopt);
        ax.c = number_in(t, "axial", "c", symmetric(kMaxLength, "m"), std::nullopt);
        ax.tau = number_in(t, "axial", "tau", positive(kMaxTime, "s"), std::nullopt);
        ax.hold = flag(t, "axial", "hold").value_or(false);
        break;
      case Profile::parabolic:
        only(t, "axial", {"profile", "cause", "eta"}, why);
        ax.eta = number_in(t, "axial", "eta", positive(kMaxSpeed, "m/s^0.5"), std::nullopt);
        break;
      case Profile::perturbed:
        only(t, "axial", {"profile", "cause", "L0", "v", "epsilon", "omega"}, why);
        ax.L0 = number_in(t, "axial", "L0", length, std::nullopt);
        ax.v = number_in(t, "axial", "v", speed, 0.0);
        ax.epsilon = number_in(t, "axial", "epsilon", {-1.0, 1.0, true, true, ""}, std::nullopt);
        ax.omega = number_in(t, "axial", "omega", {0.0, kMaxOmega, false, false, "rad/s"},
                             std::nullopt);
        break;
    }
    scene_.axial = ax;
  }

  void read_time(const toml::table& t) {
    Time tm;
    const bool parabolic = scene_.axial->profile == Profile::parabolic;
    if (parabolic && !t.contains("start")) {
      missing("time.start", line_of(t),
              "time.start > 0 s: the parabolic profile L = eta sqrt(t) is defined only for t > 0 "
              "(L(0) = 0)");
    }
    tm.start = number_in(t, "time", "start",
                         {0.0, kMaxTime, parabolic, false,
                          parabolic ? "s (the parabolic profile needs t > 0)" : "s"},
                         0.0);
    const std::optional<double> end = number(t, "time", "end");
    if (!end) {
      missing("time.end", line_of(t), "the end time of the run, s");
    }
    if (!(*end > tm.start) || *end > kMaxTime) {
      fail("time.end", *t.get("end"), shortest(*end),
           "a time after time.start = " + shortest(tm.start) + " s and at most " +
               shortest(kMaxTime) + " s");
    }
    tm.end = *end;
    const double span = tm.end - tm.start;
    tm.step = choice(t, "time", "step", kSteps).value_or(StepControl::adaptive);
    tm.dt = number_in(t, "time", "dt", {0.0, span, true, false, "s (at most time.end - time.start)"},
                      std::min(Time{}.dt, span));
    tm.jerk_critical =
        number_in(t, "time", "jerk_critical", positive(1.0, ""), Time{}.jerk_critical);
    tm.output_interval = number_in(t, "time", "output_interval",
                                   {0.0, span, false, false, "s (0: every step)"}, 0.0);
    tm.method = choice(t, "time", "method", kMethods).value_or(Method::newmark);
    // Keys that mean something only with one method or step control are refused elsewhere:
    // a value that would be silently ignored is a typo's twin.
    const auto only_with = [&](const char* key, const bool allowed, const char* condition) {
      if (!allowed && t.contains(key)) {
        fail(join("time", key), *t.get(key), show(*t.get(key)),
             std::string("no time.") + key + " unless " + condition);
      }
    };
    only_with("rho_inf", tm.method == Method::generalized_alpha,
              R"(time.method = "generalized-alpha")");
    only_with("tolerance", tm.step == StepControl::error, R"(time.step = "error")");
    only_with("dt_floor", tm.step != StepControl::constant,
              R"(time.step is "adaptive" or "error" (a constant step has no floor))");
    tm.rho_inf = number_in(t, "time", "rho_inf", {0.0, 1.0, false, false, ""}, Time{}.rho_inf);
    tm.tolerance = number_in(t, "time", "tolerance", positive(1.0, "(relative)"), Time{}.tolerance);
    tm.dt_floor = number_in(t, "time", "dt_floor",
                            {0.0, tm.dt, false, true, "s (below time.dt; 0: 1e-12 (end - start))"},
                            0.0);
    scene_.time = tm;
  }

  void read_stability(const toml::table& t) {
    Stability st;
    st.U_max = number_in(t, "stability", "U_max", positive(kMaxU, ""), std::nullopt);
    if (scene_.is_pipe()) {
      only(t, "stability", {"U_max"}, "in a pipe scene");
      scene_.stability = st;
      return;
    }
    const Axial& ax = *scene_.axial;
    const double sign = ax.profile == Profile::smooth_ramp ? ax.c
                        : ax.profile == Profile::parabolic ? 1.0
                                                           : ax.v;
    st.direction = choice(t, "stability", "direction", kDirections)
                       .value_or(sign < 0.0 ? Direction::retraction : Direction::extrusion);
    const double default_L = ax.profile == Profile::parabolic ? 1.0 : ax.L0;
    st.frozen_L = number_in(t, "stability", "frozen_L", positive(kMaxLength, "m"), default_L);
    scene_.stability = st;
  }

  void read_tip(const toml::table& t) {
    Tip tip;
    tip.support = choice(t, "tip", "support", kSupports).value_or(Support::free);
    if (t.contains("mass") && t.contains("mass_ratio")) {
      fail("tip.mass_ratio", *t.get("mass_ratio"), show(*t.get("mass_ratio")),
           "either tip.mass or tip.mass_ratio, not both");
    }
    if (t.contains("mass_ratio")) {
      tip.mass_ratio =
          number_in(t, "tip", "mass_ratio", {0.0, kMaxMassRatio, false, false, ""}, std::nullopt);
    } else {
      tip.mass = number_in(t, "tip", "mass", {0.0, kMaxTipMass, false, false, "kg"}, 0.0);
    }
    scene_.tip = tip;
  }

  void read_damping(const toml::table& t) {
    Damping d;
    const toml::node* ratios = t.get("modal_ratios");
    const toml::node* model = t.get("model");
    if (ratios != nullptr && model != nullptr) {
      fail("damping.model", *model, show(*model),
           "either damping.modal_ratios or damping.model, not both");
    }
    if (ratios == nullptr && model == nullptr) {
      missing("damping.modal_ratios", line_of(t),
              "damping.modal_ratios = [xi1, xi2] or damping.model = \"yuh-young\" (remove "
              "[damping] for no physical damping)");
    }
    if (model != nullptr) {
      d.model = *choice(t, "damping", "model", kDampingModels);
    } else {
      const auto* arr = ratios->as_array();
      const std::string expected = "two damping ratios [xi1, xi2], each a number in [0, 1)";
      if (arr == nullptr || arr->size() != 2) {
        fail("damping.modal_ratios", *ratios,
             arr == nullptr ? show(*ratios) : "an array of " + std::to_string(arr->size()),
             expected);
      }
      std::array<double, 2> xi{};
      for (std::size_t i = 0; i < 2; ++i) {
        const toml::node& e = *arr->get(i);
        const std::string key = "damping.modal_ratios[" + std::to_string(i) + "]";
        const auto* f = e.as_floating_point();
        const auto* n = e.as_integer();
        if (f == nullptr && n == nullptr) {
          fail(key, e, show(e), expected);
        }
        xi.at(i) = f != nullptr ? f->get() : static_cast<double>(n->get());
        if (!(std::isfinite(xi.at(i)) && xi.at(i) >= 0.0 && xi.at(i) < 1.0)) {
          fail(key, e, shortest(xi.at(i)), "a damping ratio in [0, 1)");
        }
      }
      d.model = DampingModel::modal_ratios;
      d.xi1 = xi[0];
      d.xi2 = xi[1];
    }
    scene_.damping = d;
  }

  void read_initial(const toml::table& t) {
    Initial in;
    if (t.contains("tip_deflection") && t.contains("shape")) {
      fail("initial.shape", *t.get("shape"), show(*t.get("shape")),
           "either initial.tip_deflection or initial.shape, not both");
    }
    if (const auto shape = choice(t, "initial", "shape", kShapes)) {
      in.shape = *shape;
      if (scene_.axial->profile != Profile::parabolic) {
        fail("initial.shape", *t.get("shape"), quote_value("similarity-1"),
             "axial.profile = \"parabolic\" (the similarity mode S_1 belongs to L = eta sqrt(t))");
      }
    } else {
      const double L = scene_.derived.L;
      in.tip_deflection = number_in(
          t, "initial", "tip_deflection",
          {-L, L, true, true, "m (smaller in magnitude than L(t_start) = " + shortest(L) + " m)"},
          0.0);
    }
    scene_.initial = in;
  }

  void read_pipe(const toml::table& t) {
    Pipe p;
    const auto supports = choice(t, "pipe", "supports", kPipeSupports);
    if (!supports) {
      missing("pipe.supports", line_of(t), kPipeSupports.choices());
    }
    p.supports = *supports;
    p.beta = number_in(t, "pipe", "beta", {0.0, 1.0, false, true, "(beta = M/(M+m))"},
                       std::nullopt);
    p.elements = count(t, "pipe", "elements");
    scene_.pipe = p;
  }

  // -- resolution --
  void resolve_start() {
    Derived& d = scene_.derived;
    const Axial& ax = *scene_.axial;
    if (scene_.time) {
      d.t_start = scene_.time->start;
    } else if (ax.profile == Profile::parabolic) {
      // Without [time], the instant of the parabolic profile is where L = frozen_L (1 m by
      // default): L = eta sqrt(t) gives t = (L/eta)^2.
      const double L = scene_.stability ? scene_.stability->frozen_L : 1.0;
      d.t_start = (L / ax.eta) * (L / ax.eta);
    }
    const kin::AxialProfile profile = make_profile(ax);
    if (scene_.time) {
      const std::optional<double> t0 =
          kin::first_nonpositive_length(profile, scene_.time->start, scene_.time->end);
      if (t0) {
        fail_key("axial.profile", quote_value(kProfiles.name(ax.profile)),
                 "L(t) > 0 on [time.start, time.end] = [" + shortest(scene_.time->start) + ", " +
                     shortest(scene_.time->end) + "] s; axial.profile gives L(t) = 0 at t = " +
                     digits4(*t0) + " s, before time.end = " + shortest(scene_.time->end));
      }
    }
    const kin::AxialState s = profile.at(d.t_start);
    if (!(s.L > 0.0)) {
      fail_key("axial.L0", shortest(s.L), "L(t_start) > 0 m");
    }
    d.L = s.L;
    d.L_dot = s.L_dot;
    d.L_ddot = s.L_ddot;
    const Beam& b = *scene_.beam;
    d.U = s.L * s.L_dot * std::sqrt(b.rho_A / b.EI);
    d.element_length = s.L / b.elements;
  }

  void resolve_derived() {
    Derived& d = scene_.derived;
    const Beam& b = *scene_.beam;
    Tip& tip = scene_.tip;
    if (tip.mass_ratio) {
        tip.mass = pay::tip_mass_from_ratio(*tip.mass_ratio, b.rho_A, d.L);
    }
    d.tip_mass = tip.mass;
    d.tip_mass_ratio = pay::mass_ratio(tip.mass, b.rho_A, d.L);
  }

  std::string file_;
  const toml::table& root_;
  Scene scene_;
};

}  // namespace

// ---- SceneError, Scene ---------------------------------------------------------------------

namespace {
std::string compose(const std::string& file, const int line, const std::string& key,
                    const std::string& value, const std::string& expected) {
  return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + key + " = " +
         value + "; expected " + expected;
}
}  // namespace

SceneError::SceneError(std::string file, const int line, std::string key, std::string value,
                       std::string expected)
    : std::runtime_error(compose(file, line, key, value, expected)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      value_(std::move(value)),
      expected_(std::move(expected)) {}

SceneError SceneError::syntax(std::string file, const int line, const int column,
                              const std::string_view description) {
  std::string message = file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                        ": TOML syntax error: " + std::string(description);
  return {message, std::move(file), line, "(syntax)",
          "column " + std::to_string(column), "valid TOML: " + std::string(description)};
}

SceneError::SceneError(const std::string& message, std::string file, const int line,
                       std::string key, std::string value, std::string expected)
    : std::runtime_error(message),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      value_(std::move(value)),
      expected_(std::move(expected)) {}

int Scene::line_of(std::string_view key) const {
  while (true) {
    if (const auto it = lines.find(key); it != lines.end()) {
      return it->second;
    }
    const std::size_t dot = key.rfind('.');
    if (dot == std::string_view::npos) {
      return 0;
    }
    key = key.substr(0, dot);
  }
}

SceneError Scene::error(const std::string_view key, const std::string_view value,
                        const std::string_view expected) const {
  return {file, line_of(key), std::string(key), std::string(value), std::string(expected)};
}

const char* to_string(const Effect effect) {
  switch (effect) {
    case Effect::axial_motion:
      return "axial-motion";
    case Effect::root_force_k2:
      return "root-force-k2";
    case Effect::tip_mass:
      return "tip-mass";
    case Effect::tip_support:
      return "tip-support";
    case Effect::physical_damping:
      return "physical-damping";
    case Effect::fluid_flow:
      return "fluid-flow";
  }
  return "?";
}

std::vector<std::string> EffectSet::names() const {
  std::vector<std::string> out;
  for (int i = 0; i < kEffectCount; ++i) {
    const auto e = static_cast<Effect>(i);
    if (has(e)) {
      out.emplace_back(to_string(e));
    }
  }
  return out;
}

Scene read_scene(const std::string_view text, const std::string_view source_name) {
  const std::string file(source_name);
  if (text.size() > kMaxSceneBytes) {
    throw SceneError(file, 0, "(file)", std::to_string(text.size()) + " bytes",
                     "a scene of at most " + std::to_string(kMaxSceneBytes) + " bytes");
  }
  if (text.find('\0') != std::string_view::npos) {
    throw SceneError(file, 0, "(file)", "binary data (a NUL byte)", "a TOML text file");
  }
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw SceneError::syntax(file, static_cast<int>(e.source().begin.line),
                             static_cast<int>(e.source().begin.column), e.description());
  }
  return Reader(file, root).read();
}

Scene read_scene_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw SceneError(name, 0, "(file)", "not found", "a readable scene file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw SceneError(name, 0, "(file)", "not a regular file", "a readable scene file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    throw SceneError(name, 0, "(file)", "unreadable (" + ec.message() + ")",
                     "a readable scene file");
  }
  if (size > kMaxSceneBytes) {
    throw SceneError(name, 0, "(file)", std::to_string(size) + " bytes",
                     "a scene of at most " + std::to_string(kMaxSceneBytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw SceneError(name, 0, "(file)", "unreadable", "a readable scene file");
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return read_scene(text, name);
}

const char* to_string(const Profile p) { return kProfiles.name(p).data(); }
const char* to_string(const Cause c) { return kCauses.name(c).data(); }
const char* to_string(const Support s) { return kSupports.name(s).data(); }
const char* to_string(const DampingModel m) {
  switch (m) {
    case DampingModel::none:
      return "none";
    case DampingModel::modal_ratios:
      return "modal-ratios";
    case DampingModel::yuh_young:
      return "yuh-young";
  }
  return "?";
}
const char* to_string(const StepControl s) { return kSteps.name(s).data(); }
const char* to_string(const Method m) { return kMethods.name(m).data(); }
const char* to_string(const Direction d) { return kDirections.name(d).data(); }
const char* to_string(const PipeSupports s) { return kPipeSupports.name(s).data(); }
const char* to_string(const SectionShape s) { return kShapesOfSection.name(s).data(); }

}  // namespace flexb::scene
