#include "cli/rollout_report.h"

#include <cstdio>

#include "actors/sim/svg_renderer.h"
#include "common/io/output_file.h"

namespace lsnav::cli {
namespace {

void PrintRate(const char* name, double rate, const proto::Interval& ci) {
  std::printf("  %-14s %5.1f%%  [%5.1f, %5.1f]\n", name, 100 * rate, 100 * ci.low(), 100 * ci.high());
}

}  // namespace

void PrintRolloutSummary(const std::string& heading, const proto::RolloutSummary& s) {
  std::printf("%s, %d episodes (rate, 95%% interval)\n", heading.c_str(), s.episodes());
  PrintRate("success", s.rates().success(), s.ci95().success());
  PrintRate("collision", s.rates().collision(), s.ci95().collision());
  PrintRate("lost", s.rates().lost(), s.ci95().lost());
  PrintRate("false arrival", s.rates().false_arrival(), s.ci95().false_arrival());
  PrintRate("timeout", s.rates().timeout(), s.ci95().timeout());
  PrintRate("unsafe entry", s.unsafe_entry_rate(), s.ci95().unsafe_entry());
  if (s.unsafe_entry_rate() > 0) {
    std::printf("  reach into UNSAFE regions, from where it entered: median %.2f m, max %.2f m\n",
                s.median_unsafe_reach_m(), s.max_unsafe_reach_m());
  }
  std::printf("  SPL %.3f, mean steps %.1f, mean path %.2f m\n", s.spl(), s.mean_steps(), s.mean_path_length_m());
  std::printf("  safe path within reach in %.1f%% of episodes: success %.1f%% there, %.1f%% elsewhere\n",
              100 * s.safe_path_within_reach_rate(), 100 * s.success_within_reach(), 100 * s.success_beyond_reach());
  for (const proto::ScenarioSummary& row : s.scenarios()) {
    const proto::RolloutSummary& r = row.summary();
    std::printf("  %-24s %3d episodes: success %5.1f%%  lost+false arrival %5.1f%%  collision %5.1f%%  unsafe %5.1f%%\n",
                row.scenario().c_str(), r.episodes(), 100 * r.rates().success(), 100 * r.localisation_failure_rate(),
                100 * r.rates().collision(), 100 * r.unsafe_entry_rate());
  }
}

bool WriteTrajectorySvg(const std::string& path, const proto::ExperimentConfig& config,
                        const actors::env::NavMap& map, const std::vector<proto::Trajectory>& trajectories,
                        std::string* error) {
  actors::sim::SvgStyle style;
  style.goal_tolerance = config.env().goal_tolerance();
  return common::WriteFileAtomically(path, actors::sim::RenderSvg(map.map(), trajectories, style), error);
}

}  // namespace lsnav::cli
