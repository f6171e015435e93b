// libFuzzer target: bytes -> robot, grid, options, obstacles (circles, polygons, boxes and
// keep-in fences, valid or not) and a sequence of add / remove / move / setObstacles / plan
// calls on the Planner facade, dynamic or fixed-capacity (the fixed one holds polygons of at
// most kFixedVertices vertices). Invariants
// (any violation aborts, so libFuzzer reports it as a crash):
//  * no crash, no sanitizer report, no core assertion (asserts are on in this build);
//  * every status is a real Status and one that the called function documents;
//  * obstacle bookkeeping: obstacleCount() follows the successful adds and removes, stale
//    handles are refused with kInvalidArgument; a shape is refused exactly when shapeError()
//    names a fault (kInvalidObstacle) or a valid one does not fit the map's vertex capacity
//    (kCapacityExceeded);
//  * a kOk plan starts exactly at the start and ends exactly at the goal, every waypoint is
//    finite and within the limits, the cells form an 8-connected chain of free cells, and no
//    waypoint or segment collides according to the independent reference
//    (test/reference/reference.hpp);
//  * failure statuses agree with the facts they claim (out of limits, in collision, budget).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

#include "scara_planner/scara_planner.hpp"
#if SCARA_FUZZ_WITH_REFERENCE
#include "reference/reference.hpp"
#endif

