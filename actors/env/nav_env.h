#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "actors/env/nav_map.h"
#include "actors/sim/lidar.h"
#include "actors/sim/world.h"
#include "actors/slam/localiser.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors::env {

struct EnvStep {
  std::vector<float> observation;
  double reward = 0;
  bool done = false;
  proto::Outcome outcome = proto::OUTCOME_UNSPECIFIED;  // set when done
  double log10_det = 0;                                 // highest over the decision's scans
  double health_score = 0;                              // the LOST detector's, highest over them
  bool flagged = false;  // the detector said LOST on one of them (whether or not that ends the episode)
  common::Pose2 truth;
  common::Pose2 estimate;
};

// What happened during one step, before eq. 8 turns it into an outcome.
struct StepEvents {
  bool lost = false;          // the LOST detector fired (and lost_termination on)
  bool collided = false;
  bool arrived = false;       // the estimated goal distance is below goal_tolerance
  bool really_there = false;  // the true one is below goal_tolerance + false_arrival_margin_m
  bool out_of_steps = false;  // max_steps reached
};

// Eq. 8's order: LOST, COLLISION, arrival (SUCCESS or FALSE_ARRIVAL), TIMEOUT; otherwise
// the episode goes on (OUTCOME_UNSPECIFIED).
proto::Outcome Judge(const StepEvents& events);

// The reward of a step with this outcome; `progress` is d_{t-1} - d_t in metres and
// `clearance` the metres between the robot's edge and the nearest wall.
double Reward(proto::Outcome outcome, double progress, double clearance, const proto::RewardOptions& reward);

// The task the agent learns: point-goal navigation with the pose from the scan matcher.
//
// One Step() holds the chosen action for env.action_repeat scan periods; every period is
// simulated, scanned and matched (the matcher runs at the sensor's rate whatever the
// decision period). Rewards follow eq. 8, checked in this order:
//   1. LOST, r_lost: the LOST detector (localisation.lost_detector) fired on any scan
//      of the step (only with lost_termination; otherwise the signal is only recorded);
//   2. COLLISION, r_collision: the robot touched a wall;
//   3. arrival, when the *estimated* goal distance is below goal_tolerance: SUCCESS and
//      r_goal if the true distance is below goal_tolerance + false_arrival_margin_m,
//      else FALSE_ARRIVAL and r_false_arrival (the robot believes it arrived but is
//      elsewhere: a localisation failure);
//   4. otherwise distance_rate * (d_{t-1} - d_t), d being env.reward.shaping's distance:
//      the estimated straight-line one the agent observes (the paper), or the true
//      shortest path (TRUE_GEODESIC), or that path kept out of UNSAFE regions
//      (TRUE_SAFE_GEODESIC) or out of poorly localisable places
//      (TRUE_LOCALISABLE_GEODESIC), at most common::MaxShapingProgressM a decision (a
//      larger change is paid over the next ones); TIMEOUT after max_steps ends the
//      episode with that reward. Within near_wall_clearance_m of a wall,
//      near_wall_penalty scaled by how near is added.
// Not thread-safe; one per actor thread.
class NavEnv {
 public:
  // `instruments` are for tools (a benchmark); training uses none.
  NavEnv(const proto::ExperimentConfig& config, std::shared_ptr<const NavMap> map, uint64_t seed,
         slam::LocaliserInstruments instruments = {});

  // A random start and goal from the map's sampler; returns the first observation.
  const std::vector<float>& Reset();
  // A fixed start and goal (a scenario).
  const std::vector<float>& ResetTo(const common::Pose2& start, const Eigen::Vector2d& goal,
                                    const std::string& scenario_name);

  const EnvStep& Step(int action);

  // Called with every scan's true pose and estimate, the reset scan's included, for the
  // localisation-health tools, which judge the detector scan by scan.
  using ScanObserver = std::function<void(const common::Pose2& truth, const slam::LocalisationEstimate&)>;
  void set_scan_observer(ScanObserver observer) { scan_observer_ = std::move(observer); }

  int num_actions() const { return config_.env().actions().angular_velocities_size(); }
  // The running episode's record, final once a step is done.
  const proto::EpisodeRecord& record() const { return record_; }
  const proto::Trajectory& trajectory() const { return trajectory_; }
  const Eigen::Vector2d& goal() const { return goal_; }

 private:
  void Observe(const common::Pose2& estimate);
  // The shaping term's d for the current step (see the class comment).
  double ShapingDistance(const common::Pose2& truth, const common::Pose2& estimate) const;
  void Finish(proto::Outcome outcome);

  const proto::ExperimentConfig config_;
  std::shared_ptr<const NavMap> map_;
  sim::World world_;
  sim::Lidar lidar_;
  slam::Localiser localiser_;
  std::mt19937_64 rng_;
  const double max_progress_m_;  // the most shaping progress one decision pays (common::MaxShapingProgressM)

  Eigen::Vector2d goal_;
  sim::GeodesicField geodesic_;  // the geodesic shapings only; unusable if the start cannot reach the goal
  double last_distance_ = 0;     // ShapingDistance after the previous step
  double owed_progress_m_ = 0;   // progress beyond max_progress_m_, paid over the next decisions
  double log10_det_sum_ = 0;
  std::optional<Eigen::Vector2d> unsafe_entry_;  // where the current visit of an UNSAFE region began
  std::vector<float> scan_, beams_;
  EnvStep step_;
  ScanObserver scan_observer_;
  proto::EpisodeRecord record_;
  proto::Trajectory trajectory_;
};

}  // namespace lsnav::actors::env
