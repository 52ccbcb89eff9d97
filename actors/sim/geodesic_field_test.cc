#include "actors/sim/geodesic_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "actors/sim/sim_test_maps.h"

namespace lsnav::actors::sim {
namespace {

TEST(GeodesicField, InTheOpenItIsTheStraightLineWithinTheGridsError) {
  const MapGeometry geometry(BoxRoom(6, 4));
  const ClearanceGrid grid(geometry, 0.2, 0.1);
  const GeodesicField field(grid, {5, 2});
  EXPECT_NEAR(field.DistanceFrom({5, 2}), 0, 0.01);
  EXPECT_NEAR(field.DistanceFrom({1, 2}), 4, 0.05);
  // Off-axis the 8-connected grid is longer than the Euclidean distance, by at most 8%.
  const double euclid = std::hypot(4.0, 1.5);
  EXPECT_GE(field.DistanceFrom({1, 0.5}), euclid - 0.05);
  EXPECT_LE(field.DistanceFrom({1, 0.5}), euclid * 1.08 + 0.05);
}

TEST(GeodesicField, GoesAroundAWallAndDecreasesAlongTheWayAround) {
  const MapGeometry geometry(WalledRoom());
  const ClearanceGrid grid(geometry, 0.2, 0.1);
  const GeodesicField field(grid, {5, 1});
  // From (1, 1) the straight line is 4 m; around the wall's end it is at least 2 * 3.0 m.
  const double behind = field.DistanceFrom({1, 1});
  EXPECT_GT(behind, 2 * std::hypot(2.0, 2.2) - 0.05);
  // Driving 1.7 m straight at the goal (into the wall) gains under half of that, since the
  // way lies over the wall's end; driving 1.7 m up toward that end gains more.
  const double into_wall = behind - field.DistanceFrom({2.7, 1});
  EXPECT_LT(into_wall, 0.5 * 1.7);
  EXPECT_GT(behind - field.DistanceFrom({1, 2.7}), into_wall);
  // The value changes smoothly within a cell: a 4 cm step changes it by at most ~4 cm.
  for (double x = 0.5; x < 2.5; x += 0.04) {
    EXPECT_LE(std::abs(field.DistanceFrom({x + 0.04, 3.5}) - field.DistanceFrom({x, 3.5})), 0.06) << x;
  }
}

TEST(GeodesicField, UnreachableOrOutsideIsInfinite) {
  const MapGeometry geometry(BoxRoom(4, 4));
  const ClearanceGrid grid(geometry, 0.3, 0.1);
  const GeodesicField field(grid, {2, 2});
  EXPECT_TRUE(std::isinf(field.DistanceFrom({-0.7, 2})));  // outside the walls: another component
  EXPECT_TRUE(std::isinf(field.DistanceFrom({50, 50})));   // outside the grid
  EXPECT_TRUE(std::isinf(GeodesicField().DistanceFrom({2, 2})));
  // Touching a wall (centre within the clearance) still reads from the cells beside it.
  EXPECT_TRUE(std::isfinite(field.DistanceFrom({0.25, 2})));
}

}  // namespace
}  // namespace lsnav::actors::sim
