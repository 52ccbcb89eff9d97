#include "common/rl/episode_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "common/config/experiment_config.h"

namespace lsnav::common {
namespace {

class EpisodeCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(LoadExperimentConfig(kDefaultConfigPath, {}, &config_, &error)) << error;
    limits_ = EpisodeLimitsOf(config_);
  }

  static proto::EpisodeRecord Honest() {
    proto::EpisodeRecord r;
    r.set_map("train");
    r.set_outcome(proto::SUCCESS);
    r.set_steps(240);
    r.set_episode_return(180.5);
    r.set_path_length_m(9.3);
    r.set_shortest_path_m(8.1);
    r.set_spl(8.1 / 9.3);
    r.set_max_log10_det(-15.2);
    r.set_mean_log10_det(-16.4);
    r.set_unsafe_steps(12);
    r.set_entered_unsafe(true);
    r.set_unsafe_reach_m(0.4);
    r.set_final_position_error_m(0.02);
    return r;
  }

  const char* RejectionOf(const std::function<void(proto::EpisodeRecord*)>& mutate) const {
    proto::EpisodeRecord r = Honest();
    mutate(&r);
    return EpisodeRejection(r, limits_);
  }

  proto::ExperimentConfig config_;
  EpisodeLimits limits_;
};

TEST_F(EpisodeCheck, HonestRecordsPassIncludingAZeroDetAndNoPath) {
  EXPECT_EQ(EpisodeRejection(Honest(), limits_), nullptr);
  EXPECT_EQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_max_log10_det(-HUGE_VAL); }), nullptr);
  EXPECT_EQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_shortest_path_m(HUGE_VAL); }), nullptr);
  EXPECT_EQ(RejectionOf([](proto::EpisodeRecord* r) {
              r->set_outcome(proto::COLLISION);
              r->set_spl(0);
              r->set_episode_return(-100);
            }),
            nullptr);
}

TEST_F(EpisodeCheck, TheFieldsFoundForgedAreRejectedByName) {
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_steps(-1); }), "steps");
  EXPECT_STREQ(RejectionOf([&](proto::EpisodeRecord* r) { r->set_steps(limits_.max_steps + 1); }), "steps");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_max_log10_det(std::nan("")); }), "max_log10_det");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_mean_log10_det(HUGE_VAL); }), "mean_log10_det");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_map(std::string(200 << 10, 'x')); }), "map");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_scenario("a\nb"); }), "scenario");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_spl(-5); }), "spl");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) {
                 r->set_outcome(proto::LOST);
                 r->set_spl(0.9);
               }),
               "spl");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_outcome(static_cast<proto::Outcome>(99)); }),
               "outcome");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_episode_return(3e38); }), "episode_return");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_path_length_m(-1); }), "path_length_m");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_unsafe_steps(241); }), "unsafe_steps");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_unsafe_reach_m(std::nan("")); }), "unsafe_reach_m");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_unsafe_reach_m(-0.5); }), "unsafe_reach_m");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_final_position_error_m(std::nan("")); }),
               "final_position_error_m");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_epsilon(1.5); }), "epsilon");
  EXPECT_STREQ(RejectionOf([](proto::EpisodeRecord* r) { r->set_epsilon(std::nan("")); }), "epsilon");
}

}  // namespace
}  // namespace lsnav::common
