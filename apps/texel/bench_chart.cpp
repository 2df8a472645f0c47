#include "apps/texel/bench_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace texel::app {

namespace {

constexpr double kWidth = 860, kHeight = 540;
constexpr double kLeft = 90, kRight = 230, kTop = 96, kBottom = 70;
constexpr double kPlotW = kWidth - kLeft - kRight, kPlotH = kHeight - kTop - kBottom;

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

std::string tick_label(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// A log-scale axis over [lo, hi] (both > 0), padded so points sit inside.
struct LogAxis {
  double lo = 1, hi = 10;
  static LogAxis around(double min_value, double max_value) {
    LogAxis axis;
    min_value = std::max(min_value, 1e-12);
    max_value = std::max(max_value, min_value);
    axis.lo = min_value / 1.3;
    axis.hi = max_value * 1.3;
    if (axis.hi / axis.lo < 4.0) {  // at least a factor 4, so ticks exist
      const double mid = std::sqrt(axis.lo * axis.hi);
      axis.lo = mid / 2.0;
      axis.hi = mid * 2.0;
    }
    return axis;
  }
  double fraction(double v) const { return (std::log10(std::max(v, 1e-12)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)); }
  std::vector<double> ticks() const {
    // 1-2-5 per decade; every integer mantissa when that gives fewer than four ticks.
    for (const std::vector<double>& mantissas :
         {std::vector<double>{1, 2, 5}, std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
      std::vector<double> values;
      for (int e = int(std::floor(std::log10(lo))) - 1; e <= int(std::ceil(std::log10(hi))); ++e) {
        for (double m : mantissas) {
          const double v = m * std::pow(10.0, e);
          if (v >= lo && v <= hi) values.push_back(v);
        }
      }
      if (values.size() >= 4 || mantissas.size() > 3) return values;
    }
    return {};
  }
};

// Splits text at spaces into lines of at most `width` characters (a longer word stays whole).
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines(1);
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!lines.back().empty() && lines.back().size() + 1 + word.size() > width) lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : " ") + word;
    start = end + 1;
  }
  return lines;
}

// Point labels placed greedily where they overlap no earlier label (approximate text boxes).
struct LabelPlacer {
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  // Returns the text's baseline origin for a point at (x, y).
  std::pair<double, double> place(double x, double y, const std::string& text) {
    const double w = 6.2 * double(text.size()), h = 12.0;
    const std::pair<double, double> candidates[] = {{x + 8, y - 6}, {x + 8, y + 15}, {x - 8 - w, y - 6},
                                                    {x - 8 - w, y + 15}, {x + 8, y - 19}, {x + 8, y + 28}};
    for (const auto& [tx, ty] : candidates) {
      const Box box{tx, ty - h + 2, tx + w, ty + 2};
      bool clear = true;
      for (const Box& other : placed)
        clear = clear && (box.x1 < other.x0 || box.x0 > other.x1 || box.y1 < other.y0 || box.y0 > other.y1);
      if (clear) {
        placed.push_back(box);
        return {tx, ty};
      }
    }
    placed.push_back({x + 8, y - 6 - h + 2, x + 8 + w, y - 4});
    return {x + 8, y - 6};
  }
};

}  // namespace

