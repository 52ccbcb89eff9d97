#include "common/rl/episode_check.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/rl/sequence_check.h"

namespace lsnav::common {
namespace {

// Names are shown in logs and written to episodes.jsonl: short and printable only.
bool PrintableWithin(const std::string& s, size_t max_chars) {
  return s.size() <= max_chars &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= 0x20 && c < 0x7f; });
}

bool Within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// log10 det C: -inf is honest (det C can be 0), NaN and +inf are not.
bool LogDet(double v) { return !std::isnan(v) && v != HUGE_VAL; }

}  // namespace

EpisodeLimits EpisodeLimitsOf(const proto::ExperimentConfig& config) {
  EpisodeLimits limits;
  limits.max_steps = std::max(1, config.env().max_steps());
  limits.max_abs_return = limits.max_steps * SequenceShapeOf(config).max_abs_reward;
  const double decision_s = std::max(1, config.env().action_repeat()) * config.simulator().scan_period_s();
  // Box2D may push the robot a little faster than it drives, hence the factor 2.
  limits.max_path_m = 2 * limits.max_steps * decision_s * config.robot().max_linear_velocity();
  limits.max_name_chars = 256;
  return limits;
}

const char* EpisodeRejection(const proto::EpisodeRecord& r, const EpisodeLimits& limits) {
  if (!proto::Outcome_IsValid(r.outcome()) || r.outcome() == proto::OUTCOME_UNSPECIFIED) return "outcome";
  if (r.steps() < 1 || r.steps() > limits.max_steps) return "steps";
  if (!Within(r.episode_return(), -limits.max_abs_return, limits.max_abs_return)) return "episode_return";
  if (!Within(r.path_length_m(), 0, limits.max_path_m)) return "path_length_m";
  if (std::isnan(r.shortest_path_m()) || r.shortest_path_m() < 0) return "shortest_path_m";  // inf: no path
  if (!Within(r.spl(), 0, 1) || (r.outcome() != proto::SUCCESS && r.spl() != 0)) return "spl";
  if (!LogDet(r.max_log10_det())) return "max_log10_det";
  if (!LogDet(r.mean_log10_det())) return "mean_log10_det";
  if (r.unsafe_steps() < 0 || r.unsafe_steps() > r.steps()) return "unsafe_steps";
  if (!Within(r.unsafe_reach_m(), 0, limits.max_path_m)) return "unsafe_reach_m";
  if (!Within(r.final_position_error_m(), 0, 1e6)) return "final_position_error_m";
  if (!std::isfinite(r.max_health_signal()) || r.max_health_signal() < 0) return "max_health_signal";
  if (!Within(r.epsilon(), 0, 1)) return "epsilon";
  if (!PrintableWithin(r.map(), limits.max_name_chars)) return "map";
  if (!PrintableWithin(r.scenario(), limits.max_name_chars)) return "scenario";
  return nullptr;
}

}  // namespace lsnav::common
