#include "common/peers/weights_follower.h"

#include <algorithm>
#include <cmath>

namespace lsnav::common {

WeightsFollower::Verdict WeightsFollower::Offer(uint64_t session, uint64_t writer, uint64_t version,
                                                const std::vector<float>& values, Clock::time_point now) {
  if (!std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); })) {
    return Verdict::kNonFinite;
  }
  if (values.empty() || std::all_of(values.begin(), values.end(), [&](float v) { return v == values[0]; })) {
    return Verdict::kDegenerate;
  }
  const bool same = following_ && session == session_ && writer == writer_;
  if (!same) {
    if (Alive(now)) return Verdict::kOtherLearner;
    following_ = true;
    session_ = session;
    writer_ = writer;
    version_ = version;
    heard_ = applied_at_ = now;
    return Verdict::kSwitch;
  }
  heard_ = now;
  if (version <= version_) return Verdict::kStale;
  const double seconds = std::chrono::duration<double>(now - applied_at_).count();
  const double allowed = options_.version_slack + options_.max_updates_per_s * seconds;
  if (static_cast<double>(version - version_) > allowed) return Verdict::kVersionJump;
  version_ = version;
  applied_at_ = now;
  return Verdict::kApply;
}

const char* WeightsFollower::Name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kApply: return "apply";
    case Verdict::kSwitch: return "switch";
    case Verdict::kNonFinite: return "non_finite";
    case Verdict::kDegenerate: return "degenerate";
    case Verdict::kOtherLearner: return "other_learner";
    case Verdict::kStale: return "stale";
    case Verdict::kVersionJump: return "version_jump";
  }
  return "unknown";
}

}  // namespace lsnav::common
