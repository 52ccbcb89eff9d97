#pragma once

#include <string>
#include <vector>

namespace lsnav::common {

// A minimal line chart for the tools' SVG output (locdemo, training curves): series,
// vertical and horizontal markers, linear axes fitted to the data.
class LineChart {
 public:
  LineChart(std::string y_label, std::string x_label);

  void AddSeries(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                 const std::string& colour);
  void AddVertical(const std::string& name, double x, const std::string& colour);
  void AddHorizontal(const std::string& name, double y, const std::string& colour);
  // Fixes the y axis (rates: 0 to 1) instead of fitting it to the data.
  void SetYRange(double low, double high);

  // The chart as SVG elements inside a `width` x `height` pixel box at (left, top).
  std::string Render(double left, double top, double width, double height) const;

 private:
  struct Series {
    std::string name;
    std::vector<double> x, y;
    std::string colour;
  };
  struct Marker {
    std::string name;
    double value;
    std::string colour;
  };
  std::string y_label_, x_label_;
  std::vector<Series> series_;
  std::vector<Marker> verticals_, horizontals_;
  double y_low_ = 0, y_high_ = 0;  // equal: fitted to the data
};

// Round axis ticks covering [low, high]: multiples of a step of 1, 2 or 5 times a power
// of ten, the step chosen so there are at most `max_ticks`. The first tick is at or below
// `low` and the last at or above `high`, so the axis can end on them.
std::vector<double> RoundTicks(double low, double high, int max_ticks = 7);

// A tick's label with as many decimals as the step between ticks needs ("0.2", "1500").
std::string TickLabel(double value, double step);

// Charts stacked vertically in one standalone SVG document.
std::string StackCharts(const std::vector<const LineChart*>& charts, const std::string& title);

}  // namespace lsnav::common
