#include "actors/env/nav_env.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "actors/env/observation.h"
#include "actors/sim/sim_test_maps.h"
#include "common/config/experiment_config.h"
#include "common/rl/sequence_check.h"

namespace lsnav::actors::env {
namespace {

constexpr int kStraight = 2;  // angular velocity 0 in the paper's action set

// The actors' detour curriculum is off: NavEnv never draws it, and the tests set shapings
// it does not go with.
proto::ExperimentConfig Config(std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), "actor.detour_start_fraction=0");
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, overrides, &config, &error)) << error;
  return config;
}

// Metres one step covers driving straight: the speed times the decision period.
double StepLength(const proto::ExperimentConfig& config) {
  return config.env().actions().linear_velocity() * config.simulator().scan_period_s() * config.env().action_repeat();
}

std::shared_ptr<const NavMap> Map(const std::string& name, const proto::ExperimentConfig& config) {
  std::string error;
  auto map = NavMap::Load(name, config, &error);
  EXPECT_NE(map, nullptr) << error;
  return map;
}

std::shared_ptr<const NavMap> Box(const proto::ExperimentConfig& config) {
  return std::make_shared<const NavMap>(sim::BoxRoom(6, 4), config);
}

// Drives straight until the episode ends; returns the last step.
EnvStep DriveStraight(NavEnv* env) {
  EnvStep step;
  do step = env->Step(kStraight); while (!step.done);
  return step;
}

TEST(NavEnv, ObservationHas74FloatsFromTheEstimatedPose) {
  const auto config = Config();
  NavEnv env(config, Box(config), 1);
  const auto& obs = env.ResetTo({1.0, 2.0, 0.0}, {4.0, 2.0}, "");
  ASSERT_EQ(obs.size(), 74u);
  EXPECT_NEAR(obs[72] * kGoalDistanceScale, 3.0, 0.02);
  EXPECT_NEAR(obs[73], 0.0, 0.01);
  EXPECT_NEAR(obs[0] * 3.5, 3.5, 1e-6);          // 5 m to the wall ahead: no return
  EXPECT_NEAR(obs[18] * 3.5, 2.0, 0.05);         // 90 degrees left: the wall at y = 4
}

TEST(Observation, GoalTermsFollowTheEstimateNotTheTruth) {
  const std::vector<float> beams(72, 1.0f);
  std::vector<float> truth_obs, offset_obs;
  const Eigen::Vector2d goal(3.0, 0.0);
  BuildObservation(beams, 3.5, {0.0, 0.0, 0.0}, goal, &truth_obs);
  // An estimate 1 m to the left and turned 90 degrees sees the goal elsewhere.
  BuildObservation(beams, 3.5, {0.0, 1.0, M_PI / 2}, goal, &offset_obs);
  EXPECT_NEAR(truth_obs[72] * kGoalDistanceScale, 3.0, 1e-6);
  EXPECT_NEAR(truth_obs[73], 0.0, 1e-6);
  EXPECT_NEAR(offset_obs[72] * kGoalDistanceScale, std::sqrt(10.0), 1e-5);
  EXPECT_NEAR(offset_obs[73] * M_PI, -M_PI / 2 - std::atan2(1.0, 3.0), 1e-5);
}

TEST(NavEnv, EnvObservationUsesTheDriftedEstimateInACorridor) {
  const auto config = Config({"env.lost_termination=false"});
  NavEnv env(config, Map("room_corridor", config), 3);
  env.ResetTo({4.0, 2.5, 0.0}, {18.0, 2.5}, "");
  EnvStep step;
  for (int i = 0; i < 400; ++i) step = env.Step(kStraight);
  const double drift = (step.truth.position() - step.estimate.position()).norm();
  ASSERT_GT(drift, 0.5);  // the matcher froze in the featureless corridor
  EXPECT_NEAR(step.observation[72] * kGoalDistanceScale, GoalDistance(step.estimate, env.goal()), 1e-4);
  EXPECT_GT(std::abs(step.observation[72] * kGoalDistanceScale - GoalDistance(step.truth, env.goal())), 0.4);
}

