// Live frames paste the panel's kept pixels instead of drawing its widgets (ui/kept_panel.hpp):
// a pasted panel must be the drawn one pixel for pixel, and it must be redrawn when it changes.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>

#include "../run/tiny_scene.hpp"
#include "render/renderer.hpp"
#include "run/session.hpp"
#include "ui/kept_panel.hpp"
#include "ui/panel.hpp"
#include "ui/panel_window.hpp"
#include "view/views.hpp"

using namespace rbcx;

namespace {
// The first frame of a paused live session, as `rbcx serve` gets it.
run::Frame first_frame(const std::string& scene) {
  run::SessionOptions so;
  so.start_paused = true;
  so.open_ended = true;
  so.lossless = false;
  run::Session s(scene, {}, so);
  s.start();
  run::Frame f;
  EXPECT_TRUE(s.next(f));
  s.stop();
  return f;
}
}  // namespace

TEST(KeptPanel, APastedPanelIsTheDrawnOnePixelForPixel) {
  const fixtures::ScratchDir scratch("rbcx_kept_panel");
  const run::Frame live = first_frame(fixtures::write_tiny_scene(scratch.path()));
  ASSERT_TRUE(live.scene);
  const int W = 640, H = 360;
  ui::PanelView pv;
  pv.interactive = true;
  ui::PanelActions shown;
  const std::function<void()> widgets = [&] { shown = ui::draw_panel(live, pv, W, H); };
  view::Frame frame =
      ui::view_in_frame(live.snapshot, {}, "3d", W - static_cast<int>(ui::panel_column_width(pv.width_fraction, W)), W, H);

  render::Renderer r(render::RendererOptions{1});
  render::Image drawn, bare;
  r.render_into(frame, drawn, widgets);
  r.render_into(frame, bare);
  ASSERT_NE(drawn.rgba, bare.rgba) << "the panel must show in the frame for this test to mean anything";
  ui::KeptPanel kept(0.2);
  const auto t0 = ui::KeptPanel::clock::now();
  kept.keep(drawn, shown.window, t0);
  kept.paste(bare);
  EXPECT_EQ(drawn.rgba, bare.rgba);

  // Redrawn on a change, when stale, or for another frame size; kept otherwise.
  EXPECT_FALSE(kept.due(false, W, H, t0 + std::chrono::milliseconds(100)));
  EXPECT_TRUE(kept.due(true, W, H, t0 + std::chrono::milliseconds(100)));
  EXPECT_TRUE(kept.due(false, W, H, t0 + std::chrono::milliseconds(200)));
  EXPECT_TRUE(kept.due(false, W + 2, H, t0));
  // A frame of another size is left as it was drawn.
  render::Image other;
  frame.width = W / 2;
  r.render_into(frame, other);
  const auto before = other.rgba;
  kept.paste(other);
  EXPECT_EQ(other.rgba, before);
  kept.forget();
  EXPECT_TRUE(kept.due(false, W, H, t0));
}
