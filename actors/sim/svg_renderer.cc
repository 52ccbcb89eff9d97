#include "actors/sim/svg_renderer.h"

#include <fmt/format.h>

#include "actors/sim/map_geometry.h"

namespace lsnav::actors::sim {
namespace {

constexpr double kMargin = 20;  // pixels

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Map metres to SVG pixels (y up in the map, down in SVG).
class Canvas {
 public:
  Canvas(const proto::Rectangle& bounds, double scale) : bounds_(bounds), scale_(scale) {}
  double X(double x) const { return kMargin + (x - bounds_.min().x()) * scale_; }
  double Y(double y) const { return kMargin + (bounds_.max().y() - y) * scale_; }
  double Width() const { return 2 * kMargin + (bounds_.max().x() - bounds_.min().x()) * scale_; }
  double Height() const { return 2 * kMargin + (bounds_.max().y() - bounds_.min().y()) * scale_ + 30; }
  double scale() const { return scale_; }

 private:
  proto::Rectangle bounds_;
  double scale_;
};

std::string Rect(const Canvas& c, const proto::Rectangle& r, const std::string& attributes) {
  return fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" {}/>\n",
                     c.X(r.min().x()), c.Y(r.max().y()), (r.max().x() - r.min().x()) * c.scale(),
                     (r.max().y() - r.min().y()) * c.scale(), attributes);
}

template <typename Poses>
std::string Path(const Canvas& c, const Poses& poses, const std::string& attributes) {
  std::string points;
  for (const auto& p : poses) points += fmt::format("{:.1f},{:.1f} ", c.X(p.x()), c.Y(p.y()));
  return "<polyline fill=\"none\" points=\"" + points + "\" " + attributes + "/>\n";
}

}  // namespace

const char* OutcomeColour(proto::Outcome outcome) {
  switch (outcome) {
    case proto::SUCCESS: return "#2e9e44";
    case proto::COLLISION: return "#f08c00";
    case proto::LOST: return "#d62728";
    case proto::FALSE_ARRIVAL: return "#8e44ad";
    case proto::TIMEOUT: return "#7f7f7f";
    default: return "#1f77b4";
  }
}

std::string RenderSvg(const proto::Map& map, const std::vector<proto::Trajectory>& trajectories,
                      const SvgStyle& style) {
  const Canvas c(map.bounds(), style.scale);
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<title>{2}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      c.Width(), c.Height(), Escape(map.name()));

  for (const proto::Region& r : map.regions()) {
    const char* fill = r.kind() == proto::UNSAFE ? "#d62728" : r.kind() == proto::SPAWN ? "#2e9e44" : "#1f77b4";
    svg += Rect(c, r.rectangle(),
                fmt::format("class=\"region {}\" fill=\"{}\" fill-opacity=\"{}\"",
                            proto::RegionKind_Name(r.kind()), fill,
                            r.kind() == proto::UNSAFE ? 0.3 : 0.08));
  }
  for (const SvgCell& cell : style.cells) {
    svg += fmt::format(
        "<rect class=\"cell\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\" "
        "fill-opacity=\"{:.2f}\"><title>{}</title></rect>\n",
        c.X(cell.x), c.Y(cell.y + cell.size), cell.size * c.scale(), cell.size * c.scale(), cell.fill, cell.opacity,
        Escape(cell.title));
  }
  for (const proto::Wall& w : map.walls()) {
    if (w.has_rectangle()) svg += Rect(c, w.rectangle(), "class=\"solid\" fill=\"#bbbbbb\"");
  }
  const MapGeometry geometry(map);
  for (const WallSegment& s : geometry.segments()) {
    svg += fmt::format(
        "<line class=\"wall\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
        "stroke=\"black\" stroke-width=\"3\" stroke-linecap=\"round\"/>\n",
        c.X(s.a.x()), c.Y(s.a.y()), c.X(s.b.x()), c.Y(s.b.y()));
  }
  const double goal_r = style.goal_tolerance * c.scale();
  for (const proto::Scenario& s : map.scenarios()) {
    svg += fmt::format(
        "<circle class=\"start\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"black\"/>\n"
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"black\" stroke-width=\"2\"/>\n"
        "<circle class=\"goal\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>\n"
        "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
        c.X(s.start().x()), c.Y(s.start().y()), c.X(s.start().x()), c.Y(s.start().y()),
        c.X(s.start().x() + 0.3 * std::cos(s.start().theta())),
        c.Y(s.start().y() + 0.3 * std::sin(s.start().theta())), c.X(s.goal().x()),
        c.Y(s.goal().y()), goal_r, c.X(s.start().x()) + 6, c.Y(s.start().y()) - 6,
        Escape(s.name()));
  }
  for (const proto::Trajectory& t : trajectories) {
    const char* colour = OutcomeColour(t.outcome());
    svg += fmt::format(
        "<circle class=\"goal\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" stroke=\"#d62728\"/>\n",
        c.X(t.goal().x()), c.Y(t.goal().y()), goal_r);
    svg += Path(c, t.true_poses(),
                fmt::format("class=\"trajectory {}\" stroke=\"{}\" stroke-width=\"2\"",
                            proto::Outcome_Name(t.outcome()), colour));
    if (!t.estimated_poses().empty()) {
      svg += Path(c, t.estimated_poses(),
                  fmt::format("class=\"estimate\" stroke=\"{}\" stroke-width=\"1\" "
                              "stroke-dasharray=\"4 3\"", colour));
    }
  }
  const double bar_y = c.Height() - 15;
  svg += fmt::format(
      "<line class=\"scale\" x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" "
      "stroke=\"black\" stroke-width=\"3\"/>\n<text x=\"{3:.1f}\" y=\"{4:.1f}\">1 m</text>\n",
      kMargin, bar_y, kMargin + c.scale(), kMargin + c.scale() + 6, bar_y + 4);
  double legend_x = kMargin + c.scale() + 50;
  if (!style.caption.empty()) {
    svg += fmt::format("<text class=\"caption\" x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n</svg>\n", legend_x,
                       bar_y + 4, Escape(style.caption));
    return svg;
  }
  for (proto::Outcome o : {proto::SUCCESS, proto::COLLISION, proto::LOST, proto::FALSE_ARRIVAL,
                           proto::TIMEOUT}) {
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" "
        "stroke-width=\"3\"/><text x=\"{4:.1f}\" y=\"{5:.1f}\">{6}</text>\n",
        legend_x, bar_y, legend_x + 20, OutcomeColour(o), legend_x + 24, bar_y + 4,
        proto::Outcome_Name(o));
    legend_x += 130;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace lsnav::actors::sim
