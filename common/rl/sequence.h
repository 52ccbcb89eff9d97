#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lsnav::common {

// A fixed-length slice of one episode, as actors send it and the replay stores it.
// Step t saw observations[t], took actions[t], received rewards[t] and then continued with
// discount discounts[t] (0 after the episode's last step). Steps past the episode's end
// are padding: valid[t] = 0. observations has length + 1 rows, the last one the
// observation after the final step, for bootstrapping.
struct Sequence {
  int length = 0;
  int observation_size = 0;
  std::vector<float> observations;  // (length + 1) x observation_size
  std::vector<int32_t> actions;
  std::vector<float> rewards;
  std::vector<float> discounts;
  std::vector<uint8_t> valid;
  std::vector<float> initial_h;  // LSTM state before step 0 (empty for an MLP)
  std::vector<float> initial_c;
  uint32_t actor_id = 0;
  uint64_t policy_version = 0;
  // The sequence begins its episode, so initial_h/c are the episode's own initial state,
  // not a stale stored one: the learner trains its first steps instead of burning them in.
  bool starts_episode = false;
  float priority = -1;  // < 0: let the learner assign its running maximum

  const float* observation(int t) const { return observations.data() + static_cast<size_t>(t) * observation_size; }
  int valid_steps() const {
    int n = 0;
    for (uint8_t v : valid) n += v;
    return n;
  }
};

}  // namespace lsnav::common
