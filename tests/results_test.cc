// `lsnav results`: reproduce.sh's result files become tables with each seed's value and
// the mean, and the comparisons carry a 95% interval of the difference.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/run_process.h"
#include "tests/temp_path.h"

namespace {

using lsnav::tests::Execute;

std::string Result(const std::string& experiment, int seed, double corridor_success,
                   const std::string& commit = "0123456789abcdef0123456789abcdef01234567") {
  const int episodes = 50;
  return "{\"experiment\":\"" + experiment + "\",\"seed\":" + std::to_string(seed) +
         ",\"training\":{\"episodes\":3000,\"wall_seconds\":900,\"success_rate_last_100\":0.8,"
         "\"commit\":\"" + commit + "\"},"
         "\"evaluations\":[{\"name\":\"corridor\",\"summary\":{\"episodes\":" + std::to_string(episodes) +
         ",\"rates\":{\"success\":" + std::to_string(corridor_success) + ",\"collision\":" +
         std::to_string(1 - corridor_success) + "}}}]}";
}

TEST(Results, TablesShowTheMeanAndEachSeedAndTheComparisonsInterval) {
  std::vector<std::string> files;
  const std::pair<const char*, double> runs[] = {{"full", 0.9}, {"full", 0.8}, {"mlp", 0.5}, {"mlp", 0.4}};
  for (size_t i = 0; i < 4; ++i) {
    files.push_back(lsnav::tests::TempPath("result_" + std::to_string(i) + ".json"));
    std::ofstream(files.back()) << Result(runs[i].first, static_cast<int>(i % 2) + 1, runs[i].second);
  }
  const auto run = Execute(std::string(LSNAV_BIN) + " results " + files[0] + " " + files[1] + " " + files[2] + " " +
                           files[3]);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("| full | 50 | **85.0** (90.0 / 80.0) |"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("| mlp | 50 | **45.0** (50.0 / 40.0) |"), std::string::npos) << run.out;
  // Pooled: 85 of 100 against 45 of 100, +40 points, well clear of zero.
  EXPECT_NE(run.out.find("success on `corridor`, full − mlp: +40.0 points, 95% interval [+"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("(85 of 100 vs 45 of 100 episodes, seeds pooled): significant at 5%"), std::string::npos)
      << run.out;
  EXPECT_LT(run.out.find("| full |"), run.out.find("| mlp |"));
}

TEST(Results, TheAblationsCorridorEntriesAreComparedWithFull) {
  const std::string full = lsnav::tests::TempPath("full_entries.json");
  const std::string ablation = lsnav::tests::TempPath("no_rlost_geodesic_entries.json");
  auto write = [](const std::string& path, const std::string& experiment, double entries) {
    std::ofstream(path) << "{\"experiment\":\"" << experiment << "\",\"seed\":1,\"evaluations\":[{\"name\":"
                           "\"corridor\",\"summary\":{\"episodes\":50,\"unsafe_entry_rate\":" << entries << "}}]}";
  };
  write(full, "full", 0.1);
  write(ablation, "no_rlost_geodesic", 1.0);
  const auto run = Execute(std::string(LSNAV_BIN) + " results " + ablation + " " + full);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("unsafe entry on `corridor`, no_rlost_geodesic − full: +90.0 points, 95% interval [+"),
            std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(50 of 50 vs 5 of 50 episodes, seeds pooled): significant at 5%"), std::string::npos)
      << run.out;
  // Without a `no_rlost` result that comparison is left out, not printed empty.
  EXPECT_EQ(run.out.find("no_rlost − full"), std::string::npos) << run.out;
  EXPECT_LT(run.out.find("| full |"), run.out.find("| no_rlost_geodesic |"));
}

TEST(Results, TheCommitColumnKeepsADirtyBuildsMark) {
  const std::string clean = lsnav::tests::TempPath("clean.json"), dirty = lsnav::tests::TempPath("dirty.json");
  std::ofstream(clean) << Result("mlp", 1, 0.5);
  std::ofstream(dirty) << Result("mlp", 2, 0.5, "fedcba9876543210fedcba9876543210fedcba98-dirty");
  const auto run = Execute(std::string(LSNAV_BIN) + " results " + clean + " " + dirty);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("| 0123456789ab, fedcba987654-dirty |"), std::string::npos) << run.out;
}

TEST(Results, AFileThatIsNotAResultIsOneLineNamingIt) {
  const std::string bad = lsnav::tests::TempPath("bad.json");
  std::ofstream(bad) << "{\"episodes\": 3}";
  const auto run = Execute(std::string(LSNAV_BIN) + " results " + bad);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(lsnav::tests::CountLines(run.out), 1) << run.out;
  EXPECT_EQ(run.out.rfind(bad + ": not a reproduce.sh result", 0), 0u) << run.out;

  // A rate outside [0, 1] (NaN included) or an impossible episode count is named.
  for (const char* rate : {"1.5", "\"NaN\""}) {
    std::ofstream(bad) << "{\"experiment\":\"full\",\"evaluations\":[{\"name\":\"train\",\"summary\":"
                          "{\"episodes\":200,\"rates\":{\"success\":" << rate << "}}}]}";
    const auto wrong = Execute(std::string(LSNAV_BIN) + " results " + bad);
    EXPECT_NE(wrong.exit_code, 0);
    EXPECT_EQ(lsnav::tests::CountLines(wrong.out), 1) << wrong.out;
    EXPECT_NE(wrong.out.find("evaluations[0].summary.rates.success: "), std::string::npos) << wrong.out;
  }
  // The ablations' comparison pools the unsafe-entry rate, so it is checked like the others.
  std::ofstream(bad) << "{\"experiment\":\"no_rlost_geodesic\",\"evaluations\":[{\"name\":\"corridor\","
                        "\"summary\":{\"episodes\":50,\"unsafe_entry_rate\":2}}]}";
  const auto entries = Execute(std::string(LSNAV_BIN) + " results " + bad);
  EXPECT_NE(entries.exit_code, 0);
  EXPECT_EQ(lsnav::tests::CountLines(entries.out), 1) << entries.out;
  EXPECT_NE(entries.out.find("evaluations[0].summary.unsafe_entry_rate: 2"), std::string::npos) << entries.out;
  std::ofstream(bad) << "{\"experiment\":\"full\",\"evaluations\":[{\"name\":\"train\",\"summary\":"
                        "{\"episodes\":-3}}]}";
  const auto negative = Execute(std::string(LSNAV_BIN) + " results " + bad);
  EXPECT_NE(negative.out.find("evaluations[0].summary.episodes: -3"), std::string::npos) << negative.out;
}

}  // namespace
