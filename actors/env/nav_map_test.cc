#include "actors/env/nav_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/config/experiment_config.h"
#include "tests/temp_path.h"

namespace lsnav::actors::env {
namespace {

proto::ExperimentConfig Config() {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error)) << error;
  return config;
}

// configs/experiments/localisable_geodesic.textproto's threshold.
constexpr double kLocalisableMaxStd = 0.008;

// A 10 x 10 m room with a solid box at (2-5, 2-5) and the given regions.
std::string LoadError(const std::string& regions) {
  const auto path = tests::TempPath("nav_map.textproto");
  std::ofstream(path) << "name: \"t\"\nbounds { min { x: 0 y: 0 } max { x: 10 y: 10 } }\n"
                         "walls { polyline { points { x: 1 y: 1 } points { x: 9 y: 1 } points { x: 9 y: 9 } "
                         "points { x: 1 y: 9 } closed: true } }\n"
                         "walls { rectangle { min { x: 2 y: 2 } max { x: 5 y: 5 } } }\n"
                      << regions;
  std::string error;
  return NavMap::Load(path, Config(), &error) ? "" : error;
}

// A map loaded with the localisable field at this margin, kept for the other tests of a
// direct `env_test` run (ctest runs each test in a process of its own): its field costs
// a scan per lattice point (seconds under the sanitizers).
std::shared_ptr<const NavMap> LocalisableMap(const std::string& map_name, double margin = 0) {
  static std::map<std::pair<std::string, double>, std::shared_ptr<const NavMap>> loaded;
  std::shared_ptr<const NavMap>& map = loaded[{map_name, margin}];
  if (map == nullptr) {
    proto::ExperimentConfig config = Config();
    config.mutable_env()->mutable_reward()->set_shaping(proto::TRUE_LOCALISABLE_GEODESIC);
    config.mutable_env()->mutable_reward()->set_localisable_max_std_m(kLocalisableMaxStd);
    config.mutable_env()->mutable_reward()->set_localisable_margin_m(margin);
    std::string error;
    map = NavMap::Load(map_name, config, &error);
    EXPECT_NE(map, nullptr) << error;
  }
  return map;
}

// The localisable field's length of the way between each scenario's start and goal, over
// the shortest path's.
std::vector<double> LocalisableDetours(const std::string& map_name, const std::vector<std::string>& scenarios) {
  const auto map = LocalisableMap(map_name);
  std::vector<double> detours;
  for (const std::string& scenario : scenarios) {
    const proto::Scenario* s = map->FindScenario(scenario);
    EXPECT_NE(s, nullptr) << scenario;
    const Eigen::Vector2d start(s->start().x(), s->start().y()), goal(s->goal().x(), s->goal().y());
    detours.push_back(map->ShapingFieldTo(goal).DistanceFrom(start) / map->ShortestPath(start, goal));
  }
  return detours;
}

TEST(NavMap, TheLocalisableFieldGoesRoundASmoothCorridorThatNobodyLabelled) {
  // `corridor`'s 10 m corridor is drawn UNSAFE, but the field never reads the labels: it
  // finds the corridor from the scans alone, and takes the way round (the safe path).
  EXPECT_GT(LocalisableDetours("corridor", {"east"})[0], 1.3);
  // On `train` both drawn corridors are found, and the rooms stay joined the long way.
  const std::vector<double> train = LocalisableDetours("train", {"A_to_B", "A_to_C"});
  for (const double detour : train) {
    EXPECT_GT(detour, 1.3);
    EXPECT_TRUE(std::isfinite(detour));
  }
}

// The generated maps `many_maps` trains on teach the detour the same way: on each of
// them the field, built from scans alone, goes round the smooth corridor from either
// mouth, and the rooms stay joined through the hall.
TEST(NavMap, TheLocalisableFieldGoesRoundEveryGeneratedCorridor) {
  for (int seed = 1; seed <= 16; ++seed) {
    const std::string name = "generated:" + std::to_string(seed);
    for (const double detour : LocalisableDetours(name, {"east", "west", "east_far", "west_far"})) {
      EXPECT_GT(detour, 1.2) << name;
      EXPECT_TRUE(std::isfinite(detour)) << name;
    }
  }
}

// `train`'s east-hall entry, the 1.3 m gap between the hall's west wall (x = 18.9) and its
// first pillar: the agents taught without a margin passed it close to the wall, where the
// estimate slipped and the detector ended most of their LOST episodes (docs/results.md).
// Its weak places are a few cells, which the field's reading round a point steps past.
TEST(NavMap, TheLocalisableMarginKeepsThePathOffAWeakPlacesEdge) {
  const Eigen::Vector2d spot(19.4, -2.7), off_the_wall(19.6, -2.7);  // 0.5 and 0.7 m from it
  const Eigen::Vector2d gallery(17.0, -5.5), hall(20.4, 3.0);
  const sim::GeodesicField bare = LocalisableMap("train")->ShapingFieldTo(hall);
  const sim::GeodesicField widened = LocalisableMap("train", 0.6)->ShapingFieldTo(hall);
  EXPECT_TRUE(std::isfinite(bare.DistanceFrom(spot)));
  EXPECT_FALSE(std::isfinite(widened.DistanceFrom(spot)));
  EXPECT_FALSE(std::isfinite(widened.DistanceFrom(off_the_wall)));
  // The entry stays open: the way in from the gallery is barely longer.
  EXPECT_LT(widened.DistanceFrom(gallery), 1.05 * bare.DistanceFrom(gallery));
}

