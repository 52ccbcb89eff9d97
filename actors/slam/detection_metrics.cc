#include "actors/slam/detection_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/math/statistics.h"

namespace lsnav::actors::slam {

double DetectionCounts::FalseAlarmsPer100m() const {
  return negative_travel_m > 0 ? 100.0 * false_alarms / negative_travel_m : 0.0;
}

double DetectionCounts::CaughtFraction() const {
  return stretches > 0 ? static_cast<double>(caught_in_time) / stretches : 0.0;
}

double DetectionCounts::EventsCaughtFraction() const {
  return events > 0 ? static_cast<double>(events_caught_in_time) / events : 0.0;
}

double DetectionCounts::MedianDelay() const {
  return detection_delays_m.empty() ? -1.0 : common::Median(detection_delays_m);
}

namespace {

// Whether a degradation starting at scan `start` is flagged before its error has grown
// `growth` metres; `delay` gets the travel to its first flag (at or after `start`, until
// the next negative scan once it has grown), or -1 if none.
bool FlaggedInTime(const std::vector<LabelledScan>& scans, const std::vector<bool>& flagged, size_t start,
                   double growth, double* delay) {
  const size_t n = std::min(scans.size(), flagged.size());
  bool in_time = true;
  for (size_t k = start; k < n && scans[k].trajectory == scans[start].trajectory; ++k) {
    if (scans[k].error_m - scans[start].error_m >= growth) in_time = false;
    if (flagged[k]) {
      *delay = scans[k].travel_m - scans[start].travel_m;
      return in_time;
    }
    if (scans[k].label == DriftLabel::kNegative && !in_time) break;
  }
  *delay = -1;
  return false;
}

}  // namespace

DetectionCounts CountDetections(const std::vector<LabelledScan>& scans, const std::vector<bool>& flagged,
                                double positive_growth_m) {
  DetectionCounts c;
  const size_t n = std::min(scans.size(), flagged.size());
  bool in_event = false;
  int last_unjustified = -1, last_peak_unjustified = -1;  // scans of a trajectory are consecutive
  for (size_t i = 0; i < n; ++i) {
    const bool first = i == 0 || scans[i - 1].trajectory != scans[i].trajectory;
    const double step = first ? 0.0 : scans[i].travel_m - scans[i - 1].travel_m;
    c.travel_m += step;
    if (flagged[i]) c.flagged_travel_m += step;
    if (scans[i].label == DriftLabel::kNegative) c.negative_travel_m += step;
    if (flagged[i] && (first || !flagged[i - 1])) {
      ++c.onsets;
      if (scans[i].label == DriftLabel::kNegative) ++c.false_alarms;
      if (scans[i].label == DriftLabel::kPositive) {
        ++c.justified_onsets;
      } else if (last_unjustified != scans[i].trajectory) {
        last_unjustified = scans[i].trajectory;
        ++c.trajectories_with_unjustified_onset;
      }
      if (scans[i].peak_label == DriftLabel::kPositive) {
        ++c.peak_justified_onsets;
      } else if (last_peak_unjustified != scans[i].trajectory) {
        last_peak_unjustified = scans[i].trajectory;
        ++c.trajectories_with_peak_unjustified_onset;
      }
    }
    if (first) in_event = false;
    if (scans[i].label != DriftLabel::kPositive) {
      if (scans[i].label == DriftLabel::kNegative) in_event = false;
      continue;
    }
    const bool starts_stretch = first || scans[i - 1].label != DriftLabel::kPositive;
    const bool starts_event = !in_event;
    in_event = true;
    if (!starts_stretch && !starts_event) continue;
    double delay = 0;
    const bool in_time = FlaggedInTime(scans, flagged, i, positive_growth_m, &delay);
    if (starts_stretch) {
      ++c.stretches;
      c.caught_in_time += in_time;
      if (delay >= 0) c.detection_delays_m.push_back(delay);
    }
    if (starts_event) {
      ++c.events;
      c.events_caught_in_time += in_time;
    }
  }
  return c;
}

std::vector<bool> Flags(const std::vector<double>& scores, double threshold) {
  std::vector<bool> flags(scores.size());
  for (size_t i = 0; i < scores.size(); ++i) flags[i] = scores[i] >= threshold;
  return flags;
}

ThresholdChoice ChooseThreshold(const std::vector<LabelledScan>& scans, const std::vector<double>& scores,
                                double max_false_alarms_per_100m, double positive_growth_m, int grid_size) {
  std::vector<double> sorted = scores;
  std::sort(sorted.begin(), sorted.end());
  // Quantiles of the scores, and as many log-spaced values from the median up: the
  // scores cluster (quiet travel low, corridors high) and the threshold that matters
  // often falls in the gap between the clusters, where quantiles leave no grid point.
  std::vector<double> grid;
  for (int g = 0; g < grid_size && !sorted.empty(); ++g) {
    grid.push_back(sorted[std::min(sorted.size() - 1, static_cast<size_t>(g * sorted.size() / grid_size))]);
  }
  const double low = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  if (low > 0 && sorted.back() > low) {
    const double ratio = std::pow(sorted.back() / low, 1.0 / grid_size);
    for (int g = 0; g <= grid_size; ++g) grid.push_back(low * std::pow(ratio, g));
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  ThresholdChoice best;
  best.threshold = sorted.empty() ? 1.0 : std::nextafter(sorted.back(), std::numeric_limits<double>::max());
  best.counts = CountDetections(scans, Flags(scores, best.threshold), positive_growth_m);
  for (auto t = grid.rbegin(); t != grid.rend(); ++t) {
    DetectionCounts counts = CountDetections(scans, Flags(scores, *t), positive_growth_m);
    if (counts.FalseAlarmsPer100m() > max_false_alarms_per_100m) break;
    best = {*t, std::move(counts)};
  }
  return best;
}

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

}  // namespace lsnav::actors::slam
