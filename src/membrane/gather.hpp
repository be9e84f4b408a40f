#pragma once
// Summing per-element force contributions into nodes without races or order effects: elements
// write their corner forces to their own slots (in parallel), then every node adds its slots in
// ascending order (in parallel over nodes). The sums are the same for any thread count, so a
// run's results do not depend on how many cores it had.
#include <vector>

#include "membrane/mesh.hpp"

namespace rbcx::membrane {

class NodeGather {
 public:
  NodeGather() = default;
  // corner_nodes[s] = the node that contribution slot s belongs to (slot = element * K + corner).
  NodeGather(int nodes, const std::vector<int>& corner_nodes);
  // f.col(i) += sum of contrib.col(s) over the slots s of node i.
  void add(const Points& contrib, Points& f) const;
  int slots() const { return static_cast<int>(slot_.size()); }

 private:
  std::vector<int> start_;  // nodes + 1 offsets into slot_
  std::vector<int> slot_;
};

// Elements per parallel region below which one thread is faster than waking the others.
inline constexpr int parallel_threshold = 1024;

}  // namespace rbcx::membrane
