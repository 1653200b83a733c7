// Problem definition, internal: the scene reader's shared parts — how values are shown in
// messages, the names of the enumerations, the numeric ranges, the typed access to a table's
// keys (TableReader), and one reader per table (read_<table>.cpp). Not part of the module's
// interface; scene.cpp runs the readers in order (interfaces/problem_definition.md).
#pragma once

#include "problem_definition/scene.hpp"

#include <toml++/toml.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flexb::scene::detail {

// ---- formatting of values in messages ------------------------------------------------------

/// Shortest round-trip text ("nan", "inf" for non-finite values), as contracts formats values.
[[nodiscard]] std::string shortest(double x);
/// Four significant digits, for times and lengths in messages ("4.585").
[[nodiscard]] std::string digits4(double x);
/// A string value as a message shows it: quoted, control characters escaped, at most 40 chars.
[[nodiscard]] std::string quote_value(std::string_view s);
/// "a table", "an integer", … (the TOML type of a node, for messages).
[[nodiscard]] const char* type_name(const toml::node& n);
/// The value of a node as a message shows it.
[[nodiscard]] std::string show(const toml::node& n);
[[nodiscard]] int line_of(const toml::node& n);
/// The override text a node came from ("--set axial.v=0.2"), empty for a node of the file.
[[nodiscard]] std::string override_of(const toml::node& n);
/// "table.key" ("key" for the top level).
[[nodiscard]] std::string join(std::string_view table, std::string_view key);
/// "a, b, c".
[[nodiscard]] std::string list_keys(const std::vector<std::string_view>& keys);

// ---- names of the enumerations ---------------------------------------------------------------

template <class Enum, std::size_t N>
struct Names {
  std::array<std::pair<std::string_view, Enum>, N> entries;

