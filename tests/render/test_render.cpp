// The GL layer, by its pixels: shaders compile, a known mesh covers what its CPU projection
// covers, the marker shows where it projects, a sphere's profile is a circle of the right size,
// a curve passes where the axes say, and frames are reproducible.
#include <gtest/gtest.h>

#include <cmath>

#include "membrane/shapes.hpp"
#include "render/gl_program.hpp"
#include "render/renderer.hpp"
#include "render/shader_sources.hpp"
#include "view/views.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

using namespace rbcx;

namespace {
view::Snapshot sphere(int level, double radius) {
  membrane::CellSpec c;
  c.shape = membrane::Shape::sphere;
  c.level = level;
  c.radius = radius;
  c.theta0_deg = 0;  // the marker at (R, 0, 0)
  const membrane::Cell cell = membrane::make_cell(c);
  view::Snapshot s;
  s.positions = cell.mesh.nodes;
  s.reference = cell.mesh.nodes;
  s.triangles = cell.mesh.triangles;
  s.marker = cell.marker;
  return s;
}
bool is_background(const std::uint8_t* p) { return p[0] > 250 && p[1] > 250 && p[2] > 250; }
// Twice the signed area of the triangle (a, b, c) in pixels.
double edge(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}
// The CPU's answer: pixel centres inside any projected triangle.
std::vector<char> cpu_cover(const view::Snapshot& s, const view::Camera& cam, int width, int height) {
  std::vector<char> cover(static_cast<std::size_t>(width) * height, 0);
  for (const auto& t : s.triangles) {
    Eigen::Vector2d q[3];
    for (int k = 0; k < 3; ++k)
      q[k] = view::project(cam, s.positions.col(t[k]).cast<float>(), float(width), float(height)).head<2>().cast<double>();
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].x(), q[1].x(), q[2].x()}))));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({q[0].x(), q[1].x(), q[2].x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].y(), q[1].y(), q[2].y()}))));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({q[0].y(), q[1].y(), q[2].y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d c(x + 0.5, y + 0.5);
        const double e0 = edge(q[0], q[1], c), e1 = edge(q[1], q[2], c), e2 = edge(q[2], q[0], c);
        if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0)) cover[static_cast<std::size_t>(y) * width + x] = 1;
      }
  }
  return cover;
}
// A 480 x 360 view of the membrane alone: no flow, no caption.
view::ViewOptions bare_view() {
  view::ViewOptions o;
  o.width = 480;
  o.height = 360;
  o.flow = view::Flow::off;
  o.caption = false;
  return o;
}
render::Renderer& renderer() {
  static render::Renderer r;
  return r;
}
}  // namespace

TEST(Shaders, EveryShaderCompilesAndLinks) {
  renderer();  // a current context
  for (const render::ProgramSpec& p : render::program_specs()) {
    unsigned id = 0;
    EXPECT_NO_THROW(id = render::build_program(p.name)) << p.name;
    glDeleteProgram(id);
  }
  // Every file in shaders/ belongs to a program.
  for (const render::ShaderFile& f : render::shader_files()) {
    bool used = false;
    for (const render::ProgramSpec& p : render::program_specs())
      for (const char* n : p.files) used = used || std::string(n) == f.name;
    EXPECT_TRUE(used) << f.name << " is embedded but no program uses it";
  }
  EXPECT_THROW(render::build_program("no_such_program"), std::runtime_error);
}