TEST(NavMap, TheDetourCurriculumStartsAtTheMouthsOfCorridorsNobodyLabelledForIt) {
  proto::ExperimentConfig config = Config();  // the shipped TRUE_LOCALISABLE_GEODESIC
  config.mutable_actor()->set_detour_start_fraction(0);
  EXPECT_EQ(NavMap(LocalisableMap("train")->map(), config).detour_starts(), nullptr);
  // The corridors' curriculum: the shipped one's bounds (a step aside) unset.
  config.mutable_actor()->set_detour_start_fraction(0.25);
  config.mutable_actor()->set_detour_start_radius_m(3);
  config.mutable_actor()->clear_detour_min_extra_m();
  config.mutable_actor()->clear_detour_max_extra_m();
  const NavMap map(LocalisableMap("train")->map(), config);
  ASSERT_NE(map.detour_starts(), nullptr);
  std::mt19937_64 rng(2);
  int through_drawn_corridor = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    common::Pose2 start;
    Eigen::Vector2d goal;
    ASSERT_TRUE(map.detour_starts()->Sample(&rng, &start, &goal));
    // The field is built from scans alone, yet the places it sends the curriculum to are
    // `train`'s drawn UNSAFE corridors (the way that keeps out of them is longer), not
    // its few weak cells by a wall, round which the way is no longer.
    const double shortest = map.ShortestPath(start.position(), goal);
    through_drawn_corridor += map.SafeShortestPath(start.position(), goal) > shortest + 1;
  }
  EXPECT_GE(through_drawn_corridor, 0.95 * n);
}

TEST(NavMap, AimedAtAStepAsideTheCurriculumStartsBesideTheEastHallsWeakSpot) {
  proto::ExperimentConfig config = Config();
  config.mutable_actor()->set_detour_start_fraction(0.25);
  config.mutable_actor()->set_detour_start_radius_m(3);
  config.mutable_actor()->set_detour_min_extra_m(0);
  config.mutable_actor()->set_detour_max_extra_m(1);
  const NavMap map(LocalisableMap("train")->map(), config);
  ASSERT_NE(map.detour_starts(), nullptr);
  // The spot (docs/results.md): the east hall's entry from the gallery, by its west wall,
  // where the shortest path cuts the corner and a line 0.8 m off the wall keeps the pose.
  const Eigen::Vector2d weak_spot(19.5, -2.7);
  std::mt19937_64 rng(2);
  int beside_weak_spot = 0, step_aside = 0, misses = 0;
  const int n = 100;  // 45 ms a draw (seconds under the sanitizers)
  for (int i = 0; i < n; ++i) {
    common::Pose2 start;
    Eigen::Vector2d goal;
    // The bound rejects most draws near the corridors; a miss gives an ordinary episode.
    if (!map.detour_starts()->Sample(&rng, &start, &goal)) {
      ++misses;
      continue;
    }
    const double shortest = map.ShortestPath(start.position(), goal);
    const bool aside = map.SafeShortestPath(start.position(), goal) < shortest + 0.5;
    step_aside += aside;
    beside_weak_spot += aside && (start.position() - weak_spot).norm() < 3.5;
  }
  std::printf("of %d draws: %d missed, %d a step aside from a weak spot, %d of them at the east hall's entry\n", n,
              misses, step_aside, beside_weak_spot);
  EXPECT_LE(misses, 0.02 * n);
  // Few go round a drawn corridor (the field need not block all of a drawn region), and
  // the east hall's entry is the main spot.
  EXPECT_GE(step_aside, 0.8 * n);
  EXPECT_GE(beside_weak_spot, 0.2 * n);
}

TEST(NavMap, TheShapingClearanceClosesAGapTheRobotOnlyJustFits) {
  // A 10 x 10 m room split at x = 5 by a wall with a 0.5 m gap at its south end and a
  // 1.2 m one at its north end: the robot's 0.21 m fits through both, but with 0.15 m of
  // clearance beyond its radius only through the wide one.
  const auto path = tests::TempPath("nav_map_gaps.textproto");
  std::ofstream(path) << "name: \"gaps\"\nbounds { min { x: 0 y: 0 } max { x: 10 y: 10 } }\n"
                         "walls { polyline { points { x: 1 y: 1 } points { x: 9 y: 1 } points { x: 9 y: 9 } "
                         "points { x: 1 y: 9 } closed: true } }\n"
                         "walls { segment { a { x: 5 y: 1.5 } b { x: 5 y: 7.8 } } }\n";
  const auto way = [&](double clearance) {
    proto::ExperimentConfig config = Config();
    config.mutable_env()->mutable_reward()->set_shaping(proto::TRUE_GEODESIC);
    config.mutable_env()->mutable_reward()->set_shaping_clearance_m(clearance);
    std::string error;
    const auto map = NavMap::Load(path, config, &error);
    EXPECT_NE(map, nullptr) << error;
    return map->ShapingFieldTo({6.0, 1.5}).DistanceFrom({4.0, 1.5});
  };
  EXPECT_LT(way(0), 3.0);
  EXPECT_GT(way(0.15), 12.0);  // round by the north gap
  EXPECT_LT(way(0.15), 16.0);
}

