#pragma once

#include <cstdint>
#include <vector>

#include "actors/sim/range_noise.h"
#include "actors/sim/ray_caster.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::sim {

// An LDS-01 model: num_samples ranges per revolution, sample k at pose.theta + k * 360/N
// degrees, measured from the robot's centre.
// - A return farther than range_max (or none) reads range_max.
// - A return nearer than range_min reads range_min: the robot is about to touch a wall,
//   and the agent should see that rather than a dropout.
// - Seeded Gaussian range noise is added to returns, then clamped to the range limits:
//   sigma = noise_stddev_m, or, with noise_fraction_of_range, that fraction of the range
//   from noise_proportional_from_m on (the LDS-01 datasheet's +-15 mm / +-5%).
class Lidar {
 public:
  Lidar(const proto::LidarOptions& options, const MapGeometry& geometry, uint64_t seed);

  void Reseed(uint64_t seed) { noise_.Reseed(seed); }

  // The raw scan, with noise.
  void Scan(const common::Pose2& pose, std::vector<float>* ranges);
  // The raw scan without noise; `segment_ids` as in RayCaster::Cast.
  void ScanNoiseFree(const common::Pose2& pose, std::vector<float>* ranges,
                     std::vector<int>* segment_ids = nullptr) const;

  const proto::LidarOptions& options() const { return options_; }

 private:
  const proto::LidarOptions options_;
  RayCaster caster_;
  RangeNoise noise_;
};

// The agent's beams from a raw scan: beam j is the minimum of the k = N/num_beams raw
// samples jk - floor(k/2) ... jk - floor(k/2) + k - 1 (indices mod N), the sector centred
// on beam j's direction. The minimum, not a subsample, so a thin obstacle between two
// beam directions is never hidden.
void SectorMinimum(const std::vector<float>& raw, int num_beams, std::vector<float>* beams);

}  // namespace lsnav::actors::sim
