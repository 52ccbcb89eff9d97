#pragma once

#include <cstdint>
#include <vector>

namespace lsnav::learner {

// A binary tree of non-negative priorities whose inner nodes hold the sums of their
// children: set one priority and sample proportionally, each in O(log n). Not
// thread-safe; RecurrentReplay guards it.
class SumTree {
 public:
  explicit SumTree(int capacity);

  void Set(int index, double priority);
  double Get(int index) const { return nodes_[leaves_ + index]; }
  double Total() const { return nodes_[1]; }
  // The index i with prefix(i) <= mass < prefix(i) + priority(i), for mass in [0, Total()).
  int Find(double mass) const;
  int capacity() const { return capacity_; }

 private:
  int capacity_;
  int leaves_;  // a power of two >= capacity
  std::vector<double> nodes_;
};

}  // namespace lsnav::learner
