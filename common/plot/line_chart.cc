#include "common/plot/line_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lsnav::common {
namespace {

constexpr double kPanelWidth = 900, kPanelHeight = 260, kPad = 50;

}  // namespace

std::vector<double> RoundTicks(double low, double high, int max_ticks) {
  if (!(high > low)) high = low + 1;
  // The step is mantissa x 10^exponent; a tick is computed as an exact integer product
  // divided by an exact power of ten, so 3 x 0.2 prints as 0.6, not 0.6000000000000001.
  int exponent = static_cast<int>(std::floor(std::log10((high - low) / max_ticks)));
  for (;; ++exponent) {
    const double scale = std::pow(10.0, std::abs(exponent));
    for (double mantissa : {1.0, 2.0, 5.0}) {
      const double step = exponent >= 0 ? mantissa * scale : mantissa / scale;
      const long first = static_cast<long>(std::floor(low / step + 1e-9));
      const long last = static_cast<long>(std::ceil(high / step - 1e-9));
      if (last - first + 1 > max_ticks) continue;
      std::vector<double> ticks;
      for (long i = first; i <= last; ++i) {
        const double units = static_cast<double>(i) * mantissa;
        ticks.push_back(i == 0 ? 0.0 : exponent >= 0 ? units * scale : units / scale);  // i == 0: no "-0"
      }
      return ticks;
    }
  }
}

std::string TickLabel(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", value, decimals);
}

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

void LineChart::SetYRange(double low, double high) { y_low_ = low, y_high_ = high; }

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
  if (y_high_ > y_low_) y0 = y_low_, y1 = y_high_;
  const std::vector<double> x_ticks = RoundTicks(x0, x1), y_ticks = RoundTicks(y0, y1);
  x0 = x_ticks.front(), x1 = x_ticks.back(), y0 = y_ticks.front(), y1 = y_ticks.back();
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * width; };
  auto py = [&](double y) { return top + height - (y - y0) / (y1 - y0) * height; };

  std::string svg = fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#444\"/>\n",
      left, top, width, height);
  for (double yv : y_ticks) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", left - 4, py(yv) + 4,
                       TickLabel(yv, y_ticks[1] - y_ticks[0]));
  }
  for (double xv : x_ticks) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", px(xv),
                       top + height + 14, TickLabel(xv, x_ticks[1] - x_ticks[0]));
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
