// libFuzzer target: any bytes as a scene file. A scene either parses or fails with a SceneError
// naming the key; a parsed scene gives a setup, its warnings and TOML that parses back to the
// same scene (results files store it, and `rbcx run --resume` reads it again). Anything else (a
// crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene.hpp"
#include "scene/validity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rbcx::scene::Scene s;
  try {
    s = rbcx::scene::parse(text, "fuzz.toml");
  } catch (const rbcx::scene::SceneError&) {
    return 0;
  }
  (void)rbcx::scene::run_setup(s);
  (void)rbcx::scene::warnings(s);
  const rbcx::scene::Scene back = rbcx::scene::parse(rbcx::scene::to_toml(s), "round-trip");
  if (back.G != s.G || back.Re != s.Re || back.mesh_level != s.mesh_level || back.resolution != s.resolution ||
      back.effects != s.effects)
    __builtin_trap();
  return 0;
}
