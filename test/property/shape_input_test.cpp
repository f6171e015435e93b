// Bad shapes at the core level (issue 17): every malformed polygon, box, fence or circle is
// refused with Status::kInvalidObstacle (kCapacityExceeded where the polygon does not fit the
// vertex capacity) and the ShapeError that names the fault, through shapeError(), validate(),
// ObstacleMap::add / move / assign and Planner::setObstacles; nothing is silently fixed, and
// the map is left as documented (add / move: unchanged; assign: empty, *bad_index set).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "scara_planner/scara_planner.hpp"

namespace sp = scara_planner;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

sp::Shape poly(std::vector<sp::Point2> v, bool keep_in = false) {
  return keep_in ? sp::Shape::makeKeepIn(v.data(), v.size()) : sp::Shape::makePolygon(v.data(), v.size());
}

std::vector<sp::Point2> regular(int n, double r = 0.1, double cx = 0.3, double cy = 0.2) {
  std::vector<sp::Point2> v;
  for (int i = 0; i < n; ++i) v.emplace_back(cx + r * std::cos(sp::kTwoPi * i / n), cy + r * std::sin(sp::kTwoPi * i / n));
  return v;
}

template <typename Map>
void configure(Map* m) {
  sp::Robot r;
  sp::GridGeometry g;
  ASSERT_EQ(sp::GridGeometry::make(sp::GridSpec::fromRobot(r, sp::degToRad(6.0)), &g), sp::Status::kOk);
  ASSERT_EQ(m->configure(r, g, sp::CSpaceOptions{}), sp::Status::kOk);
}

template <typename Map>
std::vector<bool> cells(const Map& m) {
  std::vector<bool> out;
  for (sp::CellIndex i = 0; i < m.grid().cellCount(); ++i) out.push_back(m.blocked(i));
  return out;
}

struct BadCase {
  const char* name;
  sp::Shape shape;
  sp::ShapeError error;
};

std::vector<BadCase> badCases() {
  std::vector<BadCase> c;
  c.push_back({"no vertices", poly({}), sp::ShapeError::kTooFewVertices});
  c.push_back({"one vertex", poly({{0.3, 0.2}}), sp::ShapeError::kTooFewVertices});
  c.push_back({"two vertices", poly({{0.3, 0.2}, {0.4, 0.2}}), sp::ShapeError::kTooFewVertices});
  c.push_back({"two-vertex fence", poly({{-1, -1}, {1, 1}}, true), sp::ShapeError::kTooFewVertices});
  c.push_back({"area below 1e-12 of the extent squared", poly({{0.3, 0.2}, {0.4, 0.2}, {0.5, 0.2 + 1e-15}}),
               sp::ShapeError::kZeroArea});
  c.push_back({"bow-tie", poly({{0.3, 0.2}, {0.4, 0.3}, {0.4, 0.2}, {0.3, 0.3}}), sp::ShapeError::kSelfIntersecting});
  c.push_back({"bow-tie fence", poly({{-1, -1}, {1, 1}, {1, -1}, {-1, 1}}, true), sp::ShapeError::kSelfIntersecting});
  c.push_back({"vertex on a non-adjacent edge", poly({{0, 0}, {0.2, 0}, {0.2, 0.2}, {0.1, 0}, {0, 0.2}}),
               sp::ShapeError::kSelfIntersecting});
  c.push_back({"edges crossing in a 7-gon", poly({{0, 0}, {0.4, 0}, {0.4, 0.4}, {0.2, 0.1}, {0.1, 0.5}, {-0.1, 0.3}, {0.5, 0.2}}),
               sp::ShapeError::kSelfIntersecting});
  c.push_back({"edge folded back on the next", poly({{0.3, 0.2}, {0.5, 0.2}, {0.4, 0.2}, {0.4, 0.4}}),
               sp::ShapeError::kSelfIntersecting});
  c.push_back({"repeated consecutive vertex", poly({{0.3, 0.2}, {0.4, 0.2}, {0.4, 0.2}, {0.4, 0.3}}),
               sp::ShapeError::kRepeatedVertex});
  c.push_back({"last vertex equal to the first", poly({{0.3, 0.2}, {0.4, 0.2}, {0.4, 0.3}, {0.3, 0.2}}),
               sp::ShapeError::kRepeatedVertex});
  c.push_back({"NaN coordinate", poly({{0.3, 0.2}, {kNaN, 0.2}, {0.4, 0.3}}), sp::ShapeError::kNonFinite});
  c.push_back({"infinite coordinate", poly({{0.3, 0.2}, {0.4, kInf}, {0.4, 0.3}}), sp::ShapeError::kNonFinite});
  c.push_back({"-inf in a fence", poly({{-1, -1}, {1, -1}, {-kInf, 1}}, true), sp::ShapeError::kNonFinite});
  c.push_back({"coordinate beyond 1e6", poly({{0.3, 0.2}, {1.000001e6, 0.2}, {0.4, 0.3}}), sp::ShapeError::kOutOfRange});
  c.push_back({"negative coordinate beyond 1e6", poly({{0.3, -2e6}, {0.4, 0.2}, {0.4, 0.3}}), sp::ShapeError::kOutOfRange});
  c.push_back({"box of NaN yaw", sp::Shape::makeBox(0.3, 0.2, 0.1, 0.1, kNaN), sp::ShapeError::kNonFinite});
  c.push_back({"box of infinite width", sp::Shape::makeBox(0.3, 0.2, kInf, 0.1, 0.0), sp::ShapeError::kNonFinite});
  c.push_back({"box of NaN centre", sp::Shape::makeBox(kNaN, 0.2, 0.1, 0.1, 0.0), sp::ShapeError::kNonFinite});
  c.push_back({"box of zero width", sp::Shape::makeBox(0.3, 0.2, 0.0, 0.1, 0.0), sp::ShapeError::kBadSize});
  c.push_back({"box of negative height", sp::Shape::makeBox(0.3, 0.2, 0.1, -0.1, 0.2), sp::ShapeError::kBadSize});
  c.push_back({"box wider than 2e6", sp::Shape::makeBox(0.3, 0.2, 3e6, 0.1, 0.0), sp::ShapeError::kOutOfRange});
  sp::Shape neg = sp::Shape::makeBox(0.3, 0.2, 0.1, 0.1, 0.0);
  neg.height = -0.5;
  c.push_back({"negative obstacle height", neg, sp::ShapeError::kBadHeight});
  sp::Shape nan_h = poly(regular(5));
  nan_h.height = kNaN;
  c.push_back({"NaN obstacle height", nan_h, sp::ShapeError::kBadHeight});
  c.push_back({"circle of negative radius", sp::Shape::makeCircle(0.3, 0.2, -0.01), sp::ShapeError::kNegativeRadius});
  c.push_back({"circle of NaN centre", sp::Shape::makeCircle(kNaN, 0.2, 0.01), sp::ShapeError::kNonFinite});
  return c;
}

}  // namespace

