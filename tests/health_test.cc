// Localisation health as acceptance (issue 11): the shipped LOST detector against the
// drift label on `train`, a localisable pilastered corridor that must stay quiet, a
// warehouse's aisles that must be flagged, and the map of where it all happens.
#include <gtest/gtest.h>

#include <google/protobuf/util/json_util.h>

#include "lsnav/proto/episode.pb.h"
#include "lsnav/proto/localisation.pb.h"
#include "tests/run_process.h"
#include "tests/temp_path.h"

namespace {

using lsnav::tests::Execute;

template <typename Message>
Message RunJson(const std::string& args) {
  const auto run = Execute(std::string(LSNAV_BIN) + " " + args + " --json");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  Message m;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(run.out, &m).ok()) << run.out;
  return m;
}

TEST(Calibrate, TheShippedDetectorIsQuietOnOrdinaryTravelAndCatchesDriftInTime) {
  // Scripted, goal-seeker and wander drives on `train`, LOST termination off.
  const auto report = RunJson<lsnav::proto::CalibrationReport>("calibrate --map train");
  EXPECT_GT(report.negative_travel_m(), 500);
  EXPECT_GT(report.configured().stretches(), 50);
  EXPECT_LE(report.configured().false_alarms_per_100m(), 1.0);
  EXPECT_GE(report.configured().caught_in_time(), 0.85);
  ASSERT_EQ(report.candidates_size(), 10);
  for (const auto& c : report.candidates()) {
    EXPECT_GT(c.roc_auc(), 0.5) << c.name();  // reported for every candidate
  }
  // The drawn UNSAFE corridors agree with the drift: the degrading scans are in them.
  EXPECT_GT(report.positive_inside_unsafe(), 0.7);
  EXPECT_LT(report.negative_inside_unsafe(), 0.05);
}

TEST(Calibrate, GoingDownAnAisleIsFlagged) {
  // An entry is a visit with at least 3 m inside an aisle, not a turn at its mouth.
  const auto report = RunJson<lsnav::proto::CalibrationReport>("calibrate --map aisles --trajectories 40");
  ASSERT_GT(report.unsafe_entries(), 30);
  // Of the visits whose estimate really degraded, nearly all.
  EXPECT_GE(report.degrading_unsafe_entries_flagged(), 0.95 * report.degrading_unsafe_entries());
  EXPECT_GE(static_cast<double>(report.unsafe_entries_flagged()) / report.unsafe_entries(), 0.9)
      << report.unsafe_entries_flagged() << " of " << report.unsafe_entries();
}

TEST(Calibrate, AnUnknownDriverIsOneClearLine) {
  const auto run = Execute(std::string(LSNAV_BIN) + " calibrate --drivers scripted,bogus");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.out.find("unknown driver 'bogus'"), std::string::npos) << run.out;
}

TEST(Calibrate, TheCsvHoldsEveryScanWithEveryCandidatesScore) {
  const std::string csv = lsnav::tests::TempPath("scans.csv");
  const auto run = Execute(std::string(LSNAV_BIN) + " calibrate --map corridor --drivers scripted --trajectories 2 --csv " + csv);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(Execute("head -1 " + csv).out,
            "trajectory,travel_m,error_m,label,x,y,theta,in_unsafe,configured_score,det_c_point_to_line,"
            "det_c_map_gradient,worst_std,worst_std_3_of_5,filter_q1e-3,filter_q1e-2,filter_q1e-3_gated,"
            "odometry_10,odometry_25,odometry_50\n");
  // Every row as wide as the header, and more than a handful of scans.
  EXPECT_EQ(Execute("awk -F, 'NF != 19' " + csv + " | wc -l").out, "0\n");
  EXPECT_GT(std::stoi(Execute("wc -l < " + csv).out), 100);
}

TEST(Config, TheOldThresholdFieldIsRejectedByName) {
  const std::string file = lsnav::tests::TempPath("old.textproto");
  Execute("sed 's/  lost_termination: true/  det_threshold: 1.2e-16\\n  lost_termination: true/' configs/paper.textproto > " +
          file);
  const auto run = Execute(std::string(LSNAV_BIN) + " config check " + file);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.out.find("det_threshold"), std::string::npos) << run.out;
}

TEST(Rollout, TheGoalSeekerCrossesThePilasteredCorridorWithTheScanMatcherPose) {
  const auto s = RunJson<lsnav::proto::RolloutSummary>(
      "rollout --map pilaster_corridor --scenario all --episodes 40 --policy goal_seeker --pose scan_matcher");
  EXPECT_GE(s.rates().success(), 0.9);
  EXPECT_LE(s.rates().lost(), 0.05);
}

TEST(LocMap, DrawsTheSignalAndTheDriftAsValidSvg) {
  const std::string svg = lsnav::tests::TempPath("locmap.svg");
  const auto run = Execute(std::string(LSNAV_BIN) + " locmap --map corridor --trajectories 3 --out " + svg);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(Execute("xmllint --noout " + svg).exit_code, 0);
  EXPECT_NE(Execute("grep -c 'class=\"cell\"' " + svg).out, "0\n");
  // The README's picture is committed and parses too.
  EXPECT_EQ(Execute("xmllint --noout docs/train_locmap.svg").exit_code, 0);
}

}  // namespace
