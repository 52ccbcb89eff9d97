#pragma once

#include <string>
#include <vector>

#include "common/math/pose2.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/localisation.pb.h"

namespace lsnav::actors::slam {

struct LocDemoStep {
  common::Pose2 truth;
  common::Pose2 estimate;
  double position_error;  // metres
  double heading_error;   // rad
  double log10_det;       // configured covariance model
  double log10_det_map_gradient;
  double log10_det_point_to_line;
  double health_signal;   // the LOST detector's signal, before persistence and its odometry gate
  double health_score;    // the LOST detector's score, in its signal's unit
  bool lost;              // and its decision
  bool in_corridor;
  bool featureless;
  double mouth_distance;  // metres
};

struct LocDemoRun {
  std::vector<LocDemoStep> steps;
  proto::LocDemoSummary summary;
};

// Fig. 6: the robot drives a scripted, noisy path on `map_name` (its first scenario): a
// loop of radius 0.8 m around the start, then straight to the goal through the
// corridor. One step per scan. Returns false with `error` if the map is unusable.
bool RunLocDemo(const proto::ExperimentConfig& config, const std::string& map_name, uint64_t seed,
                LocDemoRun* run, std::string* error);

// The per-step series as CSV, one row per step.
std::string LocDemoCsv(const LocDemoRun& run);

// The LOST detector's signal, log10 det C and position error against step, with corridor
// entry, featureless onset, detection and the threshold marked.
std::string LocDemoSvg(const LocDemoRun& run);

}  // namespace lsnav::actors::slam
