#include "common/config/provenance.h"

#include <gtest/gtest.h>

#include <regex>

namespace lsnav::common {
namespace {

TEST(Provenance, TheCommitIsAHashOrUnknown) {
  EXPECT_TRUE(std::regex_match(BuildCommit(), std::regex("[0-9a-f]{40}(-dirty)?|unknown"))) << BuildCommit();
}

TEST(Provenance, EqualConfigsHashEquallyAndAnyChangedFieldChangesTheHash) {
  proto::ExperimentConfig a, b;
  a.mutable_learner()->set_gamma(0.99);
  a.set_seed(3);
  b.set_seed(3);  // set in another order
  b.mutable_learner()->set_gamma(0.99);
  EXPECT_EQ(ConfigHash(a), ConfigHash(b));
  EXPECT_TRUE(std::regex_match(ConfigHash(a), std::regex("[0-9a-f]{16}")));
  b.set_experiment_id("paper-host-1234");  // a launch's name, not what was run
  EXPECT_EQ(ConfigHash(a), ConfigHash(b));
  b.set_seed(4);
  EXPECT_NE(ConfigHash(a), ConfigHash(b));
}

}  // namespace
}  // namespace lsnav::common
