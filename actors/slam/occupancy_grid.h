#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/math/pose2.h"

namespace lsnav::actors::slam {

// A square log-odds occupancy grid centred on a chosen point, as in Hector SLAM: each
// scan lowers the log-odds of the cells along every beam (free) and raises the cell at
// its end (occupied), each cell at most once per scan, with the occupied update winning.
// Probabilities are cached per cell so that matching never calls exp(). Not
// thread-safe; one grid per environment.
class OccupancyGrid {
 public:
  /// metres, metres, probabilities in (0, 1)
  OccupancyGrid(double cell_size, double size, double p_free, double p_occupied);

  // Forgets everything and re-centres the grid on `centre`. Cost is proportional to the
  // area touched since the last Reset, not to the grid's size.
  void Reset(const Eigen::Vector2d& centre);

  // Integrates one scan taken from `origin`; `endpoints` are the beams' hit points in
  // world coordinates.
  void Update(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& endpoints);

  // Occupancy probability at a world point, bilinearly interpolated between cell centres,
  // and its exact gradient (per metre). Outside the grid: 0.5 and zero gradient. Inline:
  // the scan matcher calls it a few thousand times per scan.
  double Interpolate(const Eigen::Vector2d& point, Eigen::Vector2d* gradient) const {
    const double cx = (point.x() - corner_.x()) * inverse_cell_size_ - 0.5;
    const double cy = (point.y() - corner_.y()) * inverse_cell_size_ - 0.5;
    const int x = static_cast<int>(std::floor(cx));
    const int y = static_cast<int>(std::floor(cy));
    if (x < 0 || y < 0 || x + 1 >= side_ || y + 1 >= side_) {
      gradient->setZero();
      return 0.5;
    }
    const double fx = cx - x, fy = cy - y;
    const float* row = probability_.data() + CellIndex(x, y);
    const double m00 = row[0], m10 = row[1], m01 = row[side_], m11 = row[side_ + 1];
    // The exact derivative of the bilinear interpolant (Hector's code swaps fx and fy here).
    gradient->x() = ((1 - fy) * (m10 - m00) + fy * (m11 - m01)) * inverse_cell_size_;
    gradient->y() = ((1 - fx) * (m01 - m00) + fx * (m11 - m10)) * inverse_cell_size_;
    return (1 - fy) * ((1 - fx) * m00 + fx * m10) + fy * ((1 - fx) * m01 + fx * m11);
  }

  /// probability of the cell holding a world point (0.5 if unknown or outside)
  double Probability(const Eigen::Vector2d& point) const;
  double LogOdds(const Eigen::Vector2d& point) const;
  double cell_size() const { return cell_size_; }
  int cells_per_side() const { return side_; }

 private:
  int CellIndex(int x, int y) const { return y * side_ + x; }
  bool Inside(int x, int y) const { return x >= 0 && y >= 0 && x < side_ && y < side_; }
  // Cell coordinates of a world point: integer values at cell centres.
  Eigen::Vector2d ToCell(const Eigen::Vector2d& point) const;
  void Touch(int x, int y);
  void Set(int index, float log_odds);

  const double cell_size_;
  const double inverse_cell_size_;  // multiplications, not divisions, in the hot path
  const int side_;
  const float free_log_odds_;
  const float occupied_log_odds_;
  Eigen::Vector2d corner_;         // world position of cell (0, 0)'s lower-left corner
  std::vector<float> log_odds_;
  std::vector<float> probability_;
  std::vector<uint32_t> free_stamp_;      // scan number of the last free update
  std::vector<uint32_t> occupied_stamp_;  // scan number of the last occupied update
  uint32_t scan_ = 0;
  int touched_min_x_, touched_min_y_, touched_max_x_, touched_max_y_;
};

}  // namespace lsnav::actors::slam