std::string error_time_chart_svg(const BenchReport& report, const std::string& scene_name, const std::string& lab) {
  const BenchScene* scene = nullptr;
  for (const BenchScene& s : report.scenes)
    if (s.name == scene_name) scene = &s;
  std::vector<const BenchRow*> points, unavailable;
  for (const BenchRow& row : report.rows) {
    if (row.scene != scene_name || row.lab != lab) continue;
    (row.available ? points : unavailable).push_back(&row);
  }
  const ChartMetric metric = report.chart_metric;
  const std::string metric_name = metric == ChartMetric::Flip ? "mean FLIP" : "RMSE (linear)";

  double t_min = 1e300, t_max = 0, e_min = 1e300, e_max = 0;
  for (const BenchRow* row : points) {
    t_min = std::min(t_min, row->median_ms);
    t_max = std::max(t_max, row->median_ms);
    e_min = std::min(e_min, row->chart_error(metric));
    e_max = std::max(e_max, row->chart_error(metric));
  }
  if (points.empty()) t_min = t_max = e_min = e_max = 1.0;
  const LogAxis x_axis = LogAxis::around(t_min, t_max);
  const LogAxis y_axis = LogAxis::around(e_min, e_max);
  auto px = [&](double t) { return kLeft + x_axis.fraction(t) * kPlotW; };
  auto py = [&](double e) { return kTop + (1.0 - y_axis.fraction(e)) * kPlotH; };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << kWidth << "\" height=\"" << kHeight << "\" fill=\"white\"/>\n";
  // Title and what was measured.
  svg << "<text x=\"" << kLeft << "\" y=\"24\" font-size=\"16\" font-weight=\"bold\">" << escape(scene_name)
      << ", lab " << escape(lab) << ": error against time</text>\n";
  std::string subtitle = scene ? std::to_string(scene->width) + "x" + std::to_string(scene->height) : "";
  subtitle += ", " + (report.threads > 0 ? std::to_string(report.threads) : std::string("all")) + " threads, median of " +
              std::to_string(report.repeat) + " frames; error: " + metric_name + " against the ground truth";
  svg << "<text x=\"" << kLeft << "\" y=\"42\">" << escape(subtitle) << "</text>\n";
  if (scene) {
    std::string truth = scene->truth.description;
    for (const auto& [l, t] : scene->truth_per_lab)
      if (l == lab) truth = t;
    double y = 56;
    for (const std::string& line : wrap("ground truth: " + truth, 130)) {
      svg << "<text x=\"" << kLeft << "\" y=\"" << y << "\" font-size=\"10\" fill=\"#444\">" << escape(line)
          << "</text>\n";
      y += 11;
    }
  }

  // Axes, grid and ticks.
  svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotW << "\" height=\"" << kPlotH
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double t : x_axis.ticks()) {
    const double x = px(t);
    svg << "<line x1=\"" << num(x) << "\" y1=\"" << kTop << "\" x2=\"" << num(x) << "\" y2=\"" << kTop + kPlotH
        << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << num(x) << "\" y=\"" << kTop + kPlotH + 16 << "\" text-anchor=\"middle\">" << tick_label(t)
        << "</text>\n";
  }
  for (double e : y_axis.ticks()) {
    const double y = py(e);
    svg << "<line x1=\"" << kLeft << "\" y1=\"" << num(y) << "\" x2=\"" << kLeft + kPlotW << "\" y2=\"" << num(y)
        << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << kLeft - 6 << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\">" << tick_label(e)
        << "</text>\n";
  }
  svg << "<text x=\"" << kLeft + kPlotW / 2 << "\" y=\"" << kHeight - 30
      << "\" text-anchor=\"middle\">median frame time (ms, log scale)</text>\n";
  svg << "<text transform=\"translate(22," << kTop + kPlotH / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << escape(metric_name) << " (log scale; lower is better)</text>\n";

  // The Pareto front, then the points with their names.
  std::vector<const BenchRow*> front;
  for (const BenchRow* row : points)
    if (row->pareto) front.push_back(row);
  std::sort(front.begin(), front.end(), [](const BenchRow* a, const BenchRow* b) { return a->median_ms < b->median_ms; });
  if (front.size() > 1) {
    svg << "<polyline fill=\"none\" stroke=\"#c0392b\" stroke-width=\"1.5\" stroke-dasharray=\"6,4\" points=\"";
    for (const BenchRow* row : front) svg << num(px(row->median_ms)) << "," << num(py(row->chart_error(metric))) << " ";
    svg << "\"/>\n";
  }
  LabelPlacer labels;
  for (const BenchRow* row : points) {
    const double x = px(row->median_ms), y = py(row->chart_error(metric));
    labels.placed.push_back({x - 5, y - 5, x + 5, y + 5});
  }
  for (const BenchRow* row : points) {
    const double x = px(row->median_ms), y = py(row->chart_error(metric));
    svg << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"5\" stroke=\"#1f4e99\" stroke-width=\"1.5\" fill=\""
        << (row->pareto ? "#1f4e99" : "white") << "\"><title>" << escape(row->variant) << ": " << row->median_ms
        << " ms, " << row->chart_error(metric) << "</title></circle>\n";
    const auto [tx, ty] = labels.place(x, y, row->variant);
    svg << "<text x=\"" << num(tx) << "\" y=\"" << num(ty) << "\" font-size=\"11\">" << escape(row->variant)
        << "</text>\n";
  }

  // Legend and the variants that could not be measured.
  const double lx = kLeft + kPlotW + 16;
  double ly = kTop + 12;
  svg << "<circle cx=\"" << lx + 6 << "\" cy=\"" << ly << "\" r=\"5\" fill=\"#1f4e99\" stroke=\"#1f4e99\"/>"
      << "<text x=\"" << lx + 18 << "\" y=\"" << ly + 4 << "\">Pareto-optimal variant</text>\n";
  ly += 20;
  svg << "<circle cx=\"" << lx + 6 << "\" cy=\"" << ly << "\" r=\"5\" fill=\"white\" stroke=\"#1f4e99\" stroke-width=\"1.5\"/>"
      << "<text x=\"" << lx + 18 << "\" y=\"" << ly + 4 << "\">dominated variant</text>\n";
  ly += 20;
  svg << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 14 << "\" y2=\"" << ly
      << "\" stroke=\"#c0392b\" stroke-width=\"1.5\" stroke-dasharray=\"6,4\"/>"
      << "<text x=\"" << lx + 18 << "\" y=\"" << ly + 4 << "\">Pareto front</text>\n";
  ly += 32;
  for (const BenchRow* row : unavailable) {
    svg << "<text x=\"" << lx << "\" y=\"" << ly << "\" font-size=\"11\">" << escape(row->variant)
        << ": unavailable</text>\n";
    for (const std::string& line : wrap(row->note, 36)) {
      ly += 12;
      svg << "<text x=\"" << lx << "\" y=\"" << ly << "\" font-size=\"9\" fill=\"#444\">" << escape(line) << "</text>\n";
    }
    ly += 20;
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace texel::app