TEST(NavEnv, ShapingRewardIsDistanceRateTimesProgress) {
  const auto config = Config({"env.reward.shaping=ESTIMATED_STRAIGHT_LINE"});
  NavEnv env(config, Box(config), 1);
  env.ResetTo({1.0, 2.0, 0.0}, {5.0, 2.0}, "");
  double previous = GoalDistance(env.Step(kStraight).estimate, env.goal());
  double total = 0;
  for (int i = 0; i < 20; ++i) {
    const EnvStep& step = env.Step(kStraight);
    ASSERT_FALSE(step.done);
    const double distance = GoalDistance(step.estimate, env.goal());
    EXPECT_NEAR(step.reward, config.env().reward().distance_rate() * (previous - distance), 1e-9);
    total += step.reward;
    previous = distance;
  }
  // On average the progress of one step at full speed: 4 cm in the shipped 0.4 s step.
  EXPECT_NEAR(total / 20, config.env().reward().distance_rate() * StepLength(config), 0.01);
}

TEST(NavEnv, GeodesicShapingPaysTheTrueShortestPathsProgressNotTheStraightLines) {
  const auto config = Config({"env.reward.shaping=TRUE_GEODESIC"});
  // A wall across the room at x = 3 from y = 0 to y = 3: the goal lies behind it.
  auto nav_map = std::make_shared<const NavMap>(sim::WalledRoom(), config);
  NavEnv env(config, nav_map, 1);
  env.ResetTo({1.0, 1.0, 0.0}, {5.0, 1.0}, "");
  const sim::GeodesicField field = nav_map->ShapingFieldTo({5.0, 1.0});
  double previous = field.DistanceFrom({1.0, 1.0});
  double total = 0;
  for (int i = 0; i < 30; ++i) {  // 1.2 m straight at the wall, which is 2 m ahead
    const EnvStep& step = env.Step(kStraight);
    ASSERT_FALSE(step.done);
    const double distance = field.DistanceFrom(step.truth.position());
    EXPECT_NEAR(step.reward, config.env().reward().distance_rate() * (previous - distance), 1e-9);
    total += step.reward;
    previous = distance;
  }
  // The straight line would have paid 1.2 m of progress; toward the wall the path to the
  // goal over its end (3, 3) shortens by under half of that.
  EXPECT_LT(total, 0.5 * 1.2 * config.env().reward().distance_rate());
}

TEST(NavEnv, TheSafeShapingsPayNothingForHeadingIntoAnUnsafeCorridor) {
  // East from room A's corridor mouth: 0.7 m in the room, then 0.5 m into the UNSAFE corridor.
  double total[3] = {0, 0, 0};
  const char* shapings[3] = {"TRUE_GEODESIC", "TRUE_SAFE_GEODESIC", "TRUE_LOCALISABLE_GEODESIC"};
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(shapings[k]);
    const auto config = Config({std::string("env.reward.shaping=") + shapings[k], "env.lost_termination=false",
                                "env.reward.localisable_max_std_m=0.008"});
    NavEnv env(config, Map("corridor", config), 1);
    env.ResetTo({3.3, 2.0, 0.0}, {15.0, 2.0}, "");
    for (int i = 0; i < 30; ++i) {
      const EnvStep& step = env.Step(kStraight);
      ASSERT_FALSE(step.done);
      total[k] += step.reward;
    }
  }
  const double rate = Config().env().reward().distance_rate();
  EXPECT_GT(total[0], 0.9 * 1.2 * rate);  // the shortest path runs down the corridor
  EXPECT_LT(total[1], 0.0);               // the safe one starts at room A's north door
  EXPECT_GT(total[1], -0.8 * rate);        // and pays nothing once inside the corridor
  // The field from the scans alone, which the labels do not reach: the corridor's first
  // metres still see room A, so they are a pocket off the way round, and entering it costs.
  EXPECT_LT(total[2], 0.0);
}

