#include "common/plot/line_chart.h"

#include <gtest/gtest.h>

#include <regex>

namespace lsnav::common {
namespace {

TEST(RoundTicks, CoverTheRangeWithOneTwoOrFiveTimesAPowerOfTen) {
  // The ranges that read 0.945, 0.698 and 78.79 on the old axes.
  EXPECT_EQ(RoundTicks(0.0, 1.0), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(RoundTicks(0.0, 78.79), (std::vector<double>{0, 20, 40, 60, 80}));
  EXPECT_EQ(RoundTicks(5.0166, 301.2), (std::vector<double>{0, 100, 200, 300, 400}));
  EXPECT_EQ(RoundTicks(-0.05, 0.945), (std::vector<double>{-0.2, 0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(RoundTicks(1, 2934), (std::vector<double>{0, 500, 1000, 1500, 2000, 2500, 3000}));
  for (double span : {0.003, 0.7, 13.0, 999.0, 123456.0}) {
    const std::vector<double> ticks = RoundTicks(1.0, 1.0 + span);
    ASSERT_GE(ticks.size(), 2u);
    EXPECT_LE(ticks.size(), 7u);
    EXPECT_LE(ticks.front(), 1.0);
    EXPECT_GE(ticks.back(), 1.0 + span);
  }
}

TEST(RoundTicks, AnEmptyRangeStillGivesAnAxis) {
  EXPECT_GE(RoundTicks(3, 3).size(), 2u);
}

TEST(TickLabel, UsesTheDecimalsOfTheStep) {
  EXPECT_EQ(TickLabel(0.4, 0.2), "0.4");
  EXPECT_EQ(TickLabel(1500, 500), "1500");
  EXPECT_EQ(TickLabel(0.0005 * 3, 0.0005), "0.0015");
}

TEST(LineChart, EveryAxisLabelIsARoundNumber) {
  LineChart chart("rate", "episodes");
  chart.AddSeries("success", {1, 1000, 2934}, {0.12, 0.698, 0.945}, "#000");
  chart.SetYRange(0, 1);
  const std::string svg = chart.Render(0, 0, 900, 260);
  const std::regex label(">(-?[0-9.]+)</text>");
  std::vector<std::string> labels;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it) {
    labels.push_back((*it)[1]);
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0", "0", "500", "1000", "1500", "2000", "2500", "3000"}));
}

}  // namespace
}  // namespace lsnav::common
