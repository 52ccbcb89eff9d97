#include "actors/slam/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lsnav::actors::slam {
namespace {

constexpr double kCell = 0.05;

double LogOdds(double p) { return std::log(p / (1 - p)); }

// A grid with a few scans of a wall at x = 1, seen from the origin.
OccupancyGrid WallGrid() {
  OccupancyGrid grid(kCell, 10.0, 0.4, 0.9);
  std::vector<Eigen::Vector2d> hits;
  for (double y = -1.0; y <= 1.0; y += 0.02) hits.emplace_back(1.013, y);
  for (int i = 0; i < 3; ++i) grid.Update({0.0, 0.0}, hits);
  return grid;
}

TEST(OccupancyGrid, InterpolationGradientMatchesFiniteDifferences) {
  const OccupancyGrid grid = WallGrid();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> x(0.8, 1.2), y(-0.5, 0.5);
  const double h = 1e-6;
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d p(x(rng), y(rng));
    Eigen::Vector2d gradient, unused;
    grid.Interpolate(p, &gradient);
    const double dx = (grid.Interpolate(p + Eigen::Vector2d(h, 0), &unused) -
                       grid.Interpolate(p - Eigen::Vector2d(h, 0), &unused)) / (2 * h);
    const double dy = (grid.Interpolate(p + Eigen::Vector2d(0, h), &unused) -
                       grid.Interpolate(p - Eigen::Vector2d(0, h), &unused)) / (2 * h);
    EXPECT_NEAR(gradient.x(), dx, 1e-4 * (1 + std::abs(dx)));
    EXPECT_NEAR(gradient.y(), dy, 1e-4 * (1 + std::abs(dy)));
    checked += std::abs(dx) > 1.0;  // points on the wall's flank, where it matters
  }
  EXPECT_GT(checked, 50);
}

TEST(OccupancyGrid, BeamsMarkFreeCellsAndTheirHitOccupied) {
  OccupancyGrid grid(kCell, 10.0, 0.4, 0.9);
  grid.Update({0.0, 0.0}, {{1.013, 0.0}});
  EXPECT_NEAR(grid.LogOdds({1.013, 0.0}), LogOdds(0.9), 1e-5);  // the hit
  for (double x = 0.0; x < 0.97; x += kCell) EXPECT_NEAR(grid.LogOdds({x, 0.0}), LogOdds(0.4), 1e-5) << x;
  EXPECT_EQ(grid.LogOdds({1.1, 0.0}), 0.0);  // behind the wall: unknown
  EXPECT_EQ(grid.LogOdds({0.5, 0.5}), 0.0);  // off the beam
  grid.Update({0.0, 0.0}, {{1.013, 0.0}});
  EXPECT_NEAR(grid.LogOdds({1.013, 0.0}), 2 * LogOdds(0.9), 1e-5);
  EXPECT_NEAR(grid.Probability({0.5, 0.0}), 1 / (1 + std::exp(-2 * LogOdds(0.4))), 1e-5);
}

TEST(OccupancyGrid, HitWinsOverFreeMarkInTheSameScan) {
  OccupancyGrid grid(kCell, 10.0, 0.4, 0.9);
  // The first beam passes through (0.5, 0) on its way to (1, 0); the second ends there.
  grid.Update({0.0, 0.0}, {{1.013, 0.0}, {0.513, 0.0}});
  EXPECT_NEAR(grid.LogOdds({0.513, 0.0}), LogOdds(0.9), 1e-5);
  // Each cell is updated at most once per scan, however many beams cross it.
  EXPECT_NEAR(grid.LogOdds({0.2, 0.0}), LogOdds(0.4), 1e-5);
}

TEST(OccupancyGrid, ResetForgetsAndRecentres) {
  OccupancyGrid grid = WallGrid();
  grid.Reset({20.0, 20.0});
  EXPECT_EQ(grid.LogOdds({1.013, 0.0}), 0.0);  // outside the re-centred grid now
  grid.Reset({0.0, 0.0});
  EXPECT_EQ(grid.LogOdds({1.013, 0.0}), 0.0);
  EXPECT_EQ(grid.Probability({1.013, 0.0}), 0.5);
}

}  // namespace
}  // namespace lsnav::actors::slam
