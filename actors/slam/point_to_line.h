#pragma once

#include <Eigen/Core>

#include <vector>

#include "common/math/pose2.h"

namespace lsnav::actors::slam {

// One lidar return in the robot frame, with the index of the beam that saw it.
struct ScanPoint {
  Eigen::Vector2d point;  // metres
  int beam;
};

// Directions of a scan's samples in the robot frame: sample k at k * 2pi / num_samples.
std::vector<Eigen::Vector2d> BeamDirections(int num_samples);

// A raw scan's returns as points in the robot frame, in beam order. Readings at the
// limits carry no position: no return, or closer than the sensor sees.
void ExtractScanPoints(const std::vector<float>& scan, const std::vector<Eigen::Vector2d>& directions,
                       double range_min, double range_max, std::vector<ScanPoint>* points);

// Surface normals at scan points, from their neighbours in the same scan (not from the
// map, so the result does not depend on the map's cell size or update rule): a line is
// fitted to the points of the beams within +-10 of each point, on the same unbroken run
// of returns and within 0.3 m of it. Points whose neighbourhood is too sparse or not line-like (corners, clutter) get no
// normal (zero vector) and add no information.
// With `short_faces`, a point whose full window spans two faces takes its normal from
// the largest window on one side or a narrower centred one that lies on a single face
// (at least 3 points spanning 10 cm): the faces of pilasters and recesses. Without it,
// only the full centred window or a full one-sided window counts (the first model).
// `points` must be in increasing beam order.
std::vector<Eigen::Vector2d> EstimateNormals(const std::vector<ScanPoint>& points, bool short_faces = true);

// Gauss-Newton Hessian H = sum J^T J of the point-to-line error
// e_i = n_i^T (R p_i + t - q_i) at `pose`, in world units (m, m, rad). H does not depend on
// the correspondences q_i, only on the points and their normals, so it needs no map.
// Between two parallel walls every normal is perpendicular to the corridor, and H loses
// its along-axis information.
Eigen::Matrix3d PointToLineHessian(const std::vector<ScanPoint>& points,
                                   const std::vector<Eigen::Vector2d>& normals,
                                   const common::Pose2& pose);

}  // namespace lsnav::actors::slam
