#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "actors/env/policy.h"
#include "actors/slam/detection_metrics.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::env {

// A LOST detector to compare with the others on the same scans.
struct HealthCandidate {
  std::string name;
  proto::CovarianceModel covariance_model;
  proto::LostDetectorOptions detector;  // its threshold is ignored: calibration chooses one
};

// The candidates of the localisation-health comparison: (a) single-scan det C from the
// point-to-line and the map-gradient Hessian, (b) the worst-direction position std,
// (c) that std held for 3 of 5 scans, (d) the information filter at two process noises,
// (e) the filter behind the configured odometry gate (2.5 cm over 25 scans if none is
// set), and (f) the estimate's motion against wheel odometry's over 10, 25 and 50 scans.
std::vector<HealthCandidate> StandardCandidates(const proto::LostDetectorOptions& configured);

struct HealthDriveOptions {
  // "scripted" (shortest paths 0.5 m off the walls), "goal_seeker", "wander" (a random
  // walk that keeps off walls) and "policy" (`policy`, e.g. a trained agent).
  std::vector<std::string> drivers;
  int trajectories = 20;  // per driver
  uint64_t seed = 1;
  /// metres: a drive stops once this far off, where the label no longer says anything
  double give_up_error_m = 1.0;
  /// metres of travel per trajectory at most
  double max_travel_m = 60.0;
  Policy* policy = nullptr;
};

// Every scan of ground-truth drives (LOST termination off), labelled by drift, with the
// configured detector's score and every candidate's.
struct HealthDataset {
  std::vector<slam::LabelledScan> scans;
  std::vector<Eigen::Vector2d> positions;  // true
  std::vector<double> headings;            // true, radians
  std::vector<bool> in_unsafe;             // inside a drawn UNSAFE region
  std::vector<double> configured_scores;
  std::vector<std::vector<double>> candidate_scores;  // [candidate][scan]
  int trajectories = 0;

  // Adds another dataset's scans after these, as further trajectories.
  void Append(const HealthDataset& other);
};

// Drives `options.trajectories` trajectories per driver on a map and records them.
// Returns false with `error` for an unusable map, an unknown driver, or "policy"
// without one.
bool DriveForHealth(const proto::ExperimentConfig& config, const std::string& map_name,
                    const std::vector<HealthCandidate>& candidates, const HealthDriveOptions& options,
                    HealthDataset* dataset, std::string* error);

}  // namespace lsnav::actors::env
