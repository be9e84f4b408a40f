#pragma once
// Browser input into Dear ImGui 1.86's IO (mouse position and buttons, wheel, the key map and
// typed text), so the panel drawn into the frames is the real user interface. Call with the
// renderer's ImGui context current.
#include "serve/protocol.hpp"

namespace rbcx::serve {

// Maps ImGui's named keys to the protocol's key indices (once per context).
void map_keys();
// Applies one event to ImGui's IO.
void feed(const InputEvent& e);
// Whether ImGui must run a frame after this event before the next one is fed: a press and its
// release in one frame would be lost (1.86 has no input queue).
bool needs_own_frame(const InputEvent& e);

}  // namespace rbcx::serve