namespace {

using namespace scara_planner;
#if SCARA_FUZZ_WITH_REFERENCE
namespace ref = scara_planner_ref;
#endif

constexpr std::size_t kMaxFuzzCells = 1u << 15;   // bigger grids only slow the fuzzer
constexpr std::size_t kFixedCells = 4096;
constexpr std::size_t kFixedObstacles = 6;
constexpr std::size_t kFixedVertices = 8;
constexpr int kMaxOps = 24;

/// FUZZ_PLANNER_VERBOSE=1 prints every decoded call (to turn a crash into a regression test).
const bool kVerbose = std::getenv("FUZZ_PLANNER_VERBOSE") != nullptr;

[[noreturn]] void failInvariant(const char* what) {
  std::fprintf(stderr, "fuzz_planner invariant violated: %s\n", what);
  std::abort();
}
#define FUZZ_CHECK(cond)                         \
  do {                                           \
    if (!(cond)) failInvariant(#cond);           \
  } while (0)

bool validStatus(Status s) { return static_cast<unsigned>(s) <= static_cast<unsigned>(Status::kTrajectoryFailed); }

/// A double in [lo, hi] most of the time; now and then a value chosen to break things.
double pick(FuzzedDataProvider& p, double lo, double hi) {
  const std::uint8_t m = p.ConsumeIntegral<std::uint8_t>();
  switch (m) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return 0.0;
    case 4: return -lo;
    case 5: return p.ConsumeFloatingPoint<double>();
    case 6: return lo;
    case 7: return hi;
    case 8: return 2.0e6;
    case 9: return std::numeric_limits<double>::denorm_min();
    default: return p.ConsumeFloatingPointInRange<double>(lo, hi);
  }
}

#if SCARA_FUZZ_WITH_REFERENCE
struct Model {
  ref::RefRobot robot;
  ref::RefWorld world;  // active shapes, in no particular order
  double clearance = 0.0;
};
#endif

template <typename P>
struct Harness {
  P planner;
  bool configured = false;
  bool fixed = false;
  bool has_stop = false;
  std::size_t budget = 0;
  std::vector<ObstacleId> ids;  // handles believed live
  std::vector<Shape> shapes;    // parallel to ids

#if SCARA_FUZZ_WITH_REFERENCE
  Model model() const {
    Model m;
    const Robot& r = planner.config().robot;
    m.robot = ref::RefRobot{r.link_length[0], r.link_length[1], r.link_radius[0], r.link_radius[1],
                            r.limits[0].lower, r.limits[0].upper, r.limits[1].lower, r.limits[1].upper};
    for (const Shape& s : shapes) {
      if (s.kind == ShapeKind::kCircle) {
        m.world.circles.push_back(ref::RefCircle{s.circle.x, s.circle.y, s.circle.radius});
        continue;
      }
      ref::RefPolygon poly;
      poly.keep_in = s.keepIn();
      for (std::size_t i = 0; i < s.vertex_count; ++i) poly.vertices.push_back({s.vertices[i].x(), s.vertices[i].y()});
      m.world.polygons.push_back(poly);
    }
    m.clearance = planner.config().cspace.clearance;
    return m;
  }
#endif
};

CircleObstacle makeCircle(FuzzedDataProvider& p, double reach) {
  CircleObstacle c;
  c.x = pick(p, -1.5 * reach, 1.5 * reach);
  c.y = pick(p, -1.5 * reach, 1.5 * reach);
  c.radius = pick(p, 0.0, 0.6 * reach);
  return c;
}

/// A circle, a polygon (star-shaped about a centre, or raw vertices), a box or a keep-in fence;
/// often valid, sometimes not (too few or too many vertices, crossing edges, repeats, NaN).
Shape makeShape(FuzzedDataProvider& p, double reach) {
  const std::uint8_t kind = p.ConsumeIntegral<std::uint8_t>();
  Shape s;
  if (kind < 80) {
    s = Shape::makeCircle(makeCircle(p, reach));
  } else if (kind < 200) {
    const bool fence = kind >= 170;
    const std::size_t n = p.ConsumeIntegral<std::uint8_t>() < 240 ? p.ConsumeIntegralInRange<std::size_t>(3, 12)
                                                                  : p.ConsumeIntegralInRange<std::size_t>(0, 70);
    std::vector<Point2> v(n);
    if (p.ConsumeIntegral<std::uint8_t>() < 200) {
      // Star-shaped: increasing angles, radii from the bytes.
      const double cx = fence ? pick(p, -0.3 * reach, 0.3 * reach) : pick(p, -1.3 * reach, 1.3 * reach);
      const double cy = fence ? pick(p, -0.3 * reach, 0.3 * reach) : pick(p, -1.3 * reach, 1.3 * reach);
      const double r_max = fence ? 1.5 * reach : 0.5 * reach;
      for (std::size_t i = 0; i < n; ++i) {
        const double a = kTwoPi * (static_cast<double>(i) + p.ConsumeFloatingPointInRange<double>(0.05, 0.95)) /
                         static_cast<double>(n);
        const double r = p.ConsumeFloatingPointInRange<double>(0.1, 1.0) * r_max;
        v[i] = Point2(cx + r * std::cos(a), cy + r * std::sin(a));
      }
    } else {
      for (Point2& q : v) q = Point2(pick(p, -1.5 * reach, 1.5 * reach), pick(p, -1.5 * reach, 1.5 * reach));
    }
    if (n >= 2 && p.ConsumeIntegral<std::uint8_t>() < 8) v[n - 1] = v[0];  // last == first
    s = fence ? Shape::makeKeepIn(v.data(), n) : Shape::makePolygon(v.data(), n);
  } else {
    s = Shape::makeBox(pick(p, -1.3 * reach, 1.3 * reach), pick(p, -1.3 * reach, 1.3 * reach), pick(p, 0.0, 0.6 * reach),
                       pick(p, 0.0, 0.6 * reach), pick(p, -kPi, kPi));
  }
  if (p.ConsumeIntegral<std::uint8_t>() < 8) s.height = pick(p, 0.0, 1.0);
  return s;
}

/// What add() must return for a shape on a map of `cap` vertices per slot with `live` of at
/// most `max_obstacles` slots in use.
Status expectedAdd(const Shape& s, std::size_t cap, std::size_t live, std::size_t max_obstacles) {
  if (shapeError(s) != ShapeError::kNone) return Status::kInvalidObstacle;
  if (s.isPolygon() && s.vertex_count > cap) return Status::kCapacityExceeded;
  if (live >= max_obstacles) return Status::kCapacityExceeded;
  return Status::kOk;
}

void printShape(const char* what, const Shape& s) {
  if (!kVerbose) return;
  std::fprintf(stderr, "%s %s", what, toString(s.kind));
  if (s.kind == ShapeKind::kCircle) std::fprintf(stderr, " {%.17g, %.17g, %.17g}", s.circle.x, s.circle.y, s.circle.radius);
  for (std::size_t i = 0; i < s.vertex_count && i < s.vertices.size(); ++i)
    std::fprintf(stderr, " (%.17g, %.17g)", s.vertices[i].x(), s.vertices[i].y());
  std::fprintf(stderr, " n=%zu height=%.17g error=%s", s.vertex_count, s.height, toString(shapeError(s)));
}

JointVector makeConfig(FuzzedDataProvider& p, const PlannerConfig& cfg, const GridGeometry& grid,
                       bool configured) {
  const JointRange r[2] = {cfg.robot.limits[0], cfg.robot.limits[1]};
  JointVector q;
  for (int k = 0; k < 2; ++k) {
    if (!std::isfinite(r[k].lower) || !std::isfinite(r[k].upper) || !(r[k].lower < r[k].upper)) {
      q[k] = pick(p, -10.0, 10.0);  // a robot configure() rejected: anything goes
      continue;
    }
    const std::uint8_t how = p.ConsumeIntegral<std::uint8_t>() % 8;
    const int n = configured ? grid.count(k) : 1;
    const int i = p.ConsumeIntegralInRange<int>(0, n);
    double v;
    switch (how) {
      case 0: v = configured ? grid.edge(k, i) : r[k].lower; break;                       // a cell boundary
      case 1: v = configured ? grid.centre(k, i < n ? i : n - 1) : r[k].upper; break;     // a centre
      case 2: v = r[k].lower; break;
      case 3: v = r[k].upper; break;
      case 4: v = pick(p, r[k].lower - 0.1, r[k].upper + 0.1); break;                       // maybe outside
      default: v = p.ConsumeFloatingPointInRange<double>(r[k].lower, r[k].upper);
    }
    q[k] = v;
  }
  return q;
}

template <typename H>
void checkPlan(H& h, const JointVector& start, const JointVector& goal, Status st,
               const typename decltype(h.planner)::Result& res) {
  FUZZ_CHECK(validStatus(st));
  FUZZ_CHECK(st == res.status);
  if (!h.configured) {
    FUZZ_CHECK(st == Status::kNotConfigured);
    return;
  }
  const Robot& robot = h.planner.config().robot;
  const GridGeometry& grid = h.planner.grid();
  switch (st) {
    case Status::kOk: break;
    case Status::kInvalidArgument: FUZZ_CHECK(!start.allFinite() || !goal.allFinite()); return;
    case Status::kStartOutOfLimits: FUZZ_CHECK(start.allFinite() && !robot.withinLimits(start)); return;
    case Status::kGoalOutOfLimits: FUZZ_CHECK(goal.allFinite() && !robot.withinLimits(goal)); return;
    case Status::kStartInCollision:
    case Status::kGoalInCollision: {
      const JointVector& q = st == Status::kStartInCollision ? start : goal;
#if SCARA_FUZZ_WITH_REFERENCE
      const Model m = h.model();
      FUZZ_CHECK(ref::refMargin(m.robot, m.world, m.clearance, q.x(), q.y()) < 1e-9);
#else
      FUZZ_CHECK(!h.planner.cspace().configurationFree(q));
#endif
      return;
    }
    case Status::kStartCellBlocked:
    case Status::kGoalCellBlocked:
      FUZZ_CHECK(res.start_cell >= 1 && res.start_cell <= grid.cellCount());
      return;
    case Status::kNoPath:
      FUZZ_CHECK(res.reachable_cells >= 1 && res.reachable_cells < grid.cellCount());
      return;
    case Status::kBudgetExhausted: FUZZ_CHECK(h.budget != 0 && res.expanded >= h.budget); return;
    case Status::kStopped: FUZZ_CHECK(h.has_stop); return;
    case Status::kCapacityExceeded: FUZZ_CHECK(h.fixed); return;
    default: failInvariant("status not documented for plan()");
  }
  // A path.
  const auto& w = res.waypoints;
  FUZZ_CHECK(w.size() >= 1);
  FUZZ_CHECK(w[0] == start);
  FUZZ_CHECK(w[w.size() - 1] == goal);
  FUZZ_CHECK(std::isfinite(res.cost) && res.cost >= 0.0);
  FUZZ_CHECK(res.cell_ids.size() >= 1);
  FUZZ_CHECK(res.cell_ids[0] == res.start_cell && res.cell_ids[res.cell_ids.size() - 1] == res.goal_cell);
  for (std::size_t i = 0; i < w.size(); ++i) FUZZ_CHECK(w[i].allFinite() && robot.withinLimits(w[i]));
  Cell prev{};
  for (std::size_t i = 0; i < res.cell_ids.size(); ++i) {
    Cell c;
    FUZZ_CHECK(grid.cellOfId(res.cell_ids[i], &c));
    FUZZ_CHECK(!h.planner.cspace().blocked(c));
    if (i > 0) FUZZ_CHECK(std::abs(c.col - prev.col) <= 1 && std::abs(c.row - prev.row) <= 1 &&
                          !(c.col == prev.col && c.row == prev.row));
    prev = c;
  }
  // Independent check: every waypoint and every straight segment is collision-free. Only a
  // witness of a collision counts (a reference work cap is not a finding).
#if SCARA_FUZZ_WITH_REFERENCE
  const Model m = h.model();
  for (std::size_t i = 0; i < w.size(); ++i)
    FUZZ_CHECK(ref::refMargin(m.robot, m.world, m.clearance, w[i].x(), w[i].y()) >= -1e-9);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const ref::RefSegmentCheck c = ref::refCheckSegment(m.robot, m.world, m.clearance, w[i].x(), w[i].y(),
                                                        w[i + 1].x(), w[i + 1].y(), 1e-9, 20000);
    FUZZ_CHECK(c.collision_free || c.work_cap_hit);
  }
#else
  for (std::size_t i = 0; i < w.size(); ++i) FUZZ_CHECK(h.planner.cspace().configurationFree(w[i]));
#endif
  // The core's own certified check agrees on every segment it returned.
  for (std::size_t i = 0; i + 1 < w.size(); ++i) FUZZ_CHECK(h.planner.cspace().motionFree(w[i], w[i + 1]));
}