TEST(ShapeInput, EveryBadShapeIsRefusedWithItsReason) {
  for (const BadCase& c : badCases()) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(sp::shapeError(c.shape), c.error) << sp::toString(sp::shapeError(c.shape));
    EXPECT_EQ(sp::validate(c.shape), sp::Status::kInvalidObstacle);
    sp::ObstacleMap<> map;
    configure(&map);
    ASSERT_EQ(map.add(sp::Shape::makeCircle(0.4, 0.0, 0.05)), sp::Status::kOk);
    const std::vector<bool> before = cells(map);
    sp::ObstacleId id = 12345;
    EXPECT_EQ(map.add(c.shape, &id), sp::Status::kInvalidObstacle);
    EXPECT_EQ(id, 12345u) << "a refused add must not hand out a handle";
    EXPECT_EQ(map.obstacleCount(), 1u);
    EXPECT_EQ(cells(map), before) << "a refused add must leave the cells as they were";
    // move() to a bad shape refuses and keeps the old one.
    EXPECT_EQ(map.move(0, c.shape), sp::Status::kInvalidObstacle);
    EXPECT_EQ(map.obstacleCount(), 1u);
    EXPECT_EQ(cells(map), before);
  }
}

TEST(ShapeInput, ValidShapesAtTheLimitsAreAccepted) {
  // The boundaries of each rule, just inside: 3 vertices, 64 vertices, |coordinate| = 1e6,
  // either orientation, a non-convex polygon, a fence, a box of any yaw.
  const std::vector<sp::Shape> ok = {
      poly({{0.3, 0.2}, {0.4, 0.2}, {0.4, 0.3}}),
      poly({{0.4, 0.3}, {0.4, 0.2}, {0.3, 0.2}}),
      poly(regular(64)),
      poly({{0.3, 0.2}, {1e6, 0.2}, {0.4, 0.3}}),
      poly({{0, 0}, {0.2, 0}, {0.2, 0.1}, {0.1, 0.1}, {0.1, 0.2}, {0, 0.2}}),
      poly(regular(7, 0.9, 0.0, 0.0), true),
      sp::Shape::makeBox(0.3, 0.2, 0.1, 0.02, sp::degToRad(33.0)),
      sp::Shape::makeBox(0.3, 0.2, 1e-6, 0.02, sp::degToRad(-90.0)),
  };
  for (std::size_t i = 0; i < ok.size(); ++i) {
    EXPECT_EQ(sp::shapeError(ok[i]), sp::ShapeError::kNone) << i;
    sp::ObstacleMap<> map;
    configure(&map);
    EXPECT_EQ(map.add(ok[i]), sp::Status::kOk) << i;
  }
}

