// Problem definition: reading, validating and resolving a scene (interfaces/problem_definition.md).
// The readers of the tables are in read_<table>.cpp, their shared parts in reader.cpp.
#include "problem_definition/scene.hpp"

#include "contracts/contracts.hpp"
#include "problem_definition/reader.hpp"
#include "problem_definition/scene_resolve.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

namespace flexb::scene {

namespace detail {

namespace {

/// A pipe scene: [pipe] and [stability], no table of a beam scene.
void read_pipe_scene(TableReader& r, const toml::table& pipe) {
  for (const char* other : {"beam", "axial", "tip", "damping", "initial", "time", "rotation"}) {
    if (const auto* node = r.root().get(other)) {
      r.fail(other, *node, "a table",
             "no [" + std::string(other) +
                 "] in a pipe scene (a pipe scene is [pipe] and [stability] only)");
    }
  }
  read_pipe(r, pipe);
  if (const toml::table* st = r.table("stability")) {
    read_stability(r, *st);
  }
}

/// A beam scene: [beam] and [axial] required, then the optional tables.
void read_beam_scene(TableReader& r) {
  const toml::table* beam = r.table("beam");
  const toml::table* axial = r.table("axial");
  if (beam == nullptr) {
    r.missing("beam", 0, "a [beam] table (or a [pipe] table for a pipe scene)");
  }
  if (axial == nullptr) {
    r.missing("axial", 0, "an [axial] table: the prescribed length L(t)");
  }
  read_beam(r, *beam);
  read_axial(r, *axial);
  // [time] and [stability] come before [tip]: the instant t_start (and with it L(t_start),
  // the base of mass_ratio) depends on them.
  if (const toml::table* tt = r.table("time")) {
    read_time(r, *tt);
  }
  if (const toml::table* st = r.table("stability")) {
    read_stability(r, *st);
  }
  resolve_start(r);
  if (const toml::table* tp = r.table("tip")) {
    read_tip(r, *tp);
  }
  if (const toml::table* dp = r.table("damping")) {
    read_damping(r, *dp);
  }
  if (const toml::table* en = r.table("envelope")) {
    read_envelope(r, *en, *beam);
  } else {
    refuse_nested_keys(r, *beam);
  }
  if (const toml::table* fi = r.table("field")) {
    read_field(r, *fi);
  }
  if (const toml::table* ro = r.table("rotation")) {
    read_rotation(r, *ro);
  }
  if (const toml::node* ld = r.root().get("load")) {
    read_loads(r, *ld);
  }
  if (const toml::table* in = r.table("initial")) {
    read_initial(r, *in);
  }
  resolve_derived(r);
}

}  // namespace

void read_top_level(TableReader& r) {
  Scene& scene = r.scene();
  r.check_unknown(r.root(), "");
  if (const auto* t = r.root().get("title")) {
    const auto* s = t->as_string();
    if (s == nullptr) {
      r.fail("title", *t, show(*t) + " (" + type_name(*t) + ")", "a string");
    }
    scene.title = s->get();
    scene.lines["title"] = line_of(*t);
  }
  if (const toml::table* pipe = r.table("pipe")) {
    read_pipe_scene(r, *pipe);
  } else {
    read_beam_scene(r);
  }
  scene.effects = effects_of(scene);
  check_spatial(scene);
  check_damping(scene);
}

}  // namespace detail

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
  for (std::string_view k = key;;) {
    if (const auto it = overridden.find(k); it != overridden.end()) {
      return {it->second, 0, std::string(key), std::string(value), std::string(expected)};
    }
    if (lines.contains(k)) {
      break;
    }
    const std::size_t dot = k.rfind('.');
    if (dot == std::string_view::npos) {
      break;
    }
    k = k.substr(0, dot);
  }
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
    case Effect::rigid_body_rotation:
      return "rigid-body-rotation";
    case Effect::envelope:
      return "envelope";
    case Effect::transverse_loads:
      return "transverse-loads";
    case Effect::transverse_field:
      return "transverse-field";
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

struct SceneDocument::Text {
  std::string file;
  std::string text;
};

namespace {

/// Line `line` (1-based) of text; empty past the end.
std::string_view line_of(const std::string_view text, const std::size_t line) {
  std::size_t begin = 0;
  for (std::size_t i = 1; i < line && begin != std::string_view::npos; ++i) {
    begin = text.find('\n', begin);
    begin = begin == std::string_view::npos ? begin : begin + 1;
  }
  if (begin == std::string_view::npos || begin > text.size()) {
    return {};
  }
  return text.substr(begin, text.find('\n', begin) - begin);
}

/// The end of the TOML key written from `from` in s: bare characters, dots, blanks and quoted
/// parts ("…" with backslash escapes, '…' literal).
std::size_t end_of_key(const std::string_view s, std::size_t at) {
  while (at < s.size()) {
    const char c = s[at];
    if (c == '"' || c == '\'') {
      ++at;
      while (at < s.size() && s[at] != c) {
        at += (c == '"' && s[at] == '\\') ? 2 : 1;
      }
      ++at;
    } else if (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' ||
               c == '.' || c == ' ' || c == '\t') {
      ++at;
    } else {
      break;
    }
  }
  return std::min(at, s.size());
}

/// The raw key of the table header on a line, or of the key-value pair whose value starts at
/// `column` (1-based): the pair starts at the line's start or after the last '{' or ',' before
/// the value outside quotes (an inline table). Empty when neither is found.
std::string_view raw_key_at(const std::string_view s, const std::size_t column) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  if (s[first] == '[') {
    const std::size_t from = s.find_first_not_of('[', first);
    return from == std::string_view::npos ? std::string_view{}
                                          : s.substr(from, end_of_key(s, from) - from);
  }
  std::size_t start = first;
  for (std::size_t at = first; at + 1 < column && at < s.size(); ++at) {
    if (s[at] == '"' || s[at] == '\'') {
      at = end_of_key(s, at) - 1;  // past a quoted part (of a key or a value)
    } else if (s[at] == '{' || s[at] == ',') {
      start = at + 1;
    }
  }
  const std::size_t end = end_of_key(s, start);
  return end < s.size() && s[end] == '=' ? s.substr(start, end - start) : std::string_view{};
}

/// The parts of a raw TOML key joined by '.', unquoted ("EI" and 'EI' are EI); toml++ reads
/// it ("<raw> = 0"). Empty when raw is no key.
std::string key_path(const std::string_view raw) {
  try {
    const toml::table t = toml::parse(std::string(raw) + " = 0");
    std::string path;
    for (const toml::table* at = &t; at != nullptr && at->size() == 1;) {
      const toml::table* next = nullptr;
      for (const auto& [key, node] : *at) {  // the one key of this level
        path += (path.empty() ? "" : ".") + std::string(key.str());
        next = node.as_table();
      }
      at = next;
    }
    return path;
  } catch (const toml::parse_error&) {
    return {};
  }
}

/// The description of a parse error. toml++ garbles a quoted key in "cannot redefine existing
/// …" ('"EIEI" ' for "EI" = …): the key is named again as the scene's line writes it.
std::string description_of(const std::string_view text, const toml::parse_error& e) {
  std::string d(e.description());
  const std::size_t redefine = d.find("cannot redefine existing ");
  const std::size_t open = redefine == std::string::npos ? redefine : d.find('\'', redefine);
  const std::size_t close = d.rfind('\'');
  if (open == std::string::npos || close <= open) {
    return d;
  }
  const std::string key = key_path(raw_key_at(line_of(text, e.source().begin.line),
                                              e.source().begin.column));
  return key.empty() ? d : d.substr(0, open) + "'" + key + "'" + d.substr(close + 1);
}

/// The document of a scene text; a SceneError for bad syntax (file:line:column).
toml::table parse_document(const std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw SceneError::syntax(file, static_cast<int>(e.source().begin.line),
                             static_cast<int>(e.source().begin.column), description_of(text, e));
  }
}

}  // namespace

