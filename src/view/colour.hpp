#pragma once
// Colour maps and the per-node scalars they show.
#include <string>
#include <vector>

#include "view/frame.hpp"
#include "view/snapshot.hpp"

#include "common/names.hpp"

namespace rbcx::view {

enum class NodeScalar { none, tension, area, height };
inline constexpr Name<NodeScalar> node_scalar_names[] = {
    {NodeScalar::none, "none", "none", "plain membrane"},
    {NodeScalar::tension, "tension", "tension", "principal tension T1 / Es"},
    {NodeScalar::area, "area", "area", "area strain A/A0 - 1"},
    {NodeScalar::height, "height", "height", "z / R"},
};
// "none" | "tension" | "area" | "height"; throws std::invalid_argument naming the allowed names.
NodeScalar parse_node_scalar(const std::string& name);
const char* name(NodeScalar s);
// What the legend says (quantity and unit).
const char* legend(NodeScalar s);

// Per-node values, averaged over the triangles around each node:
//   tension: the larger principal tension of the Skalak law, in units of Es (seed eq. 6 with
//            W = Es/12 [(I1^2 + 2 I1 - 2 I2) + C I2^2]: T1 = Es/3 (l1/l2) [l1^2 - 1 + C I2 l2^2]);
//   area:    local area strain A/A0 - 1;
//   height:  z, the distance from the shear plane, in R.
std::vector<double> node_scalar(const Snapshot& s, NodeScalar what);

// Perceptually ordered map from [0, 1] (viridis, anchor colours from matplotlib's definition).
Rgba viridis(double t);
// Diverging blue-white-red map from [-1, 1].
Rgba diverging(double t);

}  // namespace rbcx::view
