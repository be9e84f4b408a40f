#include "membrane/gather.hpp"

namespace rbcx::membrane {

NodeGather::NodeGather(int nodes, const std::vector<int>& corner_nodes) : start_(nodes + 1, 0) {
  for (int n : corner_nodes) ++start_[n + 1];
  for (int i = 0; i < nodes; ++i) start_[i + 1] += start_[i];
  slot_.resize(corner_nodes.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int s = 0; s < static_cast<int>(corner_nodes.size()); ++s) slot_[fill[corner_nodes[s]]++] = s;
}

void NodeGather::add(const Points& contrib, Points& f) const {
  const int n = static_cast<int>(start_.size()) - 1;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = start_[i]; k < start_[i + 1]; ++k) sum += contrib.col(slot_[k]);
    f.col(i) += sum;
  }
}

}  // namespace rbcx::membrane
