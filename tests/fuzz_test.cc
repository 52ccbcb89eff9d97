// Deterministic mutation fuzzing of every loader and every DDS sample check: 2,000
// loader mutations (900 config, 600 map, 250 checkpoint, 250 trajectory file) and 1,400
// random samples, from a fixed seed of the shipped config, every shipped map, a checkpoint, a
// trajectory file, and random field values for sequences (through ingest into the
// replay and the trainer) and episode records. A crash fails the binary, a hang its
// CTest timeout; every refusal must be one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "actors/env/baseline_policies.h"
#include "actors/env/nav_map.h"
#include "actors/env/rollout.h"
#include "actors/sim/map_loader.h"
#include "actors/sim/trajectory_file.h"
#include "common/config/experiment_config.h"
#include "common/rl/episode_check.h"
#include "common/rl/sequence_check.h"
#include "learner/replay/recurrent_replay.h"
#include "learner/trainer.h"
#include "tests/temp_path.h"

namespace lsnav::tests {
namespace {

constexpr uint64_t kSeed = 20261216;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// One random edit of a text file: a flipped byte, a cut, a duplicated span, or a number
// or token swapped for a hostile one.
std::string Mutate(const std::string& text, std::mt19937_64* rng) {
  static const std::vector<std::string> kTokens = {
      "nan", "inf", "-inf", "1e308", "-1e308", "0", "-1", "2147483648", "99999999999999999999", "1e-320",
      "\"\"", "\"" + std::string(5000, 'z') + "\"", "{", "}", ":", "SPAWN", "GOAL", "UNSAFE", "walls { }",
      "polyline { points { x: 1 y: 1 } }", "\x01", "\xff"};
  std::string out = text;
  if (out.empty()) return kTokens[(*rng)() % kTokens.size()];
  std::uniform_int_distribution<size_t> at(0, out.size() - 1);
  switch ((*rng)() % 5) {
    case 0:
      out[at(*rng)] = static_cast<char>((*rng)() % 256);
      break;
    case 1: {
      const size_t a = at(*rng);
      out.erase(a, std::min<size_t>((*rng)() % 200, out.size() - a));
      break;
    }
    case 2: {
      const size_t a = at(*rng);
      const std::string span = out.substr(a, (*rng)() % 400);
      out.insert(at(*rng), span);
      break;
    }
    default: {
      // Replace the next number after a random point, or insert a token there.
      const size_t a = at(*rng);
      const size_t digit = out.find_first_of("0123456789", a);
      const std::string& token = kTokens[(*rng)() % kTokens.size()];
      if (digit != std::string::npos) {
        size_t end = digit;
        while (end < out.size() && (std::isdigit(static_cast<unsigned char>(out[end])) || out[end] == '.')) ++end;
        out.replace(digit, end - digit, token);
      } else {
        out.insert(a, token);
      }
    }
  }
  return out;
}

bool OneLine(const std::string& error) { return !error.empty() && error.find('\n') == std::string::npos; }

proto::ExperimentConfig ShippedConfig() {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error)) << error;
  return config;
}

TEST(Fuzz, MutatedConfigsLoadOrFailInOneLine) {
  std::mt19937_64 rng(kSeed);
  const std::string text = ReadFile(common::kDefaultConfigPath);
  const std::string path = TempPath("fuzz_config.textproto");
  int refused = 0;
  for (int i = 0; i < 900; ++i) {
    std::string mutated = text;
    for (int edits = 1 + rng() % 3; edits > 0; --edits) mutated = Mutate(mutated, &rng);
    WriteFile(path, mutated);
    proto::ExperimentConfig config;
    std::string error;
    if (!common::LoadExperimentConfig(path, {}, &config, &error)) {
      ++refused;
      ASSERT_TRUE(OneLine(error)) << "mutation " << i << ": " << error.substr(0, 500);
    }
  }
  EXPECT_GT(refused, 100);  // the mutations do bite
}

