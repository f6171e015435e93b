#include "markers.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace scara_planner_ros {

namespace {

visualization_msgs::Marker base(const std::string& ns, int id, int type, const std::string& frame_id,
                                const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.a = 1.0;
  return m;
}

geometry_msgs::Point point(const sp::Point2& p, double z) {
  geometry_msgs::Point g;
  g.x = p.x();
  g.y = p.y();
  g.z = z;
  return g;
}

/// Triangles of a simple polygon (ear clipping; either orientation), as index triples.
std::vector<std::array<std::size_t, 3>> triangulate(const sp::Point2* v, std::size_t n) {
  std::vector<std::array<std::size_t, 3>> out;
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  const double orient = sp::polygon::doubleArea(v, n) > 0.0 ? 1.0 : -1.0;
  auto cross = [](const sp::Point2& a, const sp::Point2& b, const sp::Point2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  while (idx.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < idx.size() && !clipped; ++k) {
      const std::size_t ia = idx[(k + idx.size() - 1) % idx.size()], ib = idx[k], ic = idx[(k + 1) % idx.size()];
      if (orient * cross(v[ia], v[ib], v[ic]) <= 0.0) continue;  // reflex or flat corner
      bool empty = true;
      for (std::size_t j : idx) {
        if (j == ia || j == ib || j == ic) continue;
        if (orient * cross(v[ia], v[ib], v[j]) >= 0.0 && orient * cross(v[ib], v[ic], v[j]) >= 0.0 &&
            orient * cross(v[ic], v[ia], v[j]) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) break;  // only for a polygon validation would have refused
  }
  if (idx.size() == 3) out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

}  // namespace

visualization_msgs::MarkerArray makeMarkers(const SceneView& scene, const MarkerStyle& style,
                                            const std::string& frame_id, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear = base("", 0, visualization_msgs::Marker::CUBE, frame_id, stamp);
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);

  if (scene.obstacles) {
    const std::size_t n = std::min(scene.obstacles->size(), style.max_obstacle_markers);
    for (std::size_t i = 0; i < n; ++i) {
      const sp::Shape& shape = (*scene.obstacles)[i];
      const double height = std::isfinite(shape.height) ? shape.height : style.obstacle_height;
      if (shape.keepIn()) {
        auto m = base("keep_in", static_cast<int>(i), visualization_msgs::Marker::LINE_STRIP, frame_id, stamp);
        m.scale.x = 0.01;
        for (std::size_t k = 0; k <= shape.vertex_count; ++k)
          m.points.push_back(point(shape.vertices[k % shape.vertex_count], 0.005));
        m.color.r = 0.95f;
        m.color.g = 0.75f;
        m.color.b = 0.1f;
        out.markers.push_back(m);
        continue;
      }
      if (shape.isPolygon()) {
        // A prism: the walls and the top, as one triangle list.
        auto m = base("obstacles", static_cast<int>(i), visualization_msgs::Marker::TRIANGLE_LIST, frame_id, stamp);
        const sp::Point2* v = shape.vertices.data();
        const std::size_t nv = shape.vertex_count;
        for (std::size_t k = 0; k < nv; ++k) {
          const sp::Point2& a = v[k];
          const sp::Point2& b = v[(k + 1) % nv];
          for (const geometry_msgs::Point& p : {point(a, 0.0), point(b, 0.0), point(b, height), point(a, 0.0),
                                                point(b, height), point(a, height)})
            m.points.push_back(p);
        }
        for (const auto& t : triangulate(v, nv))
          for (std::size_t k : t) m.points.push_back(point(v[k], height));
        m.color.r = 0.85f;
        m.color.g = 0.25f;
        m.color.b = 0.2f;
        m.color.a = 0.8f;
        out.markers.push_back(m);
        continue;
      }
      const sp::CircleObstacle& c = shape.circle;
      auto m = base("obstacles", static_cast<int>(i), visualization_msgs::Marker::CYLINDER, frame_id, stamp);
      m.pose.position.x = c.x;
      m.pose.position.y = c.y;
      m.pose.position.z = 0.5 * height;
      // RViz does not draw a zero-size cylinder; a point obstacle still shows as a thin post.
      m.scale.x = m.scale.y = std::max(2.0 * c.radius, 0.005);
      m.scale.z = height;
      m.color.r = 0.85f;
      m.color.g = 0.25f;
      m.color.b = 0.2f;
      m.color.a = 0.8f;
      out.markers.push_back(m);
    }
  }

  if (!scene.trajectory || !scene.robot || scene.trajectory->knots().empty()) return out;
  const sp::Trajectory<>& traj = *scene.trajectory;
  const sp::Robot& robot = *scene.robot;

  // The arm at evenly timed poses, fading from the start to the goal.
  const int poses = std::max(2, style.arm_poses);
  auto arm = base("arm_poses", 0, visualization_msgs::Marker::LINE_LIST, frame_id, stamp);
  arm.scale.x = style.link_width;
  for (int k = 0; k < poses; ++k) {
    const double t = traj.duration() * k / (poses - 1);
    const sp::ArmPose pose = sp::forwardKinematics(robot, traj.evaluate(t).q);
    std_msgs::ColorRGBA colour;
    const float f = static_cast<float>(k) / static_cast<float>(poses - 1);
    colour.r = 0.2f * (1.0f - f);
    colour.g = 0.45f + 0.35f * f;
    colour.b = 0.9f * (1.0f - f) + 0.2f * f;
    colour.a = 0.35f + 0.5f * f;
    const sp::Point2 o = sp::Point2::Zero();
    for (const auto& seg : {std::make_pair(o, pose.elbow), std::make_pair(pose.elbow, pose.tip)}) {
      arm.points.push_back(point(seg.first, style.arm_z));
      arm.points.push_back(point(seg.second, style.arm_z));
      arm.colors.push_back(colour);
      arm.colors.push_back(colour);
    }
  }
  out.markers.push_back(arm);

  // The tool-tip trace, sampled densely enough that the drawn polyline follows the arc.
  auto trace = base("tool_trace", 0, visualization_msgs::Marker::LINE_STRIP, frame_id, stamp);
  trace.scale.x = 0.5 * style.link_width;
  trace.color.r = 1.0f;
  trace.color.g = 0.75f;
  trace.color.b = 0.0f;
  const int trace_samples = 400;
  for (int k = 0; k <= trace_samples; ++k) {
    const double t = traj.duration() * k / trace_samples;
    trace.points.push_back(point(sp::forwardKinematics(robot, traj.evaluate(t).q).tip, style.arm_z));
  }
  out.markers.push_back(trace);

  // The joint-space path over the C-space grid drawing.
  if (scene.grid) {
    auto path = base("cspace_path", 0, visualization_msgs::Marker::LINE_STRIP, frame_id, stamp);
    path.scale.x = 0.4 * style.cspace.cellSize(*scene.grid);
    path.color.r = 0.1f;
    path.color.g = 0.8f;
    path.color.b = 0.2f;
    // The blended path (lines and arcs) the trajectory follows: piece ends, arcs subdivided.
    const sp::BlendedPath<>& bp = traj.path();
    path.points.push_back(point(style.cspace.toDisplay(*scene.grid, bp.start()), 0.01));
    for (std::size_t i = 0; i < bp.size(); ++i) {
      const sp::PathPiece& piece = bp[i];
      const int n = piece.kind == sp::PieceKind::kArc ? 16 : 1;
      for (int k = 1; k <= n; ++k)
        path.points.push_back(
            point(style.cspace.toDisplay(*scene.grid, piece.position(piece.length * k / n)), 0.01));
    }
    out.markers.push_back(path);
  }
  return out;
}

}  // namespace scara_planner_ros