// Straight down the corridor, where the safe field is frozen, and out into room B: on
// leaving it the safe path's length drops by the detour (over 15 m). Every step stays within
// what the learner accepts from an honest actor, and the drop is still paid in full.
TEST(NavEnv, AGeodesicJumpIsPaidOverSeveralDecisionsWithinTheLearnersBound) {
  const auto config = Config({"env.reward.shaping=TRUE_SAFE_GEODESIC", "env.lost_termination=false"});
  auto nav_map = Map("corridor", config);
  NavEnv env(config, nav_map, 1);
  const Eigen::Vector2d goal(16.0, 3.5);
  env.ResetTo({3.3, 2.0, 0.0}, goal, "");
  const sim::GeodesicField field = nav_map->ShapingFieldTo(goal);
  const double start_distance = field.DistanceFrom({3.3, 2.0});
  const double bound = common::SequenceShapeOf(config).max_abs_reward;
  double total = 0, largest = 0;
  EnvStep step;
  do {
    step = env.Step(kStraight);
    ASSERT_FALSE(step.done) << "at x = " << step.truth.x;
    EXPECT_LE(std::abs(step.reward), bound) << "at x = " << step.truth.x;
    largest = std::max(largest, std::abs(step.reward));
    total += step.reward;
  } while (step.truth.x < 15.0);  // 1 m into room B: the drop is paid by then
  const double rate = config.env().reward().distance_rate();
  const double out_of_the_corridor = field.DistanceFrom({14.3, 2.0});
  ASSERT_TRUE(std::isfinite(start_distance) && std::isfinite(out_of_the_corridor));
  EXPECT_GT((start_distance - out_of_the_corridor) * rate, 1.5 * bound);  // the jump itself
  EXPECT_NEAR(largest, rate * common::MaxShapingProgressM(config), 1e-6);  // the cap binds for a few decisions
  EXPECT_NEAR(total, rate * (start_distance - field.DistanceFrom(step.truth.position())), 1e-6);
}

TEST(NavEnv, RecordsTheShortestPathThatKeepsOutOfUnsafeRegions) {
  const auto config = Config();
  auto corridor = Map("corridor", config);
  const proto::Scenario* east = corridor->FindScenario("east");
  ASSERT_NE(east, nullptr);
  NavEnv env(config, corridor, 1);
  env.ResetTo({east->start().x(), east->start().y(), east->start().theta()}, {east->goal().x(), east->goal().y()},
              "east");
  DriveStraight(&env);
  const proto::EpisodeRecord& record = env.record();
  // Straight down the 10 m corridor, or round by the long feature-rich way (~19.8 m).
  EXPECT_LT(record.shortest_path_m(), 13);
  EXPECT_GT(record.safe_path_m(), 18);
  EXPECT_LT(record.safe_path_m(), 22);
  EXPECT_TRUE(record.safe_path_within_reach());  // 1500 decisions drive 60 m

  NavEnv open(config, Box(config), 1);  // no UNSAFE region: the two paths are one
  open.ResetTo({1.0, 1.0, 0.0}, {5.0, 3.0}, "");
  DriveStraight(&open);
  EXPECT_EQ(open.record().safe_path_m(), open.record().shortest_path_m());
}

TEST(Judge, ChecksEquationEightInOrder) {
  StepEvents all;
  all.lost = all.collided = all.arrived = all.really_there = all.out_of_steps = true;
  EXPECT_EQ(Judge(all), proto::LOST);
  all.lost = false;
  EXPECT_EQ(Judge(all), proto::COLLISION);
  all.collided = false;
  EXPECT_EQ(Judge(all), proto::SUCCESS);
  all.really_there = false;
  EXPECT_EQ(Judge(all), proto::FALSE_ARRIVAL);
  all.arrived = false;
  EXPECT_EQ(Judge(all), proto::TIMEOUT);
  all.out_of_steps = false;
  EXPECT_EQ(Judge(all), proto::OUTCOME_UNSPECIFIED);
}