// Every cell's distance to one goal, on a 0.25 m lattice over the map.
std::vector<double> FieldSamples(const NavMap& map, const Eigen::Vector2d& goal) {
  const sim::GeodesicField field = map.ShapingFieldTo(goal);
  const auto& bounds = map.map().bounds();
  std::vector<double> samples;
  for (double x = bounds.min().x(); x <= bounds.max().x(); x += 0.25) {
    for (double y = bounds.min().y(); y <= bounds.max().y(); y += 0.25) samples.push_back(field.DistanceFrom({x, y}));
  }
  return samples;
}

TEST(NavMap, TheLocalisableFieldIsCachedOnDiskAndReadBackUnchanged) {
  const std::string directory = tests::TempPath("cache");
  ASSERT_EQ(::setenv("LSNAV_CACHE_DIR", directory.c_str(), 1), 0);
  proto::ExperimentConfig config = Config();
  config.mutable_env()->mutable_reward()->set_shaping(proto::TRUE_LOCALISABLE_GEODESIC);
  config.mutable_env()->mutable_reward()->set_localisable_max_std_m(kLocalisableMaxStd);
  std::string error;
  const auto computed = NavMap::Load("corridor", config, &error);
  ASSERT_NE(computed, nullptr) << error;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) files.push_back(entry.path());
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].filename().string().rfind("localisable-", 0), 0u) << files[0];
  const auto written = std::filesystem::last_write_time(files[0]);
  std::ifstream in(files[0], std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  const Eigen::Vector2d goal(computed->map().scenarios(0).goal().x(), computed->map().scenarios(0).goal().y());
  const std::vector<double> field = FieldSamples(*computed, goal);
  const auto cached = NavMap::Load("corridor", config, &error);
  ASSERT_NE(cached, nullptr) << error;
  EXPECT_EQ(FieldSamples(*cached, goal), field);
  EXPECT_EQ(std::filesystem::last_write_time(files[0]), written);  // read, nothing recomputed

  // A damaged file is recomputed, to the same field, and rewritten.
  std::ofstream(files[0], std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  const auto recomputed = NavMap::Load("corridor", config, &error);
  ASSERT_NE(recomputed, nullptr) << error;
  EXPECT_EQ(FieldSamples(*recomputed, goal), field);
  std::ifstream again(files[0], std::ios::binary);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()), bytes);

  // Another threshold is another rule, in a file of its own.
  config.mutable_env()->mutable_reward()->set_localisable_max_std_m(2 * kLocalisableMaxStd);
  ASSERT_NE(NavMap::Load("corridor", config, &error), nullptr) << error;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(directory), std::filesystem::directory_iterator()), 2);
  std::filesystem::remove_all(directory);
}

TEST(NavMap, TheLocalisableFieldKeepsALocalisableCorridorOpen) {
  // `pilaster_corridor`'s corridor has pilasters every 2 m: the estimate holds there.
  EXPECT_LT(LocalisableDetours("pilaster_corridor", {"W_to_E"})[0], 1.05);
}

TEST(NavMap, FreeSpawnAndGoalRegionsLoad) {
  EXPECT_EQ(LoadError("regions { name: \"s\" kind: SPAWN rectangle { min { x: 6 y: 6 } max { x: 8.5 y: 8.5 } } }\n"
                      "regions { name: \"g\" kind: GOAL rectangle { min { x: 1.5 y: 6 } max { x: 4 y: 8.5 } } }\n"),
            "");
}

TEST(NavMap, SpawnRegionsOnlyInsideASolidBoxAreRejected) {
  const std::string error =
      LoadError("regions { name: \"s\" kind: SPAWN rectangle { min { x: 2.5 y: 2.5 } max { x: 4.5 y: 4.5 } } }\n");
  EXPECT_NE(error.find("nav_map.textproto: no free space for a start in its SPAWN regions"), std::string::npos)
      << error;
}

TEST(NavMap, GoalsTooCloseToEveryStartAreRejected) {
  // Both regions in one 0.6 m square: never min_start_goal_distance_m apart.
  const std::string error =
      LoadError("regions { name: \"s\" kind: SPAWN rectangle { min { x: 6 y: 6 } max { x: 6.6 y: 6.6 } } }\n"
                "regions { name: \"g\" kind: GOAL rectangle { min { x: 6 y: 6 } max { x: 6.6 y: 6.6 } } }\n");
  EXPECT_NE(error.find("no start and goal"), std::string::npos) << error;
}

}  // namespace
}  // namespace lsnav::actors::env
