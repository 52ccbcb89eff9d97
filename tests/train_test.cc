// `lsnav train --inprocess` end to end on a small budget: it trains, writes its run
// directory, and the summary's rates come from the per-episode records.
#include <gtest/gtest.h>

#include "tests/temp_path.h"
#include <google/protobuf/util/json_util.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lsnav/proto/episode.pb.h"
#include "tests/run_process.h"

namespace {

using lsnav::tests::Execute;

TEST(TrainInProcess, WritesARunDirectory) {
  const std::string out = lsnav::tests::TempPath("train_run");
  std::filesystem::remove_all(out);
  const auto run = Execute(std::string(LSNAV_BIN) + " train --inprocess --map open_room --updates 30 --minutes 2 --out " +
                           out + " --set replay.min_size_to_sample=50 --set env.max_steps=50");  // episodes end within the short run
  ASSERT_EQ(run.exit_code, 0) << run.out;
  for (const char* file : {"config.textproto", "episodes.jsonl", "trajectories.jsonl", "progress.csv", "checkpoint.pt",
                           "model.pt", "curve.svg", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
  }
  // Every 10th episode's trajectory, one JSON object a line.
  std::ifstream trajectories(out + "/trajectories.jsonl");
  int trajectory_lines = 0;
  for (std::string line; std::getline(trajectories, line); ++trajectory_lines) {
    lsnav::proto::Trajectory trajectory;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(line, &trajectory).ok()) << line;
    EXPECT_GT(trajectory.true_poses_size(), 0);
  }
  EXPECT_GT(trajectory_lines, 0);
  std::stringstream text;
  text << std::ifstream(out + "/summary.json").rdbuf();
  lsnav::proto::TrainingSummary summary;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(text.str(), &summary).ok()) << text.str();
  EXPECT_GE(summary.updates(), 30);
  EXPECT_EQ(summary.commit().size() >= 40 || summary.commit() == "unknown", true) << summary.commit();
  EXPECT_EQ(summary.config_hash().size(), 16u) << summary.config_hash();
  EXPECT_GT(summary.env_steps(), 0);
  // --map trains on that map alone, although the shipped config lists training maps.
  EXPECT_EQ(summary.map(), "open_room");
  // Recount the last 100 episodes' successes from the records.
  std::ifstream records(out + "/episodes.jsonl");
  std::vector<int> outcomes;
  // The steady rate counts the steps of the episodes recorded from the first update on.
  ASSERT_GT(summary.training_seconds(), 0);
  ASSERT_LT(summary.training_seconds(), summary.wall_seconds());
  const double first_update = summary.wall_seconds() - summary.training_seconds();
  int64_t steady_steps = 0;
  for (std::string line; std::getline(records, line);) {
    lsnav::proto::EpisodeRecord record;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(line, &record).ok()) << line;
    outcomes.push_back(record.outcome());
    // Up to the end of training (wall_seconds): an episode that ends after it is not counted.
    if (record.wall_seconds() >= first_update && record.wall_seconds() <= summary.wall_seconds()) {
      steady_steps += record.steps();
    }
  }
  EXPECT_NEAR(summary.steady_env_steps_per_s() * summary.training_seconds(), steady_steps, 1e-6 * steady_steps);
  EXPECT_NEAR(summary.steady_updates_per_s() * summary.training_seconds(), summary.updates() - 1, 1e-6);
  ASSERT_EQ(static_cast<int64_t>(outcomes.size()), summary.episodes());
  const size_t from = outcomes.size() > 100 ? outcomes.size() - 100 : 0;
  int successes = 0;
  for (size_t i = from; i < outcomes.size(); ++i) successes += outcomes[i] == lsnav::proto::SUCCESS;
  EXPECT_DOUBLE_EQ(summary.success_rate_last_100(),
                   outcomes.empty() ? 0.0 : static_cast<double>(successes) / (outcomes.size() - from));
}

TEST(Train, ABadActorCountIsOneLineAndAFailure) {
  const auto run = Execute(std::string(LSNAV_BIN) + " train --actors 0 --minutes 1");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(lsnav::tests::CountLines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("--actors"), std::string::npos) << run.out;
}

}  // namespace
