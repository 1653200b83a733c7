// Module: problem definition (behaviour-hiding; see module-guide/MG.md and
// interfaces/problem_definition.md). Secret: the format of a scene file — which TOML keys
// exist, their defaults, their valid ranges and how the derived quantities and the effect set
// follow from them.
//
// A scene is read and validated completely before any analysis starts. Every error is a
// SceneError naming the file, the line, the key, the offending value and what was expected.
// The keys are documented in docs/scenes.md (the user-facing contract, SRS Sec. 3.4); the keys
// added to the original ones are listed in interfaces/problem_definition.md.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flexb::scene {

/// Bad input in a scene file. what() reads
///   "<file>:<line>: <key> = <value>; expected <expected>"
/// (no ":<line>" when the error concerns the whole file, line() == 0).
class SceneError : public std::runtime_error {
public:
  SceneError(std::string file, int line, std::string key, std::string value,
             std::string expected);
  /// A TOML syntax error: what() reads "<file>:<line>:<column>: TOML syntax error: <what>";
  /// key() is "(syntax)", value() "column <column>", expected() "valid TOML: <what>".
  [[nodiscard]] static SceneError syntax(std::string file, int line, int column,
                                         std::string_view description);

  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] int line() const noexcept { return line_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  [[nodiscard]] const std::string& expected() const noexcept { return expected_; }

private:
  SceneError(const std::string& message, std::string file, int line, std::string key,
             std::string value, std::string expected);
  std::string file_;
  int line_;
  std::string key_;
  std::string value_;
  std::string expected_;
};

// ---- [beam] -------------------------------------------------------------------------------

enum class SectionShape { rectangle, circle, hollow_circle, hollow_rectangle };

/// A cross section, SI (m). Only the members of its shape are meaningful:
/// rectangle: width (b), thickness (h, in the bending plane); circle: diameter;
/// hollow_circle: diameter, inner_diameter; hollow_rectangle: width, height (in the bending
/// plane), wall.
struct Section {
  SectionShape shape = SectionShape::rectangle;
  double width = 0.0;
  double thickness = 0.0;
  double height = 0.0;
  double diameter = 0.0;
  double inner_diameter = 0.0;
  double wall = 0.0;
};

/// How ρA and EI were given.
enum class BeamSource { direct, material_and_section };

/// beam.model: the planar beam (Chs. 2–5, deflection y) or the spatial beam of Ch. 6 (the 8-DOF
/// element (6.6), deflections y and z).
enum class BeamModel { planar, spatial };

struct Beam {
  BeamSource source = BeamSource::direct;
  BeamModel model = BeamModel::planar;
  double rho_A = 0.0;    ///< ρA, kg/m (resolved)
  /// EI, N·m² (resolved): the rigidity of bending in the x–y plane (deflection y). A spatial
  /// beam's EI_z (beam.EI_z; from a section E·I_z, width along y).
  double EI = 0.0;
  /// Spatial only (0 otherwise): EI_y, N·m², bending in the x–z plane (deflection z; beam.EI_y,
  /// from a section E·I_y, thickness along z).
  double EI_y = 0.0;
  int elements = 0;      ///< n ≥ 1, variable-domain elements on the protruding part
  // Only for source == material_and_section:
  std::string material;  ///< "aluminium", "steel" or "custom" (E and density given)
  double E = 0.0;        ///< Young's modulus, Pa
  double density = 0.0;  ///< kg/m³
  Section section;
  double area = 0.0;     ///< A, m²
  double second_moment = 0.0;  ///< I, m⁴ (about the axis normal to the bending plane; spatial: I_z)
  double second_moment_y = 0.0;  ///< I_y, m⁴ (spatial with a section only; 0 otherwise)
  double length = 0.0;   ///< L_B, m: total length (simply-supported envelope only; 0 otherwise)
  int left_elements = 0; ///< elements of the retracting left part (simply supported; else 0)
};

// ---- [envelope], [field] (Secs. 4.3, 5.2.3) ---------------------------------------------------

enum class EnvelopeSupport { cantilever, simply_supported };

/// The flexible envelope the beam passes through. `elements` counts the envelope's and the
/// nested part's elements (they share nodes); beam.elements then counts the extruding part's.
struct Envelope {
  EnvelopeSupport support = EnvelopeSupport::cantilever;
  double length = 0.0;  ///< L_E, m
  double rho_A = 0.0;   ///< kg/m
  double EI = 0.0;      ///< N·m² (spatial: EI_z, bending in x–y, envelope.EI_z)
  double EI_y = 0.0;    ///< N·m², spatial only (envelope.EI_y, bending in x–z); 0 otherwise
  int elements = 4;
};