  [[nodiscard]] constexpr std::optional<Enum> find(const std::string_view s) const {
    for (const auto& [name, e] : entries) {
      if (name == s) {
        return e;
      }
    }
    return std::nullopt;
  }
  [[nodiscard]] constexpr std::string_view name(const Enum e) const {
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

inline constexpr Names<Profile, 4> kProfiles{{{{"polynomial", Profile::polynomial},
                                                {"smooth-ramp", Profile::smooth_ramp},
                                                {"parabolic", Profile::parabolic},
                                                {"perturbed", Profile::perturbed}}}};
inline constexpr Names<Cause, 2> kCauses{
    {{{"root-force", Cause::root_force}, {"acceleration-field", Cause::acceleration_field}}}};
inline constexpr Names<Support, 3> kSupports{
    {{{"free", Support::free}, {"pinned", Support::pinned}, {"clamped", Support::clamped}}}};
inline constexpr Names<TipEnd, 2> kTipEnds{
    {{{"tip", TipEnd::extruding}, {"left-tip", TipEnd::left}}}};
inline constexpr Names<DampingModel, 1> kDampingModels{{{{"yuh-young", DampingModel::yuh_young}}}};
inline constexpr Names<InitialShape, 1> kShapes{{{{"similarity-1", InitialShape::similarity_1}}}};
inline constexpr Names<StepControl, 3> kSteps{{{{"adaptive", StepControl::adaptive},
                                                 {"constant", StepControl::constant},
                                                 {"error", StepControl::error}}}};
inline constexpr Names<Method, 4> kMethods{{{{"newmark", Method::newmark},
                                              {"generalized-alpha", Method::generalized_alpha},
                                              {"radau-iia", Method::radau_iia},
                                              {"auto", Method::automatic}}}};
inline constexpr Names<Direction, 2> kDirections{
    {{{"extrusion", Direction::extrusion}, {"retraction", Direction::retraction}}}};
inline constexpr Names<PipeSupports, 3> kPipeSupports{
    {{{"pinned-pinned", PipeSupports::pinned_pinned},
      {"clamped-clamped", PipeSupports::clamped_clamped},
      {"clamped-free", PipeSupports::clamped_free}}}};
inline constexpr Names<EnvelopeSupport, 2> kEnvelopeSupports{
    {{{"cantilever", EnvelopeSupport::cantilever},
      {"simply-supported", EnvelopeSupport::simply_supported}}}};
inline constexpr Names<RotationProfile, 5> kRotationProfiles{
    {{{"constant", RotationProfile::constant},
      {"link", RotationProfile::link},
      {"smooth-ramp", RotationProfile::smooth_ramp},
      {"linear", RotationProfile::linear},
      {"spin-up", RotationProfile::spin_up}}}};
inline constexpr Names<BeamModel, 2> kBeamModels{
    {{{"planar", BeamModel::planar}, {"spatial", BeamModel::spatial}}}};
inline constexpr Names<LoadOn, 2> kLoadOn{
    {{{"beam", LoadOn::beam}, {"envelope", LoadOn::envelope}}}};
inline constexpr Names<SectionShape, 4> kShapesOfSection{
    {{{"rectangle", SectionShape::rectangle},
      {"circle", SectionShape::circle},
      {"hollow-circle", SectionShape::hollow_circle},
      {"hollow-rectangle", SectionShape::hollow_rectangle}}}};

// ---- numeric ranges --------------------------------------------------------------------------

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
  [[nodiscard]] std::string text() const;
};

constexpr Range positive(const double hi, const std::string_view unit) {
  return {0.0, hi, true, false, unit};
}
constexpr Range symmetric(const double bound, const std::string_view unit) {
  return {-bound, bound, false, false, unit};
}

// Plausible ranges (interfaces/problem_definition.md, "Data constraints").
inline constexpr double kMaxLength = 1.0e4;     // m: longer than any deployable structure
/// m: the shortest protruding length (axial.L0, L(time.start), stability.frozen_L). The frozen
/// system's critical values are independent of L down to it (R-STAB-18); at 1e-300 m the
/// stiffness EI/l³ of an element overflows to inf.
inline constexpr double kMinLength = 1.0e-12;
inline constexpr double kMaxSpeed = 1.0e4;      // m/s
inline constexpr double kMaxAccel = 1.0e6;      // m/s²
inline constexpr double kMaxTime = 1.0e6;       // s: 11.6 days of simulated time
/// m: the tip-error target of time.method = "auto" (time.tolerance): from 1e-12 m (the
/// round-off of a double over a tip deflection of about 1e-4 … 1 m) to 1 m.
inline constexpr double kMinErrorTarget = 1.0e-12;
inline constexpr double kMaxErrorTarget = 1.0;
inline constexpr double kMaxSection = 10.0;     // m
inline constexpr double kMaxU = 1.0e4;          // non-dimensional velocity
inline constexpr double kMaxRhoA = 1.0e5;       // kg/m
inline constexpr double kMaxEI = 1.0e12;        // N m²
inline constexpr double kMaxE = 1.0e13;         // Pa (diamond: 1.2e12)
inline constexpr double kMaxDensity = 1.0e5;    // kg/m³ (osmium: 2.26e4)
inline constexpr double kMaxTipMass = 1.0e6;    // kg
inline constexpr double kMaxMassRatio = 1.0e4;  // tip mass / beam mass
inline constexpr double kMaxOmega = 1.0e6;      // rad/s
inline constexpr double kMaxAngle = 1.0e6;      // rad
inline constexpr double kMaxForce = 1.0e9;      // N

/// [kMinLength, kMaxLength] m: a protruding length.
inline constexpr Range kLengthRange{kMinLength, kMaxLength, false, false, "m"};

// ---- the keys each table may hold ----------------------------------------------------------

struct Schema {
  std::string_view table;  ///< "" for the top level, "beam.section" for a sub-table
  std::vector<std::string_view> keys;
};

/// Every table the reader knows, with its keys.
[[nodiscard]] const std::vector<Schema>& schemas();
[[nodiscard]] const Schema* schema_of(std::string_view table);

// ---- typed access to the keys of a scene being read ------------------------------------------

/// The state of one reading: the file name errors use, the parsed document and the scene
/// filled in so far. Every accessor checks type and range and throws SceneError naming the key.
class TableReader {
public:
  TableReader(std::string file, const toml::table& root) : file_(std::move(file)), root_(root) {
    scene_.file = file_;
  }

  [[nodiscard]] Scene& scene() noexcept { return scene_; }
  [[nodiscard]] const Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const toml::table& root() const noexcept { return root_; }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }

  // -- errors --
  [[noreturn]] void fail(std::string_view key, const toml::node& at, std::string value,
                         std::string expected) const;
  [[noreturn]] void missing(std::string_view key, int line, std::string expected) const;
  /// An error about key located by the scene's `lines` (for values derived from several keys).
  [[noreturn]] void fail_key(std::string_view key, const std::string& value,
                             const std::string& expected) const;

  // -- structure --
  /// Refuses every key of t (named name) that its schema does not list, and records the line
  /// of every key and table read.
  void check_unknown(const toml::table& t, std::string_view name);
  /// The top-level table [name], nullptr when absent; a SceneError when it is not a table.
  [[nodiscard]] const toml::table* table(std::string_view name) const;
  /// Refuses every key of t that is present but not in `used` (keys of another variant).
  void only(const toml::table& t, std::string_view tname, const std::vector<std::string_view>& used,
            const std::string& why) const;

