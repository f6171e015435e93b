#include "markers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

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

std::vector<visualization_msgs::Marker> obstacleMarkers(const std::vector<sp::Shape>& obstacles,
                                                        const MarkerStyle& style, const std::string& frame_id,
                                                        const ros::Time& stamp) {
  // The ones nearest to the base (those the arm can meet) first, when not all are drawn; the
  // fence (unbounded) counts as nearest.
  std::vector<double> near(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    bool bounded = true;
    const sp::CircleObstacle c = sp::boundingCircle(obstacles[i], &bounded);
    near[i] = bounded ? std::hypot(c.x, c.y) - c.radius : -1.0;
  }
  std::vector<std::size_t> order(obstacles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const std::size_t n = std::min(obstacles.size(), style.max_obstacle_markers);
  auto nearer = [&near](std::size_t a, std::size_t b) { return near[a] < near[b] || (near[a] == near[b] && a < b); };
  if (n < order.size()) {
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(), nearer);
    order.resize(n);
    std::sort(order.begin(), order.end());
  }
  std::vector<visualization_msgs::Marker> out;
  out.reserve(n + 1);
  for (std::size_t i : order) {
    const sp::Shape& shape = obstacles[i];
    const double height = std::isfinite(shape.height) ? shape.height : style.obstacle_height;
    if (shape.keepIn()) {
      auto m = base("keep_in", static_cast<int>(i), visualization_msgs::Marker::LINE_STRIP, frame_id, stamp);
      m.scale.x = 0.01;
      for (std::size_t k = 0; k <= shape.vertex_count; ++k)
        m.points.push_back(point(shape.vertices[k % shape.vertex_count], 0.005));
      m.color.r = 0.95f;
      m.color.g = 0.75f;
      m.color.b = 0.1f;
      out.push_back(m);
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
      out.push_back(m);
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
    out.push_back(m);
  }
  if (n < obstacles.size()) {
    auto text = base("obstacles_not_drawn", 0, visualization_msgs::Marker::TEXT_VIEW_FACING, frame_id, stamp);
    text.pose.position.z = style.obstacle_height + 0.1;
    text.scale.x = text.scale.y = text.scale.z = 0.05;
    text.text = std::to_string(obstacles.size() - n) + " of " + std::to_string(obstacles.size()) +
                " obstacles not drawn (max_obstacle_markers " + std::to_string(style.max_obstacle_markers) + ")";
    out.push_back(text);
  }
  return out;
}

visualization_msgs::MarkerArray makeMarkers(const SceneView& scene, const MarkerStyle& style,
                                            const std::string& frame_id, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear = base("", 0, visualization_msgs::Marker::CUBE, frame_id, stamp);
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);

  if (scene.obstacle_markers) {
    out.markers.insert(out.markers.end(), scene.obstacle_markers->begin(), scene.obstacle_markers->end());
    for (std::size_t i = 1; i < out.markers.size(); ++i) out.markers[i].header.stamp = stamp;
  } else if (scene.obstacles) {
    const auto obstacles = obstacleMarkers(*scene.obstacles, style, frame_id, stamp);
    out.markers.insert(out.markers.end(), obstacles.begin(), obstacles.end());
  }

  const bool three_axis = scene.motion && scene.axis;
  if (!scene.robot) return out;
  if (!three_axis && (!scene.trajectory || scene.trajectory->knots().empty())) return out;
  if (three_axis && scene.motion->xy.points().size() == 0) return out;
  const sp::Robot& robot = *scene.robot;
  // The motion as functions of time: joints, and the height of the tool's lowest point.
  const double duration = three_axis ? scene.motion->duration() : scene.trajectory->duration();
  auto q_at = [&](double t) {
    return three_axis ? sp::evaluate(*scene.motion, t).joints.q : scene.trajectory->evaluate(t).q;
  };
  auto z_at = [&](double t) { return three_axis ? sp::evaluate(*scene.motion, t).z.x : style.arm_z; };

  // The arm at evenly timed poses, fading from the start to the goal.
  const int poses = std::max(2, style.arm_poses);
  auto arm = base("arm_poses", 0, visualization_msgs::Marker::LINE_LIST, frame_id, stamp);
  arm.scale.x = style.link_width;
  for (int k = 0; k < poses; ++k) {
    const double t = duration * k / (poses - 1);
    const sp::ArmPose pose = sp::forwardKinematics(robot, q_at(t));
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
    if (three_axis) {
      // The tool: a vertical cylinder on the tip axis from its lowest point up to the arm.
      const double z = z_at(t), top = scene.axis->arm_bottom_z;
      auto tool = base("tool", k, visualization_msgs::Marker::CYLINDER, frame_id, stamp);
      tool.pose.position.x = pose.tip.x();
      tool.pose.position.y = pose.tip.y();
      tool.pose.position.z = 0.5 * (z + top);
      tool.scale.x = tool.scale.y = std::max(2.0 * scene.axis->tool_radius, 0.005);  // a zero radius still shows
      tool.scale.z = std::max(top - z, 0.001);
      tool.color = colour;
      out.markers.push_back(tool);
    }
  }
  out.markers.push_back(arm);

  // The tool-tip trace (at the tool's lowest point for a three-axis plan), sampled densely
  // enough that the drawn polyline follows the arcs.
  auto trace = base("tool_trace", 0, visualization_msgs::Marker::LINE_STRIP, frame_id, stamp);
  trace.scale.x = 0.5 * style.link_width;
  trace.color.r = 1.0f;
  trace.color.g = 0.75f;
  trace.color.b = 0.0f;
  const int trace_samples = 400;
  for (int k = 0; k <= trace_samples; ++k) {
    const double t = duration * k / trace_samples;
    trace.points.push_back(point(sp::forwardKinematics(robot, q_at(t)).tip, z_at(t)));
  }
  out.markers.push_back(trace);

  // The joint-space path over the C-space grid drawing.
  if (scene.grid) {
    auto path = base("cspace_path", 0, visualization_msgs::Marker::LINE_STRIP, frame_id, stamp);
    path.scale.x = 0.4 * style.cspace.cellSize(*scene.grid);
    path.color.r = 0.1f;
    path.color.g = 0.8f;
    path.color.b = 0.2f;
    auto add = [&](const sp::JointVector& q) { path.points.push_back(point(style.cspace.toDisplay(*scene.grid, q), 0.01)); };
    if (three_axis) {
      // The route's vertices (the short blends between them are not drawn).
      const auto& v = scene.motion->xy.points();
      for (std::size_t i = 0; i < v.size(); ++i) add(v[i]);
    } else {
      // The blended path (lines and arcs) the trajectory follows: piece ends, arcs subdivided.
      const sp::BlendedPath<>& bp = scene.trajectory->path();
      add(bp.start());
      for (std::size_t i = 0; i < bp.size(); ++i) {
        const sp::PathPiece& piece = bp[i];
        const int n = piece.kind == sp::PieceKind::kArc ? 16 : 1;
        for (int k = 1; k <= n; ++k) add(piece.position(piece.length * k / n));
      }
    }
    out.markers.push_back(path);
  }
  return out;
}

}  // namespace scara_planner_ros
