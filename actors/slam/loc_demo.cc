#include "actors/slam/loc_demo.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "actors/sim/corridor.h"
#include "actors/sim/lidar.h"
#include "actors/sim/map_loader.h"
#include "actors/sim/world.h"
#include "actors/slam/localiser.h"
#include "actors/slam/scripted_robot.h"
#include "actors/slam/waypoint_driver.h"
#include "common/math/statistics.h"
#include "common/plot/line_chart.h"

namespace lsnav::actors::slam {
namespace {

constexpr int kMaxSteps = 2000;
constexpr int kSettleSteps = 30;      // room error statistics skip the first steps
constexpr double kLoopRadius = 0.8;   // metres
constexpr double kTurnNoise = 0.05;   // rad/s
constexpr double kMouthMargin = 1.0;  // metres: alarms nearer the mouth are early warnings

std::vector<Eigen::Vector2d> Script(const proto::Scenario& scenario) {
  const Eigen::Vector2d centre(scenario.start().x(), scenario.start().y());
  std::vector<Eigen::Vector2d> waypoints;
  for (int k = 1; k <= 16; ++k) {  // counter-clockwise from the bottom of the loop
    const double a = -M_PI / 2 + k * 2 * M_PI / 16;
    waypoints.push_back(centre + kLoopRadius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  waypoints.push_back(centre + Eigen::Vector2d(kLoopRadius, 0));
  waypoints.emplace_back(scenario.goal().x(), scenario.goal().y());
  return waypoints;
}

void Summarise(const proto::ExperimentConfig& config, LocDemoRun* run) {
  proto::LocDemoSummary& s = run->summary;
  s.set_threshold(config.localisation().lost_detector().threshold());
  s.set_signal(proto::HealthSignal_Name(config.localisation().lost_detector().signal()));
  s.set_steps(static_cast<int>(run->steps.size()));
  s.set_entry_step(-1);
  s.set_featureless_step(-1);
  s.set_detection_step(-1);
  std::vector<double> room_errors, room_log, room_mg, room_pl, feat_log, feat_mg, feat_pl, room_signal, feat_signal;
  int flagged = 0, false_alarms = 0;
  for (int i = 0; i < static_cast<int>(run->steps.size()); ++i) {
    const LocDemoStep& step = run->steps[i];
    const bool alarm = step.lost;
    if (step.in_corridor && s.entry_step() < 0) s.set_entry_step(i);
    if (step.featureless && s.featureless_step() < 0) s.set_featureless_step(i);
    if (alarm && s.detection_step() < 0) s.set_detection_step(i);
    const bool room = s.entry_step() < 0;
    if (room) {
      room_log.push_back(step.log10_det);
      room_mg.push_back(step.log10_det_map_gradient);
      room_pl.push_back(step.log10_det_point_to_line);
      // Near the mouth the corridor is already in view: early warnings, not the room.
      // The margins are the signal's: a gate that keeps the score at 0 in the room would
      // make any threshold look clear of it.
      if (step.mouth_distance > kMouthMargin) room_signal.push_back(step.health_signal);
      if (i >= kSettleSteps) room_errors.push_back(step.position_error);
      if (alarm && step.mouth_distance > kMouthMargin) ++false_alarms;
    }
    if (step.featureless) {
      feat_log.push_back(step.log10_det);
      feat_mg.push_back(step.log10_det_map_gradient);
      feat_pl.push_back(step.log10_det_point_to_line);
      feat_signal.push_back(step.health_signal);
      if (alarm) ++flagged;
    }
  }
  auto ratio = [](const std::vector<double>& corridor, const std::vector<double>& room) {
    return std::pow(10.0, common::Quantile(corridor, 0.5) - common::Quantile(room, 0.5));
  };
  s.set_det_ratio(ratio(feat_log, room_log));
  s.set_det_ratio_map_gradient(ratio(feat_mg, room_mg));
  s.set_det_ratio_point_to_line(ratio(feat_pl, room_pl));
  s.set_room_median_log10_det(common::Quantile(room_log, 0.5));
  s.set_room_p99_signal(common::Quantile(room_signal, 0.99));
  s.set_featureless_median_signal(common::Quantile(feat_signal, 0.5));
  s.set_margin_above_room(s.room_p99_signal() > 0 ? s.threshold() / s.room_p99_signal() : 0);
  s.set_margin_below_featureless(s.threshold() > 0 ? s.featureless_median_signal() / s.threshold() : 0);
  s.set_featureless_median_log10_det(common::Quantile(feat_log, 0.5));
  s.set_flagged_fraction(feat_log.empty() ? 0 : static_cast<double>(flagged) / feat_log.size());
  s.set_room_false_alarms(false_alarms);
  s.set_steps_to_threshold(s.detection_step() >= 0 && s.featureless_step() >= 0
                               ? s.detection_step() - s.featureless_step()
                               : 1 << 30);
  s.set_error_at_detection_m(s.detection_step() >= 0 ? run->steps[s.detection_step()].position_error : -1);
  s.set_room_max_error_m(room_errors.empty() ? 0 : *std::max_element(room_errors.begin(), room_errors.end()));
  s.set_room_p95_error_m(common::Quantile(room_errors, 0.95));
  s.set_final_error_m(run->steps.empty() ? 0 : run->steps.back().position_error);
}

}  // namespace

bool RunLocDemo(const proto::ExperimentConfig& config, const std::string& map_name, uint64_t seed,
                LocDemoRun* run, std::string* error) {
  proto::Map map;
  if (!sim::LoadMap(map_name, config.robot().radius_m(), &map, error)) return false;
  if (map.scenarios().empty()) {
    *error = sim::MapPath(map_name) + ": locdemo needs a scenario (start in a room, goal down a corridor)";
    return false;
  }
  const proto::Scenario& scenario = map.scenarios(0);
  const Eigen::Vector2d start(scenario.start().x(), scenario.start().y());
  const proto::Region* unsafe = sim::FindUnsafeRegion(map, {scenario.goal().x(), scenario.goal().y()});
  if (unsafe == nullptr) {
    *error = sim::MapPath(map_name) + ": locdemo needs an UNSAFE region (the corridor)";
    return false;
  }
  const sim::MapGeometry geometry(map);
  const sim::Corridor corridor(geometry, *unsafe, start);
  sim::World world(config.simulator(), config.robot(), geometry);
  sim::Lidar lidar(config.lidar(), geometry, seed);
  Localiser localiser(config.localisation(), config.lidar(), seed + 1, LocaliserInstruments{true, false});
  WaypointDriver driver(Script(scenario), config.env().actions().linear_velocity(),
                        config.robot().max_angular_velocity() / 2, kTurnNoise, seed + 2);

  // The start is jittered within a cell: every wall of the shipped maps is on a round
  // coordinate, and a start on one too would put them all on cell boundaries of a grid
  // anchored at the start, which real walls do not do (see README, Localisation).
  std::mt19937_64 jitter_rng(seed + 3);
  std::uniform_real_distribution<double> jitter(-0.025, 0.025);
  const common::Pose2 spawn{start.x() + jitter(jitter_rng), start.y() - kLoopRadius + jitter(jitter_rng), 0.0};
  ScriptedRobot robot(&world, &lidar, &localiser);
  robot.Start(spawn);
  std::vector<float> clean;
  std::vector<int> ids;
  run->steps.clear();
  while (!driver.done() && !robot.collided() && static_cast<int>(run->steps.size()) < kMaxSteps) {
    LocalisationEstimate estimate;
    if (!robot.Step(&driver, &estimate, error)) return false;
    const common::Pose2 truth = robot.truth();
    lidar.ScanNoiseFree(truth, &clean, &ids);
    LocDemoStep step;
    step.truth = truth;
    step.estimate = estimate.pose;
    step.position_error = (truth.position() - estimate.pose.position()).norm();
    step.heading_error = std::abs(common::NormalizeAngle(truth.theta - estimate.pose.theta));
    step.log10_det = estimate.covariance.log10_det;
    step.log10_det_map_gradient = estimate.models.value().map_gradient.log10_det;
    step.log10_det_point_to_line = estimate.models.value().point_to_line.log10_det;
    step.health_signal = estimate.health_signal;
    step.health_score = estimate.health_score;
    step.lost = estimate.lost;
    step.in_corridor = corridor.Contains(truth.position());
    step.featureless = step.in_corridor && corridor.Featureless(ids);
    step.mouth_distance = corridor.MouthDistance(truth.position());
    run->steps.push_back(step);
  }
  run->summary.set_map(map.name());
  run->summary.set_seed(seed);
  run->summary.set_covariance_model(
      proto::CovarianceModel_Name(config.localisation().covariance_model()));
  Summarise(config, run);
  return true;
}

std::string LocDemoCsv(const LocDemoRun& run) {
  std::string csv =
      "step,true_x,true_y,true_theta,est_x,est_y,est_theta,position_error_m,heading_error_rad,"
      "log10_det,log10_det_map_gradient,log10_det_point_to_line,health_score,lost,in_corridor,featureless\n";
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const LocDemoStep& s = run.steps[i];
    csv += fmt::format("{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},{:.6g},{},{},{}\n",
                       i, s.truth.x, s.truth.y, s.truth.theta, s.estimate.x, s.estimate.y, s.estimate.theta,
                       s.position_error, s.heading_error, s.log10_det, s.log10_det_map_gradient,
                       s.log10_det_point_to_line, s.health_score, s.lost ? 1 : 0, s.in_corridor ? 1 : 0,
                       s.featureless ? 1 : 0);
  }
  return csv;
}

std::string LocDemoSvg(const LocDemoRun& run) {
  const proto::LocDemoSummary& s = run.summary;
  common::LineChart health("log10 " + s.signal() + " (LOST detector)", "step");
  common::LineChart det("log10 det C", "step");
  common::LineChart err("position error (m)", "step");
  std::vector<double> x, log_det, other, error, signal;
  const bool p2l = s.covariance_model() == "POINT_TO_LINE";
  for (size_t i = 0; i < run.steps.size(); ++i) {
    x.push_back(static_cast<double>(i));
    log_det.push_back(run.steps[i].log10_det);
    other.push_back(p2l ? run.steps[i].log10_det_map_gradient : run.steps[i].log10_det_point_to_line);
    error.push_back(run.steps[i].position_error);
    signal.push_back(std::log10(std::max(run.steps[i].health_score, 1e-300)));
  }
  health.AddSeries(s.signal(), x, signal, "#d62728");
  health.AddHorizontal("threshold", std::log10(s.threshold()), "#000000");
  det.AddSeries(s.covariance_model() + " (configured)", x, log_det, "#ff7f0e");
  det.AddSeries(p2l ? "MAP_GRADIENT" : "POINT_TO_LINE", x, other, "#7f7f7f");
  err.AddSeries("position error", x, error, "#1f77b4");
  for (common::LineChart* chart : {&health, &det, &err}) {
    if (s.entry_step() >= 0) chart->AddVertical("corridor entry", s.entry_step(), "#2e9e44");
    if (s.featureless_step() >= 0) chart->AddVertical("featureless", s.featureless_step(), "#8e44ad");
    if (s.detection_step() >= 0) chart->AddVertical("LOST", s.detection_step(), "#d62728");
  }
  return common::StackCharts({&health, &det, &err},
                             fmt::format("{}: localisation health and pose error (seed {})", s.map(), s.seed()));
}

}  // namespace lsnav::actors::slam
