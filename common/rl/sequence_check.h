#pragma once

#include <cstdint>

#include "common/rl/sequence.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// What a sequence must look like on this experiment before the learner trusts it: its
// shape, and the ranges its contents can take when an honest actor made it. A sequence
// from a buggy or hostile peer that falls outside them would crash the trainer (an
// action out of range is an out-of-bounds gather) or poison it (a reward of 3e38 turns
// every later weight into NaN).
struct SequenceShape {
  int length = 0;
  int observation_size = 0;
  int hidden_size = 0;  // 0 for an MLP
  uint64_t layout_hash = 0;
  int num_actions = 0;
  // The largest |reward| eq. 8 can give one decision (SequenceShapeOf says how).
  double max_abs_reward = 0;
  // The largest |LSTM cell| an episode can reach: |c_t| <= |c_{t-1}| + 1, from 0.
  double max_abs_cell = 0;
  // The largest priority an actor may suggest: |TD| <= 2 max_abs_reward / (1 - gamma).
  double max_priority = 0;
};

SequenceShape SequenceShapeOf(const proto::ExperimentConfig& config);

// Metres of shaping progress one decision may pay: the robot's own motion plus, with
// the estimated shaping, every clamped Gauss-Newton step of every scan in the decision.
// The environment pays a larger change of its shaping distance (a geodesic field's
// jump on leaving the cells where it is frozen) over the following decisions.
double MaxShapingProgressM(const proto::ExperimentConfig& config);

// nullptr if `s` fits `shape`, else the reason to reject it ("shape", "non_finite",
// "action", "reward", "discount", "valid", "lstm_state", "priority").
const char* SequenceRejection(const Sequence& s, const SequenceShape& shape);

}  // namespace lsnav::common
