// libFuzzer: the parser of what browsers send `rbcx serve` (serve/protocol.cpp). Any bytes
// must give an event within the frame or a refusal with a reason; never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "serve/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view msg(reinterpret_cast<const char*>(data), size);
  std::string why;
  const auto e = rbcx::serve::parse_message(msg, 1280, 720, &why);
  if (!e && why.empty()) std::abort();
  if (e && (e->x < -64 || e->x > 1344 || e->y < -64 || e->y > 784)) std::abort();
  if (e && e->kind == rbcx::serve::InputEvent::Kind::down && (e->button < 0 || e->button > 2)) std::abort();
  return 0;
}
