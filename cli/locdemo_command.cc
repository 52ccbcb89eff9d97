#include "cli/locdemo_command.h"

#include <cstdio>
#include <memory>

#include "actors/slam/loc_demo.h"
#include "common/io/output_file.h"
#include "common/cli/command_line.h"
#include "common/cli/json_output.h"

namespace lsnav::cli {
namespace {

struct LocDemoFlags {
  common::ConfigFlags config;
  std::string map = "room_corridor";
  uint64_t seed = 1;
  bool json = false;
  std::string csv;
  std::string svg;
};

int Run(const LocDemoFlags& flags) {
  proto::ExperimentConfig config;
  actors::slam::LocDemoRun run;
  std::string error;
  if (!flags.config.Load(&config, &error) ||
      !actors::slam::RunLocDemo(config, flags.map, flags.seed, &run, &error) ||
      (!flags.csv.empty() && !common::WriteFileAtomically(flags.csv, actors::slam::LocDemoCsv(run), &error)) ||
      (!flags.svg.empty() && !common::WriteFileAtomically(flags.svg, actors::slam::LocDemoSvg(run), &error))) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const proto::LocDemoSummary& s = run.summary;
  if (flags.json) {
    std::printf("%s\n", common::ToJson(s).c_str());
    return 0;
  }
  std::printf("%s, seed %llu, %s, %s threshold %.3g, %d steps\n", s.map().c_str(),
              static_cast<unsigned long long>(s.seed()), s.covariance_model().c_str(), s.signal().c_str(),
              s.threshold(), s.steps());
  std::printf("  corridor entry step %d, featureless from step %d, LOST at step %d (%+d)\n",
              s.entry_step(), s.featureless_step(), s.detection_step(), s.steps_to_threshold());
  std::printf("  det ratio featureless/room: %.3g (map_gradient %.3g, point_to_line %.3g)\n", s.det_ratio(),
              s.det_ratio_map_gradient(), s.det_ratio_point_to_line());
  std::printf("  flagged %.1f%% of featureless steps, %d room false alarms\n", 100 * s.flagged_fraction(),
              s.room_false_alarms());
  std::printf("  signal: room p99 %.3g, featureless median %.3g; threshold %.1fx above the room, %.1fx below "
              "the corridor\n",
              s.room_p99_signal(), s.featureless_median_signal(), s.margin_above_room(), s.margin_below_featureless());
  std::printf("  error: room max %.3f m, p95 %.3f m; at detection %.3f m; final %.2f m\n", s.room_max_error_m(),
              s.room_p95_error_m(), s.error_at_detection_m(), s.final_error_m());
  return 0;
}

}  // namespace

void AddLocDemoCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<LocDemoFlags>();
  CLI::App* cmd = app->add_subcommand("locdemo", "Fig. 6: the LOST signal and pose error from a room into a corridor");
  flags->config.AddTo(cmd);
  cmd->add_option("--map", flags->map, "map with a scenario and an UNSAFE corridor")->capture_default_str();
  cmd->add_option("--seed", flags->seed, "noise seed")->capture_default_str();
  cmd->add_flag("--json", flags->json, "print the summary as one JSON object");
  cmd->add_option("--csv", flags->csv, "write the per-step series as CSV");
  cmd->add_option("--svg", flags->svg, "write the Fig. 6 plot as SVG");
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
