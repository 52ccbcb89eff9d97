#include "actors/actor/auto_actor_id.h"

#include <gtest/gtest.h>

#include <set>

namespace lsnav::actors {
namespace {

TEST(AutoActorId, EachPartOfTheIdentityChangesTheId) {
  const uint32_t base = ActorIdFromIdentity("m1", "host-a", 1);
  EXPECT_EQ(base, ActorIdFromIdentity("m1", "host-a", 1));
  EXPECT_NE(base, ActorIdFromIdentity("m2", "host-a", 1));
  EXPECT_NE(base, ActorIdFromIdentity("m1", "host-b", 1));
  EXPECT_NE(base, ActorIdFromIdentity("m1", "host-a", 2));
  // Parts do not run into each other: ("ab", "c") is not ("a", "bc").
  EXPECT_NE(ActorIdFromIdentity("ab", "c", 1), ActorIdFromIdentity("a", "bc", 1));
}

TEST(AutoActorId, ReplicasOfOneImageGetDistinctIds) {
  // Compose replicas: the same (or no) machine id, pid 1, their own container host names.
  std::set<uint32_t> ids;
  for (int i = 0; i < 1000; ++i) {
    const uint32_t id = ActorIdFromIdentity("", "c0ffee" + std::to_string(i), 1);
    EXPECT_LE(id, 0x7fffffffU);
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 1000u);
  EXPECT_EQ(AutoActorId(), AutoActorId());  // stable within a process
}

}  // namespace
}  // namespace lsnav::actors