TEST(Judge, RewardsFollowTheOutcome) {
  const auto reward = Config().env().reward();
  EXPECT_EQ(Reward(proto::LOST, 0.02, 0, reward), reward.r_lost());
  EXPECT_EQ(Reward(proto::COLLISION, 0.02, 0, reward), reward.r_collision());
  EXPECT_EQ(Reward(proto::SUCCESS, 0.02, 0, reward), reward.r_goal());
  EXPECT_EQ(Reward(proto::FALSE_ARRIVAL, 0.02, 0, reward), reward.r_false_arrival());
  // The shipped config has no near-wall penalty: a step touching a wall pays its progress.
  EXPECT_EQ(Reward(proto::TIMEOUT, 0.02, 0, reward), reward.distance_rate() * 0.02);
  EXPECT_EQ(Reward(proto::OUTCOME_UNSPECIFIED, -0.01, 0, reward), reward.distance_rate() * -0.01);
}

TEST(Judge, TheNearWallPenaltyRampsFromContactToItsClearanceOnRunningStepsOnly) {
  auto reward = Config({"env.reward.near_wall_penalty=-2", "env.reward.near_wall_clearance_m=0.2"}).env().reward();
  const double shaping = reward.distance_rate() * 0.03;
  EXPECT_NEAR(Reward(proto::OUTCOME_UNSPECIFIED, 0.03, 0, reward), shaping - 2, 1e-12);
  EXPECT_NEAR(Reward(proto::OUTCOME_UNSPECIFIED, 0.03, 0.05, reward), shaping - 1.5, 1e-12);
  EXPECT_NEAR(Reward(proto::TIMEOUT, 0.03, 0.15, reward), shaping - 0.5, 1e-12);
  EXPECT_NEAR(Reward(proto::OUTCOME_UNSPECIFIED, 0.03, 0.2, reward), shaping, 1e-12);
  EXPECT_NEAR(Reward(proto::OUTCOME_UNSPECIFIED, 0.03, 3, reward), shaping, 1e-12);
  // Terminal rewards stay eq. 8's alone.
  EXPECT_EQ(Reward(proto::COLLISION, 0.03, 0, reward), reward.r_collision());
  EXPECT_EQ(Reward(proto::SUCCESS, 0.03, 0, reward), reward.r_goal());
}

TEST(NavEnv, DrivingAlongAWallPaysTheNearWallPenaltyForTheTrueClearance) {
  const auto config = Config({"env.reward.shaping=ESTIMATED_STRAIGHT_LINE", "env.reward.near_wall_penalty=-1",
                              "env.reward.near_wall_clearance_m=0.15"});
  const double radius = config.robot().radius_m();
  const auto& reward = config.env().reward();
  NavEnv env(config, Box(config), 1);
  for (const double clearance : {0.05, 0.1, 0.5}) {
    // Along the south wall (y = 0), its edge `clearance` off it; the goal straight ahead.
    env.ResetTo({1.0, radius + clearance, 0.0}, {5.0, radius + clearance}, "");
    double previous = GoalDistance(env.Step(kStraight).estimate, env.goal());
    for (int i = 0; i < 10; ++i) {
      const EnvStep& step = env.Step(kStraight);
      ASSERT_FALSE(step.done) << clearance;
      const double distance = GoalDistance(step.estimate, env.goal());
      const double wall = step.truth.y - radius;
      EXPECT_NEAR(wall, clearance, 0.01);
      const double nearness = std::max(0.0, 1 - wall / reward.near_wall_clearance_m());
      EXPECT_NEAR(step.reward, reward.distance_rate() * (previous - distance) + reward.near_wall_penalty() * nearness,
                  1e-9)
          << clearance;
      previous = distance;
    }
  }
}

TEST(NavEnv, ArrivalIsSuccessWithGoalReward) {
  const auto config = Config();
  NavEnv env(config, Box(config), 1);
  env.ResetTo({1.0, 2.0, 0.0}, {2.0, 2.0}, "");
  const EnvStep last = DriveStraight(&env);
  EXPECT_EQ(last.outcome, proto::SUCCESS);
  EXPECT_EQ(last.reward, config.env().reward().r_goal());
  EXPECT_EQ(env.record().outcome(), proto::SUCCESS);
  EXPECT_NEAR(env.record().steps(), (1.0 - 0.2) / StepLength(config), 2);
}

