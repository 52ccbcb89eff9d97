#include "actors/actor/actor_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "actors/actor/exploration.h"
#include "actors/sim/sim_test_maps.h"
#include "common/config/experiment_config.h"
#include "common/nn/network_layout.h"

namespace lsnav::actors {
namespace {

using namespace std::chrono_literals;

proto::ExperimentConfig Config(const std::vector<std::string>& overrides = {}) {
  proto::ExperimentConfig config;
  std::string error;
  std::vector<std::string> all = {"actor.num_envs=2", "actor.max_backlog_sequences=6", "actor.weights_timeout_s=1"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, all, &config, &error)) << error;
  return config;
}

// Hands out one set of small random weights, once, and again under each version Offer()ed.
class OneWeights : public WeightsSource {
 public:
  explicit OneWeights(const proto::ExperimentConfig& config, bool any = true) : any_(any) {
    const common::NetworkLayout layout(config.network());
    std::mt19937 rng(5);
    std::normal_distribution<float> w(0, 0.05f);
    weights_.version = 7;
    for (int64_t i = 0; i < layout.num_floats(); ++i) weights_.values.push_back(w(rng));
  }
  void Offer(uint64_t version) {
    std::lock_guard<std::mutex> lock(mutex_);
    weights_.version = version;
    taken_ = false;
  }
  bool TakeNewer(common::PolicyWeights* weights) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!any_ || taken_) return false;
    taken_ = true;
    *weights = weights_;
    return true;
  }
  bool WaitForNewer(std::chrono::milliseconds timeout) override {
    std::this_thread::sleep_for(timeout);
    std::lock_guard<std::mutex> lock(mutex_);
    return any_ && !taken_;
  }

 private:
  std::mutex mutex_;
  bool any_;
  bool taken_ = false;
  common::PolicyWeights weights_;
};

// A learner the test switches on and off, with room for `room` more sequences.
class FakeLearner : public ExperienceSink {
 public:
  void Set(bool present, int64_t room) {
    std::lock_guard<std::mutex> lock(mutex_);
    present_ = present;
    room_ = room;
    changed_.notify_all();
  }
  bool LearnerPresent() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return present_;
  }
  bool HasRoom() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return present_ && room_ > 0;
  }
  bool WaitForRoom(std::chrono::milliseconds timeout) override {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [this] { return present_ && room_ > 0; });
  }
  bool Send(const common::Sequence& sequence) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!present_ || room_ <= 0) return false;
    --room_;
    versions_.push_back(sequence.policy_version);
    return true;
  }
  bool SendEpisode(const proto::EpisodeRecord& record, const proto::Trajectory&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!present_) return false;
    episode_seeds_.push_back(record.seed());
    episode_epsilons_.insert(record.epsilon());
    return true;
  }
  bool Flush(std::chrono::milliseconds) override {
    if (on_flush) on_flush();
    return true;
  }
  std::function<void()> on_flush;

  size_t sequences() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return versions_.size();
  }
  std::vector<uint64_t> versions() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return versions_;
  }
  size_t episodes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return episode_seeds_.size();
  }
  std::set<double> episode_epsilons() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return episode_epsilons_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool present_ = true;
  int64_t room_ = 0;
  std::vector<uint64_t> versions_;
  std::vector<uint64_t> episode_seeds_;
  std::set<double> episode_epsilons_;
};