SceneDocument SceneDocument::from_text(const std::string_view text,
                                       const std::string_view source_name) {
  std::string file(source_name);
  if (text.size() > kMaxSceneBytes) {
    throw SceneError(file, 0, "(file)", std::to_string(text.size()) + " bytes",
                     "a scene of at most " + std::to_string(kMaxSceneBytes) + " bytes");
  }
  if (text.find('\0') != std::string_view::npos) {
    throw SceneError(file, 0, "(file)", "binary data (a NUL byte)", "a TOML text file");
  }
  (void)parse_document(text, file);  // syntax errors now, not at the first read
  return SceneDocument(std::make_shared<const Text>(Text{std::move(file), std::string(text)}));
}

SceneDocument SceneDocument::from_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels) {
    throw SceneError(name, 0, "(file)", "a symlink loop (cannot be resolved: " + ec.message() + ")",
                     "a readable scene file");
  }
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
  return from_text(text, name);
}

Scene SceneDocument::read(const std::span<const Override> overrides) const {
  toml::table root = parse_document(text_->text, text_->file);
  for (const Override& o : overrides) {
    detail::apply_override(root, o);
  }
  detail::TableReader reader(text_->file, root);
  detail::read_top_level(reader);
  return reader.scene();
}

struct ParsedScene::Impl {
  std::string file;
  toml::table root;
  std::vector<detail::OverrideUndo> undo;  // empty between reads
};

