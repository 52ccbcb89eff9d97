// summary.json means the same whichever way a run is made: the same short run through
// `lsnav train --inprocess` and through `--actors 1` (lsnav-learner + lsnav-actor over
// Fast DDS) gives the same fields, and each obeys the invariants the one formula
// (learner/run_recorder.h: SummariseRun) promises.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lsnav/proto/episode.pb.h"
#include "tests/run_process.h"
#include "tests/temp_path.h"

namespace lsnav::tests {
namespace {

constexpr int kDomain = 140;  // outside distributed_test's 20..99

struct TrainedRun {
  proto::TrainingSummary summary;
  std::set<std::string> keys;  // summary.json's top-level fields
  std::vector<proto::EpisodeRecord> records;
};

std::string ReadFile(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

// The top-level keys of a flat-or-nested JSON object, without a JSON library: protobuf's
// own parser reads it into a Struct.
std::set<std::string> Keys(const std::string& json) {
  google::protobuf::Struct object;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(json, &object).ok()) << json;
  std::set<std::string> keys;
  for (const auto& [key, value] : object.fields()) keys.insert(key);
  return keys;
}

TrainedRun Train(const std::string& how, const std::string& name) {
  const std::string out = TempPath(name);
  std::filesystem::remove_all(out);
  const std::string command = std::string(LSNAV_BIN) + " train " + how +
                              " --map open_room --minutes 0.25 --out " + out +
                              // annealed over the first half of the 15 s
                              " --set learner.final_learning_rate=1e-4 --set learner.learning_rate_decay_budget=0.5" +
                              " --set transport.udp_interfaces=127.0.0.1 --set transport.domain_id=" +
                              std::to_string(kDomain) + " 2>&1";
  const ProcessResult result = Execute(command);
  EXPECT_EQ(result.exit_code, 0) << result.out;
  TrainedRun run;
  const std::string json = ReadFile(out + "/summary.json");
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(json, &run.summary).ok()) << json;
  run.keys = Keys(json);
  std::ifstream log(out + "/episodes.jsonl");
  for (std::string line; std::getline(log, line);) {
    proto::EpisodeRecord record;
    EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(line, &record).ok()) << line;
    run.records.push_back(record);
  }
  std::filesystem::remove_all(out);
  return run;
}

void ExpectInvariants(const TrainedRun& run, const std::string& how) {
  SCOPED_TRACE(how);
  const proto::TrainingSummary& s = run.summary;
  ASSERT_GT(s.episodes(), 0);
  EXPECT_EQ(s.episodes(), static_cast<int64_t>(run.records.size()));
  const double sum = s.success_rate_last_100() + s.collision_rate_last_100() + s.lost_rate_last_100() +
                     s.false_arrival_rate_last_100() + s.timeout_rate_last_100();
  EXPECT_NEAR(sum, 1.0, 1e-9);
  // Recounted from the log: the window's success rate, the totals, the steady span's steps.
  const size_t from = run.records.size() > 100 ? run.records.size() - 100 : 0;
  int successes = 0;
  int64_t steps = 0, steady_steps = 0, session_steps = 0;
  const double first_update = s.wall_seconds() - s.training_seconds();
  for (size_t i = 0; i < run.records.size(); ++i) {
    const proto::EpisodeRecord& r = run.records[i];
    if (i >= from) successes += r.outcome() == proto::SUCCESS;
    steps += r.steps();
    if (r.wall_seconds() <= s.wall_seconds()) session_steps += r.steps();
    if (r.wall_seconds() >= first_update && r.wall_seconds() <= s.wall_seconds()) steady_steps += r.steps();
    EXPECT_EQ(r.map(), "open_room");
  }
  EXPECT_DOUBLE_EQ(s.success_rate_last_100(), static_cast<double>(successes) / (run.records.size() - from));
  EXPECT_EQ(s.env_steps(), steps);
  EXPECT_NEAR(s.env_steps_per_s() * s.wall_seconds(), session_steps, 1e-6 * session_steps);
  ASSERT_GT(s.training_seconds(), 0);
  EXPECT_LT(s.training_seconds(), s.wall_seconds());
  EXPECT_NEAR(s.steady_env_steps_per_s() * s.training_seconds(), steady_steps, 1e-6 * steady_steps);
  EXPECT_NEAR(s.updates_per_s() * s.wall_seconds(), s.updates(), 1e-6 * s.updates());
  EXPECT_NEAR(s.steady_updates_per_s() * s.training_seconds(), s.updates() - 1, 1e-6 * s.updates());
  EXPECT_NEAR(s.sequences_per_s() * s.wall_seconds(), s.sequences_inserted(), 1e-6 * s.sequences_inserted());
  EXPECT_GT(s.sequences_inserted(), 0);
  EXPECT_GE(s.mean_policy_lag_updates(), 0);
  EXPECT_GT(s.updates(), 0);
  EXPECT_GE(s.weights_version_final(), 1u);
  // The run's budget was 15 s; training time is what the rates are over.
  EXPECT_NEAR(s.wall_seconds(), 15, 3);
  // Its rate annealed over the first half of that budget, in either way of running.
  EXPECT_NEAR(s.final_learning_rate(), 1e-4, 1e-12);
}

TEST(SummaryParity, InProcessAndOneActorOverDdsGiveTheSameFieldsWithTheSameMeaning) {
  const TrainedRun local = Train("--inprocess", "inprocess");
  const TrainedRun dds = Train("--actors 1", "actors1");
  ExpectInvariants(local, "--inprocess");
  ExpectInvariants(dds, "--actors 1");
  EXPECT_EQ(local.keys, dds.keys);
  // The transport's own counts are there in both; only over DDS do they hold anything.
  EXPECT_EQ(local.summary.sequences_sent_size(), 0);
  ASSERT_EQ(dds.summary.sequences_sent_size(), 1);
  EXPECT_EQ(dds.summary.sequences_sent().at("0"), dds.summary.sequences_received().at("0"));
  // Sequences inserted are the received ones that arrived before training stopped.
  EXPECT_LE(dds.summary.sequences_inserted(), dds.summary.sequences_received().at("0"));
}

}  // namespace
}  // namespace lsnav::tests
