// `lsnav bench map` as a user runs it: one JSON object whose grid agrees with the per-cell
// rule on every shipped map it times, and one clear line for a map it cannot load. Its
// timings are not judged here (they belong to the benchmark), only that it produced them.
#include <gtest/gtest.h>
#include <google/protobuf/util/json_util.h>

#include <string>

#include "lsnav/proto/bench.pb.h"
#include "tests/run_process.h"

namespace {

using lsnav::tests::Execute;

TEST(BenchMap, TimesTheLoadAndTheSamplerGridThatMatchesThePerCellRule) {
  for (const std::string map : {"train", "corridor"}) {
    const auto run = Execute(std::string(LSNAV_BIN) + " bench map --set simulator.map=" + map + " --loads 2 --json");
    ASSERT_EQ(run.exit_code, 0) << run.out;
    lsnav::proto::MapBenchmark bench;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(run.out, &bench).ok()) << run.out;
    EXPECT_EQ(bench.map(), map);
    EXPECT_EQ(bench.loads(), 2);
    EXPECT_EQ(bench.cells_differing(), 0) << map;
    EXPECT_GT(bench.grid_cells(), 1000) << map;
    EXPECT_GT(bench.load_ms(), 0);
    EXPECT_GT(bench.cached_load_ms(), 0);
    EXPECT_GT(bench.sampler_grid_ms(), 0);
    EXPECT_GT(bench.per_cell_rule_ms(), 0);
    EXPECT_GT(bench.per_cell_rule_over_grid(), 0);
  }
}

TEST(BenchMap, AMissingMapIsOneLineAndAFailure) {
  const auto run = Execute(std::string(LSNAV_BIN) + " bench map --set simulator.map=/nonexistent/map.textproto --loads 1");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(lsnav::tests::CountLines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("/nonexistent/map.textproto"), std::string::npos) << run.out;
}

}  // namespace