TEST(ShapeInput, DegenerateBoxIsBadSize) {
  // Zero or negative width or height: kBadSize, whatever the other values.
  EXPECT_EQ(sp::shapeError(sp::Shape::makeBox(0.3, 0.2, 0.0, 0.1, 0.0)), sp::ShapeError::kBadSize);
  EXPECT_EQ(sp::shapeError(sp::Shape::makeBox(0.3, 0.2, 0.1, 0.0, 0.0)), sp::ShapeError::kBadSize);
  EXPECT_EQ(sp::shapeError(sp::Shape::makeBox(0.3, 0.2, -0.1, 0.1, 0.4)), sp::ShapeError::kBadSize);
  EXPECT_EQ(sp::shapeError(sp::Shape::makeBox(0.3, 0.2, 0.1, -0.1, 0.0)), sp::ShapeError::kBadSize);
  EXPECT_EQ(sp::shapeError(sp::Shape::makeBox(0.3, 0.2, -1.0, -1.0, 0.0)), sp::ShapeError::kBadSize);
}

// Vertices all on one line are reported as zero area (not as the edges folding back on each
// other, which they also do).
TEST(ShapeInput, CollinearPolygonIsZeroArea) {
  EXPECT_EQ(sp::shapeError(poly({{0.3, 0.2}, {0.4, 0.2}, {0.5, 0.2}})), sp::ShapeError::kZeroArea);
  EXPECT_EQ(sp::shapeError(poly({{0.3, 0.2}, {0.4, 0.25}, {0.5, 0.3}, {0.6, 0.35}})), sp::ShapeError::kZeroArea);
}

TEST(ShapeInput, CollinearPolygonsAndDegenerateBoxesAreRefused) {
  const std::vector<sp::Shape> bad = {
      poly({{0.3, 0.2}, {0.4, 0.2}, {0.5, 0.2}}),
      poly({{0.3, 0.2}, {0.4, 0.25}, {0.5, 0.3}, {0.6, 0.35}}),
      poly({{-1, 0}, {0, 0}, {1, 0}}, true),
      sp::Shape::makeBox(0.3, 0.2, 0.0, 0.1, 0.0),
      sp::Shape::makeBox(0.3, 0.2, 0.1, 0.0, 0.0),
      sp::Shape::makeBox(0.3, 0.2, -0.1, 0.1, 0.0),
      sp::Shape::makeBox(0.3, 0.2, 0.1, -0.1, 0.0),
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_NE(sp::shapeError(bad[i]), sp::ShapeError::kNone) << i;
    EXPECT_EQ(sp::validate(bad[i]), sp::Status::kInvalidObstacle) << i;
    sp::ObstacleMap<> map;
    configure(&map);
    EXPECT_EQ(map.add(bad[i]), sp::Status::kInvalidObstacle) << i;
    EXPECT_EQ(map.obstacleCount(), 0u);
  }
}

