#include "common/config/config_validator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "common/config/message_sanity.h"
#include "common/config/security_keys.h"
#include "common/nn/network_layout.h"
#include "common/transport/sample_limits.h"

namespace lsnav::common {
namespace {

// Hand-written, not std::regex: libstdc++'s regex recurses per character, and a 30,000
// character value overflowed the stack.
bool AllOf(const std::string& s, const char* extra) {
  return std::all_of(s.begin(), s.end(), [extra](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr(extra, c) != nullptr;
  });
}

bool IsDecimal(const std::string& s, size_t max_digits) {
  return !s.empty() && s.size() <= max_digits &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool IsHostPort(const std::string& s) {
  const size_t colon = s.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon > 253) return false;
  const std::string host = s.substr(0, colon), port = s.substr(colon + 1);
  return AllOf(host, ".-") && IsDecimal(port, 5) && std::stoi(port) <= 65535;
}

bool IsIpv4(const std::string& s) {
  size_t start = 0;
  for (int part = 0; part < 4; ++part) {
    const size_t end = part < 3 ? s.find('.', start) : s.size();
    if (end == std::string::npos) return false;
    const std::string octet = s.substr(start, end - start);
    if (!IsDecimal(octet, 3) || std::stoi(octet) > 255) return false;
    start = end + 1;
  }
  return true;
}

// Collects violations under a field-path prefix ("env.reward.").
class Rules {
 public:
  Rules(std::vector<std::string>* errors, std::string prefix)
      : errors_(errors), prefix_(std::move(prefix)) {}

  Rules Sub(const std::string& name) const { return Rules(errors_, prefix_ + name + "."); }

  void Fail(const std::string& field, const std::string& rule) const {
    errors_->push_back(prefix_ + field + ": " + rule);
  }
  template <typename T>
  void Check(bool ok, const std::string& field, const std::string& rule, T got) const {
    if (!ok) Fail(field, fmt::format("{}, got {}", rule, got));
  }
  void Positive(const std::string& field, double v) const { Check(v > 0, field, "must be > 0", v); }
  void NonNegative(const std::string& field, double v) const {
    Check(v >= 0, field, "must be >= 0", v);
  }
  void Negative(const std::string& field, double v) const { Check(v < 0, field, "must be < 0", v); }
  void AtLeast(const std::string& field, long long v, long long min) const {
    Check(v >= min, field, fmt::format("must be >= {}", min), v);
  }
  void Closed(const std::string& field, double v, double lo, double hi) const {
    Check(v >= lo && v <= hi, field, fmt::format("must be in [{}, {}]", lo, hi), v);
  }
  void Open(const std::string& field, double v, double lo, double hi) const {
    Check(v > lo && v < hi, field, fmt::format("must be in ({}, {})", lo, hi), v);
  }
  void EnumSet(const std::string& field, int v) const {
    if (v == 0) Fail(field, "must be set");
  }

