#include "cli/render_command.h"

#include <cstdio>
#include <memory>

#include "actors/sim/map_loader.h"
#include "actors/sim/svg_renderer.h"
#include "actors/sim/trajectory_file.h"
#include "common/io/output_file.h"
#include "common/cli/command_line.h"

namespace lsnav::cli {
namespace {

struct RenderFlags {
  common::ConfigFlags config;
  std::string map;
  std::string out;
  std::string trajectories;
};

int Render(const RenderFlags& flags) {
  proto::ExperimentConfig config;
  proto::Map map;
  std::vector<proto::Trajectory> trajectories;
  std::string error;
  if (!flags.config.Load(&config, &error) ||
      !actors::sim::LoadMap(flags.map.empty() ? config.simulator().map() : flags.map,
                            config.robot().radius_m(), &map, &error) ||
      (!flags.trajectories.empty() &&
       !actors::sim::ReadTrajectories(flags.trajectories, &trajectories, &error))) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  actors::sim::SvgStyle style;
  style.goal_tolerance = config.env().goal_tolerance();
  if (!common::WriteFileAtomically(flags.out, actors::sim::RenderSvg(map, trajectories, style), &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App* app, int* exit_code) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* render = app->add_subcommand("render", "draw a map (and trajectories) as SVG");
  flags->config.AddTo(render);
  render->add_option("--map", flags->map, "map name under configs/maps/ or a path (default: simulator.map)");
  render->add_option("--out", flags->out, "SVG file to write")->required();
  render->add_option("--trajectories", flags->trajectories,
                     "trajectory file (one lsnav.proto.Trajectory JSON per line)");
  render->callback([flags, exit_code] { *exit_code = Render(*flags); });
}

}  // namespace lsnav::cli
