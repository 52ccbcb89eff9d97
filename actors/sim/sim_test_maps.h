#pragma once

#include <utility>

#include "lsnav/proto/map.pb.h"

namespace lsnav::actors::sim {

// Test helper: an empty axis-aligned box room with walls on its four sides.
inline proto::Map BoxRoom(double width, double height) {
  proto::Map map;
  map.set_name("box");
  map.mutable_bounds()->mutable_min()->set_x(-1);
  map.mutable_bounds()->mutable_min()->set_y(-1);
  map.mutable_bounds()->mutable_max()->set_x(width + 1);
  map.mutable_bounds()->mutable_max()->set_y(height + 1);
  auto* outline = map.add_walls()->mutable_polyline();
  for (auto [x, y] : {std::pair{0.0, 0.0}, {width, 0.0}, {width, height}, {0.0, height}}) {
    auto* p = outline->add_points();
    p->set_x(x);
    p->set_y(y);
  }
  outline->set_closed(true);
  return map;
}

// A 6 x 4 room with a wall across it at x = 3 from y = 0 to y = 3: the way from one side
// to the other goes over the wall's top end.
inline proto::Map WalledRoom() {
  proto::Map map = BoxRoom(6, 4);
  auto* wall = map.add_walls()->mutable_segment();
  wall->mutable_a()->set_x(3);
  wall->mutable_b()->set_x(3);
  wall->mutable_b()->set_y(3);
  return map;
}

}  // namespace lsnav::actors::sim
