#include "learner/run_recorder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "common/cli/json_output.h"

namespace lsnav::learner {
namespace {

proto::EpisodeRecord Record(proto::Outcome outcome, int steps, double seconds) {
  proto::EpisodeRecord r;
  r.set_map("open_room");
  r.set_outcome(outcome);
  r.set_steps(steps);
  r.set_wall_seconds(seconds);
  return r;
}

std::string Log(const std::vector<proto::EpisodeRecord>& records) {
  std::string text;
  for (const auto& r : records) text += common::ToJson(r) + "\n";
  return text;
}

TEST(SummariseRun, RatesSumToOneTotalsCoverTheRunAndRatesThisSessionsTrainingTime) {
  std::vector<proto::EpisodeRecord> records;
  // An earlier session (before the clock offset of 100 s), this one, and a drain after 200 s.
  for (int i = 0; i < 50; ++i) records.push_back(Record(proto::COLLISION, 10, 1 + i));
  const proto::Outcome cycle[] = {proto::SUCCESS, proto::SUCCESS, proto::LOST, proto::FALSE_ARRIVAL, proto::TIMEOUT};
  for (int i = 0; i < 100; ++i) records.push_back(Record(cycle[i % 5], 20, 101 + i));
  records.push_back(Record(proto::SUCCESS, 1000, 205));
  std::istringstream log(Log(records) + "{\"outcome\": \"SUCC");  // and a line cut by a kill
  RunFacts facts;
  facts.configured_map = "unused";
  facts.clock_offset = 100;
  facts.first_update_seconds = 150;
  facts.training_end_seconds = 200;
  facts.counts.set_updates(1500);
  facts.counts.set_resumed_from_update(1000);
  facts.counts.set_sequences_inserted(300);

  const proto::TrainingSummary s = SummariseRun(facts, log);
  EXPECT_EQ(s.episodes(), 151);
  EXPECT_EQ(s.map(), "open_room");
  const double sum = s.success_rate_last_100() + s.lost_rate_last_100() + s.collision_rate_last_100() +
                     s.false_arrival_rate_last_100() + s.timeout_rate_last_100();
  EXPECT_DOUBLE_EQ(sum, 1.0);
  EXPECT_EQ(s.env_steps(), 50 * 10 + 100 * 20 + 1000);
  EXPECT_DOUBLE_EQ(s.wall_seconds(), 200);
  // This session: 100 s of training; its episodes up to 200 s, not the drain's.
  EXPECT_DOUBLE_EQ(s.env_steps_per_s(), 100 * 20 / 100.0);
  EXPECT_DOUBLE_EQ(s.updates_per_s(), 500 / 100.0);
  EXPECT_DOUBLE_EQ(s.sequences_per_s(), 3.0);
  EXPECT_DOUBLE_EQ(s.training_seconds(), 50);
  EXPECT_DOUBLE_EQ(s.steady_env_steps_per_s(), 51 * 20 / 50.0);  // the 51 episodes at 150..200 s
  EXPECT_DOUBLE_EQ(s.steady_updates_per_s(), 499 / 50.0);
  EXPECT_EQ(s.resumed_from_update(), 1000);
}

TEST(SummariseRun, ARunOnSeveralMapsSaysHowManyNotTheLastOnesName) {
  std::vector<proto::EpisodeRecord> records;
  for (int i = 0; i < 6; ++i) {
    records.push_back(Record(proto::SUCCESS, 10, 1 + i));
    records.back().set_map(i % 3 == 0 ? "train" : "generated:" + std::to_string(i % 3));
  }
  std::istringstream log(Log(records));
  RunFacts facts;
  facts.configured_map = "train";
  facts.training_end_seconds = 10;
  EXPECT_EQ(SummariseRun(facts, log).map(), "3 maps");
}

TEST(SummariseRun, NoEpisodesAndNoUpdatesGiveZerosNotNaN) {
  std::istringstream empty;
  RunFacts facts;
  facts.configured_map = "open_room";
  facts.training_end_seconds = 0;
  const proto::TrainingSummary s = SummariseRun(facts, empty);
  EXPECT_EQ(s.map(), "open_room");
  EXPECT_EQ(s.episodes(), 0);
  EXPECT_EQ(s.env_steps_per_s(), 0);
  EXPECT_EQ(s.training_seconds(), 0);
  EXPECT_EQ(s.seconds_to_90_percent(), -1);
}

TEST(RunRecorder, AResumedRecorderCarriesOnTheWindowAndTheClock) {
  const std::string dir = ::testing::TempDir() + "/recorder_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::string error;
  {
    auto first = RunRecorder::Open(dir, false, &error);
    ASSERT_NE(first, nullptr) << error;
    for (int i = 0; i < 4; ++i) first->AddEpisode(Record(i < 3 ? proto::SUCCESS : proto::LOST, 5, 0), 10.0 + i);
    first->AddProgress(14, 3, first->window());
  }
  auto resumed = RunRecorder::Open(dir, true, &error);
  ASSERT_NE(resumed, nullptr) << error;
  EXPECT_DOUBLE_EQ(resumed->clock_offset(), 13.0);
  const RunRecorder::Window w = resumed->window();
  EXPECT_EQ(w.episodes, 4);
  EXPECT_DOUBLE_EQ(w.success, 0.75);
  EXPECT_DOUBLE_EQ(w.lost, 0.25);
  resumed->AddEpisode(Record(proto::SUCCESS, 5, 0), 20);
  RunFacts facts;
  facts.clock_offset = resumed->clock_offset();
  facts.training_end_seconds = 21;
  proto::TrainingSummary summary;
  ASSERT_TRUE(resumed->Finish(facts, &summary, &error)) << error;
  EXPECT_EQ(summary.episodes(), 5);
  EXPECT_TRUE(std::filesystem::exists(dir + "/curve.svg"));
  proto::TrainingSummary on_disk;
  ASSERT_TRUE(common::ReadJsonFile(dir + "/summary.json", &on_disk));
  EXPECT_EQ(on_disk.SerializeAsString(), summary.SerializeAsString());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lsnav::learner
