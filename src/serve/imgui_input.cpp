#include "serve/imgui_input.hpp"

#include <imgui.h>

namespace rbcx::serve {

void map_keys() {
  ImGuiIO& io = ImGui::GetIO();
  const std::pair<ImGuiKey_, Key> map[] = {
      {ImGuiKey_Tab, Key::tab},     {ImGuiKey_LeftArrow, Key::left}, {ImGuiKey_RightArrow, Key::right},
      {ImGuiKey_UpArrow, Key::up},  {ImGuiKey_DownArrow, Key::down}, {ImGuiKey_Home, Key::home},
      {ImGuiKey_End, Key::end},     {ImGuiKey_Delete, Key::del},     {ImGuiKey_Backspace, Key::backspace},
      {ImGuiKey_Enter, Key::enter}, {ImGuiKey_Escape, Key::escape},  {ImGuiKey_A, Key::a},
      {ImGuiKey_C, Key::c},         {ImGuiKey_V, Key::v},            {ImGuiKey_X, Key::x},
      {ImGuiKey_Z, Key::z}};
  for (const auto& [imgui_key, key] : map) io.KeyMap[imgui_key] = static_cast<int>(key);
}

void feed(const InputEvent& e) {
  ImGuiIO& io = ImGui::GetIO();
  switch (e.kind) {
    case InputEvent::Kind::move: io.MousePos = ImVec2(e.x, e.y); break;
    case InputEvent::Kind::down:
    case InputEvent::Kind::up:
      io.MousePos = ImVec2(e.x, e.y);
      io.MouseDown[e.button] = e.kind == InputEvent::Kind::down;
      break;
    // The browser's positive deltaY scrolls down; ImGui's positive wheel scrolls up.
    case InputEvent::Kind::wheel: io.MouseWheel -= e.wheel; break;
    case InputEvent::Kind::key:
      if (e.key == Key::ctrl)
        io.KeyCtrl = e.pressed;
      else if (e.key == Key::shift)
        io.KeyShift = e.pressed;
      else if (e.key == Key::alt)
        io.KeyAlt = e.pressed;
      else
        io.KeysDown[static_cast<int>(e.key)] = e.pressed;
      break;
    case InputEvent::Kind::text: io.AddInputCharactersUTF8(e.text.c_str()); break;
  }
}

bool needs_own_frame(const InputEvent& e) {
  return e.kind == InputEvent::Kind::down || e.kind == InputEvent::Kind::up || e.kind == InputEvent::Kind::key ||
         e.kind == InputEvent::Kind::text;
}

}  // namespace rbcx::serve
