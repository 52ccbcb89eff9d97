// Runs lsnav, lsnav-actor and lsnav-learner as a user would and checks exit codes
// and messages.
#include <gtest/gtest.h>

#include "tests/temp_path.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/run_process.h"

namespace {

using lsnav::tests::CountLines;
using lsnav::tests::Execute;
using lsnav::tests::ProcessResult;

// A copy of the paper config with `from` replaced by `to`, in a temporary file.
std::string EditedPaperConfig(const std::string& from, const std::string& to,
                              const std::string& name) {
  std::ifstream in("configs/paper.textproto");
  std::stringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  const auto at = content.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  content.replace(at, from.size(), to);
  const std::string path = lsnav::tests::TempPath(name);
  std::ofstream(path) << content;
  return path;
}

const std::string kLsnav = LSNAV_BIN;

TEST(Cli, PaperConfigChecks) {
  const ProcessResult run = Execute(kLsnav + " config check configs/paper.textproto");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_TRUE(std::regex_match(run.out, std::regex("configs/paper.textproto: valid \\(config hash [0-9a-f]{16}\\)\n")))
      << run.out;
  const auto hash = [](const ProcessResult& check) { return check.out.substr(check.out.find("(")); };
  // The same config reached through bases has the same hash: `localisable_anneal` puts
  // back on `paper_method` the shaping and the annealed rate that `paper_method` takes off
  // the shipped config, which makes it `single_map`, the shipped config on `train` alone.
  const ProcessResult same = Execute(kLsnav + " config check configs/experiments/localisable_anneal.textproto");
  const ProcessResult single_map = Execute(kLsnav + " config check configs/experiments/single_map.textproto");
  EXPECT_EQ(hash(same), hash(single_map));
  EXPECT_NE(hash(same), hash(run));
  // So does `full`, which is the shipped config under another experiment_id, since the id
  // only names the run; a changed seed does not.
  const ProcessResult full = Execute(kLsnav + " config check configs/experiments/full.textproto");
  EXPECT_EQ(hash(full), hash(run));
  const ProcessResult other = Execute(kLsnav + " config check configs/paper.textproto --set seed=2");
  EXPECT_NE(hash(other), hash(run));
}

TEST(Cli, PositiveRLostIsRejectedByName) {
  const std::string path = EditedPaperConfig("r_lost: -100", "r_lost: 5", "lsnav_rlost.textproto");
  const ProcessResult run = Execute(kLsnav + " config check " + path);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.out, "env.reward.r_lost: must be < 0, got 5\n");
}

TEST(Cli, SyntaxErrorGivesLineNumber) {
  const std::string path =
      EditedPaperConfig("goal_tolerance: 0.2", "goal_tolerance 0.2", "lsnav_syntax.textproto");
  std::ifstream in(path);
  int line = 0;
  for (std::string l; std::getline(in, l);) {
    ++line;
    if (l.find("goal_tolerance 0.2") != std::string::npos) break;
  }
  const ProcessResult run = Execute(kLsnav + " config check " + path);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(CountLines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find(path + ":" + std::to_string(line + 0) + ":"), std::string::npos)
      << "expected line " << line << " in: " << run.out;
}

TEST(Cli, UnknownFieldIsNamed) {
  const std::string path =
      EditedPaperConfig("goal_tolerance: 0.2", "goal_tolerence: 0.2", "lsnav_unknown.textproto");
  const ProcessResult run = Execute(kLsnav + " config check " + path);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.out.find("goal_tolerence"), std::string::npos) << run.out;
  EXPECT_EQ(CountLines(run.out), 1) << run.out;
}

TEST(Cli, SetOverrideIsValidated) {
  const ProcessResult run = Execute(kLsnav + " config check configs/paper.textproto --set env.reward.r_lost=5");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.out, "env.reward.r_lost: must be < 0, got 5\n");
}

TEST(Cli, ARateLimiterThatWouldDeadlockIsRejectedInOneLineNamingTheFields) {
  const ProcessResult run =
      Execute(kLsnav + " config check configs/paper.textproto --set replay.samples_per_insert_tolerance=1");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(CountLines(run.out), 1) << run.out;
  for (const char* field : {"replay.samples_per_insert_tolerance", "replay.samples_per_insert", "learner.batch_size"}) {
    EXPECT_NE(run.out.find(field), std::string::npos) << run.out;
  }
}

TEST(Cli, SetOverrideOfUnknownFieldIsNamed) {
  const ProcessResult run = Execute(kLsnav + " config check --set env.reward.r_los=5");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.out.find("env.reward.r_los: no such field"), std::string::npos) << run.out;
}

TEST(Cli, PrintShowsEffectiveConfig) {
  const ProcessResult run = Execute(kLsnav + " config print --set seed=42 --set simulator.map=corridor");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("seed: 42"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("map: \"corridor\""), std::string::npos) << run.out;
}

TEST(Cli, EveryExecutableAnswersHelp) {
  for (const std::string& bin : {kLsnav, std::string(LSNAV_ACTOR_BIN), std::string(LSNAV_LEARNER_BIN)}) {
    const ProcessResult run = Execute(bin + " --help");
    EXPECT_EQ(run.exit_code, 0) << bin << ": " << run.out;
    EXPECT_NE(run.out.find("--help"), std::string::npos) << run.out;
  }
  const ProcessResult run = Execute(kLsnav + " --help");
  EXPECT_NE(run.out.find("config"), std::string::npos) << run.out;
}

TEST(Cli, UnknownFlagGivesOneLineAndFails) {
  for (const std::string& bin : {kLsnav, std::string(LSNAV_ACTOR_BIN), std::string(LSNAV_LEARNER_BIN)}) {
    const ProcessResult run = Execute(bin + " --no-such-flag");
    EXPECT_NE(run.exit_code, 0) << bin;
    EXPECT_EQ(CountLines(run.out), 1) << bin << ": " << run.out;
  }
}

// Each restart takes seconds of a learner's budget sized by the count, so the count is
// bounded before anything is spawned.
TEST(Cli, BenchRestartRefusesACountOutOfRangeInOneLine) {
  const ProcessResult run = Execute(kLsnav + " bench restart --restarts 101");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(CountLines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("--restarts wants 1 to 100, got 101"), std::string::npos) << run.out;
}

// (Their good runs are in distributed_test.)
TEST(Cli, ActorAndLearnerRejectABadConfigInOneLine) {
  for (const std::string& bin : {std::string(LSNAV_ACTOR_BIN), std::string(LSNAV_LEARNER_BIN)}) {
    const ProcessResult bad = Execute(bin + " --set learner.gamma=2");
    EXPECT_NE(bad.exit_code, 0) << bin;
    EXPECT_EQ(bad.out, "learner.gamma: must be in (0, 1), got 2\n") << bin;
  }
}

TEST(Cli, LearnerResumeOfADirectoryWithoutCheckpointIsOneLine) {
  const ProcessResult bad = Execute(std::string(LSNAV_LEARNER_BIN) + " --resume /nonexistent/run");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(bad.out, "--resume: /nonexistent/run/checkpoint.pt does not exist\n");
}

}  // namespace
