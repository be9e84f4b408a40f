#include "membrane/lanes.hpp"

namespace rbcx::membrane {

void to_quads(const Points& x, NodeQuads& q) {
  q.resize(static_cast<std::size_t>(x.cols()));
  for (Eigen::Index i = 0; i < x.cols(); ++i) q[static_cast<std::size_t>(i)] = Lanes{x(0, i), x(1, i), x(2, i), 0.0};
}

void add_quads(const NodeQuads& q, Points& f) {
  for (Eigen::Index i = 0; i < f.cols(); ++i) {
    const Lanes& r = q[static_cast<std::size_t>(i)];
    f(0, i) += r[0], f(1, i) += r[1], f(2, i) += r[2];
  }
}

}  // namespace rbcx::membrane
