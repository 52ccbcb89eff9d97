// `lsnav render` on every shipped map: the SVG parses as XML and shows every wall.
#include <gtest/gtest.h>

#include "tests/temp_path.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "actors/sim/map_geometry.h"
#include "actors/sim/map_loader.h"
#include "tests/run_process.h"

namespace {

using lsnav::tests::Execute;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Render, EveryShippedMapRendersAsValidSvgWithItsWalls) {
  for (const std::string& name : lsnav::actors::sim::ShippedMapNames()) {
    const std::filesystem::path out = lsnav::tests::TempPath("render_" + name + ".svg");
    const auto run = Execute(std::string(LSNAV_BIN) + " render --map " + name + " --out " + out.string());
    ASSERT_EQ(run.exit_code, 0) << run.out;
    const auto lint = Execute("xmllint --noout " + out.string());
    EXPECT_EQ(lint.exit_code, 0) << name << ": " << lint.out;
    std::stringstream svg;
    svg << std::ifstream(out).rdbuf();
    lsnav::proto::Map map;
    std::string error;
    ASSERT_TRUE(lsnav::actors::sim::LoadMap(name, 0.105, &map, &error)) << error;
    const lsnav::actors::sim::MapGeometry geometry(map);
    EXPECT_EQ(Count(svg.str(), "class=\"wall\""), static_cast<int>(geometry.segments().size())) << name;
  }
}

TEST(Render, DrawsTrajectoriesFromAFile) {
  const std::filesystem::path trajectories = lsnav::tests::TempPath("traj.jsonl");
  std::ofstream(trajectories)
      << R"({"outcome":"SUCCESS","goal":{"x":5,"y":5},"true_poses":[{"x":1,"y":1},{"x":2,"y":2}]})" "\n"
      << R"({"outcome":"LOST","true_poses":[{"x":1,"y":1},{"x":1,"y":3}],"estimated_poses":[{"x":1,"y":1}]})" "\n";
  const std::filesystem::path out = lsnav::tests::TempPath("traj.svg");
  const auto run = Execute(std::string(LSNAV_BIN) + " render --map open_room --out " + out.string() +
                           " --trajectories " + trajectories.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  std::stringstream svg;
  svg << std::ifstream(out).rdbuf();
  EXPECT_EQ(Count(svg.str(), "class=\"trajectory SUCCESS\""), 1);
  EXPECT_EQ(Count(svg.str(), "class=\"trajectory LOST\""), 1);
  EXPECT_EQ(Count(svg.str(), "class=\"estimate\""), 1);
}

TEST(Render, BadMapGivesOneLineAndWritesNothing) {
  const std::filesystem::path map = lsnav::tests::TempPath("bad.textproto");
  std::ofstream(map) << "name: \"bad\"\nbounds { max { x: 5 y: 5 } }\n"
                        "walls { name: \"dot\" segment { a { x: 1 y: 1 } b { x: 1 y: 1 } } }\n";
  const std::filesystem::path out = lsnav::tests::TempPath("bad.svg");
  std::filesystem::remove(out);
  const auto run = Execute(std::string(LSNAV_BIN) + " render --map " + map.string() + " --out " + out.string());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.out, map.string() + ": walls[0] 'dot': degenerate segment, both ends at (1, 1)\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
