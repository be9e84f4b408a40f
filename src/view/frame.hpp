#pragma once
// Draw lists: what a frame shows, with no GL in sight. The view layer (this folder) builds a
// Frame from a snapshot; the GL layer (src/render/) only draws it. Pixel coordinates have their
// origin at the top left of the frame, y down; 3-D content lives in world units (R) seen by a
// camera.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rbcx::view {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

// Triangles with per-vertex normal and colour, lit; optionally their edges drawn on top.
struct Mesh3 {
  std::vector<Eigen::Vector3f> position, normal;
  std::vector<Rgba> colour;
  std::vector<unsigned> index;  // three per triangle
  bool wireframe = false;
  bool see_through = false;  // also drawn faintly where hidden (the marker behind the cell)
  // A closed surface whose triangles run counter-clockwise seen from outside (the membrane:
  // its signed volume is positive). From an eye outside it, every back face lies behind a front
  // face, so the renderer need not fill them.
  bool closed = false;
  Rgba wire_colour{0.1f, 0.1f, 0.12f, 1};
};

// Line segments in world space (pairs of points), drawn depth-tested with a width in pixels.
struct Lines3 {
  std::vector<Eigen::Vector3f> point;  // two per segment
  Rgba colour;
  float width_px = 1.5f;
};

struct Camera {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity(), projection = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
};

struct Scene3 {
  Camera camera;
  std::vector<Mesh3> meshes;
  std::vector<Lines3> lines;
};

// 2-D shapes in frame pixels, drawn over the 3-D content in list order.
struct Polyline2 {
  std::vector<Eigen::Vector2f> point;
  Rgba colour;
  float width_px = 1.5f;
  bool closed = false;
};
struct Disc2 {
  Eigen::Vector2f centre;
  float radius_px;
  Rgba colour;
};
struct Rect2 {
  Eigen::Vector2f min, max;
  Rgba colour;
  bool filled = true;
};
enum class Align { left, centre, right };
struct Text2 {
  Eigen::Vector2f at;  // top-left (left), top-centre (centre) or top-right (right) of the text
  std::string text;
  Rgba colour;
  float size_px = 18;
  Align align = Align::left;
};
struct Layer2 {
  std::vector<Rect2> rects;
  std::vector<Polyline2> lines;
  std::vector<Disc2> discs;
  std::vector<Text2> texts;
};

// A rectangle of the frame with its own 3-D scene (optional) and 2-D overlay.
struct Panel {
  Eigen::Vector2f min{0, 0}, max{0, 0};  // pixels
  bool has_scene = false;
  Scene3 scene;
  Layer2 overlay;
};

struct Frame {
  int width = 1280, height = 720;
  Rgba background{1, 1, 1, 1};
  std::vector<Panel> panels;
};

}  // namespace rbcx::view
