#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "actors/sim/lidar.h"
#include "actors/sim/map_geometry.h"
#include "actors/slam/point_to_line.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::slam {

// How well one scan pins the robot's position at a place, from the map alone: the
// worst-direction position standard deviation (metres) of eq. 7's covariance from a scan's
// point-to-line Hessian, which is what the LOST detector's WORST_STD reads of a single
// scan. It is the median over a few simulated scans at evenly spread headings, with range
// noise seeded by the place, so one noise draw does not decide and the same place always
// reads the same. A smooth corridor reads high (no along-axis information), a room low.
// For teachers that keep an agent where its localisation works; no agent observes it.
// With `lattice_m` > 0 a place reads the value at the nearest point of a lattice that
// fine, each computed once: neighbouring places see nearly the same scan, and one costs
// three scans (~0.15 ms). Not thread-safe (the lidar's noise generator, the cache).
class ScanLocalisability {
 public:
  ScanLocalisability(const sim::MapGeometry& geometry, const proto::LidarOptions& lidar,
                     const proto::LocalisationOptions& localisation, double lattice_m = 0);

  /// metres
  double WorstStd(const Eigen::Vector2d& position);

 private:
  const double sigma_;
  const bool short_faces_;
  sim::Lidar lidar_;
  const std::vector<Eigen::Vector2d> directions_;
  std::vector<float> ranges_;
  std::vector<ScanPoint> points_;
  const double lattice_m_;
  std::unordered_map<uint64_t, double> cache_;  // by lattice point

  double Compute(const Eigen::Vector2d& position);
};

}  // namespace lsnav::actors::slam
