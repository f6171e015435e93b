// The closed-form C-space against the independent reference (adaptive subdivision with a
// rigorous Lipschitz bound): no false free cell ever, no false blocked cell beyond tolerance,
// in both cell modes, on every public scenario and on seeded random scenarios.
#include "test_support.hpp"

namespace {
using namespace scara_test;

struct Mismatch {
  int false_free = 0;
  int false_blocked = 0;
  int ambiguous = 0;
  std::string first;
};

Mismatch compare(const sp::Scenario& s, sp::CellMode mode) {
  sp::PlannerConfig cfg;
  cfg.robot = s.robot;
  cfg.step = s.step;
  cfg.cspace.mode = mode;
  cfg.cspace.clearance = s.clearance;
  sp::Planner<> p;
  EXPECT_EQ(p.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(p.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
  const std::vector<bool> core = blockedById(p.cspace());
  const std::vector<ref::RefVerdict> truth =
      ref::refCSpace(toRef(s.robot), toRef(s.obstacles), s.clearance, s.step[0], s.step[1],
                     mode == sp::CellMode::kConservative);
  Mismatch m;
  EXPECT_EQ(core.size(), truth.size());
  for (std::size_t i = 0; i < core.size() && i < truth.size(); ++i) {
    if (truth[i] == ref::RefVerdict::kAmbiguous) {
      ++m.ambiguous;
      continue;
    }
    const bool t = truth[i] == ref::RefVerdict::kBlocked;
    if (t == core[i]) continue;
    (t ? m.false_free : m.false_blocked)++;
    if (m.first.empty()) m.first = "cell id " + std::to_string(i + 1) + (t ? " is free but collides" : " is blocked but free");
  }
  return m;
}

class ScenarioCSpace : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioCSpace, ConservativeEqualsExactReference) {
  const sp::Scenario s = loadScenario(GetParam());
  const Mismatch m = compare(s, sp::CellMode::kConservative);
  EXPECT_EQ(m.false_free, 0) << m.first;
  EXPECT_EQ(m.false_blocked, 0) << m.first;
}

TEST_P(ScenarioCSpace, CenterEqualsExactReference) {
  const sp::Scenario s = loadScenario(GetParam());
  const Mismatch m = compare(s, sp::CellMode::kCenter);
  EXPECT_EQ(m.false_free, 0) << m.first;
  EXPECT_EQ(m.false_blocked, 0) << m.first;
}

INSTANTIATE_TEST_SUITE_P(PublicScenarios, ScenarioCSpace, ::testing::ValuesIn(scenarioFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string n = param_info.param.substr(param_info.param.find_last_of('/') + 1);
                           n = n.substr(0, n.size() - 5);
                           for (char& c : n) if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(CSpace, ReferenceCaseHasTheExpectedShape) {
  // Both obstacles are within reach: cells are blocked, corners 1 and 1600 are free.
  const sp::Scenario s = sp::referenceScenario();
  sp::Planner<> p;
  sp::PlannerConfig cfg;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  ASSERT_EQ(p.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
  EXPECT_GT(p.cspace().blockedCount(), 100u);
  EXPECT_LT(p.cspace().blockedCount(), 800u);
  EXPECT_FALSE(p.cspace().blocked(sp::Cell{0, 0}));
  EXPECT_FALSE(p.cspace().blocked(sp::Cell{39, 39}));
  const Mismatch m = compare(s, sp::CellMode::kConservative);
  EXPECT_EQ(m.false_free + m.false_blocked, 0) << m.first;
}

TEST(CSpace, RandomScenariosBothModes) {
  const unsigned seed = testSeed(20261213);
  const auto scenarios = randomScenarios(seed, 300);
  int total_ambiguous = 0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
      const Mismatch m = compare(scenarios[i], mode);
      total_ambiguous += m.ambiguous;
      EXPECT_EQ(m.false_free, 0) << "scenario #" << i << " (seed " << seed << ") " << sp::toString(mode) << ": " << m.first;
      EXPECT_EQ(m.false_blocked, 0) << "scenario #" << i << " (seed " << seed << ") " << sp::toString(mode) << ": " << m.first;
    }
  }
  RecordProperty("ambiguous_cells", total_ambiguous);
}

TEST(CSpace, ClearanceActsLikeLargerObstacles) {
  sp::Scenario s = sp::referenceScenario();
  s.clearance = 0.02;
  sp::Scenario inflated = sp::referenceScenario();
  for (auto& c : inflated.obstacles) c.circle.radius += 0.02;
  sp::PlannerConfig a, b;
  a.cspace.clearance = 0.02;
  sp::Planner<> pa, pb;
  ASSERT_EQ(pa.configure(a), sp::Status::kOk);
  ASSERT_EQ(pb.configure(b), sp::Status::kOk);
  ASSERT_EQ(pa.setObstacles(s.obstacles.data(), 2), sp::Status::kOk);
  ASSERT_EQ(pb.setObstacles(inflated.obstacles.data(), 2), sp::Status::kOk);
  EXPECT_EQ(blockedById(pa.cspace()), blockedById(pb.cspace()));
  const Mismatch m = compare(s, sp::CellMode::kConservative);
  EXPECT_EQ(m.false_free + m.false_blocked, 0) << m.first;
}


// The blocked q2 set of one column within the joint range, as merged intervals.
std::vector<std::pair<double, double>> withinRange(sp::detail::SpanList spans, bool all, const sp::JointRange& r) {
  if (all) return {{r.lower, r.upper}};
  spans.normalize();
  std::vector<std::pair<double, double>> out;
  for (int i = 0; i < spans.n; ++i) {
    const double lo = std::max(spans.v[i].lo, r.lower), hi = std::min(spans.v[i].hi, r.upper);
    if (hi > lo) out.emplace_back(lo, hi);
  }
  return out;
}

TEST(CSpace, HullColumnsEqualTheGapTest) {
  // Columns without a tangency are settled as the hull of their edge arcs; every column of
  // random arms and circles (coarse and fine steps, circles near the base and near the elbow
  // circle, where the arcs turn fastest) must give the same blocked q2 set as the general gap
  // test, to the last bit.
  std::mt19937 rng(testSeed(20261214));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long hull = 0, columns = 0;
  for (int t = 0; t < 400; ++t) {
    sp::Robot robot;
    robot.link_length = {0.1 + 0.5 * u(rng), 0.05 + 0.5 * u(rng)};
    robot.link_radius = {t % 3 == 0 ? 0.0 : 0.03 * u(rng), t % 2 == 0 ? 0.0 : 0.03 * u(rng)};
    const double steps[] = {0.5, 1.0, 3.0, 6.0, 12.0, 20.0};
    const double step = sp::degToRad(steps[t % 6]);
    const int n1 = 2 + static_cast<int>(rng() % static_cast<unsigned>(sp::kTwoPi / step - 1));
    const int n2 = 2 + static_cast<int>(rng() % static_cast<unsigned>(sp::kTwoPi / step - 1));
    robot.limits[0] = sp::JointRange{-0.5 * n1 * step, 0.5 * n1 * step};
    robot.limits[1] = sp::JointRange{-step * std::floor(n2 * u(rng)), 0.0};
    robot.limits[1].upper = robot.limits[1].lower + n2 * step;
    sp::GridGeometry grid;
    ASSERT_EQ(sp::GridGeometry::make(sp::GridSpec::fromRobot(robot, step), &grid), sp::Status::kOk);
    const double l1 = robot.link_length[0];
    // Centre distance: anywhere, or within a few radii of the elbow circle.
    const double d = t % 4 == 0 ? l1 + (u(rng) - 0.5) * 0.05 : robot.reach() * (0.02 + 1.1 * u(rng));
    const double a = sp::kTwoPi * u(rng);
    const sp::CircleObstacle c{d * std::cos(a), d * std::sin(a), (t % 5 == 0 ? 0.002 : 0.12) * u(rng)};
    const double clearance = t % 7 == 0 ? 0.01 : 0.0;
    const sp::detail::CircleGeometry g = sp::detail::makeCircleGeometry(robot, c, clearance, 1e-10);
    sp::detail::ColumnRasterizer fast(robot, g, grid, sp::CellMode::kConservative, sp::kBothLinks, true);
    sp::detail::ColumnRasterizer general(robot, g, grid, sp::CellMode::kConservative, sp::kBothLinks, false);
    for (int col = 0; col < grid.cols(); ++col) {
      sp::detail::SpanList sf, sg;
      bool af = false, ag = false;
      fast.spans(col, &af, &sf);
      general.spans(col, &ag, &sg);
      ++columns;
      // The same doubles: a hull column's ends are its edge spans' own values.
      ASSERT_EQ(withinRange(sf, af, robot.limits[1]), withinRange(sg, ag, robot.limits[1]))
          << "map " << t << " column " << col << " of " << grid.cols() << ", step " << steps[t % 6] << " deg";
    }
    hull += fast.hullColumnCount();
    EXPECT_EQ(general.hullColumnCount(), 0);
  }
  // The shortcut must actually be exercised: most columns in reach of a circle are hull columns.
  EXPECT_GT(hull, columns / 10) << hull << " hull columns of " << columns;
  RecordProperty("hull_columns", static_cast<int>(hull));
}

}  // namespace
