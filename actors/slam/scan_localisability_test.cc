#include "actors/slam/scan_localisability.h"

#include <gtest/gtest.h>

#include "actors/sim/map_loader.h"
#include "common/config/experiment_config.h"

namespace lsnav::actors::slam {
namespace {

struct Shipped {
  explicit Shipped(const std::string& map_name) {
    std::string error;
    EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error)) << error;
    EXPECT_TRUE(sim::LoadMap(map_name, config.robot().radius_m(), &map, &error)) << error;
  }
  ScanLocalisability Make(const sim::MapGeometry& geometry) const {
    return ScanLocalisability(geometry, config.lidar(), config.localisation());
  }
  proto::ExperimentConfig config;
  proto::Map map;
};

TEST(ScanLocalisability, ASmoothCorridorReadsFarWorseThanARoom) {
  const Shipped shipped("room_corridor");
  const sim::MapGeometry geometry(shipped.map);
  ScanLocalisability localisability = shipped.Make(geometry);
  const double room = localisability.WorstStd({2.5, 2.5});
  const double corridor = localisability.WorstStd({12.0, 2.5});
  EXPECT_LT(room, 0.004);  // millimetres in a room with walls in reach all round
  EXPECT_GT(corridor, 5 * room);
}

TEST(ScanLocalisability, APlaceAlwaysReadsTheSame) {
  const Shipped shipped("train");
  const sim::MapGeometry geometry(shipped.map);
  ScanLocalisability first = shipped.Make(geometry);
  ScanLocalisability second = shipped.Make(geometry);
  const double a = first.WorstStd({19.4, -2.7});
  first.WorstStd({2.5, 2.5});  // another place between: no state carries over
  EXPECT_EQ(first.WorstStd({19.4, -2.7}), a);
  EXPECT_EQ(second.WorstStd({19.4, -2.7}), a);
}

}  // namespace
}  // namespace lsnav::actors::slam