TEST(Render3d, SilhouetteCoversTheCpuProjection) {
  const view::Snapshot s = sphere(3, 1.0);
  view::ViewOptions o = bare_view();
  view::Frame f = view::view_3d(s, o);
  f.panels[0].scene.lines.clear();  // only the membrane (and the marker on it)
  const render::Image img = renderer().render(f);
  const std::vector<char> cover = cpu_cover(s, f.panels[0].scene.camera, o.width, o.height);
  long gl = 0, cpu = 0;
  int gx0 = o.width, gx1 = -1, gy0 = o.height, gy1 = -1, cx0 = o.width, cx1 = -1, cy0 = o.height, cy1 = -1;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      if (!is_background(img.pixel(x, y))) {
        ++gl;
        gx0 = std::min(gx0, x), gx1 = std::max(gx1, x), gy0 = std::min(gy0, y), gy1 = std::max(gy1, y);
      }
      if (cover[static_cast<std::size_t>(y) * o.width + x]) {
        ++cpu;
        cx0 = std::min(cx0, x), cx1 = std::max(cx1, x), cy0 = std::min(cy0, y), cy1 = std::max(cy1, y);
      }
    }
  ASSERT_GT(cpu, 5000);
  // Anti-aliased edges add a partial ring of about one pixel: 2% of the area, 2 px of the box.
  EXPECT_NEAR(static_cast<double>(gl) / cpu, 1.0, 0.02);
  EXPECT_LE(std::abs(gx0 - cx0), 2);
  EXPECT_LE(std::abs(gx1 - cx1), 2);
  EXPECT_LE(std::abs(gy0 - cy0), 2);
  EXPECT_LE(std::abs(gy1 - cy1), 2);
}

TEST(Render3d, MarkerShowsWhereItProjects) {
  view::Snapshot s = sphere(3, 1.0);
  view::ViewOptions o = bare_view();
  o.orbit.azimuth_deg = 90;  // looking from +x straight at the marker at (1, 0, 0)
  o.orbit.elevation_deg = 0;
  const view::Frame f = view::view_3d(s, o);
  const render::Image img = renderer().render(f);
  const Eigen::Vector3f m = view::project(f.panels[0].scene.camera, s.positions.col(s.marker).cast<float>(), 480, 360);
  const std::uint8_t* p = img.pixel(static_cast<int>(m.x()), static_cast<int>(m.y()));
  // The marker is yellow (red and green high, blue low); the membrane around it is red.
  EXPECT_GT(p[1], 0.5 * p[0]) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
  EXPECT_LT(p[2], 0.5 * p[1]);
  const std::uint8_t* q = img.pixel(static_cast<int>(m.x()) + 40, static_cast<int>(m.y()));
  EXPECT_LT(q[1], 0.5 * q[0]) << "membrane expected 40 px right of the marker";
}

TEST(Render3d, FramesAreIdenticalAcrossRuns) {
  const view::Snapshot s = sphere(3, 1.0);
  view::ViewOptions o;
  o.width = 320;
  o.height = 240;
  o.colour = view::NodeScalar::height;
  o.wireframe = true;
  const view::Frame f = view::view_3d(s, o);
  const render::Image a = renderer().render(f);
  render::Renderer other;
  const render::Image b = other.render(f);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.rgba, renderer().render(f).rgba);
}

TEST(RenderProfile, SphereIsACircleOfTheExpectedRadius) {
  const view::Snapshot s = sphere(4, 1.0);
  view::ViewOptions o;
  o.flow = view::Flow::off;
  o.caption = false;
  const view::Frame f = view::view_profile(s, o);
  const render::Image img = renderer().render(f);
  const view::Axes a = view::profile_axes(o);
  const Eigen::Vector2f c = a.to_pixel(0, 0);
  const double expect = (a.to_pixel(1, 0) - c).norm();
  // Membrane-red pixels: their distance from the centre is the radius.
  double sum = 0, sum2 = 0;
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (p[0] > 150 && p[1] < 110 && p[2] < 110) {
        const double r = std::hypot(x + 0.5 - c.x(), y + 0.5 - c.y());
        sum += r;
        sum2 += r * r;
        ++n;
      }
    }
  ASSERT_GT(n, 500);
  const double mean = sum / n, sd = std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
  EXPECT_NEAR(mean, expect, 1.0);  // a level-4 polygon inscribed in the circle, 1 px
  EXPECT_LT(sd, 1.5);              // the line's width, no more
}