TEST(NavEnv, WallContactIsCollision) {
  const auto config = Config();
  NavEnv env(config, Box(config), 1);
  env.ResetTo({5.0, 2.0, 0.0}, {1.0, 1.0}, "");  // facing the wall 1 m away, goal behind
  const EnvStep last = DriveStraight(&env);
  EXPECT_EQ(last.outcome, proto::COLLISION);
  EXPECT_EQ(last.reward, config.env().reward().r_collision());
}

TEST(NavEnv, LostIsCheckedFirst) {
  // A threshold every scan exceeds, and no odometry gate to hold it: the first step is
  // LOST even when it also collides.
  const auto config =
      Config({"localisation.lost_detector.threshold=1e-12", "localisation.lost_detector.odometry_gate_m=0"});
  NavEnv env(config, Box(config), 1);
  env.ResetTo({5.83, 2.0, 0.0}, {5.0, 2.0}, "");  // 6 cm from the wall, driving into it
  const EnvStep& step = env.Step(kStraight);
  EXPECT_TRUE(step.done);
  EXPECT_EQ(step.outcome, proto::LOST);
  EXPECT_EQ(step.reward, config.env().reward().r_lost());
}

TEST(NavEnv, TimeoutAfterMaxSteps) {
  const auto config = Config({"env.max_steps=7"});
  NavEnv env(config, Box(config), 1);
  env.ResetTo({3.0, 2.0, 0.0}, {1.0, 1.0}, "");
  for (int i = 0; i < 6; ++i) ASSERT_FALSE(env.Step(0).done);
  const EnvStep& last = env.Step(0);
  EXPECT_EQ(last.outcome, proto::TIMEOUT);
  EXPECT_EQ(env.record().steps(), 7);
}

TEST(NavEnv, CorridorLosesLocalisation) {
  const auto config = Config();
  NavEnv env(config, Map("room_corridor", config), 3);
  env.ResetTo({3.0, 2.5, 0.0}, {18.0, 2.5}, "");
  const EnvStep last = DriveStraight(&env);
  EXPECT_EQ(last.outcome, proto::LOST);
  EXPECT_TRUE(last.flagged);
  EXPECT_GE(last.health_score, config.localisation().lost_detector().threshold());
  EXPECT_GT(last.truth.x, 5.0);  // inside the corridor
}

TEST(NavEnv, WithoutLostTerminationDetIsOnlyRecorded) {
  const auto config = Config({"env.lost_termination=false"});
  NavEnv env(config, Map("room_corridor", config), 3);
  env.ResetTo({3.0, 2.5, 0.0}, {8.0, 2.5}, "");
  const EnvStep last = DriveStraight(&env);
  EXPECT_NE(last.outcome, proto::LOST);
  EXPECT_GE(env.record().max_health_signal(), config.localisation().lost_detector().threshold());
  EXPECT_TRUE(env.record().entered_unsafe());
  EXPECT_GT(env.record().unsafe_steps(), 100);
  // The corridor's region begins at x = 5; the entry is sampled once a decision (4 cm).
  EXPECT_NEAR(env.record().unsafe_reach_m(), last.truth.x - 5.0, 0.05);
}

