#include "view/colour.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "membrane/elastic.hpp"

namespace rbcx::view {

NodeScalar parse_node_scalar(const std::string& n) {
  if (const auto s = find_name(node_scalar_names, n)) return *s;
  throw std::invalid_argument("unknown colour map '" + n + "': allowed are " + name_list(node_scalar_names, false));
}

const char* name(NodeScalar s) { return name_of(node_scalar_names, s); }

const char* legend(NodeScalar s) { return s == NodeScalar::none ? "" : entry(node_scalar_names, s).help; }

std::vector<double> node_scalar(const Snapshot& s, NodeScalar what) {
  const int n = static_cast<int>(s.positions.cols());
  std::vector<double> v(static_cast<std::size_t>(n), 0.0);
  if (what == NodeScalar::none) return v;
  if (what == NodeScalar::height) {
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = s.positions(2, i);
    return v;
  }
  std::vector<double> weight(v.size(), 0.0);
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d a0 = s.reference.col(t[1]) - s.reference.col(t[0]), b0 = s.reference.col(t[2]) - s.reference.col(t[0]);
    const Eigen::Vector3d a = s.positions.col(t[1]) - s.positions.col(t[0]), b = s.positions.col(t[2]) - s.positions.col(t[0]);
    // Gram matrices of the edge vectors; the eigenvalues of G0^-1 G are the squared stretches.
    Eigen::Matrix2d G0, G;
    G0 << a0.dot(a0), a0.dot(b0), a0.dot(b0), b0.dot(b0);
    G << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
    const Eigen::Matrix2d M = G0.inverse() * G;
    const double tr = M.trace(), det = M.determinant();
    const double disc = std::sqrt(std::max(0.25 * tr * tr - det, 0.0));
    const double l1s = 0.5 * tr + disc, l2s = std::max(0.5 * tr - disc, 1e-12);
    double value;
    if (what == NodeScalar::area) {
      value = std::sqrt(std::max(det, 0.0)) - 1.0;
    } else {
      value = membrane::skalak_tension(std::sqrt(l1s), std::sqrt(l2s), s.C);
    }
    const double area = 0.5 * a0.cross(b0).norm();
    for (int k : t) {
      v[static_cast<std::size_t>(k)] += area * value;
      weight[static_cast<std::size_t>(k)] += area;
    }
  }
  for (std::size_t i = 0; i < v.size(); ++i)
    if (weight[i] > 0) v[i] /= weight[i];
  return v;
}

namespace {
Rgba ramp(const float (*stops)[3], int n, double t) {
  t = std::clamp(t, 0.0, 1.0) * (n - 1);
  const int i = std::min(static_cast<int>(t), n - 2);
  const float f = static_cast<float>(t - i);
  return {stops[i][0] + f * (stops[i + 1][0] - stops[i][0]), stops[i][1] + f * (stops[i + 1][1] - stops[i][1]),
          stops[i][2] + f * (stops[i + 1][2] - stops[i][2]), 1.0f};
}
}  // namespace

Rgba viridis(double t) {
  // viridis at t = 0, 0.1, ..., 1
  static const float stops[11][3] = {{0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
                                     {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
                                     {0.135f, 0.659f, 0.518f}, {0.267f, 0.749f, 0.441f}, {0.478f, 0.821f, 0.318f},
                                     {0.741f, 0.873f, 0.150f}, {0.993f, 0.906f, 0.144f}};
  return ramp(stops, 11, t);
}

Rgba diverging(double t) {
  static const float stops[5][3] = {{0.230f, 0.299f, 0.754f}, {0.552f, 0.690f, 0.996f}, {0.865f, 0.865f, 0.865f},
                                    {0.958f, 0.604f, 0.482f}, {0.706f, 0.016f, 0.150f}};
  return ramp(stops, 5, 0.5 * (t + 1.0));
}

}  // namespace rbcx::view
