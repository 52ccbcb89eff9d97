#include "learner/replay/sum_tree.h"

#include <algorithm>

namespace lsnav::learner {

SumTree::SumTree(int capacity) : capacity_(capacity), leaves_(1) {
  while (leaves_ < capacity) leaves_ *= 2;
  nodes_.assign(2 * static_cast<size_t>(leaves_), 0.0);
}

void SumTree::Set(int index, double priority) {
  int node = leaves_ + index;
  const double delta = std::max(priority, 0.0) - nodes_[node];
  for (; node >= 1; node /= 2) nodes_[node] += delta;
}

int SumTree::Find(double mass) const {
  int node = 1;
  while (node < leaves_) {
    const int left = 2 * node;
    if (mass < nodes_[left] || nodes_[left + 1] <= 0) {
      node = left;
    } else {
      mass -= nodes_[left];
      node = left + 1;
    }
  }
  return std::min(node - leaves_, capacity_ - 1);
}

}  // namespace lsnav::learner
