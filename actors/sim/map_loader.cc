#include "actors/sim/map_loader.h"

#include <fmt/format.h>

#include <set>

#include "actors/sim/map_geometry.h"
#include "common/config/data_path.h"
#include "common/config/text_proto_file.h"

namespace lsnav::actors::sim {
namespace {

constexpr double kMinLength = 1e-3;  // metres; shorter walls are typos, not geometry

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
  if (map.name().empty()) return "name: must not be empty";
  if (!RectangleValid(map.bounds())) return "bounds: must have positive width and height";
  if (map.walls().empty()) return "walls: a map needs at least one wall";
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
  const bool is_name = name_or_path.find('/') == std::string::npos &&
                       name_or_path.find(".textproto") == std::string::npos;
  return common::ResolveDataPath(is_name ? "configs/maps/" + name_or_path + ".textproto"
                                         : name_or_path);
}

bool LoadMap(const std::string& name_or_path, double robot_radius_m, proto::Map* map,
             std::string* error) {
  const std::string path = MapPath(name_or_path);
  if (!common::ReadTextProtoFile(path, map, error)) return false;
  const std::string problem = ValidateMap(*map, robot_radius_m);
  if (problem.empty()) return true;
  *error = path + ": " + problem;
  return false;
}

}  // namespace lsnav::actors::sim