ParsedScene::ParsedScene(const SceneDocument& document)
    : impl_(std::make_unique<Impl>(
          Impl{document.text_->file, parse_document(document.text_->text, document.text_->file), {}})) {}
ParsedScene::~ParsedScene() = default;
ParsedScene::ParsedScene(ParsedScene&&) noexcept = default;
ParsedScene& ParsedScene::operator=(ParsedScene&&) noexcept = default;

Scene ParsedScene::read(const std::span<const Override> overrides) {
  Impl& m = *impl_;
  FLEXB_ASSERT(m.undo.empty());
  struct Restore {
    explicit Restore(std::vector<detail::OverrideUndo>& u) : undo(u) {}
    std::vector<detail::OverrideUndo>& undo;
    ~Restore() { detail::undo_overrides(undo); }
    Restore(const Restore&) = delete;
    Restore& operator=(const Restore&) = delete;
    Restore(Restore&&) = delete;
    Restore& operator=(Restore&&) = delete;
  } const restore(m.undo);
  for (const Override& o : overrides) {
    detail::apply_override(m.root, o, &m.undo);
  }
  detail::TableReader reader(m.file, m.root);
  detail::read_top_level(reader);
  return reader.scene();
}

const std::string& SceneDocument::file() const noexcept { return text_->file; }

Scene read_scene(const std::string_view text, const std::string_view source_name) {
  return SceneDocument::from_text(text, source_name).read();
}

Scene read_scene_file(const std::filesystem::path& path) {
  return SceneDocument::from_file(path).read();
}

Scene read_scene_file(const std::filesystem::path& path, const std::span<const Override> overrides) {
  return SceneDocument::from_file(path).read(overrides);
}

void require_beam_scene(const Scene& scene, const std::string_view command,
                        const bool needs_time) {
  const std::string name(command);
  if (scene.is_pipe()) {
    throw scene.error("pipe", "a table",
                      std::string("a beam scene ([beam], [axial]") + (needs_time ? " and [time]" : "") +
                          "): " + name + " does not treat pipes");
  }
  if (needs_time && !scene.time) {
    throw scene.error("time", "(missing)",
                      "a [time] table with at least time.end: " + name +
                          " integrates over [time.start, time.end]");
  }
}

void require_planar_scene(const Scene& scene, const std::string_view command) {
  if (scene.is_spatial()) {
    throw scene.error("beam.model", "\"spatial\"",
                      "\"planar\": " + std::string(command) +
                          " treats the planar beam only (flexb run, modes, stability and "
                          "scene-check take a spatial scene)");
  }
}

const char* to_string(const Profile p) { return detail::kProfiles.name(p).data(); }
const char* to_string(const Cause c) { return detail::kCauses.name(c).data(); }
const char* to_string(const Support s) { return detail::kSupports.name(s).data(); }
const char* to_string(const TipEnd e) { return detail::kTipEnds.name(e).data(); }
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
const char* to_string(const StepControl s) { return detail::kSteps.name(s).data(); }
const char* to_string(const Method m) { return detail::kMethods.name(m).data(); }
const char* to_string(const Direction d) { return detail::kDirections.name(d).data(); }
const char* to_string(const PipeSupports s) { return detail::kPipeSupports.name(s).data(); }
const char* to_string(const SectionShape s) { return detail::kShapesOfSection.name(s).data(); }
const char* to_string(const RotationProfile p) { return detail::kRotationProfiles.name(p).data(); }
const char* to_string(const BeamModel m) { return detail::kBeamModels.name(m).data(); }

}  // namespace flexb::scene
