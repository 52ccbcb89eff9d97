// Fig. 6 as acceptance: `lsnav locdemo` for seeds 1-3 shows the shipped LOST signal
// warning before the pose error grows (threshold from `lsnav calibrate`).
#include <gtest/gtest.h>

#include "tests/temp_path.h"
#include <google/protobuf/util/json_util.h>

#include <cmath>

#include "lsnav/proto/localisation.pb.h"
#include "tests/run_process.h"

namespace {

using lsnav::tests::Execute;

lsnav::proto::LocDemoSummary RunLocDemo(int seed) {
  const auto run = Execute(std::string(LSNAV_BIN) + " locdemo --map room_corridor --json --seed " + std::to_string(seed));
  EXPECT_EQ(run.exit_code, 0) << run.out;
  lsnav::proto::LocDemoSummary summary;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(run.out, &summary).ok()) << run.out;
  return summary;
}

class LocDemo : public ::testing::TestWithParam<int> {};

TEST_P(LocDemo, TheLostSignalWarnsBeforeTheErrorGrows) {
  const auto s = RunLocDemo(GetParam());
  EXPECT_GT(s.entry_step(), 0);
  EXPECT_GT(s.featureless_step(), s.entry_step());
  EXPECT_GE(s.det_ratio(), 100);  // the point-to-line det C itself
  // The threshold sits a factor 2 clear of both, in the signal's own unit.
  EXPECT_GE(s.margin_above_room(), 2.0) << "room p99 " << s.room_p99_signal();
  EXPECT_GE(s.margin_below_featureless(), 2.0) << "featureless median " << s.featureless_median_signal();
  EXPECT_LE(s.steps_to_threshold(), 10);
  EXPECT_GE(s.flagged_fraction(), 0.95);
  EXPECT_EQ(s.room_false_alarms(), 0);
  EXPECT_LE(s.error_at_detection_m(), 0.05);
  EXPECT_GE(s.error_at_detection_m(), 0);
  EXPECT_LE(s.room_max_error_m(), 0.05);
  EXPECT_LE(s.room_p95_error_m(), 0.035);
  EXPECT_GT(s.final_error_m(), 1.0);  // and localisation does fail in the corridor
}

INSTANTIATE_TEST_SUITE_P(Seeds, LocDemo, ::testing::Values(1, 2, 3));

TEST(LocDemoOutput, WritesCsvAndSvg) {
  const std::string dir = lsnav::tests::TempPath("");
  const auto run = Execute(std::string(LSNAV_BIN) + " locdemo --seed 1 --csv " + dir + "ld.csv --svg " + dir + "ld.svg");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(Execute("xmllint --noout " + dir + "ld.svg").exit_code, 0);
  const auto head = Execute("head -1 " + dir + "ld.csv");
  EXPECT_NE(head.out.find("log10_det_point_to_line"), std::string::npos) << head.out;
}

}  // namespace