TEST(RenderPlot, CurvePassesThroughTheExpectedPixels) {
  view::Series s{"", {0, 10}, {0.2, 0.6}, view::Rgba{0.9f, 0.1f, 0.1f, 1}, false};
  view::PlotOptions o;
  o.x_min = 0;
  o.x_max = 10;
  o.y_min[0] = 0;
  o.y_max[0] = 1;
  std::vector<view::Axes> axes;
  const render::Image img = renderer().render(view::view_plot({s}, {}, o, &axes));
  auto red = [&](Eigen::Vector2f p) {
    const std::uint8_t* q = img.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
    return q[0] > 180 && q[1] < 90 && q[2] < 90;
  };
  for (double t : {1.0, 3.0, 5.0, 7.0, 9.0}) {
    EXPECT_TRUE(red(axes[0].to_pixel(t, 0.2 + 0.04 * t))) << "on the line at t = " << t;
    EXPECT_FALSE(red(axes[0].to_pixel(t, 0.2 + 0.04 * t + 0.1))) << "above the line at t = " << t;
  }
}

TEST(Render, RefusesSizesTheGlCannotHold) {
  view::Frame f;
  f.width = renderer().max_size() + 1;
  f.height = 16;
  EXPECT_THROW(renderer().render(f), std::invalid_argument);
}

// Live frames (`rbcx serve`) are single-sampled: drawn and read back from one framebuffer with
// no resolve pass, into an image whose storage a loop keeps. The membrane covers the pixels its
// CPU projection covers (no anti-aliased ring), the depth test still hides the far side, and a
// second frame lands in the same buffer with the same pixels render() gives.
TEST(Render3d, SingleSampledFramesDrawDirectlyIntoAKeptImage) {
  const view::Snapshot s = sphere(3, 1.0);
  view::ViewOptions o = bare_view();
  o.orbit.azimuth_deg = 90;  // the marker at (1, 0, 0) faces the camera
  o.orbit.elevation_deg = 0;
  view::Frame f = view::view_3d(s, o);
  f.panels[0].scene.lines.clear();  // only the membrane (and the marker on it)
  render::Renderer live(render::RendererOptions{1});
  render::Image img;
  live.render_into(f, img);
  const std::uint8_t* storage = img.rgba.data();
  live.render_into(f, img);
  EXPECT_EQ(img.rgba.data(), storage) << "a frame of the same size reallocated its image";
  EXPECT_EQ(img.rgba, live.render(f).rgba);
  // One sample per pixel: no anti-aliased ring, so the pixels are the CPU's cover to a few
  // along the edges (the rasteriser's tie rules), and fewer than the multisampled frame's.
  const std::vector<char> cover = cpu_cover(s, f.panels[0].scene.camera, o.width, o.height);
  const render::Image smooth = renderer().render(f);
  long n1 = 0, n4 = 0, cpu = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      n1 += !is_background(img.pixel(x, y)), n4 += !is_background(smooth.pixel(x, y));
      cpu += cover[static_cast<std::size_t>(y) * o.width + x];
    }
  ASSERT_GT(cpu, 5000);
  EXPECT_NEAR(static_cast<double>(n1) / cpu, 1.0, 0.005);
  EXPECT_LT(n1, n4);
  const Eigen::Vector3f m = view::project(f.panels[0].scene.camera, s.positions.col(s.marker).cast<float>(), 480, 360);
  const std::uint8_t* p = img.pixel(static_cast<int>(m.x()), static_cast<int>(m.y()));
  EXPECT_GT(p[1], 0.8 * p[0]) << "the marker in front: " << int(p[0]) << " " << int(p[1]);
  // From the other side the membrane hides the marker: only its ghost (35% opaque) tints it.
  o.orbit.azimuth_deg = -90;
  live.render_into(view::view_3d(s, o), img);
  EXPECT_EQ(img.rgba.data(), storage);
  const std::uint8_t* q = img.pixel(static_cast<int>(o.width - m.x()), static_cast<int>(m.y()));
  EXPECT_LT(q[1], 0.6 * q[0]) << "the marker behind the membrane showed through: " << int(q[0]) << " " << int(q[1]);
}
