#include "common/plot/line_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lsnav::common {
namespace {

constexpr double kPanelWidth = 900, kPanelHeight = 260, kPad = 50;

}  // namespace

LineChart::LineChart(std::string y_label, std::string x_label)
    : y_label_(std::move(y_label)), x_label_(std::move(x_label)) {}

void LineChart::AddSeries(const std::string& name, const std::vector<double>& x,
                          const std::vector<double>& y, const std::string& colour) {
  series_.push_back({name, x, y, colour});
}

void LineChart::AddVertical(const std::string& name, double x, const std::string& colour) {
  verticals_.push_back({name, x, colour});
}

void LineChart::AddHorizontal(const std::string& name, double y, const std::string& colour) {
  horizontals_.push_back({name, y, colour});
}

std::string LineChart::Render(double left, double top, double width, double height) const {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : series_) {
    for (double v : s.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
    for (double v : s.y) {
      if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
  }
  for (const Marker& m : horizontals_) y0 = std::min(y0, m.value), y1 = std::max(y1, m.value);
  if (!std::isfinite(x0) || x1 <= x0) x0 = 0, x1 = 1;
  if (!std::isfinite(y0) || y1 <= y0) y0 = 0, y1 = 1;
  const double margin = 0.05 * (y1 - y0);
  y0 -= margin, y1 += margin;
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * width; };
  auto py = [&](double y) { return top + height - (y - y0) / (y1 - y0) * height; };

  std::string svg = fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#444\"/>\n",
      left, top, width, height);
  for (int t = 0; t <= 4; ++t) {
    const double yv = y0 + t * (y1 - y0) / 4, xv = x0 + t * (x1 - x0) / 4;
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:.3g}</text>\n", left - 4,
                       py(yv) + 4, yv);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.4g}</text>\n", px(xv),
                       top + height + 14, xv);
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", left, top - 6, y_label_);
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", left + width,
                     top + height + 28, x_label_);
  for (const Marker& m : horizontals_) {
    svg += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-dasharray=\"6 3\"/>\n",
        left, py(m.value), left + width, py(m.value), m.colour);
  }
  for (const Marker& m : verticals_) {
    svg += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-dasharray=\"3 3\"/>\n",
        px(m.value), top, px(m.value), top + height, m.colour);
  }
  for (const Series& s : series_) {
    std::string points;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.y[i])) points += fmt::format("{:.1f},{:.1f} ", px(s.x[i]), py(s.y[i]));
    }
    svg += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" points=\"{}\"/>\n",
                       s.colour, points);
  }
  double legend_x = left + 8;
  auto legend = [&](const std::string& name, const std::string& colour) {
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" stroke-width=\"3\"/>"
        "<text x=\"{4:.1f}\" y=\"{5:.1f}\">{6}</text>\n",
        legend_x, top + 12, legend_x + 16, colour, legend_x + 20, top + 16, name);
    legend_x += 30 + 7.0 * name.size();
  };
  for (const Series& s : series_) legend(s.name, s.colour);
  for (const Marker& m : horizontals_) legend(m.name, m.colour);
  for (const Marker& m : verticals_) legend(m.name, m.colour);
  return svg;
}

std::string StackCharts(const std::vector<const LineChart*>& charts, const std::string& title) {
  const double width = kPanelWidth + 2 * kPad;
  const double height = 40 + charts.size() * (kPanelHeight + 2 * kPad);
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2:.1f}\" y=\"24\" font-size=\"15\">{3}</text>\n",
      width, height, kPad, title);
  for (size_t i = 0; i < charts.size(); ++i) {
    svg += charts[i]->Render(kPad, 40 + kPad + i * (kPanelHeight + 2 * kPad), kPanelWidth, kPanelHeight);
  }
  return svg + "</svg>\n";
}

}  // namespace lsnav::common
