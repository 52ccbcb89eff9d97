#include "cli/calibrate_command.h"

#include <cstdio>
#include <memory>

#include "actors/slam/threshold_calibration.h"
#include "common/cli/command_line.h"
#include "common/cli/json_output.h"

namespace lsnav::cli {
namespace {

struct CalibrateFlags {
  common::ConfigFlags config;
  std::string map = "train";
  int trajectories = 60;
  uint64_t seed = 1;
  double max_false_alarm_rate = 0.01;
  bool json = false;
};

int Run(const CalibrateFlags& flags) {
  proto::ExperimentConfig config;
  proto::CalibrationReport report;
  std::string error;
  if (!flags.config.Load(&config, &error) ||
      !actors::slam::CalibrateThreshold(config, flags.map, flags.trajectories, flags.seed,
                                        flags.max_false_alarm_rate, &report, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (flags.json) {
    std::printf("%s\n", common::ToJson(report).c_str());
    return 0;
  }
  std::printf("%s: %d trajectories, %d scans inside unsafe regions, %d outside (%s)\n", report.map().c_str(),
              report.trajectories(), report.steps_inside_unsafe(), report.steps_outside_unsafe(),
              report.covariance_model().c_str());
  std::printf("  log10 det C quantiles     5%%     25%%    50%%    75%%    95%%    99%%\n");
  auto row = [](const char* name, const google::protobuf::RepeatedField<double>& q) {
    std::printf("  %-22s", name);
    for (double v : q) std::printf(" %6.2f", v);
    std::printf("\n");
  };
  row("inside unsafe", report.log10_det_quantiles_inside());
  row("outside", report.log10_det_quantiles_outside());
  std::printf("  ROC AUC %.3f\n", report.roc_auc());
  std::printf("  suggested det_threshold %.3g (log10 %.2f): %.1f%% false alarms outside (%.2f%% > 1 m away), "
              "%.1f%% of inside scans flagged\n",
              report.suggested_det_threshold(), report.suggested_log10_det_threshold(),
              100 * report.false_alarm_rate(), 100 * report.far_false_alarm_rate(), 100 * report.detection_rate());
  return 0;
}

}  // namespace

void AddCalibrateCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<CalibrateFlags>();
  CLI::App* cmd = app->add_subcommand("calibrate", "suggest det_threshold from det C inside/outside unsafe regions");
  flags->config.AddTo(cmd);
  cmd->add_option("--map", flags->map, "map with UNSAFE regions")->capture_default_str();
  cmd->add_option("--trajectories", flags->trajectories, "start-goal drives")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", flags->seed, "seed")->capture_default_str();
  cmd->add_option("--max-false-alarm-rate", flags->max_false_alarm_rate, "allowed alarm rate outside")
      ->check(CLI::Range(0.0, 0.5))->capture_default_str();
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
