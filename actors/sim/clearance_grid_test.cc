#include "actors/sim/clearance_grid.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "actors/sim/map_loader.h"
#include "actors/sim/sim_test_maps.h"

namespace lsnav::actors::sim {
namespace {

TEST(ClearanceGrid, FreeSpaceKeepsClearanceFromWalls) {
  const MapGeometry geometry(BoxRoom(4, 4));
  const ClearanceGrid grid(geometry, 0.3, 0.05);
  EXPECT_TRUE(grid.Free({2, 2}));
  EXPECT_FALSE(grid.Free({0.2, 2}));
  EXPECT_TRUE(grid.Free({-0.7, 2}));  // outside the room but inside the bounds: another component
  EXPECT_NE(grid.Component({-0.7, 2}), grid.Component({2, 2}));
  EXPECT_EQ(grid.Component({0.5, 0.5}), grid.Component({3.5, 3.5}));
}

// The grid finds the cells near walls segment by segment; each must be free exactly
// when its centre is farther than the clearance from every wall, on every shipped map.
TEST(ClearanceGrid, AgreesWithTheNearestWallDistanceOnEveryShippedMap) {
  for (const std::string& name : ShippedMapNames()) {
    proto::Map map;
    std::string error;
    ASSERT_TRUE(LoadMap(name, 0.105, &map, &error)) << error;
    const MapGeometry geometry(map);
    for (const auto& [clearance, cell] : {std::pair{0.105, 0.1}, std::pair{0.255, 0.1}}) {
      const ClearanceGrid grid(geometry, clearance, cell);
      int mismatches = 0, free = 0;
      for (int i = 0; i < grid.width() * grid.height(); ++i) {
        const Eigen::Vector2d c = grid.Centre(i);
        const bool expected = geometry.InBounds(c) && !geometry.InsideSolid(c) && geometry.DistanceToNearestWall(c) > clearance;
        mismatches += grid.FreeCell(i) != expected;
        free += expected;
      }
      EXPECT_EQ(mismatches, 0) << name << " at " << clearance << " m, " << cell << " m cells";
      EXPECT_GT(free, 100) << name;
    }
  }
}

TEST(ClearanceGrid, ShortestPathGoesAroundAWall) {
  proto::Map map = WalledRoom();
  const MapGeometry geometry(map);
  const ClearanceGrid grid(geometry, 0.2, 0.05);
  // Straight across the open room: 8-connected paths are within ~8% of Euclidean.
  const double open = grid.ShortestPath({1, 3.6}, {5, 3.6});
  EXPECT_NEAR(open, 4.0, 0.1);
  // Around the wall's top end (3, 3) with 0.2 m clearance: at least the two tangent legs.
  const double around = grid.ShortestPath({1, 1}, {5, 1});
  const double lower_bound = 2 * std::hypot(2.0, 2.2);
  EXPECT_GT(around, lower_bound - 0.05);
  EXPECT_LT(around, lower_bound * 1.1);
  EXPECT_TRUE(std::isinf(grid.ShortestPath({1, 1}, {-0.5, -0.5})));
}

TEST(ClearanceGrid, BlockedUnsafeRegionsForceTheLongWayRound) {
  proto::Map map = WalledRoom();
  // Its only gap (x 2.5-3.5, y 3-4) marked UNSAFE.
  auto* region = map.add_regions();
  region->set_kind(proto::UNSAFE);
  region->mutable_rectangle()->mutable_min()->set_x(2.5);
  region->mutable_rectangle()->mutable_min()->set_y(2.5);
  region->mutable_rectangle()->mutable_max()->set_x(3.5);
  region->mutable_rectangle()->mutable_max()->set_y(4);
  const MapGeometry geometry(map);
  const ClearanceGrid passable(geometry, 0.2, 0.05);
  const ClearanceGrid blocked(geometry, 0.2, 0.05,
                              [&](const Eigen::Vector2d& c) { return geometry.InRegion(c, proto::UNSAFE); });
  EXPECT_TRUE(std::isfinite(passable.ShortestPath({1, 1}, {5, 1})));
  EXPECT_TRUE(std::isinf(blocked.ShortestPath({1, 1}, {5, 1})));  // the gap was the only way
  EXPECT_FALSE(blocked.Free({3, 3.5}));
  EXPECT_TRUE(blocked.Free({1, 3.5}));
  EXPECT_NEAR(blocked.ShortestPath({1, 3.6}, {2, 3.6}), passable.ShortestPath({1, 3.6}, {2, 3.6}), 1e-9);
}

}  // namespace
}  // namespace lsnav::actors::sim