TEST(Fuzz, MutatedMapsLoadOrFailInOneLineAndValidOnesRoll) {
  std::mt19937_64 rng(kSeed + 1);
  const proto::ExperimentConfig config = ShippedConfig();
  const std::string path = TempPath("fuzz_map.textproto");
  int loaded = 0, refused = 0, rolled = 0;
  const std::vector<std::string> maps = actors::sim::ShippedMapNames();
  for (int i = 0; i < 600; ++i) {
    const std::string text = ReadFile(actors::sim::MapPath(maps[i % maps.size()]));
    std::string mutated = text;
    for (int edits = 1 + rng() % 2; edits > 0; --edits) mutated = Mutate(mutated, &rng);
    WriteFile(path, mutated);
    std::string error;
    const auto map = actors::env::NavMap::Load(path, config, &error);
    if (map == nullptr) {
      ++refused;
      ASSERT_TRUE(OneLine(error)) << "mutation " << i << ": " << error.substr(0, 500);
      continue;
    }
    ++loaded;
    if (loaded % 4 != 1) continue;  // a short rollout for some of the maps that validate
    actors::env::RandomPolicy policy(config.network().num_actions(), i);
    actors::env::RolloutOptions options;
    options.episodes = 1;
    options.seed = i;
    proto::ExperimentConfig short_config = config;
    short_config.mutable_env()->set_max_steps(40);
    actors::env::RolloutResult result;
    ASSERT_TRUE(actors::env::RunRollouts(short_config, map, &policy, options, &result, &error)) << error;
    ASSERT_EQ(result.episodes.size(), 1u);
    EXPECT_GE(result.episodes[0].steps(), 1);
    ++rolled;
  }
  EXPECT_GT(refused, 50);
  EXPECT_GE(rolled, 5);
}

TEST(Fuzz, MutatedCheckpointsAndTrajectoriesFailInOneLine) {
  std::mt19937_64 rng(kSeed + 2);
  const proto::ExperimentConfig config = ShippedConfig();
  const std::string checkpoint = TempPath("fuzz_checkpoint.pt"), mutated_path = TempPath("fuzz_mutated.pt");
  std::string error;
  {
    learner::Trainer trainer(config, 1);
    ASSERT_TRUE(trainer.Save(checkpoint, &error)) << error;
  }
  const std::string bytes = ReadFile(checkpoint);
  learner::Trainer trainer(config, 1);
  for (int i = 0; i < 250; ++i) {
    std::string mutated = bytes;
    switch (i % 3) {
      case 0:
        for (int k = 0; k < 8; ++k) mutated[rng() % mutated.size()] = static_cast<char>(rng() % 256);
        break;
      case 1:
        mutated.resize(rng() % mutated.size());
        break;
      default:
        mutated = Mutate(mutated, &rng);
    }
    WriteFile(mutated_path, mutated);
    if (!trainer.Load(mutated_path, &error)) {
      ASSERT_TRUE(OneLine(error)) << "mutation " << i << ": " << error;
    }
  }
  // A trajectory file, as `lsnav rollout --trajectories` writes it.
  const auto map = actors::env::NavMap::Load("open_room", config, &error);
  ASSERT_NE(map, nullptr) << error;
  actors::env::RandomPolicy policy(config.network().num_actions(), 3);
  actors::env::RolloutOptions options;
  options.episodes = 2;
  actors::env::RolloutResult result;
  ASSERT_TRUE(actors::env::RunRollouts(config, map, &policy, options, &result, &error)) << error;
  const std::string trajectories = TempPath("fuzz_trajectories.jsonl");
  {
    actors::sim::TrajectoryWriter writer(trajectories);
    ASSERT_TRUE(writer.ok());
    for (const proto::Trajectory& t : result.trajectories) writer.Append(t);
  }
  const std::string text = ReadFile(trajectories);
  for (int i = 0; i < 250; ++i) {
    WriteFile(mutated_path, Mutate(text, &rng));
    std::vector<proto::Trajectory> read;
    if (!actors::sim::ReadTrajectories(mutated_path, &read, &error)) {
      ASSERT_TRUE(OneLine(error)) << "mutation " << i << ": " << error.substr(0, 500);
    }
  }
}

