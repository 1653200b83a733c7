// libFuzzer target of the scene reader (tools/check stage 5). Any byte string must either give a
// validated Scene or a SceneError; anything else (a crash, another exception, a hang, a leak,
// undefined behaviour) is a finding. The resolved TOML of an accepted scene must read back.
#include "problem_definition/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): bytes as text
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<flexb::scene::Scene> scene;
  try {
    scene = flexb::scene::read_scene(text, "fuzz.toml");
  } catch (const flexb::scene::SceneError&) {
    return 0;  // refused with a message: the expected outcome for most inputs
  }
  // An accepted scene's resolved TOML must read back (a SceneError here escapes: a finding)
  // and describe the same model.
  const flexb::scene::Scene again =
      flexb::scene::read_scene(flexb::scene::resolved_toml(*scene), "resolved.toml");
  if (again.effects != scene->effects) {
    std::abort();
  }
  return 0;
}