// ---- [rotation] (Ch. 6) ---------------------------------------------------------------------

/// The profile of one prescribed angle of the wall frame (docs/scenes.md [rotation]).
enum class RotationProfile {
  constant,     ///< θ = θ0 + ω t (Sec. 6.7.2: ω_z = 2.6 rad/s)
  link,         ///< the link manoeuvre (6.62), Sec. 6.7.1
  smooth_ramp,  ///< (6.65); with hold: (6.68), (6.69)
  linear,       ///< θ = rate t up to `until`, then held (6.67)
  spin_up,      ///< θ̇ from 0 to omega over tau, omega after (Kane, Ryan & Banerjee 1987)
};

/// One axis's angle θ(t). Only the members of the profile are meaningful; the others stay 0.
struct RotationAxis {
  RotationProfile profile = RotationProfile::constant;
  double omega = 0.0;   ///< rad/s (constant; spin-up: the final rate)
  double theta0 = 0.0;  ///< rad (constant, link: Θ0 the final angle, smooth-ramp)
  double d = 0.0;       ///< rad, total change of the smooth ramp
  double tau = 0.0;     ///< s (link, smooth-ramp, spin-up)
  bool hold = false;    ///< smooth ramp: θ stays at θ0 + d after t = tau
  double rate = 0.0;    ///< rad/s (linear)
  double until = 0.0;   ///< s (linear)
};

/// The prescribed rotation of the wall frame about its axes (a planar scene: z only; a spatial
/// scene any of them, zyx order about the root, Sec. 6.2).
struct Rotation {
  std::optional<RotationAxis> x;
  std::optional<RotationAxis> y;
  std::optional<RotationAxis> z;
};

// ---- [[load]] (Sec. 4.3) -----------------------------------------------------------------------

enum class LoadOn { beam, envelope };

/// A transverse nodal force (direction y) at one node, constant or piecewise linear in time.
struct Load {
  LoadOn on = LoadOn::beam;
  int node = 0;               ///< the model's node index (resolved from load.node)
  std::string node_text;      ///< load.node as given ("tip", "left-tip", "root" or the integer)
  std::vector<double> time;   ///< s, strictly ascending; empty: a constant force
  std::vector<double> force;  ///< N: one value (constant) or one per time (held outside)
  /// Whether every force value is zero (then the load is no effect: SRS Sec. 4.4).
  [[nodiscard]] bool is_zero() const noexcept {
    return std::ranges::all_of(force, [](const double f) { return f == 0.0; });
  }
};

// ---- [axial] ------------------------------------------------------------------------------

enum class Profile { polynomial, smooth_ramp, parabolic, perturbed };
enum class Cause { root_force, acceleration_field };

/// The prescribed protruding length L(t) (docs/scenes.md [axial]). Only the members of the profile
/// are meaningful; the others stay 0.
struct Axial {
  Profile profile = Profile::polynomial;
  double L0 = 0.0;       ///< m (polynomial, smooth-ramp, perturbed)
  double v = 0.0;        ///< m/s (polynomial, perturbed)
  double a = 0.0;        ///< m/s² (polynomial)
  double c = 0.0;        ///< m, total extension of the smooth ramp
  double tau = 0.0;      ///< s, duration of the smooth ramp
  bool hold = false;     ///< smooth ramp: L stays at L0 + c after t = tau
  double eta = 0.0;      ///< m/√s (parabolic)
  double epsilon = 0.0;  ///< perturbation amplitude ε (perturbed), dimensionless
  double omega = 0.0;    ///< perturbation frequency ω, rad/s (perturbed)
  Cause cause = Cause::root_force;
  bool quasi_static = false;  ///< L from the profile, L̇ = L̈ = 0 in the equations (Sec. 6.7.2)
};

// ---- [tip], [damping], [initial], [time], [stability], [pipe] ---------------------------

enum class Support { free, pinned, clamped };

/// The free end that carries the tip mass: the extruding tip, or the retracting left tip of a
/// beam nested in a simply-supported envelope (Sec. 4.3, Fig. 4.20).
enum class TipEnd { extruding, left };

struct Tip {
  Support support = Support::free;
  TipEnd at = TipEnd::extruding;      ///< tip.at: "tip" or "left-tip"
  double mass = 0.0;                  ///< m̂, kg (resolved from mass_ratio when given)
  /// When given: m̂ = mass_ratio · ρA · (the protruding length of that end at t_start): L for
  /// the extruding tip, L_B − L − L_E for the left tip (Sec. 4.3).
  std::optional<double> mass_ratio;
};

