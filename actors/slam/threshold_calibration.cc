#include "actors/slam/threshold_calibration.h"

#include <algorithm>
#include <cmath>

#include "actors/slam/localisation_drive.h"
#include "common/math/statistics.h"

namespace lsnav::actors::slam {
namespace {

constexpr double kGiveUpError = 0.5;  // metres
constexpr int kMaxSteps = 3000;
constexpr double kFarFromUnsafe = 1.0;  // metres

double DistanceToUnsafe(const sim::MapGeometry& geometry, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const proto::Region& r : geometry.map().regions()) {
    if (r.kind() != proto::UNSAFE) continue;
    const double dx = std::max({r.rectangle().min().x() - p.x(), 0.0, p.x() - r.rectangle().max().x()});
    const double dy = std::max({r.rectangle().min().y() - p.y(), 0.0, p.y() - r.rectangle().max().y()});
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

double FractionAtLeast(const std::vector<double>& sorted, double threshold) {
  if (sorted.empty()) return 0;
  const auto first = std::lower_bound(sorted.begin(), sorted.end(), threshold);
  return static_cast<double>(sorted.end() - first) / sorted.size();
}

}  // namespace

double RocAuc(std::vector<double> positives, std::vector<double> negatives) {
  if (positives.empty() || negatives.empty()) return 0.5;
  std::sort(negatives.begin(), negatives.end());
  double wins = 0;
  for (double p : positives) {
    const auto lo = std::lower_bound(negatives.begin(), negatives.end(), p);
    const auto hi = std::upper_bound(negatives.begin(), negatives.end(), p);
    wins += (lo - negatives.begin()) + 0.5 * (hi - lo);
  }
  return wins / (static_cast<double>(positives.size()) * negatives.size());
}

bool CalibrateThreshold(const proto::ExperimentConfig& config, const std::string& map_name,
                        int trajectories, uint64_t seed, double max_false_alarm_rate,
                        proto::CalibrationReport* report, std::string* error) {
  std::vector<double> inside, outside, far_outside;
  const bool ok = DriveLocalisation(
      config, map_name, trajectories, seed, kGiveUpError, kMaxSteps,
      [&](const sim::MapGeometry& geometry, const DriveStep& step) {
        const double log_det = step.estimate->covariance.log10_det;
        const double distance = DistanceToUnsafe(geometry, step.truth.position());
        if (distance == 0) {
          inside.push_back(log_det);
        } else {
          outside.push_back(log_det);
          if (distance > kFarFromUnsafe) far_outside.push_back(log_det);
        }
        report->set_map(geometry.map().name());
      },
      error);
  if (!ok) return false;
  if (inside.empty() || outside.empty()) {
    *error = map_name + ": calibration needs trajectories both inside and outside UNSAFE regions";
    return false;
  }
  std::sort(inside.begin(), inside.end());
  std::sort(outside.begin(), outside.end());
  std::sort(far_outside.begin(), far_outside.end());
  report->set_trajectories(trajectories);
  report->set_steps_inside_unsafe(static_cast<int>(inside.size()));
  report->set_steps_outside_unsafe(static_cast<int>(outside.size()));
  report->set_steps_far_outside(static_cast<int>(far_outside.size()));
  for (double q : {0.05, 0.25, 0.5, 0.75, 0.95, 0.99}) {
    report->add_log10_det_quantiles_inside(common::Quantile(inside, q));
    report->add_log10_det_quantiles_outside(common::Quantile(outside, q));
  }
  report->set_roc_auc(RocAuc(inside, outside));
  report->set_max_false_alarm_rate(max_false_alarm_rate);
  // The lowest threshold above all but max_false_alarm_rate of the outside steps.
  const size_t allowed = static_cast<size_t>(std::floor(max_false_alarm_rate * outside.size()));
  const double log_threshold = std::nextafter(outside[outside.size() - 1 - allowed], 1e9);
  report->set_suggested_log10_det_threshold(log_threshold);
  report->set_suggested_det_threshold(std::pow(10.0, log_threshold));
  report->set_false_alarm_rate(FractionAtLeast(outside, log_threshold));
  report->set_far_false_alarm_rate(FractionAtLeast(far_outside, log_threshold));
  report->set_detection_rate(FractionAtLeast(inside, log_threshold));
  report->set_covariance_model(proto::CovarianceModel_Name(config.localisation().covariance_model()));
  return true;
}

}  // namespace lsnav::actors::slam
