#include "actors/slam/drift_label.h"

#include <algorithm>

namespace lsnav::actors::slam {

std::vector<DriftLabel> LabelDrift(const std::vector<double>& travel_m, const std::vector<double>& error_m,
                                   const DriftLabelOptions& options) {
  const size_t n = std::min(travel_m.size(), error_m.size());
  std::vector<DriftLabel> labels(n, DriftLabel::kUnlabelled);
  size_t end = 0;  // the horizon's last scan for the current i; it only moves forward
  for (size_t i = 0; i < n; ++i) {
    end = std::max(end, i);
    while (end < n && travel_m[end] < travel_m[i] + options.horizon_m) ++end;
    const bool horizon_seen = end < n;
    const size_t last = horizon_seen ? end : n - 1;
    double worst = 0;
    for (size_t k = i + 1; k <= last; ++k) worst = std::max(worst, error_m[k] - error_m[i]);
    const double growth = options.peak ? worst : error_m[last] - error_m[i];
    if (growth >= options.positive_growth_m) {
      labels[i] = DriftLabel::kPositive;
    } else if (horizon_seen && worst < options.negative_growth_m) {
      labels[i] = DriftLabel::kNegative;
    }
  }
  return labels;
}

}  // namespace lsnav::actors::slam
