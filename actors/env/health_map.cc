#include "actors/env/health_map.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "actors/sim/svg_renderer.h"

namespace lsnav::actors::env {
namespace {

constexpr int kMinScansPerCell = 3;  // fewer says nothing about a cell

struct CellCounts {
  int scans = 0, flagged = 0, positive = 0, negative = 0;
};

// Strips the XML declaration so that a document can be nested in another.
std::string Nested(const std::string& svg, double x_offset) {
  const size_t start = svg.find("<svg");
  return "<g transform=\"translate(" + fmt::format("{:.0f}", x_offset) + ",0)\">\n" + svg.substr(start) + "</g>\n";
}

}  // namespace

std::string RenderHealthMap(const proto::Map& map, const HealthDataset& dataset, double threshold, double cell_m,
                            const std::string& signal_name) {
  std::map<std::pair<int, int>, CellCounts> cells;
  int flagged = 0;
  for (size_t i = 0; i < dataset.scans.size(); ++i) {
    const std::pair<int, int> key{static_cast<int>(std::floor(dataset.positions[i].x() / cell_m)),
                                  static_cast<int>(std::floor(dataset.positions[i].y() / cell_m))};
    CellCounts& c = cells[key];
    ++c.scans;
    const bool lost = dataset.configured_scores[i] >= threshold;
    c.flagged += lost;
    flagged += lost;
    c.positive += dataset.scans[i].label == slam::DriftLabel::kPositive;
    c.negative += dataset.scans[i].label == slam::DriftLabel::kNegative;
  }
  sim::SvgStyle signal_style, drift_style;
  for (const auto& [key, c] : cells) {
    if (c.scans < kMinScansPerCell) continue;
    sim::SvgCell cell;
    cell.x = key.first * cell_m;
    cell.y = key.second * cell_m;
    cell.size = cell_m;
    cell.fill = "#d62728";
    cell.opacity = 0.1 + 0.9 * c.flagged / c.scans;
    cell.title = fmt::format("{} of {} scans flagged", c.flagged, c.scans);
    signal_style.cells.push_back(cell);
    const int labelled = c.positive + c.negative;
    if (labelled == 0) continue;
    cell.fill = "#6a3d9a";
    cell.opacity = 0.1 + 0.9 * c.positive / labelled;
    cell.title = fmt::format("{} of {} labelled scans degrading", c.positive, labelled);
    drift_style.cells.push_back(cell);
  }
  signal_style.caption = fmt::format("LOST detector: {} >= {:.4g}, {:.1f}% of {} scans flagged", signal_name,
                                     threshold, 100.0 * flagged / std::max<size_t>(1, dataset.scans.size()),
                                     dataset.scans.size());
  drift_style.caption = "drift label: the true error grows >= 5 cm in the next 1.5 m";
  const std::string left = sim::RenderSvg(map, {}, signal_style);
  const std::string right = sim::RenderSvg(map, {}, drift_style);
  const double width = 2 * 20 + (map.bounds().max().x() - map.bounds().min().x()) * signal_style.scale;
  const double height = 2 * 20 + (map.bounds().max().y() - map.bounds().min().y()) * signal_style.scale + 30;
  return fmt::format(
             "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" "
             "height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\">\n<title>{2}: where localisation fails</title>\n",
             2 * width, height, map.name()) +
         Nested(left, 0) + Nested(right, width) + "</svg>\n";
}

}  // namespace lsnav::actors::env
