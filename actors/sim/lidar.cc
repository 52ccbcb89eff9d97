#include "actors/sim/lidar.h"

#include <algorithm>

namespace lsnav::actors::sim {

Lidar::Lidar(const proto::LidarOptions& options, const MapGeometry& geometry, uint64_t seed)
    : options_(options),
      caster_(geometry, options.num_samples()),
      noise_(options.noise_stddev_m(), seed) {}

void Lidar::ScanNoiseFree(const common::Pose2& pose, std::vector<float>* ranges,
                          std::vector<int>* segment_ids) const {
  ranges->resize(options_.num_samples());
  if (segment_ids != nullptr) segment_ids->resize(options_.num_samples());
  caster_.Cast(pose, options_.range_max_m(), ranges->data(),
               segment_ids != nullptr ? segment_ids->data() : nullptr);
  const auto lo = static_cast<float>(options_.range_min_m());
  const auto hi = static_cast<float>(options_.range_max_m());
  for (float& r : *ranges) r = std::clamp(r, lo, hi);
}

void Lidar::Scan(const common::Pose2& pose, std::vector<float>* ranges) {
  ScanNoiseFree(pose, ranges);
  const auto lo = static_cast<float>(options_.range_min_m());
  const auto hi = static_cast<float>(options_.range_max_m());
  const auto fraction = static_cast<float>(options_.noise_fraction_of_range());
  if (fraction > 0) {
    const auto from = static_cast<float>(options_.noise_proportional_from_m());
    const auto near = static_cast<float>(options_.noise_stddev_m());
    for (float& r : *ranges) {
      if (r < hi) r = std::clamp(r + (r < from ? near : fraction * r) * noise_.DrawStandard(), lo, hi);
    }
    return;
  }
  if (options_.noise_stddev_m() <= 0) return;
  for (float& r : *ranges) {
    if (r < hi) r = std::clamp(r + noise_.Draw(), lo, hi);  // no return stays "no return"
  }
}

void SectorMinimum(const std::vector<float>& raw, int num_beams, std::vector<float>* beams) {
  const int n = static_cast<int>(raw.size());
  const int k = n / num_beams;
  beams->resize(num_beams);
  for (int j = 0; j < num_beams; ++j) {
    float best = raw[((j * k - k / 2) % n + n) % n];
    for (int i = 1; i < k; ++i) best = std::min(best, raw[((j * k - k / 2 + i) % n + n) % n]);
    (*beams)[j] = best;
  }
}

}  // namespace lsnav::actors::sim
