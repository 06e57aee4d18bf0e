#include "dmsnav/core/geometry.hpp"

#include <algorithm>
#include <limits>

namespace dmsnav {

double normalizeAngle(double angle) {
  if (angle >= -kPi && angle < kPi) return angle;
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  a -= kPi;
  // fmod can land exactly on +pi through rounding; keep the half-open interval.
  return a >= kPi ? a - 2.0 * kPi : a;
}

Vec2 Vec2::normalized() const {
  const double n = norm();
  return n > 0.0 ? Vec2{x / n, y / n} : Vec2{};
}

Vec2 Vec2::rotated(double angle) const {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * x - s * y, s * x + c * y};
}

Pose2D Pose2D::compose(const Pose2D& other) const {
  const Vec2 p = transformPoint(other.position());
  return {p.x, p.y, normalizeAngle(theta + other.theta)};
}

Pose2D Pose2D::inverse() const {
  const Vec2 p = (-position()).rotated(-theta);
  return {p.x, p.y, normalizeAngle(-theta)};
}

Vec2 Pose2D::transformPoint(Vec2 local) const { return position() + local.rotated(theta); }

Vec2 Pose2D::inverseTransformPoint(Vec2 global) const {
  return (global - position()).rotated(-theta);
}

Polygon rectangleFootprint(double length_x, double width_y) {
  const double hx = length_x / 2.0;
  const double hy = width_y / 2.0;
  return {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
}

Polygon transformPolygon(const Polygon& polygon, const Pose2D& pose) {
  Polygon out;
  out.reserve(polygon.size());
  for (const Vec2& v : polygon) out.push_back(pose.transformPoint(v));
  return out;
}

bool pointInPolygon(Vec2 point, const Polygon& polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y > point.y) != (b.y > point.y) &&
        point.x < (b.x - a.x) * (point.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

double pointSegmentDistance(Vec2 point, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (point - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(point, a + ab * t);
}

double pointPolygonDistance(Vec2 point, const Polygon& polygon) {
  if (polygon.empty()) return std::numeric_limits<double>::infinity();
  if (polygon.size() >= 3 && pointInPolygon(point, polygon)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    best =
        std::min(best, pointSegmentDistance(point, polygon[i], polygon[(i + 1) % polygon.size()]));
  }
  return best;
}

bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const auto orient = [](Vec2 p, Vec2 q, Vec2 r) { return (q - p).cross(r - p); };
  const auto on_segment = [](Vec2 p, Vec2 q, Vec2 r) {
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  const double d1 = orient(c, d, a);
  const double d2 = orient(c, d, b);
  const double d3 = orient(a, b, c);
  const double d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

std::optional<double> raySegmentIntersection(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double denom = dir.cross(e);
  if (denom == 0.0) return std::nullopt;  // parallel: a grazing ray does not count as a hit
  const Vec2 w = a - origin;
  const double t = w.cross(e) / denom;
  const double u = w.cross(dir) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::optional<double> rayCircleIntersection(Vec2 origin, Vec2 dir, Vec2 center, double radius) {
  const Vec2 m = origin - center;
  const double c = m.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double b = m.dot(dir);
  if (b > 0.0) return std::nullopt;
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  return -b - std::sqrt(disc);
}

double circumscribedRadius(const Polygon& footprint) {
  double r = 0.0;
  for (const Vec2& v : footprint) r = std::max(r, v.norm());
  return r;
}

double inscribedRadius(const Polygon& footprint) {
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    r = std::min(r, pointSegmentDistance({}, footprint[i], footprint[(i + 1) % footprint.size()]));
  }
  return footprint.empty() ? 0.0 : r;
}

double polygonDistance(const Polygon& a, const Polygon& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (segmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return 0.0;
    }
  }
  if (b.size() >= 3 && pointInPolygon(a[0], b)) return 0.0;
  if (a.size() >= 3 && pointInPolygon(b[0], a)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& p : a) best = std::min(best, pointPolygonDistance(p, b));
  for (const Vec2& p : b) best = std::min(best, pointPolygonDistance(p, a));
  return best;
}

Quaternion quaternionFromRpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

RollPitchYaw rpyFromQuaternion(const Quaternion& q) {
  RollPitchYaw out;
  out.roll = std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
  const double sinp = std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0);
  out.pitch = std::asin(sinp);
  out.yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  return out;
}

}  // namespace dmsnav
