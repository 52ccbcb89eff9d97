#pragma once

#include <functional>
#include <string>

#include "actors/sim/map_geometry.h"
#include "actors/slam/localiser.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::slam {

// One scan of a localisation drive, as the calibration and benchmark tools see it.
struct DriveStep {
  common::Pose2 truth;
  const LocalisationEstimate* estimate;
  const Localiser* localiser;
  int trajectory;
};

// Drives `trajectories` seeded random start-goal pairs on a map along their shortest
// free paths (read from the true pose), localising from every noisy scan, and calls
// `visit` once per scan. A trajectory ends at its goal, on a collision, after
// `max_steps`, or once the estimate is `give_up_error_m` off (the rest says nothing
// about localisation quality). Returns false with `error` if the map is unusable.
// `instruments` says what the tool needs from the Localiser beyond the estimate.
bool DriveLocalisation(const proto::ExperimentConfig& config, const std::string& map_name,
                       int trajectories, uint64_t seed, double give_up_error_m, int max_steps,
                       const LocaliserInstruments& instruments,
                       const std::function<void(const sim::MapGeometry&, const DriveStep&)>& visit,
                       std::string* error);

}  // namespace lsnav::actors::slam