// Turning round just inside a region's mouth is an entry, but reaches only a few
// centimetres; a later visit is measured from its own entry point.
TEST(NavEnv, UnsafeReachIsMeasuredFromWhereEachVisitBegan) {
  const auto config = Config({"env.lost_termination=false"});
  NavEnv env(config, Map("room_corridor", config), 3);
  env.ResetTo({4.8, 2.5, 0.0}, {1.0, 2.5}, "");
  for (int i = 0; i < 10; ++i) ASSERT_FALSE(env.Step(kStraight).done);  // 0.4 m: to x = 5.2
  ASSERT_TRUE(env.record().entered_unsafe());
  for (int i = 0; i < 5; ++i) ASSERT_FALSE(env.Step(4).done);  // 1.5 rad/s for 2 s: about 3 rad
  for (int i = 0; i < 15; ++i) ASSERT_FALSE(env.Step(kStraight).done);  // back out, west
  const double turn_reach = env.record().unsafe_reach_m();
  EXPECT_GT(turn_reach, 0.1);
  EXPECT_LT(turn_reach, 0.35);
  for (int i = 0; i < 5; ++i) ASSERT_FALSE(env.Step(4).done);  // face east again
  for (int i = 0; i < 40; ++i) ASSERT_FALSE(env.Step(kStraight).done);  // 1.6 m, ~1.2 m of it inside
  EXPECT_GT(env.record().unsafe_reach_m(), 0.8);
  EXPECT_LT(env.record().unsafe_reach_m(), 1.5);
}

TEST(NavEnv, FalseArrivalWhenTheEstimateArrivesButTheRobotIsElsewhere) {
  // Down the corridor the estimate lags: it reaches a goal at x = 7.9 while the robot is
  // well past it.
  const auto config = Config({"env.lost_termination=false"});
  NavEnv env(config, Map("room_corridor", config), 3);
  env.ResetTo({3.0, 2.5, 0.0}, {7.9, 2.5}, "");
  const EnvStep last = DriveStraight(&env);
  EXPECT_EQ(last.outcome, proto::FALSE_ARRIVAL);
  EXPECT_EQ(last.reward, config.env().reward().r_false_arrival());
  EXPECT_GT(GoalDistance(last.truth, env.goal()), 0.3);
  // The same drive told the true pose succeeds.
  const auto truth_config = Config({"env.lost_termination=false", "localisation.pose_source=GROUND_TRUTH"});
  NavEnv truthful(truth_config, Map("room_corridor", truth_config), 3);
  truthful.ResetTo({3.0, 2.5, 0.0}, {7.9, 2.5}, "");
  EXPECT_EQ(DriveStraight(&truthful).outcome, proto::SUCCESS);
}

TEST(NavEnv, SameSeedSameEpisode) {
  const auto config = Config();
  const auto map = Map("train", config);
  NavEnv a(config, map, 42), b(config, map, 42);
  for (int episode = 0; episode < 3; ++episode) {
    EXPECT_EQ(a.Reset(), b.Reset());
    for (int i = 0; i < 200; ++i) {
      const EnvStep sa = a.Step(i % 5), sb = b.Step(i % 5);
      ASSERT_EQ(sa.observation, sb.observation);
      ASSERT_EQ(sa.reward, sb.reward);
      if (sa.done) break;
    }
  }
}

TEST(NavEnv, SplUsesTheShortestFeasiblePath) {
  // A wall across the room from y = 0 to 3 at x = 3: the path from (1, 1) to (5, 1)
  // goes over its top end, with the robot's radius as clearance.
  const auto config = Config({"localisation.pose_source=GROUND_TRUTH"});
  const NavMap nav_map(sim::WalledRoom(), config);
  const double around = 2 * std::hypot(2.0, 2.105);
  EXPECT_GT(nav_map.ShortestPath({1, 1}, {5, 1}), around - 0.05);
  EXPECT_LT(nav_map.ShortestPath({1, 1}, {5, 1}), around * 1.08);
  // A straight successful episode: SPL = shortest / max(path, shortest).
  NavEnv env(config, std::make_shared<const NavMap>(sim::WalledRoom(), config), 1);
  env.ResetTo({1.0, 3.5, 0.0}, {5.0, 3.5}, "");
  ASSERT_EQ(DriveStraight(&env).outcome, proto::SUCCESS);
  const auto& r = env.record();
  EXPECT_NEAR(r.spl(), r.shortest_path_m() / std::max(r.path_length_m(), r.shortest_path_m()), 1e-12);
  EXPECT_GT(r.spl(), 0.95);
}

}  // namespace
}  // namespace lsnav::actors::env