template <typename Predicate>
bool WaitUntil(Predicate done, std::chrono::milliseconds limit = 20s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

class ActorLoopTest : public ::testing::Test {
 protected:
  void Start(const proto::ExperimentConfig& config, WeightsSource* weights) {
    map_ = std::make_shared<const env::NavMap>(sim::BoxRoom(4, 3), config);
    loop_ = std::make_unique<ActorLoop>(config, std::vector{map_}, ActorIdentity{0, 1}, weights, &learner_);
    thread_ = std::thread([this] { ok_ = loop_->Run(stop_, &error_); });
  }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  ~ActorLoopTest() override { Stop(); }

  FakeLearner learner_;
  std::shared_ptr<const env::NavMap> map_;
  std::unique_ptr<ActorLoop> loop_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  bool ok_ = false;
  std::string error_;
};

TEST_F(ActorLoopTest, AFullLearnerHoldsTheActorBackAndRoomLetsItOn) {
  const auto config = Config();
  OneWeights weights(config);
  learner_.Set(true, 0);
  Start(config, &weights);
  // No room: the actor fills a little more than num_envs pending sequences, then waits.
  ASSERT_TRUE(WaitUntil([&] { return loop_->status().weights_applied() == 1 && loop_->env_steps() > 0; }));
  std::this_thread::sleep_for(300ms);
  const int64_t held_at = loop_->env_steps();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(loop_->env_steps(), held_at);
  EXPECT_EQ(learner_.sequences(), 0u);
  // Room for 20: exactly 20 go, made by the weights that acted, and the actor waits again.
  learner_.Set(true, 20);
  ASSERT_TRUE(WaitUntil([&] { return learner_.sequences() == 20; }));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(learner_.sequences(), 20u);
  for (uint64_t version : learner_.versions()) EXPECT_EQ(version, 7u);
  Stop();
  EXPECT_TRUE(ok_) << error_;
  EXPECT_EQ(loop_->status().sequences_dropped(), 0);
}

TEST_F(ActorLoopTest, WithoutALearnerItActsOnKeepsTheNewestAndHandsThemOverOnReturn) {
  const auto config = Config({"env.max_steps=30"});  // short episodes, so records pile up
  OneWeights weights(config);
  learner_.Set(false, 0);
  Start(config, &weights);
  ASSERT_TRUE(WaitUntil([&] { return loop_->status().sequences_dropped() > 0 && loop_->status().episodes() >= 3; }));
  EXPECT_EQ(learner_.sequences(), 0u);
  EXPECT_EQ(learner_.episodes(), 0u);
  const int64_t episodes_before = loop_->status().episodes();
  learner_.Set(true, 1000);
  // The held records arrive, none lost, and the backlog drains.
  ASSERT_TRUE(WaitUntil([&] { return static_cast<int64_t>(learner_.episodes()) >= episodes_before; }));
  ASSERT_TRUE(WaitUntil([&] { return learner_.sequences() >= 6; }));
  Stop();
  EXPECT_TRUE(ok_) << error_;
  const proto::ActorStatus status = loop_->status();
  EXPECT_EQ(status.episodes_dropped(), 0);
  EXPECT_EQ(status.episodes_held(), 0);
  EXPECT_EQ(static_cast<int64_t>(learner_.episodes()), status.episodes());
  EXPECT_GT(status.sequences_dropped(), 0);
  // Each record carries the exploration rate of the environment that drove it.
  const std::vector<double> ladder = ActorEpsilons(config.actor(), 0, 1);
  for (const double epsilon : learner_.episode_epsilons()) {
    EXPECT_NE(std::find(ladder.begin(), ladder.end(), epsilon), ladder.end()) << epsilon;
  }
  EXPECT_GT(learner_.episode_epsilons().size(), 1u);
  // With the learner back, nothing made is left behind at the end.
  EXPECT_TRUE(status.learner_present());
  EXPECT_EQ(status.backlog(), 0);
}

// The learner's last broadcast can land while a stopping actor flushes its sequences;
// its final status must still name them, as the learner's summary does.
TEST_F(ActorLoopTest, WeightsThatArriveWhileItStopsAreTheOnesItEndsOn) {
  const auto config = Config();
  OneWeights weights(config);
  learner_.Set(true, 1000);
  learner_.on_flush = [&] { weights.Offer(9); };
  Start(config, &weights);
  ASSERT_TRUE(WaitUntil([&] { return loop_->status().weights_version() == 7 && learner_.sequences() > 0; }));
  Stop();
  EXPECT_TRUE(ok_) << error_;
  EXPECT_EQ(loop_->status().weights_version(), 9u);
}

TEST_F(ActorLoopTest, NoWeightsWithinTheTimeoutIsOneClearError) {
  const auto config = Config();
  OneWeights none(config, false);
  Start(config, &none);
  thread_.join();
  EXPECT_FALSE(ok_);
  EXPECT_NE(error_.find("actor.weights_timeout_s"), std::string::npos) << error_;
  EXPECT_EQ(loop_->env_steps(), 0);
}

}  // namespace
}  // namespace lsnav::actors
