#include "cli/calibrate_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "actors/env/health_calibration.h"
#include "cli/health_drive_flags.h"
#include "common/cli/json_output.h"
#include "common/io/output_file.h"

#include <fmt/format.h>

namespace lsnav::cli {
namespace {

struct CalibrateFlags {
  HealthDriveFlags drive;
  double target_false_alarms = 1.0;
  bool json = false;
  std::string csv;
};

// Every scan of the drives, with every candidate's score, for plots and checks outside lsnav.
std::string ScansCsv(const actors::env::HealthDataset& d, const std::vector<actors::env::HealthCandidate>& candidates) {
  std::string csv = "trajectory,travel_m,error_m,label,x,y,theta,in_unsafe,configured_score";
  for (const actors::env::HealthCandidate& c : candidates) csv += "," + c.name;
  csv += "\n";
  for (size_t i = 0; i < d.scans.size(); ++i) {
    const auto& s = d.scans[i];
    csv += fmt::format("{},{:.4f},{:.4f},{},{:.3f},{:.3f},{:.4f},{},{:.6g}", s.trajectory, s.travel_m, s.error_m,
                       static_cast<int>(s.label), d.positions[i].x(), d.positions[i].y(), d.headings[i],
                       d.in_unsafe[i] ? 1 : 0, d.configured_scores[i]);
    for (const std::vector<double>& scores : d.candidate_scores) csv += fmt::format(",{:.6g}", scores[i]);
    csv += "\n";
  }
  return csv;
}

void PrintRow(const std::string& name, double auc, const proto::DetectionSummary& s) {
  std::printf("  %-22s %6.3f %11.4g %8.2f %7.1f%% %7.1f%% %8.2f %8.1f%% %8.1f%% %8.1f%%\n", name.c_str(), auc,
              s.threshold(), s.false_alarms_per_100m(), 100 * s.caught_in_time(), 100 * s.events_caught_in_time(),
              s.median_delay_m(),
              100 * s.flagged_travel_fraction(), 100 * s.justified_onset_fraction(),
              100 * s.episodes_with_unjustified_onset());
}

int Run(const CalibrateFlags& flags) {
  proto::ExperimentConfig config;
  std::vector<actors::env::HealthCandidate> candidates;
  actors::env::HealthDataset dataset;
  std::string error;
  if (!flags.drive.Drive(&config, &candidates, &dataset, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (!flags.csv.empty() && !common::WriteFileAtomically(flags.csv, ScansCsv(dataset, candidates), &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  proto::CalibrationReport report = actors::env::CalibrateHealth(
      dataset, candidates, config.localisation().lost_detector(), flags.target_false_alarms);
  for (const std::string& m : flags.drive.maps) report.add_maps(m);
  for (const std::string& d : flags.drive.drivers) report.add_drivers(d);
  if (!flags.drive.checkpoint.empty() &&
      std::find(flags.drive.drivers.begin(), flags.drive.drivers.end(), "policy") == flags.drive.drivers.end()) {
    report.add_drivers("policy");
  }
  if (flags.json) {
    std::printf("%s\n", common::ToJson(report).c_str());
    return 0;
  }
  std::printf("%d trajectories, %d scans, %.0f m (%.0f m non-degrading); %d positive, %d negative scans\n",
              report.trajectories(), report.scans(), report.travel_m(), report.negative_travel_m(),
              report.positive_scans(), report.negative_scans());
  std::printf("  UNSAFE regions vs drift: %.1f%% of positive scans inside, %.1f%% of negative; %.1f%% of scans "
              "inside are positive\n",
              100 * report.positive_inside_unsafe(), 100 * report.negative_inside_unsafe(),
              100 * report.unsafe_scans_positive());
  std::printf("  UNSAFE visits of >= 3 m flagged by the configured detector: %d of %d; degrading visits: %d of %d\n",
              report.unsafe_entries_flagged(), report.unsafe_entries(), report.degrading_unsafe_entries_flagged(),
              report.degrading_unsafe_entries());
  std::printf("  %-22s %6s %11s %8s %8s %8s %8s %9s %9s %9s\n", "signal", "AUC", "threshold", "FA/100m", "caught",
              "events", "delay m", "flagged", "justified", "bad eps");
  std::printf("  at %.2g false alarms per 100 m of non-degrading travel:\n", flags.target_false_alarms);
  for (const proto::CandidateReport& c : report.candidates()) PrintRow(c.name(), c.roc_auc(), c.at_target());
  std::printf("  configured (%s) at its threshold:\n", report.configured_signal().c_str());
  PrintRow(report.configured_signal(), 0, report.configured());
  std::printf("  its onsets by the label's peak reading (5 cm higher anywhere within 1.5 m): %.1f%% justified, "
              "%.1f%% of episodes with one that is not\n",
              100 * report.configured().peak_justified_onset_fraction(),
              100 * report.configured().episodes_with_peak_unjustified_onset());
  std::printf("  suggested threshold for it: %.4g\n", report.suggested_threshold());
  return 0;
}

}  // namespace

void AddCalibrateCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<CalibrateFlags>();
  CLI::App* cmd = app->add_subcommand("calibrate", "judge the LOST signals against true drift; suggest a threshold");
  flags->drive.AddTo(cmd);
  cmd->add_option("--target-false-alarms", flags->target_false_alarms,
                  "false alarms per 100 m of non-degrading travel the suggestion allows")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->add_option("--csv", flags->csv, "write every scan (label 1 positive, 2 negative, 0 unlabelled) as CSV");
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
