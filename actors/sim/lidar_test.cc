#include "actors/sim/lidar.h"

#include <gtest/gtest.h>

#include <numeric>

#include "actors/sim/sim_test_maps.h"

namespace lsnav::actors::sim {
namespace {

proto::LidarOptions Lds01(double noise) {
  proto::LidarOptions o;
  o.set_num_samples(360);
  o.set_num_beams(72);
  o.set_range_min_m(0.12);
  o.set_range_max_m(3.5);
  o.set_noise_stddev_m(noise);
  return o;
}

TEST(SectorMinimum, BeamIsMinimumOfItsCentredFiveDegreeSector) {
  std::vector<float> raw(360, 3.5f);
  std::vector<float> beams;
  // Beam 1 covers samples 3..7; beam 0 covers 358, 359, 0, 1, 2.
  raw[7] = 1.0f;
  raw[8] = 2.0f;     // beam 2 (samples 8..12)
  raw[358] = 0.5f;   // beam 0, through the wrap
  SectorMinimum(raw, 72, &beams);
  ASSERT_EQ(beams.size(), 72u);
  EXPECT_EQ(beams[0], 0.5f);
  EXPECT_EQ(beams[1], 1.0f);
  EXPECT_EQ(beams[2], 2.0f);
  EXPECT_EQ(beams[3], 3.5f);
  EXPECT_EQ(beams[71], 3.5f);  // samples 353..357
}

TEST(SectorMinimum, ThinObstacleBetweenBeamDirectionsIsNotHidden) {
  std::vector<float> raw(360, 3.5f);
  raw[12] = 0.4f;  // 12 degrees: between beam 2 (10 deg) and beam 3 (15 deg)
  std::vector<float> beams;
  SectorMinimum(raw, 72, &beams);
  EXPECT_EQ(*std::min_element(beams.begin(), beams.end()), 0.4f);
}

TEST(Lidar, NoReturnReadsMaxRangeAndNearHitReadsMinRange) {
  const MapGeometry geometry(BoxRoom(20.0, 0.2));
  Lidar lidar(Lds01(0.0), geometry, 1);
  std::vector<float> ranges;
  lidar.Scan({10.0, 0.1, 0.0}, &ranges);
  EXPECT_EQ(ranges[0], 3.5f);     // along the 20 m box: nothing within 3.5 m
  EXPECT_EQ(ranges[90], 0.12f);   // the wall 0.1 m away is below range_min
  EXPECT_EQ(ranges[270], 0.12f);
}

TEST(Lidar, NoiseIsSeededGaussianWithConfiguredSigma) {
  const MapGeometry geometry(BoxRoom(4.0, 4.0));
  Lidar a(Lds01(0.01), geometry, 5), b(Lds01(0.01), geometry, 5);
  std::vector<float> clean, ra, rb;
  a.ScanNoiseFree({2.0, 2.0, 0.0}, &clean);
  std::vector<double> errors;
  for (int i = 0; i < 50; ++i) {
    a.Scan({2.0, 2.0, 0.0}, &ra);
    b.Scan({2.0, 2.0, 0.0}, &rb);
    ASSERT_EQ(ra, rb);
    for (int k = 0; k < 360; ++k) errors.push_back(ra[k] - clean[k]);
  }
  const double mean = std::accumulate(errors.begin(), errors.end(), 0.0) / errors.size();
  double var = 0;
  for (double e : errors) var += (e - mean) * (e - mean);
  const double sigma = std::sqrt(var / errors.size());
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(sigma, 0.01, 0.0005);
}

}  // namespace
}  // namespace lsnav::actors::sim