 private:
  std::vector<std::string>* errors_;
  std::string prefix_;
};

void ValidateSimulator(const proto::SimulatorOptions& o, const Rules& r) {
  if (o.map().empty()) r.Fail("map", "must name a map");
  // Each distinct map costs its load (about a second) at every actor's start.
  r.Check(o.training_maps_size() <= 256, "training_maps", "must list at most 256 maps", o.training_maps_size());
  for (int i = 0; i < o.training_maps_size(); ++i) {
    if (o.training_maps(i).empty()) r.Fail("training_maps[" + std::to_string(i) + "]", "must name a map");
  }
  r.Positive("scan_period_s", o.scan_period_s());
  r.AtLeast("physics_substeps", o.physics_substeps(), 1);
  r.AtLeast("velocity_iterations", o.velocity_iterations(), 1);
  r.AtLeast("position_iterations", o.position_iterations(), 1);
}

void ValidateRobot(const proto::RobotOptions& o, const Rules& r) {
  r.Positive("radius_m", o.radius_m());
  r.Positive("max_linear_velocity", o.max_linear_velocity());
  r.Positive("max_angular_velocity", o.max_angular_velocity());
}

void ValidateLidar(const proto::LidarOptions& o, const Rules& r) {
  r.AtLeast("num_samples", o.num_samples(), 8);
  r.AtLeast("num_beams", o.num_beams(), 1);
  if (o.num_beams() > 0 && o.num_samples() % o.num_beams() != 0) {
    r.Fail("num_beams", fmt::format("must divide lidar.num_samples ({}), got {}",
                                    o.num_samples(), o.num_beams()));
  }
  r.Positive("range_min_m", o.range_min_m());
  r.Check(o.range_max_m() > o.range_min_m(), "range_max_m",
          fmt::format("must be > lidar.range_min_m ({})", o.range_min_m()), o.range_max_m());
  r.NonNegative("noise_stddev_m", o.noise_stddev_m());
  r.Closed("noise_fraction_of_range", o.noise_fraction_of_range(), 0, 0.5);
  r.NonNegative("noise_proportional_from_m", o.noise_proportional_from_m());
}

void ValidateScanMatcher(const proto::ScanMatcherOptions& o, const Rules& r) {
  r.Positive("cell_size_m", o.cell_size_m());
  r.Closed("num_levels", o.num_levels(), 1, 6);
  r.AtLeast("coarse_iterations", o.coarse_iterations(), o.num_levels() > 1 ? 1 : 0);
  r.AtLeast("fine_iterations", o.fine_iterations(), 1);
  r.Positive("max_angle_step_rad", o.max_angle_step_rad());
  r.Positive("max_translation_step_m", o.max_translation_step_m());
  r.NonNegative("map_update_distance_m", o.map_update_distance_m());
  r.NonNegative("map_update_angle_rad", o.map_update_angle_rad());
  r.Open("p_free", o.p_free(), 0, 0.5);
  r.Open("p_occupied", o.p_occupied(), 0.5, 1);
  r.Closed("rotation_search_rad", o.rotation_search_rad(), 0, M_PI);
  if (o.rotation_search_rad() > 0) r.Positive("rotation_search_step_rad", o.rotation_search_step_rad());
  const double min_size = 16 * o.cell_size_m() * (1 << std::max(0, o.num_levels() - 1));
  r.Check(o.map_size_m() >= min_size, "map_size_m",
          fmt::format("must be >= 16 coarsest cells ({} m)", min_size), o.map_size_m());
  // Each level is a square grid of floats: 4,096 finest cells a side is 64 MiB already.
  const double max_size = 4096 * o.cell_size_m();
  r.Check(o.map_size_m() <= max_size, "map_size_m", fmt::format("must be <= 4096 finest cells ({} m)", max_size),
          o.map_size_m());
}

void ValidateLostDetector(const proto::LostDetectorOptions& o, const Rules& r) {
  r.EnumSet("signal", o.signal());
  r.Positive("threshold", o.threshold());
  r.Closed("persistence_n", o.persistence_n(), 1, 100);
  r.Closed("persistence_k", o.persistence_k(), 1, std::max(1, o.persistence_n()));
  r.NonNegative("process_noise_m2_per_m", o.process_noise_m2_per_m());
  r.NonNegative("process_noise_rad2_per_rad", o.process_noise_rad2_per_rad());
  r.NonNegative("process_noise_floor", o.process_noise_floor());
  if (o.signal() == proto::FILTERED_WORST_STD) r.Positive("initial_variance", o.initial_variance());
  r.NonNegative("odometry_gate_m", o.odometry_gate_m());
  // Bounded even where unused: the detector sizes its ring from it either way.
  const bool reads_odometry = o.signal() == proto::ODOMETRY_DISAGREEMENT || o.odometry_gate_m() > 0;
  r.Closed("odometry_window_scans", o.odometry_window_scans(), reads_odometry ? 1 : 0, 500);
}

void ValidateLocalisation(const proto::LocalisationOptions& o, const Rules& r) {
  r.EnumSet("pose_source", o.pose_source());
  r.EnumSet("covariance_model", o.covariance_model());
  r.Positive("sigma_m", o.sigma_m());
  r.NonNegative("odometry.distance_noise_fraction", o.odometry().distance_noise_fraction());
  r.NonNegative("odometry.angle_noise_fraction", o.odometry().angle_noise_fraction());
  r.NonNegative("unobserved_direction_std_m", o.unobserved_direction_std_m());
  ValidateScanMatcher(o.scan_matcher(), r.Sub("scan_matcher"));
  ValidateLostDetector(o.lost_detector(), r.Sub("lost_detector"));
}

void ValidateEnv(const proto::ExperimentConfig& c, const Rules& r) {
  const proto::EnvOptions& o = c.env();
  const Rules reward = r.Sub("reward");
  reward.Negative("r_lost", o.reward().r_lost());
  reward.Negative("r_collision", o.reward().r_collision());
  reward.Positive("r_goal", o.reward().r_goal());
  reward.NonNegative("distance_rate", o.reward().distance_rate());
  if (!proto::ShapingDistance_IsValid(o.reward().shaping())) {
    reward.Fail("shaping", fmt::format("unknown value {}", static_cast<int>(o.reward().shaping())));
  }
  reward.Check(o.reward().r_false_arrival() <= 0, "r_false_arrival", "must be <= 0",
               o.reward().r_false_arrival());
  // More than this closes the shipped maps' 1.2 m doors.
  reward.Closed("shaping_clearance_m", o.reward().shaping_clearance_m(), 0, 0.3);
  reward.Check(o.reward().near_wall_penalty() <= 0, "near_wall_penalty", "must be <= 0",
               o.reward().near_wall_penalty());
  // Below half a 1.2 m door less the robot's radius (0.495 m): a door's middle stays free of it.
  reward.Closed("near_wall_clearance_m", o.reward().near_wall_clearance_m(), 0, 0.45);
  if (o.reward().near_wall_penalty() < 0) {
    reward.Check(o.reward().near_wall_clearance_m() > 0, "near_wall_clearance_m",
                 "must be > 0 with a near_wall_penalty", o.reward().near_wall_clearance_m());
  }
  if (o.reward().shaping() == proto::TRUE_LOCALISABLE_GEODESIC) {
    reward.Check(o.reward().localisable_max_std_m() > 0, "localisable_max_std_m",
                 "must be > 0 with shaping TRUE_LOCALISABLE_GEODESIC", o.reward().localisable_max_std_m());
    // Beyond a couple of metres it closes whole rooms, and its disc costs its square per cell.
    reward.Closed("localisable_margin_m", o.reward().localisable_margin_m(), 0, 2);
  }

  const Rules actions = r.Sub("actions");
  actions.Positive("linear_velocity", o.actions().linear_velocity());
  actions.Check(o.actions().linear_velocity() <= c.robot().max_linear_velocity(),
                "linear_velocity",
                fmt::format("must be <= robot.max_linear_velocity ({})",
                            c.robot().max_linear_velocity()),
                o.actions().linear_velocity());
  if (o.actions().angular_velocities().empty()) actions.Fail("angular_velocities", "must not be empty");
  for (int i = 0; i < o.actions().angular_velocities_size(); ++i) {
    const double w = o.actions().angular_velocities(i);
    actions.Check(std::abs(w) <= c.robot().max_angular_velocity(),
                  fmt::format("angular_velocities[{}]", i),
                  fmt::format("magnitude must be <= robot.max_angular_velocity ({})",
                              c.robot().max_angular_velocity()),
                  w);
  }

  r.Sub("sampler").NonNegative("clearance_margin_m", o.sampler().clearance_margin_m());
  r.Sub("sampler").NonNegative("min_start_goal_distance_m", o.sampler().min_start_goal_distance_m());
  r.Positive("goal_tolerance", o.goal_tolerance());
  r.AtLeast("max_steps", o.max_steps(), 1);
  r.AtLeast("action_repeat", o.action_repeat(), 1);
  r.NonNegative("false_arrival_margin_m", o.false_arrival_margin_m());
}

void ValidateNetwork(const proto::ExperimentConfig& c, const Rules& r) {
  const proto::NetworkOptions& o = c.network();
  const int observation = c.lidar().num_beams() + 2;
  r.Check(o.input_size() == observation, "input_size",
          fmt::format("must equal lidar.num_beams + 2 ({})", observation), o.input_size());
  if (o.recurrent()) r.AtLeast("lstm_hidden_size", o.lstm_hidden_size(), 1);
  for (int i = 0; i < o.dense_units_size(); ++i) {
    r.AtLeast(fmt::format("dense_units[{}]", i), o.dense_units(i), 1);
  }
  if (o.dueling()) r.Fail("dueling", "dueling heads are not implemented yet, must be false");
  // Samples are sized at compile time (common/transport/sample_limits.h).
  r.Check(o.input_size() <= static_cast<int>(kMaxObservationSize), "input_size",
          fmt::format("must be <= {} (the largest observation a sample holds)", kMaxObservationSize), o.input_size());
  if (o.recurrent()) {
    r.Check(o.lstm_hidden_size() <= static_cast<int>(kMaxLstmUnits), "lstm_hidden_size",
            fmt::format("must be <= {} (the largest LSTM state a sample holds)", kMaxLstmUnits),
            o.lstm_hidden_size());
  }
  bool sane = o.input_size() > 0 && o.num_actions() > 0 && (!o.recurrent() || o.lstm_hidden_size() > 0) &&
              o.input_size() <= static_cast<int>(kMaxObservationSize) &&
              (!o.recurrent() || o.lstm_hidden_size() <= static_cast<int>(kMaxLstmUnits));
  for (int units : o.dense_units()) sane = sane && units > 0 && units <= 1 << 16;
  if (sane) {
    const int64_t floats = NetworkLayout(o).num_floats();
    r.Check(floats <= kMaxWeights, "dense_units",
            fmt::format("make a network of {} floats, more than the {} a weights sample holds", floats, kMaxWeights),
            floats);
  }
  const int actions = c.env().actions().angular_velocities_size();
  r.Check(o.num_actions() == actions, "num_actions",
          fmt::format("must equal the number of env.actions.angular_velocities ({})", actions),
          o.num_actions());
}

void ValidateReplay(const proto::ReplayOptions& o, const Rules& r) {
  r.AtLeast("capacity_sequences", o.capacity_sequences(), 1);
  r.AtLeast("sequence_length", o.sequence_length(), 2);
  r.Check(o.sequence_length() <= static_cast<int>(kMaxSequenceSteps), "sequence_length",
          fmt::format("must be <= {} (the longest sequence a sample holds)", kMaxSequenceSteps), o.sequence_length());
  r.AtLeast("burn_in", o.burn_in(), 0);
  r.Check(o.burn_in() < o.sequence_length(), "burn_in",
          fmt::format("must be < replay.sequence_length ({})", o.sequence_length()), o.burn_in());
  r.Check(o.sequence_overlap() >= 0 && o.sequence_overlap() < o.sequence_length(),
          "sequence_overlap",
          fmt::format("must be in [0, replay.sequence_length) = [0, {})", o.sequence_length()),
          o.sequence_overlap());
  r.AtLeast("n_step", o.n_step(), 1);
  r.Check(o.n_step() <= o.sequence_length() - o.burn_in(), "n_step",
          fmt::format("must be <= sequence_length - burn_in ({})",
                      o.sequence_length() - o.burn_in()),
          o.n_step());
  r.Closed("priority_exponent", o.priority_exponent(), 0, 1);
  r.Closed("importance_exponent", o.importance_exponent(), 0, 1);
  r.Closed("priority_eta", o.priority_eta(), 0, 1);
  r.Closed("new_priority_decay", o.new_priority_decay(), 0, 1);
  r.Closed("min_size_to_sample", o.min_size_to_sample(), 1, o.capacity_sequences());
  r.Positive("samples_per_insert", o.samples_per_insert());
  r.NonNegative("samples_per_insert_tolerance", o.samples_per_insert_tolerance());
  // The learner replays burn-in steps only to warm up the state: an overlap shorter than
  // burn-in leaves steps of every episode that no sequence ever trains.
  r.Check(o.sequence_overlap() >= o.burn_in(), "sequence_overlap",
          fmt::format("must be >= replay.burn_in ({})", o.burn_in()), o.sequence_overlap());
}

// As Reverb's SampleToInsertRatio checks at construction: a window of +-tolerance x spi
// samples narrower than one batch plus one insert's worth can refuse both sides for good.
void ValidateRateLimiter(const proto::ExperimentConfig& c, const Rules& r) {
  const double spi = c.replay().samples_per_insert(), tolerance = c.replay().samples_per_insert_tolerance();
  const int batch = c.learner().batch_size();
  if (2 * tolerance * spi < batch + spi) {
    r.Fail("replay.samples_per_insert_tolerance",
           fmt::format("with replay.samples_per_insert {} and learner.batch_size {} the rate limiter deadlocks: "
                       "2 x tolerance x samples_per_insert must be >= batch_size + samples_per_insert, got "
                       "2 x {} x {} = {} < {}",
                       spi, batch, tolerance, spi, 2 * tolerance * spi, batch + spi));
  }
}

void ValidateLearner(const proto::LearnerOptions& o, const Rules& r) {
  r.Open("gamma", o.gamma(), 0, 1);
  r.AtLeast("batch_size", o.batch_size(), 1);
  r.Positive("learning_rate", o.learning_rate());
  r.Positive("adam_epsilon", o.adam_epsilon());
  r.Positive("max_grad_norm", o.max_grad_norm());
  r.AtLeast("target_update_period", o.target_update_period(), 1);
  r.NonNegative("value_rescaling_epsilon", o.value_rescaling_epsilon());
  r.AtLeast("torch_threads", o.torch_threads(), 1);
  r.AtLeast("publish_weights_every", o.publish_weights_every(), 1);
  r.Positive("checkpoint_period_s", o.checkpoint_period_s());
  r.AtLeast("learning_rate_decay_updates", o.learning_rate_decay_updates(), 0);
  r.Closed("learning_rate_decay_budget", o.learning_rate_decay_budget(), 0, 1);
  if (o.learning_rate_decay_updates() > 0 && o.learning_rate_decay_budget() > 0)
    r.Fail("learning_rate_decay_budget", "set it or learning_rate_decay_updates, not both");
  if (o.learning_rate_decay_updates() > 0 || o.learning_rate_decay_budget() > 0) {
    r.Positive("final_learning_rate", o.final_learning_rate());
    if (o.final_learning_rate() > o.learning_rate())
      r.Fail("final_learning_rate", fmt::format("an annealed rate must not grow: {} > learning_rate {}",
                                                o.final_learning_rate(), o.learning_rate()));
  }
}

void ValidateActor(const proto::ExperimentConfig& c, const Rules& r) {
  const proto::ActorOptions& o = c.actor();
  r.AtLeast("num_envs", o.num_envs(), 1);
  r.Closed("epsilon", o.epsilon(), 0, 1);
  r.NonNegative("epsilon_alpha", o.epsilon_alpha());
  r.Positive("weights_timeout_s", o.weights_timeout_s());
  r.Positive("max_publish_rate_hz", o.max_publish_rate_hz());
  r.AtLeast("max_backlog_sequences", o.max_backlog_sequences(), 1);
  r.Closed("max_in_flight_sequences", o.max_in_flight_sequences(), 1, 1024);
  r.Closed("detour_start_fraction", o.detour_start_fraction(), 0, 1);
  if (o.detour_start_fraction() > 0) {
    // The places to detour round are the ones the shaping's path keeps out of.
    const proto::ShapingDistance shaping = c.env().reward().shaping();
    if (shaping != proto::TRUE_SAFE_GEODESIC && shaping != proto::TRUE_LOCALISABLE_GEODESIC) {
      r.Fail("detour_start_fraction", "needs env.reward.shaping TRUE_SAFE_GEODESIC or TRUE_LOCALISABLE_GEODESIC, got " +
                                          proto::ShapingDistance_Name(shaping));
    }
    // Farther, the start is not at the place's mouth; the search costs its area per map.
    r.Check(o.detour_start_radius_m() > 0 && o.detour_start_radius_m() <= 10, "detour_start_radius_m",
            "must be in (0, 10] with a detour_start_fraction", o.detour_start_radius_m());
    if (o.has_detour_min_extra_m()) r.Closed("detour_min_extra_m", o.detour_min_extra_m(), 0, 20);
    if (o.has_detour_max_extra_m()) {
      // Stated beside each other, so that a bound is never read against a default.
      if (!o.has_detour_min_extra_m()) {
        r.Fail("detour_max_extra_m", "needs detour_min_extra_m set too");
      } else {
        r.Check(o.detour_max_extra_m() > o.detour_min_extra_m(), "detour_max_extra_m",
                fmt::format("must exceed detour_min_extra_m ({})", o.detour_min_extra_m()), o.detour_max_extra_m());
      }
    }
  }
}

void ValidateTransport(const proto::TransportOptions& o, const Rules& r) {
  // DDS maps domain ids above 232 to UDP ports outside the valid range.
  r.Closed("domain_id", o.domain_id(), 0, 232);
  r.EnumSet("kind", o.kind());
  r.AtLeast("shm_segment_size_bytes", o.shm_segment_size_bytes(), 64 * 1024);
  r.AtLeast("socket_buffer_bytes", o.socket_buffer_bytes(), 64 * 1024);
  if (!o.discovery_server().empty() && !IsHostPort(o.discovery_server())) {
    r.Fail("discovery_server", "must be host:port, got " + QuotedValue(o.discovery_server()));
  }
  for (const std::string& address : o.udp_interfaces()) {
    if (!IsIpv4(address)) r.Fail("udp_interfaces", "must be IPv4 addresses, got " + QuotedValue(address));
  }
  for (const std::string& address : o.initial_peers()) {
    if (!IsIpv4(address)) r.Fail("initial_peers", "must be IPv4 addresses, got " + QuotedValue(address));
  }
  if (!o.initial_peers().empty() && !o.discovery_server().empty()) {
    r.Fail("initial_peers", "must be empty when transport.discovery_server is set (one way of discovery)");
  }
  if (!o.initial_peers().empty() && o.kind() == proto::SHM_ONLY) {
    r.Fail("initial_peers", "needs UDP (transport.kind SHM_ONLY has none)");
  }
  if (o.has_security()) {
    // Half a security set-up would fail later with only Fast DDS's generic error.
    for (const auto& [field, path] : SecurityFiles(o.security())) {
      if (path.empty()) r.Sub("security").Fail(field, "must name a file when transport.security is set");
    }
  }
}

}  // namespace

std::vector<std::string> ValidateExperimentConfig(const proto::ExperimentConfig& config) {
  std::vector<std::string> errors;
  const Rules root(&errors, "");
  // Non-finite numbers and oversized strings anywhere, before any rule reads them.
  for (const std::string& problem : MalformedFields(config, kMaxConfigString)) errors.push_back(problem);
  const std::string& id = config.experiment_id();
  if (id.empty() || id.size() > 64 || !AllOf(id, "_-")) {
    root.Fail("experiment_id", "must be 1-64 letters, digits, '_' or '-', got " + QuotedValue(id));
  }
  ValidateSimulator(config.simulator(), root.Sub("simulator"));
  ValidateRobot(config.robot(), root.Sub("robot"));
  ValidateLidar(config.lidar(), root.Sub("lidar"));
  ValidateLocalisation(config.localisation(), root.Sub("localisation"));
  ValidateEnv(config, root.Sub("env"));
  ValidateNetwork(config, root.Sub("network"));
  ValidateReplay(config.replay(), root.Sub("replay"));
  ValidateLearner(config.learner(), root.Sub("learner"));
  ValidateRateLimiter(config, root);
  ValidateActor(config, root.Sub("actor"));
  ValidateTransport(config.transport(), root.Sub("transport"));
  return errors;
}

}  // namespace lsnav::common
