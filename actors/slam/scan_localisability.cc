#include "actors/slam/scan_localisability.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "actors/slam/lost_detector.h"
#include "actors/slam/pose_covariance.h"

namespace lsnav::actors::slam {
namespace {

// Three headings, 120 degrees apart: the lidar sees all round, so they differ only in
// where the samples fall and in the noise; the median of three drops one bad draw.
constexpr int kHeadings = 3;

// A seed from the place alone (millimetres), so a value never depends on call order.
uint64_t PlaceSeed(const Eigen::Vector2d& p, int heading) {
  const auto mm = [](double v) { return static_cast<uint64_t>(static_cast<int64_t>(std::llround(v * 1000))); };
  return (mm(p.x()) * 0x9E3779B97F4A7C15ULL) ^ (mm(p.y()) * 0xC2B2AE3D27D4EB4FULL) ^ static_cast<uint64_t>(heading);
}

}  // namespace

ScanLocalisability::ScanLocalisability(const sim::MapGeometry& geometry, const proto::LidarOptions& lidar,
                                       const proto::LocalisationOptions& localisation, double lattice_m)
    : sigma_(localisation.sigma_m()),
      short_faces_(localisation.point_to_line_short_faces()),
      lidar_(lidar, geometry, 0),
      directions_(BeamDirections(lidar.num_samples())),
      lattice_m_(lattice_m) {}

double ScanLocalisability::WorstStd(const Eigen::Vector2d& position) {
  if (lattice_m_ <= 0) return Compute(position);
  const int64_t ix = std::llround(position.x() / lattice_m_), iy = std::llround(position.y() / lattice_m_);
  const uint64_t key = (static_cast<uint64_t>(ix) << 32) ^ static_cast<uint32_t>(iy);
  const auto [it, inserted] = cache_.try_emplace(key, 0.0);
  if (inserted) it->second = Compute(Eigen::Vector2d(ix * lattice_m_, iy * lattice_m_));
  return it->second;
}

double ScanLocalisability::Compute(const Eigen::Vector2d& position) {
  std::array<double, kHeadings> stds{};
  for (int h = 0; h < kHeadings; ++h) {
    const common::Pose2 pose{position.x(), position.y(), h * 2 * M_PI / kHeadings};
    lidar_.Reseed(PlaceSeed(position, h));
    lidar_.Scan(pose, &ranges_);
    ExtractScanPoints(ranges_, directions_, lidar_.options().range_min_m(), lidar_.options().range_max_m(), &points_);
    const Eigen::Matrix3d hessian = PointToLineHessian(points_, EstimateNormals(points_, short_faces_), pose);
    stds[h] = WorstPositionStd(CovarianceMatrix(CovarianceFromHessian(hessian, sigma_)));
  }
  std::nth_element(stds.begin(), stds.begin() + kHeadings / 2, stds.end());
  return stds[kHeadings / 2];
}

}  // namespace lsnav::actors::slam
