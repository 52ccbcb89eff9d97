#include "actors/slam/point_to_line.h"

#include <array>
#include <cmath>
#include <limits>

namespace lsnav::actors::slam {
namespace {

// A wide window: with 1 cm range noise, a line through 5 neighbours a few cm apart tilts
// by ~0.2 rad, which leaks along-wall information into a corridor's Hessian.
constexpr int kNeighbourBeams = 10;
constexpr double kMaxNeighbourDistance = 0.3;  // metres
constexpr int kMinNeighbourhood = 5;           // points, the point itself included
// A face shorter than a full window (a pilaster's, a recess's) needs fewer points, but
// they must span enough of it that 1 cm of range noise cannot tilt their line much.
constexpr int kMinFaceNeighbourhood = 3;
constexpr double kMinFaceSpan = 0.10;  // metres
constexpr double kMaxLineness = 0.02;          // smaller / larger scatter eigenvalue

}  // namespace

std::vector<Eigen::Vector2d> BeamDirections(int num_samples) {
  std::vector<Eigen::Vector2d> directions;
  for (int k = 0; k < num_samples; ++k) {
    const double angle = k * 2 * M_PI / num_samples;
    directions.emplace_back(std::cos(angle), std::sin(angle));
  }
  return directions;
}

void ExtractScanPoints(const std::vector<float>& scan, const std::vector<Eigen::Vector2d>& directions,
                       double range_min, double range_max, std::vector<ScanPoint>* points) {
  points->clear();
  for (int k = 0; k < static_cast<int>(scan.size()); ++k) {
    if (scan[k] <= range_min || scan[k] >= range_max) continue;
    points->push_back({scan[k] * directions[k], k});
  }
}

std::vector<Eigen::Vector2d> EstimateNormals(const std::vector<ScanPoint>& points, bool short_faces) {
  const int n = static_cast<int>(points.size());
  std::vector<Eigen::Vector2d> normals(n, Eigen::Vector2d::Zero());
  if (n == 0) return normals;
  // Runs of points from consecutive beams that are close to each other: a neighbourhood
  // never spans a gap or a jump between surfaces. Prefix sums over each run then give
  // any window's scatter in constant time.
  std::vector<int> run_start(n);
  for (int i = 0; i < n; ++i) {
    const bool continues = i > 0 && points[i].beam == points[i - 1].beam + 1 &&
                           (points[i].point - points[i - 1].point).norm() <= kMaxNeighbourDistance;
    run_start[i] = continues ? run_start[i - 1] : i;
  }
  std::vector<int> run_end(n);
  for (int i = n - 1; i >= 0; --i) run_end[i] = (i + 1 < n && run_start[i + 1] == run_start[i]) ? run_end[i + 1] : i;
  // prefix[i] = sums over points [0, i): x, y, xx, xy, yy.
  std::vector<std::array<double, 5>> prefix(n + 1, {0, 0, 0, 0, 0});
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = points[i].point;
    prefix[i + 1] = {prefix[i][0] + p.x(), prefix[i][1] + p.y(), prefix[i][2] + p.x() * p.x(),
                     prefix[i][3] + p.x() * p.y(), prefix[i][4] + p.y() * p.y()};
  }
  const double max_distance2 = kMaxNeighbourDistance * kMaxNeighbourDistance;
  // The line through the points [lo, hi] of one run: its normal, and how far the points
  // stray from it (smaller / larger scatter eigenvalue; infinity if too few points).
  auto fit = [&](int lo, int hi, Eigen::Vector2d* normal, int min_count = kMinNeighbourhood) {
    const int count = hi - lo + 1;
    if (count < min_count) return std::numeric_limits<double>::infinity();
    double sum[5];
    for (int k = 0; k < 5; ++k) sum[k] = prefix[hi + 1][k] - prefix[lo][k];
    const double mx = sum[0] / count, my = sum[1] / count;
    const double sxx = sum[2] - count * mx * mx, sxy = sum[3] - count * mx * my, syy = sum[4] - count * my * my;
    // Closed-form eigen decomposition of the 2x2 scatter.
    const double half_trace = 0.5 * (sxx + syy);
    const double radius = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    const double larger = half_trace + radius, smaller = half_trace - radius;
    if (larger <= 0) return std::numeric_limits<double>::infinity();
    if (min_count < kMinNeighbourhood && std::sqrt(12 * larger / count) < kMinFaceSpan) {
      return std::numeric_limits<double>::infinity();  // too short to give a trustworthy normal
    }
    // The eigenvector of the smaller eigenvalue, from whichever row is better conditioned.
    const Eigen::Vector2d v = sxx - smaller > syy - smaller ? Eigen::Vector2d(-sxy, sxx - smaller)
                                                            : Eigen::Vector2d(syy - smaller, -sxy);
    if (v.squaredNorm() <= 0) return std::numeric_limits<double>::infinity();
    *normal = v.normalized();
    return smaller / larger;
  };
  for (int i = 0; i < n; ++i) {
    int lo = std::max(run_start[i], i - kNeighbourBeams);
    int hi = std::min(run_end[i], i + kNeighbourBeams);
    while (lo < i && (points[lo].point - points[i].point).squaredNorm() > max_distance2) ++lo;
    while (hi > i && (points[hi].point - points[i].point).squaredNorm() > max_distance2) --hi;
    Eigen::Vector2d normal;
    if (fit(lo, hi, &normal) <= kMaxLineness) {
      normals[i] = normal;
      continue;
    }
    // Near a corner the centred window bends, and on a short face (a pilaster, a door
    // recess, a box seen at a grazing angle) every full window spans two faces. The
    // largest window on one side of the point, or a narrower centred one, may still lie
    // on a single face: keep the one with the most points. Those faces are what pins a
    // robot along a corridor whose walls repeat features.
    if (!short_faces) {
      Eigen::Vector2d left, right;
      const double left_lineness = fit(lo, i, &left), right_lineness = fit(i, hi, &right);
      if (std::min(left_lineness, right_lineness) <= kMaxLineness) {
        normals[i] = left_lineness <= right_lineness ? left : right;
      }
      continue;
    }
    int best_count = 0;
    // Widths shrink geometrically: most points that fail here are clutter where no
    // window passes, and trying every width cost more than the rest of the covariance.
    for (int width = hi - lo; width >= kMinFaceNeighbourhood - 1 && best_count == 0;
         width = width > kMinFaceNeighbourhood - 1 ? std::max(kMinFaceNeighbourhood - 1, width * 3 / 4) : -1) {
      const int half = width / 2;
      const std::array<std::pair<int, int>, 3> windows = {
          std::pair{std::max(lo, i - half), std::min(hi, i + half)}, std::pair{std::max(lo, i - width), i},
          std::pair{i, std::min(hi, i + width)}};
      for (const auto& [a, b] : windows) {
        Eigen::Vector2d candidate;
        if (b - a + 1 > best_count && fit(a, b, &candidate, kMinFaceNeighbourhood) <= kMaxLineness) {
          normals[i] = candidate;
          best_count = b - a + 1;
        }
      }
    }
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
