#pragma once

#include <string>
#include <vector>

#include "lsnav/proto/map.pb.h"

namespace lsnav::actors::sim {

// Loads a map by name ("corridor" -> configs/maps/corridor.textproto) or by path, or
// generates one ("generated:17", MapGenerator), and validates it. On failure returns
// false with one line naming the file and the element:
// "configs/maps/x.textproto: walls[3] 'pillar': degenerate segment at (1, 2)".
bool LoadMap(const std::string& name_or_path, double robot_radius_m, proto::Map* map,
             std::string* error);

// Checks a map's elements: non-degenerate walls and bounds, regions and scenarios inside
// the bounds, named and typed regions, scenario poses clear of walls by the robot
// radius. Returns "" if valid, otherwise the first problem without the file name.
std::string ValidateMap(const proto::Map& map, double robot_radius_m);

// The file a map name or path refers to.
std::string MapPath(const std::string& name_or_path);

// The names of the maps shipped in configs/maps/, sorted: whatever files are there, so a
// new map needs no list of its own anywhere.
std::vector<std::string> ShippedMapNames();

}  // namespace lsnav::actors::sim
