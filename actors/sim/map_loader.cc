#include "actors/sim/map_loader.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "actors/sim/map_generator.h"
#include "actors/sim/map_geometry.h"
#include "common/config/data_path.h"
#include "common/config/message_sanity.h"
#include "common/config/text_proto_file.h"

namespace lsnav::actors::sim {
namespace {

constexpr double kMinLength = 1e-3;  // metres; shorter walls are typos, not geometry
// What a map may cost to load. The free-space grid the pose sampler builds has a cell
// every 5 cm and measures each cell against every wall edge (the Box2D world holds one
// body per edge too): a side of 100 m and 2,000 edges, or their product in work, keep
// loading under about a second and its memory in tens of MB. A 100,000-point polyline
// grew to 2.9 GB before.
constexpr double kMaxSide = 100;  // metres
constexpr int kMaxEdges = 2000;
constexpr double kGridCell = 0.05;          // metres, as PoseSampler
constexpr double kMaxGridWork = 5e8;        // cells x edges
constexpr int kMaxRegionsOrScenarios = 1000;
constexpr size_t kMaxName = 256;

int EdgeCount(const proto::Wall& wall) {
  switch (wall.shape_case()) {
    case proto::Wall::kSegment: return 1;
    case proto::Wall::kRectangle: return 4;
    case proto::Wall::kPolyline: {
      const int n = wall.polyline().points_size();
      return std::max(0, n - 1) + (wall.polyline().closed() && n > 2 ? 1 : 0);
    }
    default: return 0;
  }
}

std::string Element(const char* kind, int index, const std::string& name) {
  return name.empty() ? fmt::format("{}[{}]", kind, index)
                      : fmt::format("{}[{}] '{}'", kind, index, name);
}

std::string At(const proto::Point& p) { return fmt::format("({}, {})", p.x(), p.y()); }

bool RectangleValid(const proto::Rectangle& r) {
  return r.max().x() - r.min().x() >= kMinLength && r.max().y() - r.min().y() >= kMinLength;
}

bool RectangleInside(const proto::Rectangle& inner, const proto::Rectangle& outer) {
  return InRectangle({inner.min().x(), inner.min().y()}, outer) &&
         InRectangle({inner.max().x(), inner.max().y()}, outer);
}

std::string ValidateWall(const proto::Wall& wall, int index, const proto::Rectangle& bounds) {
  const std::string where = Element("walls", index, wall.name());
  std::vector<proto::Point> points;
  switch (wall.shape_case()) {
    case proto::Wall::SHAPE_NOT_SET:
      return where + ": has no segment, polyline or rectangle";
    case proto::Wall::kSegment: {
      const auto& s = wall.segment();
      if (std::hypot(s.b().x() - s.a().x(), s.b().y() - s.a().y()) < kMinLength) {
        return where + ": degenerate segment, both ends at " + At(s.a());
      }
      points = {s.a(), s.b()};
      break;
    }
    case proto::Wall::kPolyline: {
      const auto& p = wall.polyline().points();
      if (p.size() < 2) return where + ": a polyline needs at least 2 points";
      for (int k = 0; k + 1 < p.size(); ++k) {
        if (std::hypot(p[k + 1].x() - p[k].x(), p[k + 1].y() - p[k].y()) < kMinLength) {
          return fmt::format("{}: degenerate polyline edge {} at {}", where, k, At(p[k]));
        }
      }
      points.assign(p.begin(), p.end());
      break;
    }
    case proto::Wall::kRectangle:
      if (!RectangleValid(wall.rectangle())) {
        return where + ": degenerate rectangle, min " + At(wall.rectangle().min()) + " max " +
               At(wall.rectangle().max());
      }
      points = {wall.rectangle().min(), wall.rectangle().max()};
      break;
  }
  for (const proto::Point& p : points) {
    if (!InRectangle({p.x(), p.y()}, bounds)) return where + ": point " + At(p) + " outside bounds";
  }
  return "";
}

}  // namespace

std::string ValidateMap(const proto::Map& map, double robot_radius_m) {
  // Non-finite numbers first: every rule below compares numbers, and NaN passes them all.
  const std::vector<std::string> insane = common::MalformedFields(map, kMaxName);
  if (!insane.empty()) return insane.front();
  if (map.name().empty()) return "name: must not be empty";
  if (!RectangleValid(map.bounds())) return "bounds: must have positive width and height";
  const double width = map.bounds().max().x() - map.bounds().min().x();
  const double height = map.bounds().max().y() - map.bounds().min().y();
  if (width > kMaxSide || height > kMaxSide) {
    return fmt::format("bounds: at most {} m a side, got {} x {} m", kMaxSide, width, height);
  }
  if (map.walls().empty()) return "walls: a map needs at least one wall";
  int edges = 0;
  for (const proto::Wall& wall : map.walls()) edges += EdgeCount(wall);
  if (edges > kMaxEdges) return fmt::format("walls: at most {} wall edges, got {}", kMaxEdges, edges);
  const double work = (width / kGridCell) * (height / kGridCell) * edges;
  if (work > kMaxGridWork) {
    return fmt::format("walls: {} edges over {} x {} m is too much to load (cells x edges = {:.3g}, at most {:.3g})",
                       edges, width, height, work, kMaxGridWork);
  }
  if (map.regions_size() > kMaxRegionsOrScenarios || map.scenarios_size() > kMaxRegionsOrScenarios) {
    return fmt::format("regions, scenarios: at most {} each", kMaxRegionsOrScenarios);
  }
  for (int i = 0; i < map.walls_size(); ++i) {
    const std::string error = ValidateWall(map.walls(i), i, map.bounds());
    if (!error.empty()) return error;
  }
  std::set<std::string> names;
  for (int i = 0; i < map.regions_size(); ++i) {
    const proto::Region& r = map.regions(i);
    const std::string where = Element("regions", i, r.name());
    if (r.name().empty()) return where + ": must have a name";
    if (!names.insert("region " + r.name()).second) return where + ": duplicate name";
    if (r.kind() == proto::REGION_KIND_UNSPECIFIED) return where + ": kind must be set";
    if (!RectangleValid(r.rectangle())) return where + ": degenerate rectangle";
    if (!RectangleInside(r.rectangle(), map.bounds())) return where + ": outside bounds";
  }
  const MapGeometry geometry(map);
  for (int i = 0; i < map.scenarios_size(); ++i) {
    const proto::Scenario& s = map.scenarios(i);
    const std::string where = Element("scenarios", i, s.name());
    if (s.name().empty()) return where + ": must have a name";
    if (!names.insert("scenario " + s.name()).second) return where + ": duplicate name";
    const Eigen::Vector2d start(s.start().x(), s.start().y());
    const Eigen::Vector2d goal(s.goal().x(), s.goal().y());
    if (!geometry.InBounds(start)) return where + ": start outside bounds";
    if (!geometry.InBounds(goal)) return where + ": goal outside bounds";
    if (geometry.InsideSolid(start) || geometry.DistanceToNearestWall(start) <= robot_radius_m) {
      return fmt::format("{}: start ({}, {}) is inside a wall (closer than the robot radius {} m)",
                         where, start.x(), start.y(), robot_radius_m);
    }
    if (geometry.InsideSolid(goal) || geometry.DistanceToNearestWall(goal) <= robot_radius_m) {
      return fmt::format("{}: goal ({}, {}) is inside a wall (closer than the robot radius {} m)",
                         where, goal.x(), goal.y(), robot_radius_m);
    }
  }
  return "";
}

std::string MapPath(const std::string& name_or_path) {
  if (name_or_path.rfind(MapGenerator::kPrefix, 0) == 0) return name_or_path;  // no file: the generator's
  const bool is_name = name_or_path.find('/') == std::string::npos &&
                       name_or_path.find(".textproto") == std::string::npos;
  return common::ResolveDataPath(is_name ? "configs/maps/" + name_or_path + ".textproto"
                                         : name_or_path);
}

std::vector<std::string> ShippedMapNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(common::ResolveDataPath("configs/maps"), ec)) {
    if (entry.path().extension() == ".textproto") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool LoadMap(const std::string& name_or_path, double robot_radius_m, proto::Map* map,
             std::string* error) {
  const std::string path = MapPath(name_or_path);
  std::string bad_name;
  if (const auto seed = MapGenerator::SeedOf(name_or_path, &bad_name)) {
    *map = MapGenerator::RoomsAndCorridor(*seed);
  } else if (!bad_name.empty()) {
    *error = bad_name;
    return false;
  } else if (!common::ReadTextProtoFile(path, map, error)) {
    return false;
  }
  const std::string problem = ValidateMap(*map, robot_radius_m);
  if (problem.empty()) return true;
  *error = path + ": " + problem;
  return false;
}

}  // namespace lsnav::actors::sim