enum class DampingModel { none, modal_ratios, yuh_young };

struct Damping {
  DampingModel model = DampingModel::none;
  double xi1 = 0.0;  ///< ξ1 (modal_ratios), 0 ≤ ξ1 < 1
  double xi2 = 0.0;  ///< ξ2 (modal_ratios), 0 ≤ ξ2 < 1
};

enum class InitialShape { tip_deflection, similarity_1 };

struct Initial {
  InitialShape shape = InitialShape::tip_deflection;
  double tip_deflection = 0.0;  ///< m; 0 (the default) starts at rest, undeflected
  double tip_deflection_z = 0.0;  ///< m, spatial only: the tip's z in the same static shape
};

/// time.step: the thesis's jerk rule ("adaptive"), a fixed step ("constant"), or local-error
/// control with step rejection ("error", key added to the original ones).
enum class StepControl { adaptive, constant, error };
/// time.method (key added to the original ones): Newmark (1/4, 1/2), generalised-α, Radau IIA,
/// or "auto": the integration chooses the method for a tip-error target (time.tolerance, m).
enum class Method { newmark, generalized_alpha, radau_iia, automatic };

struct Time {
  double start = 0.0;            ///< s (key added to the original ones; required > 0 for parabolic)
  double end = 0.0;              ///< s, > start
  StepControl step = StepControl::adaptive;
  double dt = 1.0e-6;            ///< s, initial (adaptive, error) or fixed (constant) step
  double jerk_critical = 1.0e-5; ///< J_cr (App. C, Eqs. 46–50)
  double output_interval = 0.0;  ///< s; 0: a history row every step
  // Keys added to the original ones (interfaces/problem_definition.md):
  Method method = Method::newmark;
  double rho_inf = 0.8;          ///< ρ∞ of generalised-α, [0, 1] (only with that method)
  double tolerance = 1.0e-4;     ///< relative local-error tolerance (only with step = "error");
                                 ///< with method = "auto" the tip-error target, m
  double dt_floor = 0.0;         ///< s; a step below it is a step collapse; 0: 1e-12 (end − start)
  long max_steps = 10'000'000;   ///< step attempts allowed (budget), ≥ 1
  long max_rows = 10'000;        ///< with output_interval = 0: rows at most one per span/max_rows
                                 ///< (≤ max_rows + 2 rows); 0: a row every step
  double max_wall_seconds = 0.0; ///< s of wall-clock time allowed; 0: no limit
  double max_growth = 0.0;       ///< bound on max‖Y‖∞/‖Y(t_0)‖∞; 0: no bound (growth is physics)
};

enum class Direction { extrusion, retraction };

struct Stability {
  double U_max = 0.0;  ///< upper end of the sweep of U (from 0)
  Direction direction = Direction::extrusion;
  double frozen_L = 0.0;  ///< m (beam scenes; 0 for pipe scenes)
};

enum class PipeSupports { pinned_pinned, clamped_clamped, clamped_free };

struct Pipe {
  PipeSupports supports = PipeSupports::pinned_pinned;
  double beta = 0.0;  ///< β = M/(M+m), 0 ≤ β < 1
  int elements = 0;
};

// ---- effects ------------------------------------------------------------------------------

/// The effects (SRS Sec. 4.4) that a scene can call for (this round: planar beam,
/// pipe). The model is built from this set and nothing else.
enum class Effect : std::uint8_t {
  axial_motion,       ///< m, k, k1, c2, ṁ, ċ2 (always, for a beam scene; quasi-static: L̇ = L̈ = 0)
  root_force_k2,      ///< k2: axial motion driven by a root force with L̈ ≢ 0
  tip_mass,           ///< m(3,3) of the tip element and the tip-mass part of k2; m̂ > 0
  tip_support,        ///< pinned or clamped tip: constraints at the tip node
  physical_damping,   ///< C_p = α_c M + β_c K (modal ratios not both 0, or Yuh–Young)
  fluid_flow,         ///< pipe conveying fluid
  rigid_body_rotation,  ///< the rotation terms of Ch. 6 about Z (a [rotation] whose θ_Z moves)
  envelope,             ///< a flexible envelope beam: its regions, shared nodes and supports
  transverse_loads,     ///< [[load]] nodal forces in F (a load of zero force is none)
  transverse_field,     ///< [field] a_Y ≠ 0: ρA a_Y ∫Nᵀ dx and m̂ a_Y in F
};

inline constexpr int kEffectCount = 10;