struct StopCounter {
  int polls_left = 0;
  static bool fn(void* ctx) { return --static_cast<StopCounter*>(ctx)->polls_left < 0; }
};

template <typename P>
void run(FuzzedDataProvider& p, bool fixed) {
  auto h = std::make_unique<Harness<P>>();
  h->fixed = fixed;
  PlannerConfig cfg;
  cfg.robot.link_length = {pick(p, 1e-3, 2.0), pick(p, 1e-3, 2.0)};
  cfg.robot.link_radius = {pick(p, 0.0, 0.1), pick(p, 0.0, 0.1)};
  static const double kWidthsDeg[] = {360.0, 240.0, 180.0, 90.0, 30.0, 359.0};
  for (int k = 0; k < 2; ++k) {
    const std::uint8_t wsel = p.ConsumeIntegral<std::uint8_t>();
    const double width_deg = wsel < 192 ? kWidthsDeg[wsel % 6] : pick(p, 0.5, 360.0);
    const double lower_deg = p.ConsumeBool() ? -0.5 * width_deg : pick(p, -360.0, 180.0);
    cfg.robot.limits[k] = JointRange{degToRad(lower_deg), degToRad(lower_deg + width_deg)};
    const int n = p.ConsumeIntegralInRange<int>(1, 160);
    cfg.step[k] = p.ConsumeIntegral<std::uint8_t>() < 240 ? cfg.robot.limits[k].width() / n : pick(p, 1e-4, 7.0);
  }
  cfg.cspace.mode = p.ConsumeBool() ? CellMode::kConservative : CellMode::kCenter;
  cfg.cspace.clearance = p.ConsumeBool() ? 0.0 : pick(p, 0.0, 0.05);
  if (p.ConsumeIntegral<std::uint8_t>() < 16) cfg.cspace.tolerance = pick(p, 0.0, 1e-6);
  cfg.search.corner_cutting = p.ConsumeBool();
  if (p.ConsumeIntegral<std::uint8_t>() < 64) h->budget = p.ConsumeIntegralInRange<std::size_t>(1, 3000);
  cfg.search.max_expansions = h->budget;
  cfg.search.stop_check_interval = p.ConsumeIntegralInRange<std::uint32_t>(0, 2048);
  cfg.cost = p.ConsumeBool() ? CostModel::kJointDistance : CostModel::kMotionTime;
  if (p.ConsumeIntegral<std::uint8_t>() < 32) cfg.max_velocity = {pick(p, 0.1, 10.0), pick(p, 0.1, 10.0)};

  // Keep the fuzzer fast: refuse to configure grids that are large (but let configure() see
  // the invalid ones, which it must reject cheaply).
  GridSpec spec = GridSpec::fromRobot(cfg.robot, 0.0);
  spec.step = cfg.step;
  GridGeometry geo;
  if (GridGeometry::make(spec, &geo) == Status::kOk && geo.cellCount() > kMaxFuzzCells) return;

  if (kVerbose)
    std::fprintf(stderr,
                 "configure fixed=%d L=(%.17g, %.17g) r=(%.17g, %.17g) limits=[[%.17g, %.17g], [%.17g, %.17g]] "
                 "step=(%.17g, %.17g) mode=%s clearance=%.17g tolerance=%.17g corner_cutting=%d budget=%zu "
                 "interval=%u cost=%s vmax=(%.17g, %.17g)\n",
                 fixed, cfg.robot.link_length[0], cfg.robot.link_length[1], cfg.robot.link_radius[0],
                 cfg.robot.link_radius[1], cfg.robot.limits[0].lower, cfg.robot.limits[0].upper,
                 cfg.robot.limits[1].lower, cfg.robot.limits[1].upper, cfg.step[0], cfg.step[1],
                 toString(cfg.cspace.mode), cfg.cspace.clearance, cfg.cspace.tolerance, cfg.search.corner_cutting,
                 h->budget, cfg.search.stop_check_interval, toString(cfg.cost), cfg.max_velocity[0],
                 cfg.max_velocity[1]);
  const Status cs = h->planner.configure(cfg);
  if (kVerbose) std::fprintf(stderr, "  -> %s\n", toKey(cs));
  FUZZ_CHECK(validStatus(cs));
  FUZZ_CHECK(cs == Status::kOk || cs == Status::kInvalidRobot || cs == Status::kInvalidGrid ||
             cs == Status::kInvalidArgument || cs == Status::kCapacityExceeded);
  if (cs == Status::kCapacityExceeded) FUZZ_CHECK(fixed);
  h->configured = cs == Status::kOk;
  if (cs == Status::kOk) FUZZ_CHECK(validate(cfg.robot) == Status::kOk && validate(cfg.cspace) == Status::kOk);
  const double reach = std::isfinite(cfg.robot.reach()) && cfg.robot.reach() > 0.0 && cfg.robot.reach() < 10.0
                           ? cfg.robot.reach() : 1.0;

  StopCounter stop;
  PlanHooks hooks;
  if (p.ConsumeIntegral<std::uint8_t>() < 24) {
    h->has_stop = true;
    stop.polls_left = p.ConsumeIntegralInRange<int>(0, 8);
    hooks.stop = StopPredicate{&StopCounter::fn, &stop};
  }

  const std::size_t cap = P::ShapeType::kCapacity;
  const std::size_t max_obstacles = fixed ? kFixedObstacles : kMaxObstacles;
  auto result = std::make_unique<typename P::Result>();
  const int ops = p.ConsumeIntegralInRange<int>(1, kMaxOps);
  for (int op = 0; op < ops && p.remaining_bytes() > 0; ++op) {
    const std::uint8_t what = p.ConsumeIntegral<std::uint8_t>() % 6;
    auto& map = h->planner.obstacleMap();
    switch (what) {
      case 0: {  // add
        const Shape c = makeShape(p, reach);
        ObstacleId id = kNoObstacle;
        const Status s = map.add(c, &id);
        printShape("add", c);
        if (kVerbose) std::fprintf(stderr, " -> %s id %u\n", toKey(s), id);
        if (!h->configured) { FUZZ_CHECK(s == Status::kNotConfigured); break; }
        FUZZ_CHECK(s == expectedAdd(c, cap, h->ids.size(), max_obstacles));
        if (s == Status::kOk) {
          FUZZ_CHECK(id != kNoObstacle);
          for (ObstacleId other : h->ids) FUZZ_CHECK(other != id);
          h->ids.push_back(id);
          h->shapes.push_back(c);
        }
        break;
      }
      case 1:    // remove (sometimes a stale or invented handle)
      case 2: {  // move
        ObstacleId id;
        std::size_t at = h->ids.size();
        if (!h->ids.empty() && p.ConsumeIntegral<std::uint8_t>() < 220) {
          at = p.ConsumeIntegralInRange<std::size_t>(0, h->ids.size() - 1);
          id = h->ids[at];
        } else {
          id = p.ConsumeIntegral<ObstacleId>() % 16u;
          for (std::size_t i = 0; i < h->ids.size(); ++i)
            if (h->ids[i] == id) at = i;
        }
        const bool live = at < h->ids.size();
        if (what == 1) {
          const Status s = map.remove(id);
          if (kVerbose) std::fprintf(stderr, "remove %u -> %s\n", id, toKey(s));
          if (!h->configured) { FUZZ_CHECK(s == Status::kNotConfigured); break; }
          FUZZ_CHECK(s == (live ? Status::kOk : Status::kInvalidArgument));
          if (live) {
            h->ids.erase(h->ids.begin() + static_cast<std::ptrdiff_t>(at));
            h->shapes.erase(h->shapes.begin() + static_cast<std::ptrdiff_t>(at));
          }
        } else {
          const Shape c = makeShape(p, reach);
          const Status s = map.move(id, c);
          printShape("move", c);
          if (kVerbose) std::fprintf(stderr, " id %u -> %s\n", id, toKey(s));
          if (!h->configured) { FUZZ_CHECK(s == Status::kNotConfigured); break; }
          if (!live) { FUZZ_CHECK(s == Status::kInvalidArgument); break; }
          // A move keeps the slot: only the shape's own faults count.
          FUZZ_CHECK(s == expectedAdd(c, cap, 0, 1));
          if (s == Status::kOk) h->shapes[at] = c;
        }
        break;
      }
      case 3: {  // setObstacles
        std::vector<Shape> cs2(p.ConsumeIntegralInRange<std::size_t>(0, 8));
        for (Shape& c : cs2) c = makeShape(p, reach);
        std::size_t bad = 12345;
        const Status s = h->planner.setObstacles(cs2.data(), cs2.size(), &bad);
        if (kVerbose) {
          for (const Shape& c : cs2) {
            printShape("setObstacles", c);
            std::fprintf(stderr, "\n");
          }
          std::fprintf(stderr, "setObstacles -> %s\n", toKey(s));
        }
        if (!h->configured) { FUZZ_CHECK(s == Status::kNotConfigured); break; }
        h->ids.clear();
        h->shapes.clear();
        // The first shape add() would refuse names the failure; the map is then empty.
        std::size_t first_bad = cs2.size();
        Status expected = Status::kOk;
        for (std::size_t i = 0; i < cs2.size() && first_bad == cs2.size(); ++i) {
          expected = expectedAdd(cs2[i], cap, i, max_obstacles);
          if (expected != Status::kOk) first_bad = i;
        }
        FUZZ_CHECK(s == expected);
        if (s == Status::kOk) {
          for (std::size_t i = 0; i < cs2.size(); ++i) {
            h->ids.push_back(static_cast<ObstacleId>(i));  // assign() refills slots 0..n-1
            h->shapes.push_back(cs2[i]);
          }
        } else {
          FUZZ_CHECK(bad == first_bad);
          FUZZ_CHECK(h->planner.cspace().obstacleCount() == 0);
        }
        break;
      }
      default: {  // plan
        const JointVector start = makeConfig(p, cfg, h->planner.grid(), h->configured);
        const JointVector goal = p.ConsumeIntegral<std::uint8_t>() < 16
                                     ? start
                                     : makeConfig(p, cfg, h->planner.grid(), h->configured);
        const Status s = h->planner.plan(start, goal, result.get(), hooks);
        if (kVerbose)
          std::fprintf(stderr, "plan (%.17g, %.17g) -> (%.17g, %.17g) -> %s cost %.17g expanded %zu waypoints %zu\n",
                       start.x(), start.y(), goal.x(), goal.y(), toKey(s), result->cost, result->expanded,
                       result->waypoints.size());
        checkPlan(*h, start, goal, s, *result);
        break;
      }
    }
    if (h->configured) FUZZ_CHECK(map.obstacleCount() == h->ids.size());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider p(data, size);
  if (p.ConsumeIntegral<std::uint8_t>() < 40)
    run<Planner<kFixedCells, kFixedObstacles, kFixedVertices>>(p, true);
  else
    run<Planner<>>(p, false);
  return 0;
}
