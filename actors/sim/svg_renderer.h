#pragma once

#include <string>
#include <vector>

#include "lsnav/proto/episode.pb.h"
#include "lsnav/proto/map.pb.h"

namespace lsnav::actors::sim {

// A filled square drawn over the regions and under the walls: one cell of a per-cell
// statistic (lsnav locmap).
struct SvgCell {
  /// metres: the lower-left corner and the side
  double x = 0, y = 0, size = 0.25;
  std::string fill;
  double opacity = 1;
  std::string title;  // shown on hover
};

struct SvgStyle {
  /// pixels per metre
  double scale = 40;
  /// metres; radius of goal circles
  double goal_tolerance = 0.2;
  std::vector<SvgCell> cells;
  // A line of text under the map instead of the outcome legend (empty: the legend).
  std::string caption;
};

// Draws a map as a standalone SVG document: walls, solid boxes, regions (unsafe in
// red), scenario starts and goal circles, a 1 m scale bar, and trajectories coloured by
// outcome (true path solid, estimated path dashed).
std::string RenderSvg(const proto::Map& map, const std::vector<proto::Trajectory>& trajectories,
                      const SvgStyle& style);

// The colour a trajectory with this outcome is drawn in.
const char* OutcomeColour(proto::Outcome outcome);

}  // namespace lsnav::actors::sim