/// The name of an effect as summary.json and scene-check print it ("root-force-k2", …).
[[nodiscard]] const char* to_string(Effect effect);

class EffectSet {
public:
  EffectSet() = default;
  [[nodiscard]] bool has(const Effect e) const noexcept {
    return (bits_ & (1U << static_cast<unsigned>(e))) != 0U;
  }
  void insert(const Effect e) noexcept { bits_ |= (1U << static_cast<unsigned>(e)); }
  /// Names in the declaration order of Effect.
  [[nodiscard]] std::vector<std::string> names() const;
  [[nodiscard]] bool operator==(const EffectSet&) const = default;

private:
  unsigned bits_ = 0U;
};

// ---- the scene ----------------------------------------------------------------------------

/// Quantities derived from the scene (all at t = time.start, 0 without [time]).
struct Derived {
  double t_start = 0.0;   ///< s
  double L = 0.0;         ///< L(t_start), m
  double L_dot = 0.0;     ///< L̇(t_start), m/s
  double L_ddot = 0.0;    ///< L̈(t_start), m/s²
  /// U = L L̇ √(ρA/EI) at t_start (Eq. 5.12 with v = L̇; for L = η√t: U = (η²/2)√(ρA/EI)).
  double U = 0.0;
  double tip_mass = 0.0;  ///< m̂, kg
  double tip_mass_ratio = 0.0;  ///< m̂ / (ρA ℓ), ℓ the protruding length of tip.at (Tip)
  double element_length = 0.0;  ///< l = L/n at t_start, m
};

/// A validated scene: a record (value type). Beam scenes have beam and axial; pipe scenes have
/// pipe (and stability) only.
struct Scene {
  std::string file;   ///< the name errors use (path as given)
  std::string title;
  std::optional<Beam> beam;
  std::optional<Axial> axial;
  Tip tip;
  Damping damping;
  Initial initial;
  std::optional<Time> time;
  std::optional<Stability> stability;
  std::optional<Pipe> pipe;
  std::optional<Envelope> envelope;
  double field_y = 0.0;  ///< [field] y: a_Y, m/s², acting as gravity (0: no field)
  std::optional<Rotation> rotation;  ///< [rotation]: the wall frame's prescribed rotation
  std::vector<Load> loads;  ///< [[load]] tables, in file order
  Derived derived;
  EffectSet effects;
  /// Line of every key and table read ("axial.L0" → 12; "axial" → the table's header line;
  /// 0 for a key given by an override).
  std::map<std::string, int, std::less<>> lines;
  /// The keys given by an override, with the override's text ("axial.v" → "--set axial.v=0.2").
  std::map<std::string, std::string, std::less<>> overridden;

  [[nodiscard]] bool is_pipe() const noexcept { return pipe.has_value(); }
  /// A beam scene of beam.model = "spatial" (Ch. 6).
  [[nodiscard]] bool is_spatial() const noexcept {
    return beam.has_value() && beam->model == BeamModel::spatial;
  }
  /// The line of key, or of the nearest enclosing table that has one, 0 if none.
  [[nodiscard]] int line_of(std::string_view key) const;
  /// A SceneError about key: its file and line from `lines`, or, for a key (or the nearest
  /// enclosing table) given by an override, the override's text as the source and no line.
  [[nodiscard]] SceneError error(std::string_view key, std::string_view value,
                                 std::string_view expected) const;
};

/// Largest accepted scene file, bytes. A scene is a few hundred bytes; 1 MiB leaves room for
/// comments and refuses generated garbage before parsing it.
inline constexpr std::uintmax_t kMaxSceneBytes = 1U << 20U;
/// Largest accepted element count. The analyses use dense matrices: the first-order stability
/// matrix D of n elements is 4n × 4n, i.e. 128 MB at n = 1000, and its dense eigen-solve takes
/// minutes; the thesis never uses more than 20 elements.
inline constexpr int kMaxElements = 1000;

/// Reads, validates and resolves the scene in the file at path. Throws SceneError.
[[nodiscard]] Scene read_scene_file(const std::filesystem::path& path);

// ---- overrides --------------------------------------------------------------------------

/// One override of a scene key, as `--set key=value` gives it: key a dotted path ("axial.v",
/// "beam.section.width", "title"), value a TOML value as text ("0.2", "\"parabolic\"",
/// "[0.01, 0.02]", "{ shape = \"circle\", diameter = 0.01 }"); a bare word (letters, digits,
/// '-', '_', not true/false/inf/nan) is taken as a string ("parabolic").
struct Override {
  std::string key;
  std::string value;
};

