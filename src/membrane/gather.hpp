#pragma once
// Summing per-element force contributions into nodes in a fixed order: elements write their
// corner forces to their own slots, then every node adds its slots in ascending order.
// One thread: the membrane's loops are a few microseconds each, and split over two cores the
// contributions one core writes are read by the other (measured, all terms at level 4: 108 ns
// per node on one thread, 283 on two).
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


}  // namespace rbcx::membrane
