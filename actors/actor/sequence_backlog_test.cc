#include "actors/actor/sequence_backlog.h"

#include <gtest/gtest.h>

namespace lsnav::actors {
namespace {

common::Sequence Tagged(uint64_t tag) {
  common::Sequence s;
  s.policy_version = tag;
  return s;
}

TEST(SequenceBacklog, KeepsTheNewestWithinItsCapacityAndCountsTheDropped) {
  SequenceBacklog backlog(3);
  for (uint64_t i = 1; i <= 5; ++i) backlog.Push(Tagged(i));
  EXPECT_EQ(backlog.size(), 3);
  EXPECT_EQ(backlog.dropped(), 2);
  std::vector<uint64_t> order;
  while (!backlog.empty()) {
    order.push_back(backlog.front().policy_version);
    backlog.PopFront();
  }
  EXPECT_EQ(order, (std::vector<uint64_t>{3, 4, 5}));  // oldest first, the oldest two gone
}

}  // namespace
}  // namespace lsnav::actors
