#include "actors/slam/point_to_line.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace lsnav::actors::slam {
namespace {

// A wide window: with 1 cm range noise, a line through 5 neighbours a few cm apart tilts
// by ~0.2 rad, which leaks along-wall information into a corridor's Hessian.
constexpr int kNeighbourBeams = 10;
constexpr double kMaxNeighbourDistance = 0.3;  // metres
constexpr int kMinNeighbourhood = 5;           // points, the point itself included
constexpr double kMaxLineness = 0.02;          // smaller / larger scatter eigenvalue

}  // namespace

std::vector<Eigen::Vector2d> EstimateNormals(const std::vector<ScanPoint>& points, int num_beams) {
  std::vector<int> by_beam(num_beams, -1);
  for (size_t i = 0; i < points.size(); ++i) by_beam[points[i].beam] = static_cast<int>(i);

  std::vector<Eigen::Vector2d> normals(points.size(), Eigen::Vector2d::Zero());
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d neighbourhood[2 * kNeighbourBeams + 1];  // NOLINT: fixed, small
    int count = 0;
    for (int d = -kNeighbourBeams; d <= kNeighbourBeams; ++d) {
      const int j = by_beam[((points[i].beam + d) % num_beams + num_beams) % num_beams];
      if (j < 0 || (points[j].point - points[i].point).norm() > kMaxNeighbourDistance) continue;
      neighbourhood[count++] = points[j].point;
    }
    if (count < kMinNeighbourhood) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int k = 0; k < count; ++k) mean += neighbourhood[k];
    mean /= count;
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector2d d = neighbourhood[k] - mean;
      scatter += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
    if (solver.eigenvalues()[1] <= 0 || solver.eigenvalues()[0] > kMaxLineness * solver.eigenvalues()[1]) {
      continue;
    }
    normals[i] = solver.eigenvectors().col(0);
  }
  return normals;
}

Eigen::Matrix3d PointToLineHessian(const std::vector<ScanPoint>& points,
                                   const std::vector<Eigen::Vector2d>& normals,
                                   const common::Pose2& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    if (normals[i].isZero()) continue;
    const Eigen::Vector2d& p = points[i].point;
    const Eigen::Vector2d n(c * normals[i].x() - s * normals[i].y(), s * normals[i].x() + c * normals[i].y());
    const Eigen::Vector2d dp_dtheta(-s * p.x() - c * p.y(), c * p.x() - s * p.y());
    const Eigen::Vector3d j(n.x(), n.y(), n.dot(dp_dtheta));
    hessian += j * j.transpose();
  }
  return hessian;
}

}  // namespace lsnav::actors::slam
