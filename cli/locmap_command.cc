#include "cli/locmap_command.h"

#include <cstdio>
#include <memory>

#include "actors/env/health_map.h"
#include "actors/sim/map_loader.h"
#include "cli/health_drive_flags.h"
#include "common/io/output_file.h"

namespace lsnav::cli {
namespace {

struct LocMapFlags {
  HealthDriveFlags drive;
  std::string out;
  double cell_m = 0.25;
};

int Run(const LocMapFlags& flags) {
  proto::ExperimentConfig config;
  std::vector<actors::env::HealthCandidate> candidates;
  actors::env::HealthDataset dataset;
  proto::Map map;
  std::string error;
  if (flags.drive.maps.size() != 1) {
    std::fprintf(stderr, "--map: locmap draws one map, got %zu\n", flags.drive.maps.size());
    return 1;
  }
  if (!flags.drive.Drive(&config, &candidates, &dataset, &error) ||
      !actors::sim::LoadMap(flags.drive.maps[0], config.robot().radius_m(), &map, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const proto::LostDetectorOptions& detector = config.localisation().lost_detector();
  const std::string svg = actors::env::RenderHealthMap(map, dataset, detector.threshold(), flags.cell_m,
                                                       proto::HealthSignal_Name(detector.signal()));
  if (!common::WriteFileAtomically(flags.out, svg, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("%s: %zu scans over %d trajectories drawn to %s\n", map.name().c_str(), dataset.scans.size(),
              dataset.trajectories, flags.out.c_str());
  return 0;
}

}  // namespace

void AddLocMapCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<LocMapFlags>();
  CLI::App* cmd = app->add_subcommand("locmap", "SVG: where the LOST detector fires and where the estimate drifts");
  flags->drive.AddTo(cmd);
  cmd->add_option("--out", flags->out, "SVG file to write")->required();
  cmd->add_option("--cell", flags->cell_m, "cell size in metres")->check(CLI::Range(0.05, 5.0))->capture_default_str();
  cmd->callback([flags, exit_code] { *exit_code = Run(*flags); });
}

}  // namespace lsnav::cli