  // -- typed values --
  [[nodiscard]] std::optional<double> number(const toml::table& t, std::string_view tname,
                                             std::string_view key) const;
  [[nodiscard]] double number_in(const toml::table& t, std::string_view tname,
                                 std::string_view key, const Range& range,
                                 std::optional<double> fallback) const;
  [[nodiscard]] int count(const toml::table& t, std::string_view tname,
                          std::string_view key) const;
  [[nodiscard]] std::optional<std::string> text(const toml::table& t, std::string_view tname,
                                                std::string_view key) const;
  [[nodiscard]] std::optional<bool> flag(const toml::table& t, std::string_view tname,
                                         std::string_view key) const;
  template <class Enum, std::size_t N>
  [[nodiscard]] std::optional<Enum> choice(const toml::table& t, const std::string_view tname,
                                           const std::string_view key,
                                           const Names<Enum, N>& names) const {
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
  /// choice() of a key without a default: a SceneError "(missing)" listing the choices.
  template <class Enum, std::size_t N>
  [[nodiscard]] Enum required_choice(const toml::table& t, const std::string_view tname,
                                     const std::string_view key,
                                     const Names<Enum, N>& names) const {
    const std::optional<Enum> e = choice(t, tname, key, names);
    if (!e) {
      missing(join(tname, key), line_of(t), names.choices());
    }
    return *e;
  }

private:
  std::string file_;
  const toml::table& root_;
  Scene scene_;
};

/// How to take one applied override back: the table it changed, the key, and the node it
/// replaced (in stash under "v"; none: the key was added, to be erased).
struct OverrideUndo {
  toml::table* table = nullptr;
  std::string key;
  toml::table stash;
};

/// Applies one override to the document: the value parsed as TOML with the override's text as
/// its source, inserted at the dotted key (missing tables added). Throws SceneError naming the
/// override (malformed value, a key part that is not a table). With undo, each change to the
/// document is recorded there first (the replaced node moved into the record, so that it keeps
/// its source line); undo_overrides takes them back. overrides.cpp.
void apply_override(toml::table& root, const Override& o,
                    std::vector<OverrideUndo>* undo = nullptr);
/// Takes back the changes recorded by apply_override, the last first; undo is left empty.
void undo_overrides(std::vector<OverrideUndo>& undo) noexcept;

// ---- one reader per table (each stores its result in r.scene()) ------------------------------

/// title and the choice between a pipe scene and a beam scene; runs the other readers in order.
void read_top_level(TableReader& r);
void read_beam(TableReader& r, const toml::table& t);               // read_beam.cpp
/// The rigidities of table `name` ("beam", "envelope"): a planar scene's EI (EI_y, EI_z refused),
/// a spatial scene's EI_z into EI and EI_y (EI refused, naming both keys). read_beam.cpp.
void read_rigidities(const TableReader& r, const toml::table& t, const std::string& name,
                     double& EI, double& EI_y);
[[nodiscard]] Section read_section(const TableReader& r, const toml::table& t);
void read_axial(TableReader& r, const toml::table& t);              // read_axial.cpp
void read_time(TableReader& r, const toml::table& t);               // read_time.cpp
void read_stability(TableReader& r, const toml::table& t);          // read_stability.cpp
void read_pipe(TableReader& r, const toml::table& t);
void read_tip(TableReader& r, const toml::table& t);                // read_tip.cpp
void read_damping(TableReader& r, const toml::table& t);
/// [envelope] and the [beam] keys length, left_elements it needs (read_envelope.cpp).
void read_envelope(TableReader& r, const toml::table& t, const toml::table& beam);
void read_field(TableReader& r, const toml::table& t);                // read_envelope.cpp
/// [rotation] (read_rotation.cpp): x, y, z each an angle profile; a planar scene takes z only.
void read_rotation(TableReader& r, const toml::table& t);
/// The [[load]] array of tables (read_load.cpp): after [beam], [tip] and [envelope], whose
/// element counts and supports give the node numbering.
void read_loads(TableReader& r, const toml::node& loads);
/// Refuses beam.length and beam.left_elements in a scene without an envelope.
void refuse_nested_keys(const TableReader& r, const toml::table& beam);
void read_initial(TableReader& r, const toml::table& t);
/// t_start, L(t_start) and the rest of Derived that follows from [axial], [time], [stability]
/// (before [tip]: mass_ratio is based on L(t_start)).
void resolve_start(TableReader& r);
/// The tip mass from mass_ratio and the tip-mass ratio (after [tip]).
void resolve_derived(TableReader& r);
/// After the whole scene is read: throws the scene's SceneError (key damping.modal_ratios)
/// when the Rayleigh fit (4.2) of the modal ratios gives some mode of the model a negative
/// ratio at L(t_start), L(time.end) or stability.frozen_L (check_model.cpp).
void check_damping(const Scene& scene);
/// After the whole scene is read: throws the scene's SceneError naming the key when a spatial
/// scene asks for what the spatial model does not form — [[load]] (key load), a field
/// (field.y), a simply-supported envelope (envelope.support), the similarity shape
/// (initial.shape) — so that scene-check refuses what flexb run would (check_model.cpp).
void check_spatial(const Scene& scene);

}  // namespace flexb::scene::detail
