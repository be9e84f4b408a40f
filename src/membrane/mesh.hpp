#pragma once
// Triangulated closed surfaces: the icosahedron subdivision of the seed (section 2.2.1), and the
// geometric measures (volume, area, quality) every other membrane part needs.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace rbcx::membrane {

using Points = Eigen::Matrix3Xd;  // node positions, one column per node
using Triangle = std::array<int, 3>;

struct Mesh {
  Points nodes;                     // 3 x Nn
  std::vector<Triangle> triangles;  // counter-clockwise seen from outside (outward normals)
  int size() const { return static_cast<int>(nodes.cols()); }
};

inline constexpr int max_level = 5;
// Nodes of the level-L icosphere: 10 * 4^L + 2 (12, 42, 162, 642, 2562, 10242).
constexpr int icosphere_nodes(int level) { return 10 * (1 << (2 * level)) + 2; }

// Unit icosphere: the regular icosahedron (vertices (0, +-1, +-phi) and cyclic) with each
// triangle split into four and the new nodes projected radially, `level` times (0..5).
// Its six axis points (+-1,0,0), (0,+-1,0), (0,0,+-1) are nodes at every level >= 1 (they are
// midpoints of icosahedron edges), and the mesh is mirror-symmetric about the three coordinate
// planes. Throws std::invalid_argument outside 0..5.
Mesh icosphere(int level);

// Index of the node closest to p.
int nearest_node(const Points& x, const Eigen::Vector3d& p);

// Enclosed volume (divergence theorem, sum of a.(b x c)/6) and total area of a closed mesh.
double volume(const Points& x, const std::vector<Triangle>& t);
double area(const Points& x, const std::vector<Triangle>& t);

struct MeshQuality {
  double min_angle_deg;   // smallest triangle angle
  double max_angle_deg;
  double min_edge, max_edge, mean_edge;
  double edge_spread;     // max_edge / min_edge
  int inverted;           // triangles whose normal points inwards (towards the centroid)
};
MeshQuality quality(const Points& x, const std::vector<Triangle>& t);

}  // namespace rbcx::membrane
