#pragma once

#include <vector>

#include "actors/slam/drift_label.h"

namespace lsnav::actors::slam {

// One scan of a ground-truth drive, as the detection metrics see it. The scans of one
// trajectory are consecutive and in order.
struct LabelledScan {
  int trajectory = 0;
  /// metres of true travel since the trajectory began
  double travel_m = 0;
  /// metres between the true and the estimated position
  double error_m = 0;
  DriftLabel label = DriftLabel::kUnlabelled;
  // The same label's peak reading (DriftLabelOptions::peak), reported beside it.
  DriftLabel peak_label = DriftLabel::kUnlabelled;
};

// How a detector's flags compare with the drift label.
struct DetectionCounts {
  // Onsets of a flagged run on a negative (non-degrading) scan, and the travel over
  // negative scans they are counted against.
  int false_alarms = 0;
  double negative_travel_m = 0;
  // Degrading stretches (maximal runs of positive scans, the acceptance's definition),
  // those flagged in time (at or after the stretch's first scan, before its error has
  // grown positive_growth_m), and the travel from the stretch's start to its first flag,
  // for those flagged at all.
  int stretches = 0;
  int caught_in_time = 0;
  std::vector<double> detection_delays_m;
  // The same for degradation events: from a positive scan to the next negative one, so
  // that per-scan error noise flickering the label between positive and unlabelled does
  // not split one corridor entry into many stretches (each of them "caught" by one flag).
  int events = 0;
  int events_caught_in_time = 0;
  // Flag onsets of any label, and those on positive scans.
  int onsets = 0;
  int justified_onsets = 0;
  // Trajectories with at least one onset on a scan that is not positive.
  int trajectories_with_unjustified_onset = 0;
  // The same two by the label's peak reading.
  int peak_justified_onsets = 0;
  int trajectories_with_peak_unjustified_onset = 0;
  double flagged_travel_m = 0;
  double travel_m = 0;

  double FalseAlarmsPer100m() const;
  double CaughtFraction() const;
  double EventsCaughtFraction() const;
  double MedianDelay() const;
};

// Counts detections of `flagged` (one per scan) against the labels of `scans`;
// `positive_growth_m` is the drift label's.
DetectionCounts CountDetections(const std::vector<LabelledScan>& scans, const std::vector<bool>& flagged,
                                double positive_growth_m);

// A detector's score per scan (lost when score >= threshold) at its calibrated threshold.
struct ThresholdChoice {
  double threshold = 0;
  DetectionCounts counts;
};

// The lowest threshold, among `grid_size` quantiles of the scores and as many log-spaced
// values above their median, at which this and
// every higher grid threshold give at most `max_false_alarms_per_100m`. (False alarms
// are not monotonic in the threshold: raising it can split one flagged run in two.)
ThresholdChoice ChooseThreshold(const std::vector<LabelledScan>& scans, const std::vector<double>& scores,
                                double max_false_alarms_per_100m, double positive_growth_m, int grid_size);

std::vector<bool> Flags(const std::vector<double>& scores, double threshold);

// Area under the ROC curve for scores of positives against negatives (ties count half).
double RocAuc(std::vector<double> positives, std::vector<double> negatives);

}  // namespace lsnav::actors::slam
