#include "actors/env/health_drive.h"

#include <memory>

#include "actors/env/baseline_policies.h"
#include "actors/env/nav_env.h"
#include "actors/slam/localisation_drive.h"
#include "actors/slam/lost_detector.h"

namespace lsnav::actors::env {
namespace {

constexpr int kScriptedMaxSteps = 3000;

// Collects one trajectory at a time, then labels it and appends it to the dataset.
class Recorder {
 public:
  Recorder(const std::vector<HealthCandidate>& candidates, const sim::MapGeometry& geometry, double sigma,
           HealthDataset* dataset)
      : candidates_(candidates), geometry_(geometry), dataset_(dataset) {
    for (const HealthCandidate& c : candidates) detectors_.emplace_back(c.detector, sigma);
    dataset_->candidate_scores.resize(candidates.size());
  }

  void Begin(const common::Pose2& spawn) {
    Flush();
    for (slam::LostDetector& d : detectors_) d.Reset(spawn);
    travel_.clear();
    error_.clear();
    last_ = spawn;
  }

  void Scan(const common::Pose2& truth, const slam::LocalisationEstimate& estimate) {
    const double step = travel_.empty() ? 0.0 : (truth.position() - last_.position()).norm();
    travel_.push_back((travel_.empty() ? 0.0 : travel_.back()) + step);
    last_ = truth;
    error_.push_back((estimate.matched_pose.position() - truth.position()).norm());
    dataset_->positions.push_back(truth.position());
    dataset_->headings.push_back(truth.theta);
    dataset_->in_unsafe.push_back(geometry_.InRegion(truth.position(), proto::UNSAFE));
    dataset_->configured_scores.push_back(estimate.health_score);
    for (size_t c = 0; c < detectors_.size(); ++c) {
      const bool map_gradient = candidates_[c].covariance_model == proto::MAP_GRADIENT;
      detectors_[c].Update(map_gradient ? estimate.models.value().map_gradient : estimate.models.value().point_to_line,
                           estimate.matched_pose, estimate.odometry);
      dataset_->candidate_scores[c].push_back(detectors_[c].score());
    }
  }

  double error() const { return error_.empty() ? 0.0 : error_.back(); }
  double travel() const { return travel_.empty() ? 0.0 : travel_.back(); }

  // Labels the running trajectory and adds its scans.
  void Flush() {
    if (travel_.empty()) return;
    slam::DriftLabelOptions peak;
    peak.peak = true;
    const std::vector<slam::DriftLabel> labels = slam::LabelDrift(travel_, error_, {});
    const std::vector<slam::DriftLabel> peak_labels = slam::LabelDrift(travel_, error_, peak);
    for (size_t i = 0; i < labels.size(); ++i) {
      dataset_->scans.push_back({dataset_->trajectories, travel_[i], error_[i], labels[i], peak_labels[i]});
    }
    ++dataset_->trajectories;
    travel_.clear();
    error_.clear();
  }