TEST(ShapeInput, TooManyVertices) {
  // 65 vertices for the default capacity of 64: the shape keeps the count, validate() says
  // kTooManyVertices, and a map refuses it as an invalid shape.
  const std::vector<sp::Point2> v65 = regular(65);
  const sp::Shape s65 = sp::Shape::makePolygon(v65.data(), v65.size());
  std::size_t bad_vertex = 0;
  EXPECT_EQ(sp::shapeError(s65, &bad_vertex), sp::ShapeError::kTooManyVertices);
  EXPECT_EQ(bad_vertex, 64u);
  EXPECT_EQ(sp::validate(s65), sp::Status::kInvalidObstacle);
  sp::ObstacleMap<> map;
  configure(&map);
  EXPECT_EQ(map.add(s65), sp::Status::kInvalidObstacle);
  EXPECT_EQ(map.obstacleCount(), 0u);
  // A map of 8 vertices per slot: a valid 9-gon does not fit, an 8-gon does.
  sp::ObstacleMap<0, 0, 8> small;
  configure(&small);
  const std::vector<sp::Point2> v9 = regular(9), v8 = regular(8);
  EXPECT_EQ(sp::shapeError(sp::Shape::makePolygon(v9.data(), v9.size())), sp::ShapeError::kNone);
  EXPECT_EQ(small.add(sp::Shape::makePolygon(v9.data(), v9.size())), sp::Status::kCapacityExceeded);
  EXPECT_EQ(small.obstacleCount(), 0u);
  EXPECT_EQ(small.add(sp::Shape::makePolygon(v8.data(), v8.size())), sp::Status::kOk);
  EXPECT_EQ(small.obstacleCount(), 1u);
  // The small capacity's own shape type cannot hold a ninth vertex either: an invalid shape.
  const auto s9 = sp::BasicShape<8>::makePolygon(v9.data(), v9.size());
  EXPECT_EQ(sp::shapeError(s9), sp::ShapeError::kTooManyVertices);
  EXPECT_EQ(small.add(s9), sp::Status::kInvalidObstacle);
  // assign() on the small map: a valid 9-gon at index 1 is a capacity failure.
  const std::vector<sp::Shape> list9 = {sp::Shape::makePolygon(v8.data(), v8.size()),
                                        sp::Shape::makePolygon(v9.data(), v9.size())};
  std::size_t bad = 99;
  EXPECT_EQ(small.assign(list9.data(), list9.size(), &bad), sp::Status::kCapacityExceeded);
  EXPECT_EQ(bad, 1u);
  EXPECT_EQ(small.obstacleCount(), 0u);
  EXPECT_EQ(small.blockedCount(), 0u);
}

TEST(ShapeInput, AssignWithABadShapeLeavesTheMapEmpty) {
  const std::vector<sp::Point2> v65 = regular(65);
  for (const BadCase& c : badCases()) {
    SCOPED_TRACE(c.name);
    std::vector<sp::Shape> list = {sp::Shape::makeCircle(0.4, 0.0, 0.05), sp::Shape::makeBox(-0.3, 0.2, 0.1, 0.1, 0.3),
                                   c.shape, poly(regular(6))};
    sp::ObstacleMap<> map;
    configure(&map);
    ASSERT_EQ(map.add(sp::Shape::makeCircle(0.0, 0.4, 0.1)), sp::Status::kOk);
    std::size_t bad = 99;
    EXPECT_EQ(map.assign(list.data(), list.size(), &bad), sp::Status::kInvalidObstacle);
    EXPECT_EQ(bad, 2u);
    EXPECT_EQ(map.obstacleCount(), 0u);
    EXPECT_EQ(map.blockedCount(), 0u);
    // The same through the planner.
    sp::Planner<> planner;
    sp::PlannerConfig cfg;
    ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
    bad = 99;
    EXPECT_EQ(planner.setObstacles(list.data(), list.size(), &bad), sp::Status::kInvalidObstacle);
    EXPECT_EQ(bad, 2u);
    EXPECT_EQ(planner.cspace().obstacleCount(), 0u);
    EXPECT_EQ(planner.cspace().blockedCount(), 0u);
  }
  // A 65-gon at index 1 (beyond the shape's own capacity: invalid).
  std::vector<sp::Shape> list = {poly(regular(5)), sp::Shape::makePolygon(v65.data(), v65.size())};
  sp::ObstacleMap<> map;
  configure(&map);
  std::size_t bad = 99;
  EXPECT_EQ(map.assign(list.data(), list.size(), &bad), sp::Status::kInvalidObstacle);
  EXPECT_EQ(bad, 1u);
  EXPECT_EQ(map.obstacleCount(), 0u);
  EXPECT_EQ(map.blockedCount(), 0u);
}

TEST(ShapeInput, BadVertexNamesTheOffendingVertex) {
  std::size_t i = 99;
  EXPECT_EQ(sp::shapeError(poly({{0.3, 0.2}, {0.4, 0.2}, {kNaN, 0.3}, {0.3, 0.3}}), &i), sp::ShapeError::kNonFinite);
  EXPECT_EQ(i, 2u);
  EXPECT_EQ(sp::shapeError(poly({{0.3, 0.2}, {0.4, 0.2}, {0.4, 0.3}, {0.3, 5e6}}), &i), sp::ShapeError::kOutOfRange);
  EXPECT_EQ(i, 3u);
  EXPECT_EQ(sp::shapeError(poly({{0.3, 0.2}, {0.4, 0.2}, {0.4, 0.2}, {0.3, 0.3}}), &i), sp::ShapeError::kRepeatedVertex);
  EXPECT_EQ(i, 2u);
}
