#include "dmsnav/nav/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dmsnav::nav {

Polygon footprintFromRadius(double radius) {
  // nav2_costmap_2d::makeFootprintFromRadius: 16 points, the first at angle 0.
  constexpr int kPoints = 16;
  Polygon out;
  for (int i = 0; i < kPoints; ++i) {
    const double angle = i * 2.0 * kPi / kPoints;
    out.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return out;
}

Polygon padFootprint(const Polygon& footprint, double padding) {
  auto sign0 = [](double v) { return v < 0.0 ? -1.0 : (v > 0.0 ? 1.0 : 0.0); };
  Polygon out = footprint;
  for (auto& p : out) {
    p.x += sign0(p.x) * padding;
    p.y += sign0(p.y) * padding;
  }
  return out;
}

std::optional<Polygon> parseFootprint(const std::string& text) {
  std::string cleaned;
  for (char c : text) cleaned += (c == '[' || c == ']' || c == ',') ? ' ' : c;
  std::istringstream in(cleaned);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      const double v = std::stod(token, &used);
      if (used != token.size() || !std::isfinite(v)) return std::nullopt;
      values.push_back(v);
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (values.size() < 6 || values.size() % 2 != 0) return std::nullopt;
  Polygon out;
  for (std::size_t i = 0; i < values.size(); i += 2) out.push_back({values[i], values[i + 1]});
  return out;
}

uint8_t footprintCost(const Costmap2D& costmap, const Polygon& footprint, const Pose2D& pose) {
  const Polygon world = transformPolygon(footprint, pose);
  std::vector<Cell> cells;
  for (const auto& p : world) {
    const auto c = costmap.worldToMap(p);
    if (!c) return msg::kLethalObstacle;
    cells.push_back(*c);
  }
  uint8_t worst = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    forEachLineCell(cells[i], cells[(i + 1) % cells.size()],
                    [&](int x, int y) { worst = std::max(worst, costmap.cost(x, y)); });
    if (worst == msg::kLethalObstacle) return worst;
  }
  return worst;
}

}  // namespace dmsnav::nav
