#include "actors/slam/scanmatch_benchmark.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "actors/slam/localisation_drive.h"
#include "common/math/statistics.h"

namespace lsnav::actors::slam {
bool RunScanMatchBenchmark(const proto::ExperimentConfig& config, int scans,
                           proto::ScanMatchBenchmark* result, std::string* error) {
  std::vector<double> match, update, covariance, total;
  // Trajectories are driven until enough scans are timed; a lost estimate ends one early.
  for (uint64_t seed = config.seed(); static_cast<int>(total.size()) < scans; ++seed) {
    const bool ok = DriveLocalisation(
        config, config.simulator().map(), 1, seed, 1.0, scans, LocaliserInstruments{false, true},
        [&](const sim::MapGeometry& geometry, const DriveStep& step) {
          if (static_cast<int>(total.size()) >= scans) return;
          const LocaliserTiming& t = step.localiser->last_timing();
          match.push_back(t.match_us);
          covariance.push_back(t.covariance_us);
          if (step.localiser->map_updated()) update.push_back(t.update_us);
          total.push_back(t.match_us + t.update_us + t.covariance_us);
          result->set_map(geometry.map().name());
        },
        error);
    if (!ok) return false;
  }
  result->set_scans(static_cast<int>(total.size()));
  result->set_map_updates(static_cast<int>(update.size()));
  result->set_match_us(common::Median(match));
  result->set_update_us(common::Median(update));
  result->set_covariance_us(common::Median(covariance));
  result->set_amortised_us(std::accumulate(total.begin(), total.end(), 0.0) / total.size());
  result->set_worst_us(*std::max_element(total.begin(), total.end()));
  return true;
}

}  // namespace lsnav::actors::slam