 private:
  const std::vector<HealthCandidate>& candidates_;
  const sim::MapGeometry& geometry_;
  HealthDataset* dataset_;
  std::vector<slam::LostDetector> detectors_;
  std::vector<double> travel_, error_;
  common::Pose2 last_;
};

bool DriveScripted(const proto::ExperimentConfig& config, const std::string& map_name, const HealthDriveOptions& o,
                   Recorder* recorder, std::string* error) {
  int current = -1;
  const slam::LocaliserInstruments instruments{true, false, true};  // both models, and the odometry
  const bool ok = slam::DriveLocalisation(
      config, map_name, o.trajectories, o.seed, o.give_up_error_m, kScriptedMaxSteps, instruments,
      [&](const sim::MapGeometry&, const slam::DriveStep& step) {
        if (step.trajectory != current) {
          current = step.trajectory;
          recorder->Begin(step.estimate->matched_pose);
        }
        recorder->Scan(step.truth, *step.estimate);
      },
      error);
  recorder->Flush();
  return ok;
}

bool DrivePolicy(const proto::ExperimentConfig& config, const std::shared_ptr<const NavMap>& map, Policy* policy,
                 const HealthDriveOptions& o, uint64_t seed, Recorder* recorder) {
  // The candidates need both covariance models and the odometry.
  NavEnv env(config, map, seed, slam::LocaliserInstruments{true, false, true});
  bool new_trajectory = false;
  env.set_scan_observer([&](const common::Pose2& truth, const slam::LocalisationEstimate& estimate) {
    if (new_trajectory) recorder->Begin(truth);
    new_trajectory = false;
    recorder->Scan(truth, estimate);
  });
  for (int t = 0; t < o.trajectories; ++t) {
    new_trajectory = true;
    std::vector<float> observation = env.Reset();
    policy->Reset();
    for (bool done = false; !done;) {
      const EnvStep& step = env.Step(policy->Act(observation));
      observation = step.observation;
      done = step.done || recorder->error() > o.give_up_error_m || recorder->travel() > o.max_travel_m;
    }
  }
  recorder->Flush();
  return true;
}

}  // namespace

std::vector<HealthCandidate> StandardCandidates(const proto::LostDetectorOptions& configured) {
  auto make = [&](const std::string& name, proto::CovarianceModel model, proto::HealthSignal signal, int k, int n,
                  double q) {
    proto::LostDetectorOptions d = configured;
    d.set_signal(signal);
    d.set_persistence_k(k);
    d.set_persistence_n(n);
    d.set_odometry_gate_m(0);  // each candidate is one signal; the gated one says so
    if (q > 0) d.set_process_noise_m2_per_m(q);
    return HealthCandidate{name, model, d};
  };
  // The configured gate, or the shipped one's 2.5 cm over 25 scans where none is set.
  const bool configured_gate = configured.odometry_gate_m() > 0;
  auto gated = [&](const std::string& name, double q) {
    HealthCandidate c = make(name, proto::POINT_TO_LINE, proto::FILTERED_WORST_STD, 1, 1, q);
    c.detector.set_odometry_gate_m(configured_gate ? configured.odometry_gate_m() : 0.025);
    c.detector.set_odometry_window_scans(configured_gate ? configured.odometry_window_scans() : 25);
    return c;
  };
  auto disagreement = [&](const std::string& name, int window_scans) {
    HealthCandidate c = make(name, proto::POINT_TO_LINE, proto::ODOMETRY_DISAGREEMENT, 1, 1, 0);
    c.detector.set_odometry_window_scans(window_scans);
    return c;
  };
  return {
      make("det_c_point_to_line", proto::POINT_TO_LINE, proto::DET_C, 1, 1, 0),
      make("det_c_map_gradient", proto::MAP_GRADIENT, proto::DET_C, 1, 1, 0),
      make("worst_std", proto::POINT_TO_LINE, proto::WORST_STD, 1, 1, 0),
      make("worst_std_3_of_5", proto::POINT_TO_LINE, proto::WORST_STD, 3, 5, 0),
      make("filter_q1e-3", proto::POINT_TO_LINE, proto::FILTERED_WORST_STD, 1, 1, 1e-3),
      make("filter_q1e-2", proto::POINT_TO_LINE, proto::FILTERED_WORST_STD, 1, 1, 1e-2),
      gated("filter_q1e-3_gated", 1e-3),
      disagreement("odometry_10", 10),
      disagreement("odometry_25", 25),
      disagreement("odometry_50", 50),
  };
}

void HealthDataset::Append(const HealthDataset& other) {
  for (slam::LabelledScan s : other.scans) {
    s.trajectory += trajectories;
    scans.push_back(s);
  }
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  headings.insert(headings.end(), other.headings.begin(), other.headings.end());
  in_unsafe.insert(in_unsafe.end(), other.in_unsafe.begin(), other.in_unsafe.end());
  configured_scores.insert(configured_scores.end(), other.configured_scores.begin(), other.configured_scores.end());
  candidate_scores.resize(std::max(candidate_scores.size(), other.candidate_scores.size()));
  for (size_t c = 0; c < other.candidate_scores.size(); ++c) {
    candidate_scores[c].insert(candidate_scores[c].end(), other.candidate_scores[c].begin(),
                               other.candidate_scores[c].end());
  }
  trajectories += other.trajectories;
}

bool DriveForHealth(const proto::ExperimentConfig& config, const std::string& map_name,
                    const std::vector<HealthCandidate>& candidates, const HealthDriveOptions& options,
                    HealthDataset* dataset, std::string* error) {
  proto::ExperimentConfig drive_config = config;
  drive_config.mutable_env()->set_lost_termination(false);  // the truth is what happens next
  // The baseline drivers steer once per scan, the rate they were written and calibrated
  // at, whatever the agent's decision period: the calibration measures the lidar and the
  // matcher along their paths (an agent's LOST looks at every scan either way). A trained
  // policy drives at the decision period it learned.
  proto::ExperimentConfig baseline_config = drive_config;
  baseline_config.mutable_env()->set_action_repeat(1);
  const std::shared_ptr<const NavMap> map = NavMap::Load(map_name, drive_config, error);
  if (map == nullptr) return false;
  Recorder recorder(candidates, map->geometry(), config.localisation().sigma_m(), dataset);
  const std::vector<double> omegas(config.env().actions().angular_velocities().begin(),
                                   config.env().actions().angular_velocities().end());
  uint64_t seed = options.seed;
  for (const std::string& driver : options.drivers) {
    seed += 1000;
    if (driver == "scripted") {
      HealthDriveOptions o = options;
      o.seed = seed;
      if (!DriveScripted(baseline_config, map_name, o, &recorder, error)) return false;
      continue;
    }
    std::unique_ptr<Policy> baseline;
    Policy* policy = options.policy;
    if (driver == "goal_seeker" || driver == "wander") {
      baseline = MakeBaselinePolicy(driver, omegas, seed, error);
      policy = baseline.get();
    } else if (driver != "policy") {
      *error = "--drivers: unknown driver '" + driver + "' (scripted, goal_seeker, wander or policy)";
      return false;
    }
    if (policy == nullptr) {
      *error = "--drivers: 'policy' needs a trained policy (--checkpoint)";
      return false;
    }
    DrivePolicy(policy == options.policy ? drive_config : baseline_config, map, policy, options, seed, &recorder);
  }
  return true;
}

}  // namespace lsnav::actors::env
