// Hand-written SVG plots (no scripts, no external resources: any browser or image viewer shows
// them, and GitHub renders them inside report.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "dmsnav/eval/report.hpp"

namespace dmsnav::eval {
namespace {

constexpr double kPanelWidth = 330.0;
constexpr double kPanelHeight = 220.0;
constexpr double kLeft = 60.0;
constexpr double kTop = 40.0;
constexpr double kGap = 90.0;
constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

struct Point {
  double x{0.0};
  const CellSummary* cell{nullptr};
};

struct Series {
  std::string system{};
  std::vector<Point> points{};
};

struct PlotGroup {
  std::string base_name{};
  std::string path{};
  std::vector<Series> series{};
  std::vector<double> xs{};
};

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

std::string num(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

std::string escapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string fileSafe(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-';
    if (keep)
      out += c;
    else if (out.empty() || out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

std::vector<PlotGroup> collectGroups(const CampaignSummary& summary) {
  std::map<std::size_t, PlotGroup> groups;
  std::vector<std::size_t> order;
  for (const CellSummary& cell : summary.cells) {
    if (cell.cell.vary_paths.size() != 1 || cell.episodes == 0) continue;
    const std::optional<double> x = number(cell.cell.vary_labels[0]);
    if (!x) continue;
    auto [it, fresh] = groups.try_emplace(cell.cell.entry);
    PlotGroup& group = it->second;
    if (fresh) {
      order.push_back(cell.cell.entry);
      group.base_name = cell.cell.base_name;
      group.path = cell.cell.vary_paths[0];
    }
    auto series = std::find_if(group.series.begin(), group.series.end(),
                               [&](const Series& s) { return s.system == cell.cell.system; });
    if (series == group.series.end()) {
      group.series.push_back(Series{cell.cell.system, {}});
      series = group.series.end() - 1;
    }
    series->points.push_back(Point{*x, &cell});
    if (std::find(group.xs.begin(), group.xs.end(), *x) == group.xs.end()) group.xs.push_back(*x);
  }
  std::vector<PlotGroup> out;
  for (std::size_t entry : order) {
    PlotGroup& group = groups[entry];
    std::sort(group.xs.begin(), group.xs.end());
    for (Series& series : group.series) {
      std::sort(series.points.begin(), series.points.end(),
                [](const Point& a, const Point& b) { return a.x < b.x; });
    }
    out.push_back(std::move(group));
  }
  return out;
}

struct Axes {
  double left, lo, hi;
  double px(double x) const {
    return hi > lo ? left + 20.0 + (x - lo) / (hi - lo) * (kPanelWidth - 40.0)
                   : left + kPanelWidth / 2.0;
  }
  static double py(double rate) { return kTop + (1.0 - rate) * kPanelHeight; }
};

void drawFrame(std::ostream& svg, const Axes& axes, const PlotGroup& group,
               const std::string& title) {
  svg << "<text x=\"" << num(axes.left + kPanelWidth / 2) << "\" y=\"" << num(kTop - 12)
      << "\" text-anchor=\"middle\" font-weight=\"bold\">" << escapeXml(title) << "</text>\n";
  svg << "<rect x=\"" << num(axes.left) << "\" y=\"" << num(kTop) << "\" width=\""
      << num(kPanelWidth) << "\" height=\"" << num(kPanelHeight)
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (int tick = 0; tick <= 4; ++tick) {
    const double y = Axes::py(tick * 0.25);
    svg << "<line x1=\"" << num(axes.left) << "\" y1=\"" << num(y) << "\" x2=\""
        << num(axes.left + kPanelWidth) << "\" y2=\"" << num(y) << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << num(axes.left - 6) << "\" y=\"" << num(y + 4)
        << "\" text-anchor=\"end\">" << tick * 25 << "%</text>\n";
  }
  for (double x : group.xs) {
    char label[32];
    std::snprintf(label, sizeof label, "%g", x);
    svg << "<text x=\"" << num(axes.px(x)) << "\" y=\"" << num(kTop + kPanelHeight + 16)
        << "\" text-anchor=\"middle\">" << label << "</text>\n";
  }
  svg << "<text x=\"" << num(axes.left + kPanelWidth / 2) << "\" y=\""
      << num(kTop + kPanelHeight + 34) << "\" text-anchor=\"middle\">" << escapeXml(group.path)
      << "</text>\n";
}

void drawSeries(std::ostream& svg, const Axes& axes, const Series& series, const char* color,
                Outcome outcome, double offset) {
  std::string line;
  for (const Point& point : series.points) {
    const double x = axes.px(point.x) + offset;
    const double rate = point.cell->rate(outcome);
    const std::optional<Interval> interval = point.cell->interval(outcome);
    line += num(x) + "," + num(Axes::py(rate)) + " ";
    if (interval) {
      svg << "<line x1=\"" << num(x) << "\" y1=\"" << num(Axes::py(interval->low)) << "\" x2=\""
          << num(x) << "\" y2=\"" << num(Axes::py(interval->high)) << "\" stroke=\"" << color
          << "\" stroke-width=\"1.5\"/>\n";
      for (double bound : {interval->low, interval->high}) {
        svg << "<line x1=\"" << num(x - 4) << "\" y1=\"" << num(Axes::py(bound)) << "\" x2=\""
            << num(x + 4) << "\" y2=\"" << num(Axes::py(bound)) << "\" stroke=\"" << color
            << "\"/>\n";
      }
    }
    svg << "<circle cx=\"" << num(x) << "\" cy=\"" << num(Axes::py(rate)) << "\" r=\"3.5\" fill=\""
        << color << "\"><title>" << series.system << " " << point.cell->cell.scenario << ": "
        << point.cell->count(outcome) << "/" << point.cell->episodes << "</title></circle>\n";
  }
  svg << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"" << color
      << "\" stroke-width=\"2\"/>\n";
}

std::string renderGroup(const PlotGroup& group) {
  std::ostringstream svg;
  const double width = kLeft + 2 * kPanelWidth + kGap + 20;
  const double height = kTop + kPanelHeight + 70;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double lo = group.xs.front();
  const double hi = group.xs.back();
  const std::pair<Outcome, const char*> panels[] = {{Outcome::kSuccess, "success rate"},
                                                    {Outcome::kCollision, "collision rate"}};
  for (int p = 0; p < 2; ++p) {
    const Axes axes{kLeft + p * (kPanelWidth + kGap), lo, hi};
    drawFrame(svg, axes, group, group.base_name + ": " + panels[p].second);
    for (std::size_t s = 0; s < group.series.size(); ++s) {
      const double offset = (static_cast<double>(s) - 0.5 * (group.series.size() - 1)) * 6.0;
      drawSeries(svg, axes, group.series[s], kColors[s % 5], panels[p].first, offset);
    }
  }
  for (std::size_t s = 0; s < group.series.size(); ++s) {
    const double x = kLeft + 10 + s * 110.0;
    const double y = height - 12;
    svg << "<rect x=\"" << num(x) << "\" y=\"" << num(y - 9) << "\" width=\"14\" height=\"4\" "
        << "fill=\"" << kColors[s % 5] << "\"/><text x=\"" << num(x + 20) << "\" y=\"" << num(y)
        << "\">" << escapeXml(group.series[s].system) << "</text>\n";
  }
  svg << "<text x=\"" << num(width - 10) << "\" y=\"" << num(height - 12)
      << "\" text-anchor=\"end\" fill=\"#666\">bars: 95% Wilson interval</text>\n</svg>\n";
  return svg.str();
}

}  // namespace

std::vector<PlotFile> renderPlots(const CampaignSummary& summary) {
  std::vector<PlotFile> plots;
  for (const PlotGroup& group : collectGroups(summary)) {
    PlotFile plot;
    plot.name = "plots/" + fileSafe(group.base_name + "_" + group.path) + ".svg";
    plot.title = group.base_name + ": success and collision rate vs " + group.path;
    plot.svg = renderGroup(group);
    plots.push_back(std::move(plot));
  }
  return plots;
}

}  // namespace dmsnav::eval
