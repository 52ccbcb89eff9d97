#include "actors/sim/map_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/temp_path.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "actors/sim/map_geometry.h"
#include "actors/sim/ray_caster.h"

namespace lsnav::actors::sim {
namespace {

constexpr double kRadius = 0.105;

// Writes `text` to a temporary map file and loads it; returns the error ("" on success).
std::string LoadError(const std::string& text) {
  const auto path = tests::TempPath("bad_map.textproto");
  std::ofstream(path) << text;
  proto::Map map;
  std::string error;
  return LoadMap(path, kRadius, &map, &error) ? "" : error;
}

const std::string kHeader =
    "name: \"t\"\nbounds { min { x: 0 y: 0 } max { x: 10 y: 10 } }\n"
    "walls { polyline { points { x: 1 y: 1 } points { x: 9 y: 1 } points { x: 9 y: 9 } "
    "points { x: 1 y: 9 } closed: true } }\n";

// The map `kHeader + body` is refused with a message containing `fragment`.
void ExpectLoadError(const std::string& body, const std::string& fragment) {
  EXPECT_THAT(LoadError(kHeader + body), ::testing::HasSubstr(fragment));
}

TEST(MapLoader, AllShippedMapsLoad) {
  const std::vector<std::string> names = ShippedMapNames();
  ASSERT_NE(std::find(names.begin(), names.end(), "train"), names.end()) << "configs/maps/ not found";
  for (const std::string& name : names) {
    proto::Map map;
    std::string error;
    EXPECT_TRUE(LoadMap(name, kRadius, &map, &error)) << error;
    EXPECT_EQ(map.name(), name);
  }
}

TEST(MapLoader, ValidHeaderLoads) { EXPECT_EQ(LoadError(kHeader), ""); }

TEST(MapLoader, DegenerateSegment) {
  ExpectLoadError("walls { name: \"w\" segment { a { x: 2 y: 2 } b { x: 2 y: 2 } } }", ": walls[1] 'w': degenerate segment, both ends at (2, 2)");
}

TEST(MapLoader, DegeneratePolylineEdge) {
  ExpectLoadError("walls { polyline { points { x: 2 y: 2 } points { x: 2 y: 2 } } }", "walls[1]: degenerate polyline edge 0 at (2, 2)");
}

TEST(MapLoader, DegenerateRectangle) {
  ExpectLoadError("walls { rectangle { min { x: 3 y: 3 } max { x: 2 y: 4 } } }", "walls[1]: degenerate rectangle");
}

TEST(MapLoader, WallWithoutShape) {
  ExpectLoadError("walls { name: \"empty\" }", "walls[1] 'empty': has no segment");
}

TEST(MapLoader, WallOutsideBounds) {
  ExpectLoadError("walls { segment { a { x: 2 y: 2 } b { x: 12 y: 2 } } }", "walls[1]: point (12, 2) outside bounds");
}

TEST(MapLoader, RegionOutsideBounds) {
  ExpectLoadError("regions { name: \"r\" kind: UNSAFE rectangle { min { x: 5 y: 5 } "
                                "max { x: 11 y: 6 } } }", "regions[0] 'r': outside bounds");
}

TEST(MapLoader, RegionWithoutKind) {
  ExpectLoadError("regions { name: \"r\" rectangle { min { x: 5 y: 5 } "
                                "max { x: 6 y: 6 } } }", "regions[0] 'r': kind must be set");
}

TEST(MapLoader, ScenarioStartInsideWall) {
  ExpectLoadError("scenarios { name: \"s\" start { x: 1.05 y: 5 } goal { x: 5 y: 5 } }", "scenarios[0] 's': start (1.05, 5) is inside a wall");
  ExpectLoadError("walls { rectangle { min { x: 4 y: 4 } max { x: 6 y: 6 } } }\n"
                                "scenarios { name: \"s\" start { x: 2 y: 2 } goal { x: 5 y: 5 } }", "scenarios[0] 's': goal (5, 5) is inside a wall");
}

TEST(MapLoader, ScenarioOutsideBounds) {
  ExpectLoadError("scenarios { name: \"s\" start { x: 2 y: 2 } goal { x: 50 y: 5 } }", "scenarios[0] 's': goal outside bounds");
}

TEST(MapLoader, DuplicateScenarioName) {
  const std::string s = "scenarios { name: \"s\" start { x: 2 y: 2 } goal { x: 5 y: 5 } }\n";
  ExpectLoadError(s + s, "scenarios[1] 's': duplicate name");
}

TEST(MapLoader, NonFiniteNumbersAreRejectedByField) {
  for (const char* value : {"inf", "-inf", "nan", "1e308"}) {
    const std::string error = LoadError(std::string("name: \"t\"\nbounds { min { x: 0 y: 0 } max { x: ") + value +
                                        " y: 10 } }\nwalls { segment { a { x: 1 y: 1 } b { x: 2 y: 2 } } }\n");
    EXPECT_TRUE(error.find("bounds.max.x: must be finite") != std::string::npos ||
                error.find("bounds: at most 100 m a side") != std::string::npos)
        << value << ": " << error;
  }
}

TEST(MapLoader, HugeBoundsAreRejectedBeforeAnyGridIsBuilt) {
  const std::string error = LoadError(
      "name: \"t\"\nbounds { min { x: -2000 y: -2000 } max { x: 2000 y: 2000 } }\n"
      "walls { segment { a { x: 1 y: 1 } b { x: 2 y: 2 } } }\n");
  EXPECT_NE(error.find("bounds: at most 100 m a side, got 4000 x 4000 m"), std::string::npos) << error;
}

TEST(MapLoader, AHundredThousandPointPolylineIsRejectedByItsEdgeCount) {
  std::string text = "name: \"t\"\nbounds { min { x: 0 y: 0 } max { x: 10 y: 10 } }\nwalls { polyline {";
  for (int i = 0; i < 100000; ++i) text += " points { x: " + std::to_string(1 + (i % 2) * 0.5) + " y: " + std::to_string(1 + i * 8e-5) + " }";
  text += " } }\n";
  const std::string error = LoadError(text);
  EXPECT_NE(error.find("walls: at most 2000 wall edges, got 99999"), std::string::npos) << error.substr(0, 300);
}

TEST(MapLoader, ALongNameIsRejectedInOneShortLine) {
  const std::string error = LoadError("name: \"" + std::string(200 << 10, 'n') + "\"\n" + kHeader.substr(kHeader.find('\n') + 1));
  EXPECT_NE(error.find("name: must be at most 256 characters"), std::string::npos) << error.substr(0, 300);
  EXPECT_LT(error.size(), 400u);
}

TEST(MapLoader, SyntaxErrorNamesLine) {
  ExpectLoadError("walls { segment { a { x: 2 y 2 } } }", "bad_map.textproto:4:");
}

TEST(MapLoader, UnknownMapNameNamesTheFile) {
  proto::Map map;
  std::string error;
  EXPECT_FALSE(LoadMap("no_such_map", kRadius, &map, &error));
  EXPECT_NE(error.find("configs/maps/no_such_map.textproto: cannot open file"), std::string::npos);
}

// The localisation work relies on this: from the middle of each smooth corridor, every
// noise-free beam either returns nothing or hits one of the two side walls away from
// their ends, so the scan carries no information along the corridor's axis.
TEST(MapGeometry, CorridorMiddleSeesOnlySideWalls) {
  for (const std::string name : {"corridor", "room_corridor"}) {
    proto::Map map;
    std::string error;
    ASSERT_TRUE(LoadMap(name, kRadius, &map, &error)) << error;
    const MapGeometry geometry(map);
    const RayCaster caster(geometry, 360);
    for (const proto::Region& region : map.regions()) {
      if (region.kind() != proto::UNSAFE) continue;
      const auto& r = region.rectangle();
      const bool along_x = r.max().x() - r.min().x() > r.max().y() - r.min().y();
      const Eigen::Vector2d axis = along_x ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
      const double length = along_x ? r.max().x() - r.min().x() : r.max().y() - r.min().y();
      EXPECT_GT(length, 7.0) << name << ": twice the LDS-01's 3.5 m range";
      const common::Pose2 middle{(r.min().x() + r.max().x()) / 2, (r.min().y() + r.max().y()) / 2, 0.3};
      std::vector<float> ranges(360);
      std::vector<int> ids(360);
      caster.Cast(middle, 3.5, ranges.data(), ids.data());
      int hits = 0;
      for (int k = 0; k < 360; ++k) {
        if (ids[k] < 0) continue;
        ++hits;
        const WallSegment& s = geometry.segments()[ids[k]];
        const Eigen::Vector2d direction = (s.b - s.a).normalized();
        EXPECT_GT(std::abs(direction.dot(axis)), 0.9999) << name << " ray " << k << " hits a cross wall";
        const double angle = middle.theta + k * 2 * M_PI / 360;
        const Eigen::Vector2d hit = middle.position() + ranges[k] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        EXPECT_GT(std::min((hit - s.a).norm(), (hit - s.b).norm()), 0.3)
            << name << " ray " << k << " hits near a wall end";
      }
      EXPECT_GT(hits, 300) << name;
    }
  }
}

}  // namespace
}  // namespace lsnav::actors::sim
