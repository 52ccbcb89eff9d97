#include "actors/slam/occupancy_grid.h"

#include <algorithm>
#include <cmath>

namespace lsnav::actors::slam {
namespace {

float LogOddsOf(double p) { return static_cast<float>(std::log(p / (1 - p))); }

// Keeps cells from saturating so that a wall that moves can still be re-learned.
constexpr float kMaxLogOdds = 20.0f;

}  // namespace

OccupancyGrid::OccupancyGrid(double cell_size, double size, double p_free, double p_occupied)
    : cell_size_(cell_size),
      inverse_cell_size_(1.0 / cell_size),
      side_(static_cast<int>(std::ceil(size / cell_size))),
      free_log_odds_(LogOddsOf(p_free)),
      occupied_log_odds_(LogOddsOf(p_occupied)),
      log_odds_(static_cast<size_t>(side_) * side_, 0.0f),
      probability_(log_odds_.size(), 0.5f),
      free_stamp_(log_odds_.size(), 0),
      occupied_stamp_(log_odds_.size(), 0) {
  touched_min_x_ = touched_min_y_ = 0;
  touched_max_x_ = touched_max_y_ = side_ - 1;  // the first Reset clears everything
  Reset(Eigen::Vector2d::Zero());
}

void OccupancyGrid::Reset(const Eigen::Vector2d& centre) {
  for (int y = touched_min_y_; y <= touched_max_y_; ++y) {
    const int row = CellIndex(0, y);
    std::fill(log_odds_.begin() + row + touched_min_x_, log_odds_.begin() + row + touched_max_x_ + 1, 0.0f);
    std::fill(probability_.begin() + row + touched_min_x_,
              probability_.begin() + row + touched_max_x_ + 1, 0.5f);
    std::fill(free_stamp_.begin() + row + touched_min_x_,
              free_stamp_.begin() + row + touched_max_x_ + 1, 0u);
    std::fill(occupied_stamp_.begin() + row + touched_min_x_,
              occupied_stamp_.begin() + row + touched_max_x_ + 1, 0u);
  }
  touched_min_x_ = touched_min_y_ = side_;
  touched_max_x_ = touched_max_y_ = -1;
  scan_ = 0;
  corner_ = centre - Eigen::Vector2d::Constant(0.5 * side_ * cell_size_);
}

Eigen::Vector2d OccupancyGrid::ToCell(const Eigen::Vector2d& point) const {
  return {(point.x() - corner_.x()) * inverse_cell_size_ - 0.5,
          (point.y() - corner_.y()) * inverse_cell_size_ - 0.5};
}

void OccupancyGrid::Touch(int x, int y) {
  touched_min_x_ = std::min(touched_min_x_, x);
  touched_min_y_ = std::min(touched_min_y_, y);
  touched_max_x_ = std::max(touched_max_x_, x);
  touched_max_y_ = std::max(touched_max_y_, y);
}

void OccupancyGrid::Set(int index, float log_odds) {
  log_odds = std::clamp(log_odds, -kMaxLogOdds, kMaxLogOdds);
  log_odds_[index] = log_odds;
  probability_[index] = 1.0f / (1.0f + std::exp(-log_odds));
}

void OccupancyGrid::Update(const Eigen::Vector2d& origin,
                           const std::vector<Eigen::Vector2d>& endpoints) {
  ++scan_;
  const Eigen::Vector2d start = ToCell(origin);
  const int x0 = static_cast<int>(std::lround(start.x()));
  const int y0 = static_cast<int>(std::lround(start.y()));
  if (!Inside(x0, y0)) return;
  Touch(x0, y0);
  for (const Eigen::Vector2d& end_point : endpoints) {
    const Eigen::Vector2d end = ToCell(end_point);
    const int x1 = static_cast<int>(std::lround(end.x()));
    const int y1 = static_cast<int>(std::lround(end.y()));
    if (!Inside(x1, y1)) continue;
    Touch(x1, y1);
    // Bresenham from the robot's cell to (not including) the hit cell: free.
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy, x = x0, y = y0;
    while (x != x1 || y != y1) {
      const int i = CellIndex(x, y);
      if (free_stamp_[i] != scan_ && occupied_stamp_[i] != scan_) {
        free_stamp_[i] = scan_;
        Set(i, log_odds_[i] + free_log_odds_);
      }
      const int e2 = 2 * error;
      if (e2 >= dy) { error += dy; x += sx; }
      if (e2 <= dx) { error += dx; y += sy; }
    }
    const int hit = CellIndex(x1, y1);
    if (occupied_stamp_[hit] == scan_) continue;
    // A hit overrides a free mark from another beam of the same scan.
    const float undo = free_stamp_[hit] == scan_ ? free_log_odds_ : 0.0f;
    occupied_stamp_[hit] = scan_;
    Set(hit, log_odds_[hit] - undo + occupied_log_odds_);
  }
}

double OccupancyGrid::Probability(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d c = ToCell(point);
  const int x = static_cast<int>(std::lround(c.x())), y = static_cast<int>(std::lround(c.y()));
  return Inside(x, y) ? probability_[CellIndex(x, y)] : 0.5;
}

double OccupancyGrid::LogOdds(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d c = ToCell(point);
  const int x = static_cast<int>(std::lround(c.x())), y = static_cast<int>(std::lround(c.y()));
  return Inside(x, y) ? log_odds_[CellIndex(x, y)] : 0.0;
}

}  // namespace lsnav::actors::slam
