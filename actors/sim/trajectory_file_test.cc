#include "actors/sim/trajectory_file.h"

#include <gtest/gtest.h>

#include "tests/temp_path.h"

#include <filesystem>

namespace lsnav::actors::sim {
namespace {

TEST(TrajectoryFile, RoundTripsAndReportsBadLines) {
  const std::filesystem::path path = tests::TempPath("traj.jsonl");
  std::filesystem::remove(path);
  {
    TrajectoryWriter writer(path.string());
    ASSERT_TRUE(writer.ok());
    proto::Trajectory t;
    t.set_map("corridor");
    t.set_outcome(proto::LOST);
    auto* p = t.add_true_poses();
    p->set_x(1.5);
    p->set_theta(0.25);
    writer.Append(t);
    t.set_outcome(proto::SUCCESS);
    writer.Append(t);
  }
  std::vector<proto::Trajectory> read;
  std::string error;
  ASSERT_TRUE(ReadTrajectories(path.string(), &read, &error)) << error;
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].outcome(), proto::LOST);
  EXPECT_EQ(read[1].true_poses(0).x(), 1.5);

  std::ofstream(path, std::ios::app) << "{\"outcome\": \"NOT_AN_OUTCOME\"}\n";
  read.clear();
  EXPECT_FALSE(ReadTrajectories(path.string(), &read, &error));
  EXPECT_NE(error.find(path.string() + ":3:"), std::string::npos) << error;
}

}  // namespace
}  // namespace lsnav::actors::sim
