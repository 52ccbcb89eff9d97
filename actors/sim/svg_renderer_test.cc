#include "actors/sim/svg_renderer.h"

#include <gtest/gtest.h>

#include "actors/sim/map_geometry.h"
#include "actors/sim/sim_test_maps.h"

namespace lsnav::actors::sim {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgRenderer, DrawsEveryWallRegionAndTrajectory) {
  proto::Map map = BoxRoom(4, 3);
  auto* region = map.add_regions();
  region->set_name("danger");
  region->set_kind(proto::UNSAFE);
  region->mutable_rectangle()->mutable_max()->set_x(1);
  region->mutable_rectangle()->mutable_max()->set_y(1);
  proto::Trajectory t;
  t.set_outcome(proto::LOST);
  for (int i = 0; i < 3; ++i) {
    auto* p = t.add_true_poses();
    p->set_x(i);
    p->set_y(1);
  }
  const std::string svg = RenderSvg(map, {t}, SvgStyle());
  EXPECT_EQ(Count(svg, "class=\"wall\""), 4);
  EXPECT_EQ(Count(svg, "class=\"region UNSAFE\" fill=\"#d62728\""), 1);
  EXPECT_EQ(Count(svg, "class=\"trajectory LOST\" stroke=\"#d62728\""), 1);
  EXPECT_EQ(Count(svg, "class=\"scale\""), 1);
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
}

}  // namespace
}  // namespace lsnav::actors::sim