/// "key=value" (the text after --set) → Override. Throws SceneError (source "--set <text>")
/// when there is no '=' or the key is empty or has an empty part.
[[nodiscard]] Override parse_override(std::string_view text);

/// The SI unit of a scene key "table.key" ("beam.EI" → "N m²", "rotation.z.omega" → "rad/s"),
/// as the scene reference docs/scenes.md states it; "—" for a dimensionless or non-numeric key
/// (and for a string that is no key). Used to label plots of swept keys.
[[nodiscard]] std::string_view unit_of(std::string_view key);

/// The name an override's errors give as their source: "--set <key>=<value>".
[[nodiscard]] std::string override_source(const Override& o);

/// A scene file checked and parsed once (size, binary data, TOML syntax), read any number of
/// times with different overrides (a parameter sweep). A value; copies share the text.
class SceneDocument {
public:
  /// Throws SceneError (file missing, not a regular file, too large, binary, bad syntax).
  [[nodiscard]] static SceneDocument from_file(const std::filesystem::path& path);
  /// source_name is the file name errors use. Throws SceneError.
  [[nodiscard]] static SceneDocument from_text(std::string_view text, std::string_view source_name);

  /// The scene with each override applied in order (a later one wins; a missing table or key
  /// is added, an existing one replaced), then validated exactly as a file: an error in an
  /// overridden value names the override (`--set key=value: key = value; expected …`).
  /// Throws SceneError.
  [[nodiscard]] Scene read(std::span<const Override> overrides = {}) const;
  [[nodiscard]] const std::string& file() const noexcept;

private:
  friend class ParsedScene;
  struct Text;
  explicit SceneDocument(std::shared_ptr<const Text> text) : text_(std::move(text)) {}
  std::shared_ptr<const Text> text_;
};

/// A SceneDocument parsed once for repeated reads by one thread (a sweep's points): each read
/// applies its overrides to the parsed document in place, validates, and takes the overrides
/// back (the replaced nodes are moved aside and back, so every line number an error names is
/// the file's, as with SceneDocument::read). read gives what SceneDocument::read gives for the
/// same overrides, without parsing the text again. Move-only; not for concurrent use (one per
/// thread).
class ParsedScene {
public:
  explicit ParsedScene(const SceneDocument& document);
  ~ParsedScene();
  ParsedScene(const ParsedScene&) = delete;
  ParsedScene& operator=(const ParsedScene&) = delete;
  ParsedScene(ParsedScene&& other) noexcept;
  ParsedScene& operator=(ParsedScene&& other) noexcept;

  /// As SceneDocument::read(overrides). Throws SceneError; the document is restored either way.
  [[nodiscard]] Scene read(std::span<const Override> overrides = {});

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// read_scene_file with overrides: SceneDocument::from_file(path).read(overrides).
[[nodiscard]] Scene read_scene_file(const std::filesystem::path& path,
                                    std::span<const Override> overrides);

/// Reads, validates and resolves a scene from text; source_name is the file name errors use.
/// Throws SceneError.
[[nodiscard]] Scene read_scene(std::string_view text, std::string_view source_name);

/// The check every command that integrates a beam shares: throws the scene's SceneError unless
/// it is a beam scene (key "pipe") and, when needs_time, it has a [time] table (key "time").
/// command names the command in the message ("flexb run").
void require_beam_scene(const Scene& scene, std::string_view command, bool needs_time);

/// The check of the commands that treat the planar beam only: throws the scene's SceneError
/// (key beam.model) when the scene is spatial; command names the command ("flexb modes").
void require_planar_scene(const Scene& scene, std::string_view command);

/// The resolved scene as TOML: every default filled in; the derived quantities and the effects
/// as comments. Reading the result again gives an equal scene (up to `lines` and `file`).
[[nodiscard]] std::string resolved_toml(const Scene& scene);

[[nodiscard]] const char* to_string(Profile p);
[[nodiscard]] const char* to_string(Cause c);
[[nodiscard]] const char* to_string(Support s);
[[nodiscard]] const char* to_string(TipEnd e);
[[nodiscard]] const char* to_string(DampingModel m);
[[nodiscard]] const char* to_string(StepControl s);
[[nodiscard]] const char* to_string(Method m);
[[nodiscard]] const char* to_string(Direction d);
[[nodiscard]] const char* to_string(PipeSupports s);
[[nodiscard]] const char* to_string(SectionShape s);
[[nodiscard]] const char* to_string(RotationProfile p);
[[nodiscard]] const char* to_string(BeamModel m);

}  // namespace flexb::scene
