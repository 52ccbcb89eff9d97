#pragma once

#include <string>
#include <vector>

#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/localisation.pb.h"

namespace lsnav::actors::slam {

// Calibrates det_threshold: drives many shortest-path trajectories on a map, labels
// every scan by whether the robot is inside an UNSAFE region, and reports the det C
// distributions, the ROC AUC of det C as a detector of "inside", and the lowest
// threshold whose false-alarm rate outside stays at or below `max_false_alarm_rate`.
bool CalibrateThreshold(const proto::ExperimentConfig& config, const std::string& map_name,
                        int trajectories, uint64_t seed, double max_false_alarm_rate,
                        proto::CalibrationReport* report, std::string* error);

// Area under the ROC curve for scores of positives against negatives (ties count half).
double RocAuc(std::vector<double> positives, std::vector<double> negatives);

}  // namespace lsnav::actors::slam
