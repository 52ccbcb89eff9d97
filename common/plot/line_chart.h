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
};

// Charts stacked vertically in one standalone SVG document.
std::string StackCharts(const std::vector<const LineChart*>& charts, const std::string& title);

}  // namespace lsnav::common
