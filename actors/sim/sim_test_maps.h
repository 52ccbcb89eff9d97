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

}  // namespace lsnav::actors::sim
