// Random polygon scenes for the polygon property and fuzz-style tests: each shape is produced
// twice, as the core's Shape and as the independent reference's RefPolygon / RefCircle, from
// the same numbers (a box's corners are computed here, not taken from Shape::makeBox).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "property/property_support.hpp"

namespace scara_property {

struct SceneShape {
  /// c convex, s star, l L-shaped, b box, o circle, k fence; boundary cases (special()):
  /// v vertex on a link, e enclosing the base, g 64 vertices, t tiny box (a box along a link is b)
  char kind;
  sp::Shape core;
  ref::RefPolygon poly;  ///< unused for circles
  ref::RefCircle circle{0, 0, 0};
};

struct PolygonScene {
  std::vector<SceneShape> shapes;
  std::vector<sp::Shape> coreShapes() const {
    std::vector<sp::Shape> out;
    for (const SceneShape& s : shapes) out.push_back(s.core);
    return out;
  }
  ref::RefWorld world() const {
    ref::RefWorld w;
    for (const SceneShape& s : shapes) {
      if (s.kind == 'o') w.circles.push_back(s.circle);
      else w.polygons.push_back(s.poly);
    }
    return w;
  }
  std::string kinds() const {
    std::string k;
    for (const SceneShape& s : shapes) k += s.kind;
    return k;
  }
  /// The scene in the scenario format's keys (metres), for failure messages.
  std::string describe() const {
    std::ostringstream o;
    o.precision(17);
    for (const SceneShape& s : shapes) {
      if (s.kind == 'o') {
        o << "  - {x: " << s.circle.x << ", y: " << s.circle.y << ", radius: " << s.circle.r << "}\n";
        continue;
      }
      o << (s.kind == 'k' ? "  keep_in: [" : "  - polygon: [");
      for (std::size_t i = 0; i < s.poly.vertices.size(); ++i)
        o << (i ? ", " : "") << "[" << s.poly.vertices[i][0] << ", " << s.poly.vertices[i][1] << "]";
      o << "]  # " << s.kind << "\n";
    }
    return o.str();
  }
};

class ShapeGen {
 public:
  explicit ShapeGen(std::uint64_t seed) : rng_(seed) {}
  double u(double a = 0.0, double b = 1.0) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int i(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool p(double prob) { return u() < prob; }

  /// n increasing angles over one turn, each gap at least a fifth of the mean.
  std::vector<double> angles(int n) {
    std::vector<double> gaps(static_cast<std::size_t>(n));
    double sum = 0.0;
    for (double& g : gaps) sum += (g = u(0.2, 1.0));
    std::vector<double> a;
    double acc = u(0.0, sp::kTwoPi);
    for (double g : gaps) {
      a.push_back(acc);
      acc += sp::kTwoPi * g / sum;
    }
    return a;
  }

  static SceneShape fromVertices(char kind, std::vector<std::array<double, 2>> v, bool reverse) {
    if (reverse) std::reverse(v.begin(), v.end());
    SceneShape s;
    s.kind = kind;
    s.poly.vertices = v;
    s.poly.keep_in = kind == 'k';
    std::vector<sp::Point2> pts;
    for (const auto& p : v) pts.emplace_back(p[0], p[1]);
    s.core = kind == 'k' ? sp::Shape::makeKeepIn(pts.data(), pts.size()) : sp::Shape::makePolygon(pts.data(), pts.size());
    return s;
  }

  /// Convex: points on an ellipse at increasing angles, turned by yaw.
  SceneShape convex(double cx, double cy, double size) {
    const int n = i(3, 10);
    const double ax = size * u(0.5, 1.0), ay = size * u(0.5, 1.0), yaw = u(0.0, sp::kTwoPi);
    std::vector<std::array<double, 2>> v;
    for (double a : angles(n)) {
      const double x = ax * std::cos(a), y = ay * std::sin(a);
      v.push_back({cx + std::cos(yaw) * x - std::sin(yaw) * y, cy + std::sin(yaw) * x + std::cos(yaw) * y});
    }
    return fromVertices('c', v, p(0.5));
  }
  /// Star-shaped about its centre, radii in [0.35, 1] size (non-convex in general).
  SceneShape star(double cx, double cy, double size, char kind = 's') {
    const int n = i(5, 14);
    std::vector<std::array<double, 2>> v;
    for (double a : angles(n)) {
      const double r = size * u(0.35, 1.0);
      v.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return fromVertices(kind, v, p(0.5));
  }
  /// An L: a w x h rectangle without its upper-right (w - t) x (h - t) corner, turned by yaw
  /// about (cx, cy) (its corner), the reflex vertex at (t, t).
  SceneShape lShape(double cx, double cy, double w, double h, char kind = 'l') {
    const double t = std::min(w, h) * u(0.25, 0.7), yaw = u(0.0, sp::kTwoPi);
    const double loc[6][2] = {{0, 0}, {w, 0}, {w, t}, {t, t}, {t, h}, {0, h}};
    std::vector<std::array<double, 2>> v;
    for (const auto& q : loc)
      v.push_back({cx + std::cos(yaw) * q[0] - std::sin(yaw) * q[1], cy + std::sin(yaw) * q[0] + std::cos(yaw) * q[1]});
    return fromVertices(kind, v, p(0.5));
  }
  /// A box: the core's from makeBox, the reference's corners computed here as centre +- half
  /// width along (cos, sin) +- half height along (-sin, cos).
  SceneShape box(double cx, double cy, double w, double h, double yaw_deg) {
    const double yaw = yaw_deg * sp::kPi / 180.0;
    const double ux = std::cos(yaw), uy = std::sin(yaw);
    SceneShape s;
    s.kind = 'b';
    const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k)
      s.poly.vertices.push_back({cx + sx[k] * 0.5 * w * ux - sy[k] * 0.5 * h * uy, cy + sx[k] * 0.5 * w * uy + sy[k] * 0.5 * h * ux});
    s.core = sp::Shape::makeBox(cx, cy, w, h, yaw);
    return s;
  }
  static SceneShape circle(double x, double y, double r) {
    SceneShape s;
    s.kind = 'o';
    s.circle = ref::RefCircle{x, y, r};
    s.core = sp::Shape::makeCircle(x, y, r);
    return s;
  }

  /// A random obstacle near the arm (reach = l1 + l2).
  SceneShape obstacle(double reach) {
    const double d = u(0.1, 1.1) * reach, a = u(0.0, sp::kTwoPi);
    const double cx = d * std::cos(a), cy = d * std::sin(a), size = u(0.03, 0.25) * reach;
    const double x = u();
    if (x < 0.22) return convex(cx, cy, size);
    if (x < 0.44) return star(cx, cy, size);
    if (x < 0.62) return lShape(cx, cy, size * u(0.8, 2.0), size * u(0.8, 2.0));
    if (x < 0.88) return box(cx, cy, size * u(0.2, 2.5), size * u(0.2, 1.5), u(-180.0, 180.0));
    return circle(cx, cy, size * u(0.2, 0.8));
  }
  /// Boundary cases: a box lying along a link at a random configuration, its edge exactly
  /// radius + clearance from the axis (touching there); a polygon with a vertex on a link's
  /// axis (zero inflation: touching); a polygon enclosing the base; a 64-vertex star; a tiny
  /// box.
  SceneShape special(const sp::Robot& r, double clearance) {
    const double reach = r.reach();
    const sp::JointVector q(u(r.limits[0].lower, r.limits[0].upper), u(r.limits[1].lower, r.limits[1].upper));
    const sp::ArmPose pose = sp::forwardKinematics(r, q);
    const int link = i(0, 1);
    const sp::Point2 a = link == 0 ? sp::Point2::Zero() : pose.elbow;
    const sp::Point2 b = link == 0 ? pose.elbow : pose.tip;
    const sp::Point2 dir = (b - a).normalized();
    const sp::Point2 normal = (p(0.5) ? 1.0 : -1.0) * sp::Point2(-dir.y(), dir.x());
    const sp::Point2 foot = a + u(0.2, 0.8) * (b - a);
    const double x = u();
    if (x < 0.35) {  // box along the link
      const double w = u(0.02, 0.3) * reach, h = u(0.02, 0.2) * reach;
      const sp::Point2 c = foot + (r.link_radius[link] + clearance + 0.5 * h) * normal;
      return box(c.x(), c.y(), w, h, std::atan2(dir.y(), dir.x()) * 180.0 / sp::kPi);
    }
    if (x < 0.6) {  // a vertex on the axis, the rest on one side
      const double size = u(0.03, 0.15) * reach;
      const sp::Point2 c1 = foot + size * normal + 0.5 * size * dir, c2 = foot + size * normal - 0.5 * size * dir;
      return fromVertices('v', {{foot.x(), foot.y()}, {c1.x(), c1.y()}, {c2.x(), c2.y()}}, p(0.5));
    }
    if (x < 0.75) {  // enclosing the base
      SceneShape s = star(u(-0.02, 0.02) * reach, u(-0.02, 0.02) * reach, u(0.1, 0.4) * reach, 'e');
      return s;
    }
    if (x < 0.9) {  // 64 vertices
      std::vector<std::array<double, 2>> v;
      const double d = u(0.3, 1.0) * reach, ang = u(0.0, sp::kTwoPi), size = u(0.05, 0.3) * reach;
      for (double t : angles(64)) {
        const double rr = size * u(0.6, 1.0);
        v.push_back({d * std::cos(ang) + rr * std::cos(t), d * std::sin(ang) + rr * std::sin(t)});
      }
      return fromVertices('g', v, p(0.5));
    }
    const sp::Point2 c = foot + u(-0.01, 0.01) * reach * normal;  // tiny, near the axis
    SceneShape s = box(c.x(), c.y(), u(1e-4, 1e-3) * reach, u(1e-4, 1e-3) * reach, u(-180.0, 180.0));
    s.kind = 't';
    return s;
  }

  /// A fence about the base: a rectangle, a star or an L, usually holding the base (0, 0).
  SceneShape fence(double reach) {
    const double x = u();
    const double off = p(0.85) ? 0.2 : 0.8;
    const double ox = u(-off, off) * reach, oy = u(-off, off) * reach;
    if (x < 0.45) {
      const double w = u(0.9, 2.4) * reach, h = u(0.9, 2.4) * reach, yaw = u(0.0, sp::kTwoPi);
      std::vector<std::array<double, 2>> v;
      const double loc[4][2] = {{-0.5 * w, -0.5 * h}, {0.5 * w, -0.5 * h}, {0.5 * w, 0.5 * h}, {-0.5 * w, 0.5 * h}};
      for (const auto& q : loc)
        v.push_back({ox + std::cos(yaw) * q[0] - std::sin(yaw) * q[1], oy + std::sin(yaw) * q[0] + std::cos(yaw) * q[1]});
      return fromVertices('k', v, p(0.5));
    }
    if (x < 0.8) {
      SceneShape s = star(ox, oy, u(0.7, 1.3) * reach, 'k');
      return s;
    }
    // An L with its reflex corner near the base's side.
    const double w = u(1.2, 2.2) * reach, h = u(1.2, 2.2) * reach;
    return lShape(ox - 0.4 * w, oy - 0.4 * h, w, h, 'k');
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace scara_property
