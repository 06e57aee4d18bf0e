#pragma once
/// Plane geometry: Vec2, SE(2) poses, angles, polygons and footprints. Units are metres and
/// radians; angles are normalised to [-pi, pi).

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace dmsnav {

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to [-pi, pi).
double normalizeAngle(double angle);
/// Smallest signed difference a - b, in [-pi, pi).
inline double angleDiff(double a, double b) { return normalizeAngle(a - b); }
inline constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

struct Vec2 {
  double x{0.0};
  double y{0.0};

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double k) const { return {x * k, y * k}; }
  constexpr Vec2 operator/(double k) const { return {x / k, y / k}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(double k) {
    x *= k;
    y *= k;
    return *this;
  }
  bool operator==(const Vec2&) const = default;

  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  /// z component of the 3D cross product.
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  double norm() const { return std::hypot(x, y); }
  constexpr double squaredNorm() const { return x * x + y * y; }
  /// Unit vector; the zero vector stays zero.
  Vec2 normalized() const;
  /// Rotated counter-clockwise by `angle`.
  Vec2 rotated(double angle) const;
  double angle() const { return std::atan2(y, x); }
};

inline constexpr Vec2 operator*(double k, Vec2 v) { return v * k; }
inline double distance(Vec2 a, Vec2 b) { return (a - b).norm(); }

/// A rigid transform / pose in SE(2): position and heading.
struct Pose2D {
  double x{0.0};
  double y{0.0};
  double theta{0.0};

  constexpr Vec2 position() const { return {x, y}; }
  bool operator==(const Pose2D&) const = default;

  /// this * other: `other` expressed in this frame, brought to the parent frame.
  Pose2D compose(const Pose2D& other) const;
  /// The inverse transform, so that p.compose(p.inverse()) is the identity.
  Pose2D inverse() const;
  /// A point in this frame, expressed in the parent frame.
  Vec2 transformPoint(Vec2 local) const;
  /// A parent-frame point, expressed in this frame.
  Vec2 inverseTransformPoint(Vec2 global) const;
};

/// A simple polygon as its vertices in order (either winding).
using Polygon = std::vector<Vec2>;

/// Axis-aligned rectangle footprint of length x width centred on the base: vertices
/// counter-clockwise from front-left, Nav2's footprint convention.
Polygon rectangleFootprint(double length_x, double width_y);
/// The polygon's vertices moved by `pose`.
Polygon transformPolygon(const Polygon& polygon, const Pose2D& pose);
/// Even-odd point-in-polygon test.
bool pointInPolygon(Vec2 point, const Polygon& polygon);
/// Distance from a point to the segment [a, b].
double pointSegmentDistance(Vec2 point, Vec2 a, Vec2 b);
/// Distance from a point to the polygon boundary, 0 when inside.
double pointPolygonDistance(Vec2 point, const Polygon& polygon);
/// True when segments [a, b] and [c, d] intersect (touching counts).
bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
/// Ray `origin + t*dir` (t >= 0, |dir| = 1) against segment [a, b]: the distance t, if any.
std::optional<double> raySegmentIntersection(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b);
/// Ray against a circle: the smallest t >= 0 where it enters (or 0 when origin is inside).
std::optional<double> rayCircleIntersection(Vec2 origin, Vec2 dir, Vec2 center, double radius);
/// Largest distance from the origin to a vertex (Nav2's circumscribed radius).
double circumscribedRadius(const Polygon& footprint);
/// Smallest distance from the origin to an edge (Nav2's inscribed radius).
double inscribedRadius(const Polygon& footprint);
/// Distance between two convex or simple polygons, 0 when they overlap.
double polygonDistance(const Polygon& a, const Polygon& b);

/// Unit quaternion (ROS order x, y, z, w).
struct Quaternion {
  double x{0.0};
  double y{0.0};
  double z{0.0};
  double w{1.0};
  bool operator==(const Quaternion&) const = default;
};

/// Roll (about x), pitch (about y), yaw (about z), applied as R = Rz(yaw) Ry(pitch) Rx(roll),
/// the ROS / tf2 convention.
struct RollPitchYaw {
  double roll{0.0};
  double pitch{0.0};
  double yaw{0.0};
};

Quaternion quaternionFromRpy(double roll, double pitch, double yaw);
RollPitchYaw rpyFromQuaternion(const Quaternion& q);
inline double yawFromQuaternion(const Quaternion& q) { return rpyFromQuaternion(q).yaw; }

}  // namespace dmsnav
