#pragma once

#include <vector>

#include "actors/env/health_drive.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/localisation.pb.h"

namespace lsnav::actors::env {

// Judges every candidate and the configured detector on a dataset against the drift
// label: ROC AUC, and at the lowest threshold with at most `target_false_alarms_per_100m`
// (the suggestion) the fraction of degrading stretches caught in time and the median
// detection delay; the configured detector also at its own threshold. Fills everything
// but `maps` and `drivers`.
proto::CalibrationReport CalibrateHealth(const HealthDataset& dataset, const std::vector<HealthCandidate>& candidates,
                                         const proto::LostDetectorOptions& configured,
                                         double target_false_alarms_per_100m);

// The flags of `scores` at `threshold` against the labels, as a report section.
proto::DetectionSummary SummariseDetection(const HealthDataset& dataset, const std::vector<double>& scores,
                                           double threshold);

}  // namespace lsnav::actors::env