// Random field values through the sequence check and, for those it accepts, into the
// replay and the trainer: nothing accepted may crash the trainer or turn a weight NaN.
TEST(Fuzz, RandomSamplesThroughTheChecksTheReplayAndTheTrainer) {
  std::mt19937_64 rng(kSeed + 3);
  proto::ExperimentConfig config = ShippedConfig();
  config.mutable_replay()->set_min_size_to_sample(8);
  config.mutable_learner()->set_batch_size(8);
  config.mutable_replay()->set_samples_per_insert_tolerance(1e9);  // inserts never wait here
  const common::SequenceShape shape = common::SequenceShapeOf(config);
  const common::EpisodeLimits limits = common::EpisodeLimitsOf(config);
  learner::RecurrentReplay replay(config.replay(), 1);
  learner::Trainer trainer(config, 1);
  const std::vector<float> extremes = {0,     1,     -1,   0.5f, 3e38f, -3e38f, 1e-40f, NAN, INFINITY, -INFINITY,
                                       100.f, -100.f, 2.0f, 1e6f};
  auto value = [&]() -> float {
    if (rng() % 4 == 0) return extremes[rng() % extremes.size()];
    return std::uniform_real_distribution<float>(-2, 2)(rng);
  };
  int accepted = 0, updates = 0;
  for (int i = 0; i < 1000; ++i) {
    // An honest sequence, then (most of the time) one field of it set at random.
    common::Sequence s;
    s.length = shape.length;
    s.observation_size = shape.observation_size;
    s.observations.assign(static_cast<size_t>(s.length + 1) * s.observation_size, 0.5f);
    for (int t = 0; t < s.length; ++t) {
      s.actions.push_back(static_cast<int32_t>(rng() % shape.num_actions));
      s.rewards.push_back(std::uniform_real_distribution<float>(-1, 1)(rng));
      s.discounts.push_back(t == s.length - 1 && rng() % 2 ? 0.0f : 1.0f);
      s.valid.push_back(1);
    }
    s.initial_h.assign(shape.hidden_size, 0.1f);
    s.initial_c.assign(shape.hidden_size, 2.0f);
    const size_t t = rng() % s.length;
    switch (rng() % 12) {
      case 0: s.observations[rng() % s.observations.size()] = value(); break;
      case 1: s.actions[t] = static_cast<int32_t>(rng()); break;
      case 2: s.rewards[t] = value(); break;
      case 3: s.discounts[t] = value(); break;
      case 4: s.valid[t] = static_cast<uint8_t>(rng()); break;
      case 5: s.initial_h[rng() % s.initial_h.size()] = value(); break;
      case 6: s.initial_c[rng() % s.initial_c.size()] = value(); break;
      case 7: s.priority = value(); break;
      case 8: s.observations.resize(rng() % (2 * s.observations.size())); break;
      case 9: s.length = static_cast<int>(rng() % 200) - 10; break;
      default: break;  // left honest
    }
    if (common::SequenceRejection(s, shape) != nullptr) continue;
    ++accepted;
    ASSERT_TRUE(replay.Insert(s, std::chrono::milliseconds(100)));
    std::vector<learner::SampledSequence> batch;
    if (i % 10 == 0 && replay.Sample(config.learner().batch_size(), std::chrono::milliseconds(0), &batch)) {
      std::vector<double> priorities;
      trainer.Update(batch, &priorities);
      ++updates;
    }
  }
  EXPECT_GT(accepted, 100);
  EXPECT_GT(updates, 5);
  for (float w : trainer.OnlineWeights()) ASSERT_TRUE(std::isfinite(w));

  for (int i = 0; i < 400; ++i) {
    proto::EpisodeRecord r;
    r.set_outcome(static_cast<proto::Outcome>(rng() % 8));
    r.set_steps(static_cast<int32_t>(rng() % 3 == 0 ? rng() : rng() % 2000));
    r.set_episode_return(value());
    r.set_path_length_m(value());
    r.set_shortest_path_m(value());
    r.set_spl(value());
    r.set_max_log10_det(value());
    r.set_mean_log10_det(value());
    r.set_unsafe_steps(static_cast<int32_t>(rng() % 3000));
    r.set_unsafe_reach_m(value());
    r.set_final_position_error_m(value());
    r.set_map(std::string(rng() % 400, static_cast<char>(rng() % 128)));
    const char* field = common::EpisodeRejection(r, limits);
    if (field == nullptr) {
      EXPECT_GE(r.steps(), 1);
      EXPECT_LE(r.spl(), 1.0);
      EXPECT_TRUE(std::isfinite(r.episode_return()));
      EXPECT_TRUE(std::isfinite(r.unsafe_reach_m()));
      EXPECT_GE(r.unsafe_reach_m(), 0.0);
    }
  }
}

}  // namespace
}  // namespace lsnav::tests
