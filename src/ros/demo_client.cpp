// demo.launch's and workcell_demo.launch's client: publishes the obstacles given as parameters,
// then asks the planner for start -> goal (and, with ~loop, back and forth), waiting for each
// simulated motion to end. Parameters (private): obstacles [x, y, r, ...] m; polygons
// [[x0, y0, x1, y1, ...], ...] m; keep_in [x0, y0, ...] m; start_deg, goal_deg [q1, q2]; loop;
// pause s. Circles alone go out on `obstacles`; with polygons or keep_in, everything goes out as
// one Workcell on `workcell`. All coordinates are in the planner's base frame.
#include <ros/ros.h>
#include <scara_planner/CircleObstacles.h>
#include <scara_planner/Plan.h>
#include <scara_planner/Workcell.h>

#include <cmath>
#include <string>
#include <vector>

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::vector<double> toRad(const std::vector<double>& deg) {
  std::vector<double> r;
  for (double d : deg) r.push_back(d * kDegToRad);
  return r;
}

/// The number in v (an int or a double); false for anything else.
bool toDouble(const XmlRpc::XmlRpcValue& v, double* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    *out = static_cast<double>(v);
    return true;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    *out = static_cast<int>(v);
    return true;
  }
  return false;
}

/// A flat list [x0, y0, x1, y1, ...] of at least 3 vertices as points; false (with why) for
/// anything else: not a list, a non-number, an odd length, fewer than 3 vertices.
bool toVertices(const XmlRpc::XmlRpcValue& v, std::vector<geometry_msgs::Point>* out, std::string* why) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    *why = "is not a list [x0, y0, x1, y1, ...]";
    return false;
  }
  std::vector<double> flat(static_cast<std::size_t>(v.size()));
  for (int i = 0; i < v.size(); ++i)
    if (!toDouble(v[i], &flat[static_cast<std::size_t>(i)])) {
      *why = "has a value that is not a number at index " + std::to_string(i);
      return false;
    }
  if (flat.size() % 2 != 0 || flat.size() < 6) {
    *why = "has " + std::to_string(flat.size()) + " values; it needs x, y pairs of at least 3 vertices";
    return false;
  }
  out->clear();
  for (std::size_t i = 0; i < flat.size(); i += 2) {
    geometry_msgs::Point p;
    p.x = flat[i];
    p.y = flat[i + 1];
    out->push_back(p);
  }
  return true;
}

