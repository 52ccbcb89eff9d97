#include "actors/env/nav_env.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "actors/env/observation.h"
#include "common/rl/sequence_check.h"

namespace lsnav::actors::env {
namespace {

void AddPose(const common::Pose2& p, google::protobuf::RepeatedPtrField<proto::Pose>* poses) {
  proto::Pose* pose = poses->Add();
  pose->set_x(p.x);
  pose->set_y(p.y);
  pose->set_theta(p.theta);
}

}  // namespace

proto::Outcome Judge(const StepEvents& e) {
  if (e.lost) return proto::LOST;
  if (e.collided) return proto::COLLISION;
  if (e.arrived) return e.really_there ? proto::SUCCESS : proto::FALSE_ARRIVAL;
  if (e.out_of_steps) return proto::TIMEOUT;
  return proto::OUTCOME_UNSPECIFIED;
}

double Reward(proto::Outcome outcome, double progress, double clearance, const proto::RewardOptions& reward) {
  switch (outcome) {
    case proto::LOST: return reward.r_lost();
    case proto::COLLISION: return reward.r_collision();
    case proto::SUCCESS: return reward.r_goal();
    case proto::FALSE_ARRIVAL: return reward.r_false_arrival();
    default: {  // running, or TIMEOUT
      const double shaping = reward.distance_rate() * progress;
      if (reward.near_wall_clearance_m() <= 0) return shaping;
      const double nearness = std::clamp(1 - clearance / reward.near_wall_clearance_m(), 0.0, 1.0);
      return shaping + reward.near_wall_penalty() * nearness;
    }
  }
}

NavEnv::NavEnv(const proto::ExperimentConfig& config, std::shared_ptr<const NavMap> map, uint64_t seed,
               slam::LocaliserInstruments instruments)
    : config_(config),
      map_(std::move(map)),
      world_(config.simulator(), config.robot(), map_->geometry()),
      lidar_(config.lidar(), map_->geometry(), seed ^ 0x9e3779b97f4a7c15ULL),
      localiser_(config.localisation(), config.lidar(), seed ^ 0x632be59bd9b4e019ULL, instruments),
      rng_(seed),
      max_progress_m_(common::MaxShapingProgressM(config)) {}

const std::vector<float>& NavEnv::Reset() {
  common::Pose2 start;
  Eigen::Vector2d goal;
  // The sampler only fails on maps without free space, which validation rules out.
  if (!map_->sampler().Sample(&rng_, &start, &goal)) goal = start.position();
  return ResetTo(start, goal, "");
}

const std::vector<float>& NavEnv::ResetTo(const common::Pose2& start, const Eigen::Vector2d& goal,
                                          const std::string& scenario_name) {
  goal_ = goal;
  world_.Reset(start);
  lidar_.Scan(start, &scan_);
  const slam::LocalisationEstimate estimate = localiser_.Reset(start, scan_);
  if (scan_observer_) scan_observer_(start, estimate);
  const common::Pose2 believed = estimate.pose;  // the Localiser applies pose_source

  record_.Clear();
  unsafe_entry_.reset();
  record_.set_map(map_->map().name());
  record_.set_scenario(scenario_name);
  record_.set_shortest_path_m(map_->ShortestPath(start.position(), goal));
  record_.set_safe_path_m(map_->SafeShortestPath(start.position(), goal));
  const auto& env = config_.env();
  const double reach_m = env.max_steps() * env.action_repeat() * config_.simulator().scan_period_s() *
                         env.actions().linear_velocity();
  record_.set_safe_path_within_reach(record_.safe_path_m() <= reach_m);
  record_.set_max_log10_det(estimate.covariance.log10_det);
  record_.set_max_health_signal(estimate.health_score);
  trajectory_.Clear();
  trajectory_.set_map(map_->map().name());
  trajectory_.set_scenario(scenario_name);
  trajectory_.mutable_goal()->set_x(goal.x());
  trajectory_.mutable_goal()->set_y(goal.y());
  AddPose(start, trajectory_.mutable_true_poses());
  AddPose(believed, trajectory_.mutable_estimated_poses());

  log10_det_sum_ = 0;
  geodesic_ = map_->ShapingFieldTo(goal);  // unusable with the straight-line shaping
  // A scenario's start or goal off the shaping's grid (closer to a wall than its
  // clearance, or inside an UNSAFE region or a poorly localisable place): the straight
  // line for the whole episode, since its values do not compare with the field's.
  if (geodesic_.usable() && !std::isfinite(geodesic_.DistanceFrom(start.position()))) geodesic_ = sim::GeodesicField();
  last_distance_ = ShapingDistance(start, believed);
  owed_progress_m_ = 0;
  step_ = EnvStep();
  step_.truth = start;
  step_.estimate = believed;
  step_.log10_det = estimate.covariance.log10_det;
  step_.health_score = estimate.health_score;
  step_.flagged = estimate.lost;
  Observe(believed);
  return step_.observation;
}

double NavEnv::ShapingDistance(const common::Pose2& truth, const common::Pose2& estimate) const {
  if (config_.env().reward().shaping() == proto::ESTIMATED_STRAIGHT_LINE) return GoalDistance(estimate, goal_);
  if (!geodesic_.usable()) return GoalDistance(truth, goal_);
  const double d = geodesic_.DistanceFrom(truth.position());
  // Wedged against a wall for a step, or inside an UNSAFE region (TRUE_SAFE_GEODESIC): no progress.
  return std::isfinite(d) ? d : last_distance_;
}

void NavEnv::Observe(const common::Pose2& estimate) {
  sim::SectorMinimum(scan_, config_.lidar().num_beams(), &beams_);
  BuildObservation(beams_, config_.lidar().range_max_m(), estimate, goal_, &step_.observation);
}

void NavEnv::Finish(proto::Outcome outcome) {
  step_.done = true;
  step_.outcome = outcome;
  record_.set_outcome(outcome);
  const double shortest = record_.shortest_path_m();
  record_.set_spl(outcome == proto::SUCCESS && std::isfinite(shortest)
                      ? shortest / std::max(record_.path_length_m(), shortest)
                      : 0.0);
  record_.set_mean_log10_det(record_.steps() > 0 ? log10_det_sum_ / record_.steps() : 0.0);
  record_.set_final_position_error_m((step_.truth.position() - step_.estimate.position()).norm());
}

const EnvStep& NavEnv::Step(int action) {
  const auto& env = config_.env();
  const double w = env.actions().angular_velocities(std::clamp(action, 0, num_actions() - 1));
  std::string unused;
  // Cannot fail: the config check keeps every action within the robot's limits.
  world_.SetCommand(env.actions().linear_velocity(), w, &unused);

  double step_log10_det = -std::numeric_limits<double>::infinity();
  double step_score = 0;
  bool flagged = false;
  common::Pose2 estimate;
  const common::Pose2 before = world_.pose();
  bool collided = false;
  for (int r = 0; r < env.action_repeat(); ++r) {
    world_.Advance();
    const common::Pose2 truth = world_.pose();
    lidar_.Scan(truth, &scan_);
    const slam::LocalisationEstimate located = localiser_.Update(scan_, truth);
    if (scan_observer_) scan_observer_(truth, located);
    estimate = located.pose;
    step_log10_det = std::max(step_log10_det, located.covariance.log10_det);
    step_score = std::max(step_score, located.health_score);
    flagged = flagged || located.lost;
    collided = world_.collided();
    if (collided) break;
  }
  const common::Pose2 truth = world_.pose();

  record_.set_steps(record_.steps() + 1);
  record_.set_path_length_m(record_.path_length_m() + (truth.position() - before.position()).norm());
  record_.set_max_log10_det(std::max(record_.max_log10_det(), step_log10_det));
  record_.set_max_health_signal(std::max(record_.max_health_signal(), step_score));
  log10_det_sum_ += step_log10_det;
  if (map_->geometry().InRegion(truth.position(), proto::UNSAFE)) {
    record_.set_unsafe_steps(record_.unsafe_steps() + 1);
    record_.set_entered_unsafe(true);
    if (!unsafe_entry_) unsafe_entry_ = truth.position();
    record_.set_unsafe_reach_m(std::max(record_.unsafe_reach_m(), (truth.position() - *unsafe_entry_).norm()));
  } else {
    unsafe_entry_.reset();
  }
  AddPose(truth, trajectory_.mutable_true_poses());
  AddPose(estimate, trajectory_.mutable_estimated_poses());

  step_.truth = truth;
  step_.estimate = estimate;
  step_.log10_det = step_log10_det;
  step_.health_score = step_score;
  step_.flagged = flagged;
  step_.done = false;
  step_.outcome = proto::OUTCOME_UNSPECIFIED;
  Observe(estimate);

  const double distance = GoalDistance(estimate, goal_);
  const double shaping_distance = ShapingDistance(truth, estimate);
  StepEvents events;
  events.lost = env.lost_termination() && flagged;
  events.collided = collided;
  events.arrived = distance < env.goal_tolerance();
  events.really_there = GoalDistance(truth, goal_) < env.goal_tolerance() + env.false_arrival_margin_m();
  events.out_of_steps = record_.steps() >= env.max_steps();
  const proto::Outcome outcome = Judge(events);
  // The nearest wall costs a pass over every segment: only when the penalty is on.
  const double clearance = env.reward().near_wall_clearance_m() > 0
                               ? map_->geometry().DistanceToNearestWall(truth.position()) - config_.robot().radius_m()
                               : std::numeric_limits<double>::infinity();
  // A geodesic field is frozen where it is infinite (next to a wall, or in the places its
  // shaping keeps out of), so leaving them can change the distance by metres at once.
  // Paid in one decision, that exceeds what the learner accepts from an honest actor
  // (common::SequenceShapeOf), so the excess is paid over the next decisions instead:
  // the sum stays the potential's change, as shaping requires.
  const double progress = owed_progress_m_ + last_distance_ - shaping_distance;
  const double paid = std::clamp(progress, -max_progress_m_, max_progress_m_);
  owed_progress_m_ = progress - paid;
  step_.reward = Reward(outcome, paid, clearance, env.reward());
  if (outcome != proto::OUTCOME_UNSPECIFIED) Finish(outcome);
  last_distance_ = shaping_distance;
  record_.set_episode_return(record_.episode_return() + step_.reward);
  trajectory_.set_outcome(record_.outcome());
  return step_;
}

}  // namespace lsnav::actors::env
