#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "lsnav/proto/map.pb.h"

namespace lsnav::actors::sim {

// Maps nobody drew, so that an agent trained on many of them learns a rule for corridors
// rather than one map's routes. Each is Fig. 2's set-up at random proportions: two
// feature-rich rooms joined by a smooth corridor (UNSAFE) and by a longer detour through
// doors and a pillared hall, with boxes in the rooms. Sizes, corridor length and height,
// door places, pillars, boxes and the side of the hall all vary with the seed; a seed
// always gives the same map. The rooms and the hall are SPAWN and GOAL regions, and the
// scenarios start at either corridor mouth with the goal beyond the other.
class MapGenerator {
 public:
  // The name prefix that makes a map name a generated map: "generated:17".
  static constexpr const char* kPrefix = "generated:";

  static proto::Map RoomsAndCorridor(uint64_t seed);
  // The seed of a "generated:<seed>" name; nullopt if `name` is not one. `error` is set
  // when it has the prefix but no valid seed.
  static std::optional<uint64_t> SeedOf(const std::string& name, std::string* error);
};

}  // namespace lsnav::actors::sim