/// Reads the optional ~polygons and ~keep_in into w; false (logged with ROS_FATAL) for a bad shape.
bool readWorkcellShapes(const ros::NodeHandle& pnh, scara_planner::Workcell* w) {
  XmlRpc::XmlRpcValue v;
  std::string why;
  if (pnh.getParam("polygons", v)) {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) {
      ROS_FATAL("demo_client: ~polygons must be a list of polygons, each [x0, y0, x1, y1, ...]");
      return false;
    }
    for (int i = 0; i < v.size(); ++i) {
      scara_planner::PolygonObstacle p;
      if (!toVertices(v[i], &p.vertices, &why)) {
        ROS_FATAL_STREAM("demo_client: ~polygons[" << i << "] " << why);
        return false;
      }
      w->polygons.push_back(p);
    }
  }
  if (pnh.getParam("keep_in", v) && !toVertices(v, &w->keep_in, &why)) {
    ROS_FATAL_STREAM("demo_client: ~keep_in " << why);
    return false;
  }
  return true;
}
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "reference_demo");
  ros::NodeHandle nh, pnh("~");
  std::vector<double> flat, start_deg{-117.0, -117.0}, goal_deg{117.0, 117.0};
  // A parameter that is set but cannot be read as a list of numbers is an error, not a default.
  auto readList = [&pnh](const char* name, std::vector<double>* dest) {
    if (!pnh.hasParam(name) || pnh.getParam(name, *dest)) return true;
    ROS_FATAL_STREAM("demo_client: ~" << name << " must be a list of numbers");
    return false;
  };
  if (!readList("obstacles", &flat) || !readList("start_deg", &start_deg) || !readList("goal_deg", &goal_deg))
    return 1;
  const bool loop = pnh.param("loop", true);
  const double pause = pnh.param("pause", 1.0);
  if (flat.size() % 3 != 0 || start_deg.size() != 2 || goal_deg.size() != 2) {
    ROS_FATAL("demo_client: obstacles must be x, y, r triples; start_deg and goal_deg 2 numbers");
    return 1;
  }

  scara_planner::Workcell cell;
  if (!readWorkcellShapes(pnh, &cell)) return 1;
  cell.header.stamp = ros::Time::now();
  cell.header.frame_id = "";  // the planner's base frame
  for (std::size_t i = 0; i < flat.size(); i += 3) {
    scara_planner::Circle c;
    c.x = flat[i];
    c.y = flat[i + 1];
    c.radius = flat[i + 2];
    cell.circles.push_back(c);
  }
  // Circles alone keep the circles-only topic; anything else needs the whole workcell message.
  ros::Publisher pub;
  if (cell.polygons.empty() && cell.keep_in.empty()) {
    scara_planner::CircleObstacles obstacles;
    obstacles.header = cell.header;
    obstacles.circles = cell.circles;
    pub = nh.advertise<scara_planner::CircleObstacles>("obstacles", 1, true);
    pub.publish(obstacles);
  } else {
    pub = nh.advertise<scara_planner::Workcell>("workcell", 1, true);
    pub.publish(cell);
    ROS_INFO_STREAM("demo_client: workcell of " << cell.circles.size() << " circles, " << cell.polygons.size()
                                                   << " polygons, " << (cell.keep_in.empty() ? "no" : "a") << " fence");
  }

  ros::ServiceClient plan = nh.serviceClient<scara_planner::Plan>("plan");
  if (!plan.waitForExistence(ros::Duration(30.0))) {
    ROS_FATAL("demo_client: no plan service");
    return 1;
  }
  // The planner answers with the header of the obstacles it planned against: wait until those
  // are ours, so the first plan is the reference case.
  scara_planner::Plan srv;
  srv.request.start = toRad(start_deg);
  srv.request.goal = toRad(goal_deg);
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::ok()) {
    srv.request.dry_run = true;
    if (plan.call(srv) && srv.response.obstacles_header.stamp == cell.header.stamp) break;
    if (ros::WallTime::now() > give_up) {
      ROS_FATAL("demo_client: the planner did not receive the obstacles");
      return 1;
    }
    ros::WallDuration(0.1).sleep();
  }

  bool forward = true;
  while (ros::ok()) {
    srv.request.dry_run = false;
    srv.request.goal = toRad(forward ? goal_deg : start_deg);
    // The first motion starts at cell 1 explicitly; later ones from where the arm is.
    if (!plan.call(srv)) {
      ROS_ERROR("demo_client: plan service call failed");
      return 1;
    }
    if (!srv.response.success) {
      ROS_ERROR_STREAM("demo_client: " << srv.response.message);
      return 1;
    }
    const auto& traj = srv.response.trajectory;
    const double duration = traj.points.empty() ? 0.0 : traj.points.back().time_from_start.toSec();
    ROS_INFO_STREAM("demo_client: cells " << srv.response.cell_ids.front() << " -> "
                                             << srv.response.cell_ids.back() << ", " << srv.response.cell_ids.size()
                                             << " cells, " << traj.points.size() << " points, " << duration
                                             << " s, planned in " << srv.response.planning_time * 1e3 << " ms");
    if (!loop) break;
    ros::WallDuration(duration + pause).sleep();
    srv.request.start.clear();
    forward = !forward;
  }
  // Keep the latched obstacles alive for late subscribers.
  ros::spin();
  return 0;
}
