// The figures carry what they claim: every blocked cell of the planner's C-space drawn exactly
// once (as runs), the link attribution covering exactly the same cells, one dot per path
// waypoint at the right joint angles, one hover id per cell on small grids, and an animation
// whose key frames are the motion's points. Documents are parsed with an independent XML parser.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

#include "plot/cspace_plot.hpp"
#include "plot/html_index.hpp"
#include "plot/motion_plot.hpp"
#include "plot/plot_data.hpp"
#include "plot/workspace_plot.hpp"
#include "plot/write_plots.hpp"
#include "scenario_runner.hpp"
#include "cli/workcell_geometry.hpp"
#include "xml_check.hpp"

namespace {

using namespace scara_planner;
using viz_test::XmlNode;

double number(const XmlNode& n, const std::string& key) {
  const std::string* v = n.attr(key);
  EXPECT_NE(v, nullptr) << "<" << n.name << "> has no " << key;
  return v ? std::stod(*v) : 0.0;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

std::vector<std::pair<double, double>> polylinePoints(const std::string& s) {
  std::vector<std::pair<double, double>> pts;
  std::istringstream in(s);
  std::string tok;
  while (in >> tok) {
    const auto comma = tok.find(',');
    pts.emplace_back(std::stod(tok.substr(0, comma)), std::stod(tok.substr(comma + 1)));
  }
  return pts;
}

/// Reads a non-negative integer at s[*p], advancing *p; false when there is none.
bool readInt(const std::string& s, std::size_t* p, int* out) {
  const std::size_t b = *p;
  long v = 0;
  while (*p < s.size() && s[*p] >= '0' && s[*p] <= '9' && *p - b < 9) v = v * 10 + (s[(*p)++] - '0');
  *out = static_cast<int>(v);
  return *p > b;
}

bool expect(const std::string& s, std::size_t* p, const char* lit) {
  const std::size_t n = std::char_traits<char>::length(lit);
  if (s.compare(*p, n, lit) != 0) return false;
  *p += n;
  return true;
}

/// Cells (col, row) of a run path "M c r h w v n h -w z ..."; fails the test on any other text.
void addRunPathCells(const std::string& d, std::vector<std::pair<int, int>>* cells) {
  std::size_t p = 0;
  while (p < d.size()) {
    int c = 0, r = 0, w = 0, n = 0, w2 = 0;
    const bool ok = expect(d, &p, "M") && readInt(d, &p, &c) && expect(d, &p, " ") && readInt(d, &p, &r) &&
                    expect(d, &p, "h") && readInt(d, &p, &w) && expect(d, &p, "v") && readInt(d, &p, &n) &&
                    expect(d, &p, "h-") && readInt(d, &p, &w2) && expect(d, &p, "z");
    ASSERT_TRUE(ok) << "unexpected path text at offset " << p;
    ASSERT_EQ(w, w2);
    for (int i = 0; i < w; ++i)
      for (int j = 0; j < n; ++j) cells->emplace_back(c + i, r + j);
  }
}

XmlNode parseOrFail(const std::string& doc, const std::string& what) {
  XmlNode root;
  std::string error;
  EXPECT_TRUE(viz_test::parseXml(doc, &root, &error)) << what << ": " << error;
  return root;
}

// ---------------------------------------------------------------------------------------------
// The parser itself must reject what is not XML, or the figure checks prove nothing.

TEST(XmlCheck, AcceptsWellFormed) {
  XmlNode root;
  std::string error;
  EXPECT_TRUE(viz_test::parseXml("<?xml version=\"1.0\"?>\n<!-- c --><a x='1' y=\"&lt;&#65;&#x42;\"><b/>t&amp;<![CDATA[<raw>]]></a>\n",
                                 &root, &error))
      << error;
  EXPECT_EQ(root.name, "a");
  EXPECT_EQ(*root.attr("y"), "<AB");
  EXPECT_EQ(root.all("b").size(), 1u);
  EXPECT_EQ(root.text, "t&<raw>");
}

TEST(XmlCheck, RejectsMalformed) {
  const char* bad[] = {
      "<a>",                       // unclosed
      "<a></b>",                   // mismatched
      "<a x=1/>",                  // unquoted
      "<a x='1' x='2'/>",          // duplicate attribute
      "<a x='<'/>",                // '<' in a value
      "<a>&nbsp;</a>",             // unknown entity
      "<a>&amp</a>",               // unterminated reference
      "<a/><b/>",                  // two roots
      "<a><!-- x -- y --></a>",    // '--' in a comment
      "text<a/>",                  // text outside the root
      "<a x='1'y='2'/>",           // no space between attributes
      "<a>\x01</a>",               // control character
      "<1a/>",                     // bad name
      "<a></a><?xml version='1.0'?>",
      "",
  };
  for (const char* doc : bad) {
    XmlNode root;
    std::string error;
    EXPECT_FALSE(viz_test::parseXml(doc, &root, &error)) << "accepted: " << doc;
  }
}

// ---------------------------------------------------------------------------------------------

struct Case {
  const char* file;  ///< nullptr: the built-in reference
  CellMode mode;
};

std::ostream& operator<<(std::ostream& o, const Case& c) { return o << (c.file ? c.file : "reference"); }

RunReport runCase(const Case& c) {
  Scenario s;
  if (c.file) {
    std::string error;
    const std::string path = std::string(SCARA_PLANNER_SCENARIO_DIR) + "/" + c.file;
    EXPECT_TRUE(readScenarioFile(path, &s, &error)) << error;
  } else {
    s = referenceScenario();
  }
  RunOptions o;
  o.cell_mode = c.mode;
  return runScenario(s, o);
}

class Figures : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    report_ = runCase(GetParam());
    data_ = plot::plotDataFrom(report_);
  }
  RunReport report_;
  plot::PlotData data_;
};

TEST_P(Figures, CspaceDrawsExactlyTheBlockedCellsAndThePath) {
  const std::string svg = plot::cspaceSvg(data_);
  const XmlNode root = parseOrFail(svg, "cspace.svg");
  ASSERT_EQ(root.name, "svg");
  EXPECT_EQ(*root.attr("data-figure"), "cspace");
  EXPECT_EQ(number(root, "data-blocked-cells"), static_cast<double>(report_.blocked_cells));
  const GridGeometry& g = report_.grid;
  ASSERT_GT(g.cellCount(), 0u);

  // Blocked cells, from the drawn elements only.
  const XmlNode* blocked = root.findBy("id", "blocked");
  ASSERT_NE(blocked, nullptr);
  std::vector<std::pair<int, int>> cells;
  const std::string encoding = *blocked->attr("data-encoding");
  if (encoding == "rect") {
    std::size_t rows_sum = 0;
    for (const XmlNode* r : blocked->all("rect")) {
      ASSERT_EQ(*r->attr("class"), "blocked-run");
      const int col = static_cast<int>(number(*r, "x")), row = static_cast<int>(number(*r, "y"));
      const int n = static_cast<int>(number(*r, "height"));
      EXPECT_EQ(number(*r, "width"), 1.0);
      EXPECT_EQ(number(*r, "data-col"), col);
      EXPECT_EQ(number(*r, "data-row"), row);
      EXPECT_EQ(number(*r, "data-rows"), n);
      rows_sum += static_cast<std::size_t>(n);
      for (int j = 0; j < n; ++j) cells.emplace_back(col, row + j);
    }
    EXPECT_EQ(rows_sum, report_.blocked_cells);
  } else {
    ASSERT_EQ(encoding, "path");
    for (const XmlNode* p : blocked->all("path")) addRunPathCells(*p->attr("d"), &cells);
  }
  std::vector<CellId> ids;
  for (const auto& c : cells) {
    ASSERT_TRUE(g.contains(Cell{c.first, c.second}));
    ids.push_back(g.id(Cell{c.first, c.second}));
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end()) << "a cell drawn twice";
  EXPECT_EQ(ids, report_.blocked_cell_ids);

  // Attribution by obstacle and link covers exactly the planner's cells.
  const XmlNode* attribution = root.findBy("id", "attribution");
  ASSERT_NE(attribution, nullptr);
  if (*attribution->attr("data-complete") == "true") {
    std::set<CellId> covered;
    std::set<std::string> obstacles_seen;
    for (const XmlNode* p : attribution->all("path")) {
      std::vector<std::pair<int, int>> pc;
      addRunPathCells(*p->attr("d"), &pc);
      const std::set<std::pair<int, int>> distinct(pc.begin(), pc.end());
      EXPECT_EQ(distinct.size(), pc.size()) << *p->attr("class") << " of " << *p->attr("data-obstacle") << " overlaps itself";
      EXPECT_EQ(number(*p, "data-cells"), static_cast<double>(distinct.size()));
      obstacles_seen.insert(*p->attr("data-obstacle"));
      for (const auto& c : pc) covered.insert(g.id(Cell{c.first, c.second}));
    }
    EXPECT_EQ(std::vector<CellId>(covered.begin(), covered.end()), report_.blocked_cell_ids);
    EXPECT_LE(obstacles_seen.size(), plannerShapes(report_.scenario).size());  // the fence included
  }

  // Path: one dot per waypoint, at the waypoint's joint angles.
  const XmlNode* path = root.findBy("id", "grid-path");
  ASSERT_NE(path, nullptr);
  const std::size_t n_way = report_.path.waypoints.size();
  EXPECT_EQ(number(*path, "data-path-points"), static_cast<double>(n_way));
  EXPECT_EQ(number(*path, "data-path-cells"), static_cast<double>(report_.path.cell_ids.size()));
  const std::vector<const XmlNode*> dots = path->all("circle");
  ASSERT_EQ(dots.size(), n_way);
  const XmlNode* area = root.findBy("id", "plot-area");
  ASSERT_NE(area, nullptr);
  const double ax = number(*area, "x"), ay = number(*area, "y"), aw = number(*area, "width"), ah = number(*area, "height");
  const Robot& robot = report_.scenario.robot;
  const double tol_deg = 0.02;
  for (std::size_t i = 0; i < n_way; ++i) {
    const double q1 = radToDeg(robot.limits[0].lower) + (number(*dots[i], "cx") - ax) / aw * radToDeg(robot.limits[0].width());
    const double q2 = radToDeg(robot.limits[1].lower) + (ay + ah - number(*dots[i], "cy")) / ah * radToDeg(robot.limits[1].width());
    EXPECT_NEAR(q1, radToDeg(report_.path.waypoints[i].x()), tol_deg) << "waypoint " << i;
    EXPECT_NEAR(q2, radToDeg(report_.path.waypoints[i].y()), tol_deg) << "waypoint " << i;
  }
  if (n_way >= 2) {
    const auto lines = path->all("polyline");
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(polylinePoints(*lines[0]->attr("points")).size(), n_way);
  }
  EXPECT_NE(root.findBy("id", "start"), nullptr);
  EXPECT_EQ(root.findBy("id", "goal") != nullptr, static_cast<bool>(report_.scenario.goal));

  // Hover ids: every cell once on small grids, none on large ones.
  const XmlNode* hover = root.findBy("id", "hover");
  if (g.cellCount() <= plot::kMaxHoverCells) {
    ASSERT_NE(hover, nullptr);
    std::set<CellId> hover_ids;
    for (const XmlNode* t : hover->all("title")) {
      std::size_t p = 0;
      int id = 0;
      ASSERT_TRUE(expect(t->text, &p, "cell ") && readInt(t->text, &p, &id) && expect(t->text, &p, " ")) << t->text;
      hover_ids.insert(static_cast<CellId>(id));
    }
    EXPECT_EQ(hover_ids.size(), g.cellCount());
    EXPECT_EQ(*hover_ids.begin(), 1u);
    EXPECT_EQ(*hover_ids.rbegin(), g.cellCount());
  } else {
    EXPECT_EQ(hover, nullptr);
  }
}

TEST_P(Figures, MotionKeyFramesFollowTheTimeline) {
  const std::string svg = plot::motionSvg(data_);
  const XmlNode root = parseOrFail(svg, "motion.svg");
  EXPECT_EQ(*root.attr("data-figure"), "motion");
  const std::size_t frames = static_cast<std::size_t>(number(root, "data-frames"));
  // Without a timed trajectory the key frames are the path's waypoints (2 for no path).
  const std::size_t expected = data_.timeline_is_trajectory ? std::min(data_.timeline.size(), plot::kMaxKeyFrames)
                               : report_.path.waypoints.size() >= 2 ? report_.path.waypoints.size()
                                                                    : 2u;
  EXPECT_EQ(frames, expected);
  const auto anims = root.all("animateTransform");
  ASSERT_EQ(anims.size(), 2u);
  for (const XmlNode* a : anims) {
    EXPECT_EQ(*a->attr("type"), "rotate");
    EXPECT_EQ(*a->attr("dur"), *root.attr("data-duration-s") + "s");
    const auto keys = split(*a->attr("keyTimes"), ';');
    const auto values = split(*a->attr("values"), ';');
    ASSERT_EQ(keys.size(), frames);
    ASSERT_EQ(values.size(), frames);
    EXPECT_EQ(std::stod(keys.front()), 0.0);
    EXPECT_EQ(std::stod(keys.back()), 1.0);
    for (std::size_t i = 1; i < keys.size(); ++i) EXPECT_LE(std::stod(keys[i - 1]), std::stod(keys[i]));
  }
  // Joint 1 drives the outer group, joint 2 the inner: their values are the waypoints in degrees.
  const auto q1 = split(*anims[0]->attr("values"), ';');
  const auto q2 = split(*anims[1]->attr("values"), ';');
  if (!data_.timeline_is_trajectory && report_.path.waypoints.size() >= 2) {
    for (std::size_t i = 0; i < frames; ++i) {
      EXPECT_NEAR(std::stod(q1[i]), radToDeg(report_.path.waypoints[i].x()), 1e-3);
      EXPECT_NEAR(std::stod(q2[i]), radToDeg(report_.path.waypoints[i].y()), 1e-3);
    }
  }
  EXPECT_NEAR(std::stod(q1.front()), radToDeg(report_.scenario.start.x()), 1e-3);
  EXPECT_NEAR(std::stod(q2.front()), radToDeg(report_.scenario.start.y()), 1e-3);
  if (report_.status == Status::kOk) {
    EXPECT_NEAR(std::stod(q1.back()), radToDeg(report_.goal.x()), 1e-3);
    EXPECT_NEAR(std::stod(q2.back()), radToDeg(report_.goal.y()), 1e-3);
  }
}

TEST_P(Figures, WorkspaceShowsPosesTraceAndObstacles) {
  const std::string svg = plot::workspaceSvg(data_);
  const XmlNode root = parseOrFail(svg, "workspace.svg");
  EXPECT_EQ(*root.attr("data-figure"), "workspace");
  std::size_t poses = 0;
  for (const XmlNode* g : root.all("g")) {
    const std::string* c = g->attr("class");
    if (c && c->rfind("arm-pose", 0) == 0) {
      ++poses;
      std::size_t upper = 0, fore = 0;
      for (const XmlNode* l : g->all("line")) {
        const std::string* lc = l->attr("class");
        upper += lc && *lc == "upper-arm";
        fore += lc && *lc == "forearm";
      }
      EXPECT_EQ(upper, 1u);
      EXPECT_EQ(fore, 1u);
    }
  }
  EXPECT_EQ(poses, static_cast<std::size_t>(plot::kWorkspacePoses));
  EXPECT_EQ(number(root, "data-poses"), plot::kWorkspacePoses);
  const XmlNode* trace = root.findBy("id", "tip-trace");
  ASSERT_NE(trace, nullptr);
  EXPECT_EQ(polylinePoints(*trace->attr("points")).size(), static_cast<std::size_t>(number(*trace, "data-points")));
  std::size_t obstacles = 0;
  for (const XmlNode* g : root.all("g")) obstacles += g->attr("class") && *g->attr("class") == "obstacle";
  EXPECT_EQ(obstacles, report_.scenario.obstacles.size());

  // Elbow flips drawn = sign changes of q2 along the motion.
  std::size_t changes = 0;
  double last = 0.0;
  for (const plot::TimedPose& p : data_.timeline) {
    const double sg = p.q.y() > 0 ? 1.0 : (p.q.y() < 0 ? -1.0 : 0.0);
    if (sg != 0.0 && last != 0.0 && sg != last) ++changes;
    if (sg != 0.0) last = sg;
  }
  EXPECT_EQ(number(root, "data-elbow-flips"), static_cast<double>(changes));

  // The runner's exact minimum clearance and the figure's sampled closest approach agree
  // (sampling every <= 0.25 deg can only overestimate, by at most a few mm).
  if (data_.has_report_clearance && data_.tightest.valid) {
    EXPECT_GE(data_.tightest.distance, data_.report_min_clearance - 1e-4);
    EXPECT_LE(data_.tightest.distance, data_.report_min_clearance + 3e-3);
  }

  // Independent of the planner: a found conservative path keeps every link out of every
  // circle (plus the clearance) at every sampled point of the motion.
  if (report_.status == Status::kOk && report_.options.cell_mode == CellMode::kConservative && data_.tightest.valid) {
    EXPECT_GE(data_.tightest.distance, report_.scenario.clearance - 1e-9)
        << "the drawn motion enters K" << data_.tightest.obstacle + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, Figures,
    ::testing::Values(Case{nullptr, CellMode::kConservative}, Case{"002_link_radii.yaml", CellMode::kConservative},
                      Case{"003_overlap.yaml", CellMode::kConservative},
                      Case{"004_base_upper_arm.yaml", CellMode::kConservative},
                      Case{"007_elbow_flip.yaml", CellMode::kConservative},
                      Case{"008_no_path_wall.yaml", CellMode::kConservative},
                      Case{"011_center_only.yaml", CellMode::kCenter},
                      Case{"012_start_eq_goal.yaml", CellMode::kConservative},
                      Case{"013_start_blocked.yaml", CellMode::kConservative},
                      Case{"014_big_grid.yaml", CellMode::kConservative},
                      Case{"workcell/pick_place_cell.yaml", CellMode::kConservative},
                      Case{"workcell/000_mixed.yaml", CellMode::kConservative},
                      Case{"workcell/003_collide_goal.yaml", CellMode::kConservative},
                      Case{"workcell/011_keep_in.yaml", CellMode::kCenter}),
    [](const ::testing::TestParamInfo<Case>& i) {
      std::string n = i.param.file ? i.param.file : "reference";
      n = n.substr(0, n.find('.'));
      for (char& ch : n)
        if (ch == '/') ch = '_';
      return n + (i.param.mode == CellMode::kCenter ? "_center" : "");
    });

// ---------------------------------------------------------------------------------------------
// Workcells: the polygons, boxes and fence drawn where the file puts them (read independently
// with cli/workcell_geometry.hpp; pixels mapped back to metres with the figures' own frame).

namespace wg = workcell_geometry;

std::vector<wg::P> svgPoints(const std::string& s, const plot::WorkspaceFrame& f) {
  std::vector<wg::P> out;
  for (const auto& p : polylinePoints(s)) out.push_back(wg::P{(p.first - f.cx) / f.s, (f.cy - p.second) / f.s});
  return out;
}

void expectSameCorners(const std::vector<wg::P>& drawn, const std::vector<wg::P>& file, double tol, const std::string& what) {
  ASSERT_EQ(drawn.size(), file.size()) << what;
  for (std::size_t i = 0; i < file.size(); ++i) {
    EXPECT_NEAR(drawn[i].x, file[i].x, tol) << what << " vertex " << i;
    EXPECT_NEAR(drawn[i].y, file[i].y, tol) << what << " vertex " << i;
  }
}

/// The numbers in a text, in order ("(0.12, -0.52) (0.3, -0.4)" -> 0.12, -0.52, 0.3, -0.4).
std::vector<double> numbersIn(const std::string& s) {
  std::vector<double> out;
  for (std::size_t i = 0; i < s.size();) {
    if (std::isdigit(static_cast<unsigned char>(s[i])) || ((s[i] == '-' || s[i] == '.') && i + 1 < s.size() &&
                                                            std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      std::size_t used = 0;
      out.push_back(std::stod(s.substr(i), &used));
      i += used;
    } else {
      ++i;
    }
  }
  return out;
}

/// The table cells (<td>...</td>) of the index.html row of one obstacle.
std::vector<std::string> htmlRow(const std::string& html, const std::string& label) {
  std::vector<std::string> cells;
  const std::size_t b = html.find("<tr class=\"obstacle\" data-obstacle=\"" + label + "\">");
  if (b == std::string::npos) return cells;
  const std::size_t e = html.find("</tr>", b);
  for (std::size_t p = html.find("<td", b); p < e; p = html.find("<td", p + 1)) {
    const std::size_t open = html.find('>', p) + 1;
    cells.push_back(html.substr(open, html.find("</td>", open) - open));
  }
  return cells;
}

class WorkcellFigures : public ::testing::TestWithParam<const char*> {};

TEST_P(WorkcellFigures, ShapesAndFenceAreDrawnAtTheirCoordinatesAndListed) {
  const std::string path = std::string(SCARA_PLANNER_SCENARIO_DIR) + "/workcell/" + GetParam();
  const wg::Cell cell = wg::load(path);
  Scenario s;
  std::string error;
  ASSERT_TRUE(readScenarioFile(path, &s, &error)) << error;
  const RunReport r = runScenario(s, RunOptions{});
  const plot::PlotData d = plot::plotDataFrom(r);
  const plot::WorkspaceFrame f = plot::WorkspaceFrame::fit(d);
  const double tol = 0.006 / f.s;  // points are printed to 0.01 px
  const bool has_fence = !cell.obstacles.empty() && cell.obstacles.back().kind == "keep_in";
  const std::size_t n_obstacles = cell.obstacles.size() - (has_fence ? 1 : 0);

  for (const char* figure : {"workspace", "motion"}) {
    SCOPED_TRACE(figure);
    const XmlNode root = parseOrFail(std::string(figure) == "workspace" ? plot::workspaceSvg(d) : plot::motionSvg(d), figure);
    std::vector<const XmlNode*> groups;
    for (const XmlNode* g : root.all("g"))
      if (g->attr("class") && *g->attr("class") == "obstacle") groups.push_back(g);
    ASSERT_EQ(groups.size(), n_obstacles);
    for (std::size_t k = 0; k < n_obstacles; ++k) {
      const wg::Obstacle& o = cell.obstacles[k];
      const std::string label = "K" + std::to_string(k + 1);
      EXPECT_EQ(*groups[k]->attr("data-obstacle"), label);
      EXPECT_EQ(*groups[k]->attr("data-kind"), o.kind) << label;
      if (o.kind == "circle") {
        const auto circles = groups[k]->all("circle");
        const XmlNode* shape = nullptr;
        for (const XmlNode* c : circles)
          if (c->attr("class") && *c->attr("class") == "obstacle-shape") shape = c;
        ASSERT_NE(shape, nullptr) << label;
        EXPECT_NEAR((number(*shape, "cx") - f.cx) / f.s, o.centre.x, tol) << label;
        EXPECT_NEAR((f.cy - number(*shape, "cy")) / f.s, o.centre.y, tol) << label;
        EXPECT_NEAR(number(*shape, "r") / f.s, o.radius, tol) << label;
      } else {
        const auto polys = groups[k]->all("polygon");
        const XmlNode* shape = nullptr;
        for (const XmlNode* p : polys)
          if (p->attr("class") && *p->attr("class") == "obstacle-shape") shape = p;
        ASSERT_NE(shape, nullptr) << label << " is not drawn as a polygon";
        EXPECT_NE(*shape->attr("fill"), "none") << label << " is not filled";
        expectSameCorners(svgPoints(*shape->attr("points"), f), o.corners, tol, label);
      }
    }
    const XmlNode* fence = root.findBy("id", "keep-in");
    ASSERT_EQ(fence != nullptr, has_fence);
    if (has_fence) {
      const XmlNode* outline = nullptr;
      for (const XmlNode* p : fence->all("polygon"))
        if (*p->attr("class") == "fence-outline") outline = p;
      ASSERT_NE(outline, nullptr);
      EXPECT_EQ(*outline->attr("fill"), "none");
      ASSERT_NE(outline->attr("stroke-dasharray"), nullptr) << "the fence outline is not dashed";
      expectSameCorners(svgPoints(*outline->attr("points"), f), cell.obstacles.back().corners, tol, "fence");
    }
  }

  // index.html lists every obstacle and the fence with its kind and its vertices.
  const std::string html = plot::indexHtml(d);
  for (std::size_t k = 0; k < cell.obstacles.size(); ++k) {
    const wg::Obstacle& o = cell.obstacles[k];
    const std::string label = o.kind == "keep_in" ? "fence" : "K" + std::to_string(k + 1);
    const std::vector<std::string> row = htmlRow(html, label);
    ASSERT_GE(row.size(), 3u) << label << " missing from index.html";
    const char* kind_text = o.kind == "keep_in" ? "keep-in fence" : o.kind.c_str();
    EXPECT_EQ(row[1].rfind(kind_text, 0), 0u) << label << ": " << row[1];
    const std::vector<double> v = numbersIn(row[2]);
    if (o.kind == "circle") {
      ASSERT_EQ(v.size(), 3u) << row[2];
      EXPECT_NEAR(v[0], o.centre.x, 1e-4);
      EXPECT_NEAR(v[1], o.centre.y, 1e-4);
      EXPECT_NEAR(v[2], o.radius, 1e-4);
    } else {
      ASSERT_EQ(v.size(), 2 * o.corners.size()) << row[2];
      for (std::size_t i = 0; i < o.corners.size(); ++i) {
        EXPECT_NEAR(v[2 * i], o.corners[i].x, 6e-5) << label << " vertex " << i;
        EXPECT_NEAR(v[2 * i + 1], o.corners[i].y, 6e-5) << label << " vertex " << i;
      }
    }
  }

  // cspace.svg: the legend names every obstacle and the fence by kind; every cell whose centre
  // collides with an obstacle (found here) is in that obstacle's attribution.
  const XmlNode croot = parseOrFail(plot::cspaceSvg(d), "cspace.svg");
  std::map<std::string, std::string> legend;
  for (const XmlNode* t : croot.all("text"))
    if (t->attr("class") && *t->attr("class") == "legend-obstacle") legend[*t->attr("data-obstacle")] = t->text;
  ASSERT_EQ(legend.size(), std::min<std::size_t>(cell.obstacles.size(), 12));
  ASSERT_LE(cell.obstacles.size(), 12u) << "the legend lists the first 12 only";
  for (std::size_t k = 0; k < cell.obstacles.size(); ++k) {
    const wg::Obstacle& o = cell.obstacles[k];
    const std::string label = o.kind == "keep_in" ? "fence" : "K" + std::to_string(k + 1);
    ASSERT_TRUE(legend.count(label)) << label;
    EXPECT_NE(legend[label].find(o.kind == "keep_in" ? "fence" : o.kind), std::string::npos) << legend[label];
  }
  if (d.grid.cellCount() > 40000) return;  // the centre check below is for coarse grids
  std::map<std::string, std::set<std::pair<int, int>>> attributed;
  const XmlNode* attribution = croot.findBy("id", "attribution");
  ASSERT_NE(attribution, nullptr);
  for (const XmlNode* p : attribution->all("path")) {
    std::vector<std::pair<int, int>> pc;
    addRunPathCells(*p->attr("d"), &pc);
    attributed[*p->attr("data-obstacle")].insert(pc.begin(), pc.end());
  }
  for (std::size_t k = 0; k < cell.obstacles.size(); ++k) {
    const std::string label = cell.obstacles[k].kind == "keep_in" ? "fence" : "K" + std::to_string(k + 1);
    std::size_t colliding = 0, missing = 0;
    for (int col = 0; col < d.grid.cols(); ++col)
      for (int row = 0; row < d.grid.rows(); ++row) {
        const double m = wg::obstacleMargin(cell, k, radToDeg(d.grid.centre(0, col)), radToDeg(d.grid.centre(1, row)));
        if (m >= -1e-7) continue;
        ++colliding;
        missing += !attributed[label].count({col, row});
      }
    EXPECT_EQ(missing, 0u) << label << ": " << missing << " of " << colliding << " colliding cell centres not attributed";
  }
}

INSTANTIATE_TEST_SUITE_P(Workcells, WorkcellFigures,
                         ::testing::Values("pick_place_cell.yaml", "001_keep_in.yaml", "006_keep_in.yaml",
                                           "011_keep_in.yaml", "005_mixed.yaml"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           const std::string n = i.param;
                           return n.substr(0, n.find('.'));
                         });

TEST(WorkcellFigures, TheFenceIsAttributedWhereItBlocks) {
  // 006_keep_in: the fence is the closest obstacle of the planned motion and blocks forearm
  // cells; those carry the fence's label in the C-space figure.
  const std::string path = std::string(SCARA_PLANNER_SCENARIO_DIR) + "/workcell/006_keep_in.yaml";
  const wg::Cell cell = wg::load(path);
  Scenario s;
  std::string error;
  ASSERT_TRUE(readScenarioFile(path, &s, &error)) << error;
  const plot::PlotData d = plot::plotDataFrom(runScenario(s, RunOptions{}));
  std::size_t colliding = 0;
  for (int col = 0; col < d.grid.cols(); ++col)
    for (int row = 0; row < d.grid.rows(); ++row)
      colliding += wg::obstacleMargin(cell, cell.obstacles.size() - 1, radToDeg(d.grid.centre(0, col)),
                                      radToDeg(d.grid.centre(1, row))) < 0.0;
  ASSERT_GT(colliding, 0u) << "the fence of 006_keep_in blocks no cell centre";
  const XmlNode root = parseOrFail(plot::cspaceSvg(d), "cspace.svg");
  std::size_t fence_cells = 0;
  for (const XmlNode* p : root.findBy("id", "attribution")->all("path"))
    if (*p->attr("data-obstacle") == "fence") fence_cells += static_cast<std::size_t>(number(*p, "data-cells"));
  EXPECT_GE(fence_cells, colliding);
  EXPECT_EQ(d.attribution.back().upper_arm_cells + d.attribution.back().forearm_cells, fence_cells);
}

// ---------------------------------------------------------------------------------------------

TEST(FiguresSize, FineGridStaysSmallAndHasNoPerCellElements) {
  Scenario s = referenceScenario();
  s.step = {degToRad(0.1), degToRad(0.1)};  // 2400 x 2400
  const RunReport r = runScenario(s, RunOptions{});
  ASSERT_EQ(r.grid.cellCount(), 2400u * 2400u);
  const plot::PlotData d = plot::plotDataFrom(r);
  const std::string svg = plot::cspaceSvg(d);
  EXPECT_LT(svg.size(), 2u * 1024u * 1024u) << "cspace.svg of a 2400 x 2400 grid";
  const XmlNode root = parseOrFail(svg, "fine cspace.svg");
  EXPECT_EQ(root.findBy("id", "hover"), nullptr);
  EXPECT_EQ(number(root, "data-blocked-cells"), static_cast<double>(r.blocked_cells));
  std::printf("2400 x 2400 reference: %zu blocked cells, %zu runs, cspace.svg %zu bytes\n", r.blocked_cells,
              d.blocked_runs.size(), svg.size());
}

TEST(FiguresSize, ManyRunsSwitchToOnePathElement) {
  // More runs than kMaxRunRects: a synthetic striped C-space of 2400 x 2400 cells.
  Scenario s = referenceScenario();
  s.step = {degToRad(0.1), degToRad(0.1)};
  s.obstacles.clear();
  RunReport r = runScenario(s, RunOptions{});
  ASSERT_EQ(r.status, Status::kOk);
  for (int col = 0; col < r.grid.cols(); ++col)
    for (int row = 100; row < 2300; row += 200)
      for (int k = 0; k < 10; ++k) r.blocked_cell_ids.push_back(r.grid.id(Cell{col, row + k}));
  std::sort(r.blocked_cell_ids.begin(), r.blocked_cell_ids.end());
  r.blocked_cells = r.blocked_cell_ids.size();
  const plot::PlotData d = plot::plotDataFrom(r);
  ASSERT_GT(d.blocked_runs.size(), plot::kMaxRunRects);
  const std::string svg = plot::cspaceSvg(d);
  const XmlNode root = parseOrFail(svg, "striped cspace.svg");
  const XmlNode* blocked = root.findBy("id", "blocked");
  ASSERT_NE(blocked, nullptr);
  EXPECT_EQ(*blocked->attr("data-encoding"), "path");
  std::vector<std::pair<int, int>> cells;
  for (const XmlNode* p : blocked->all("path")) addRunPathCells(*p->attr("d"), &cells);
  EXPECT_EQ(cells.size(), r.blocked_cells);
  EXPECT_LT(svg.size(), 24u * d.blocked_runs.size() + 200000u);
}

TEST(FiguresTrajectory, KeyFramesAreTheTrajectorySamples) {
  // A report with a timed trajectory (filled here: the waypoints at 0.5 rad/s of joint-space
  // speed), so the trajectory branch is checked whatever the runner provides.
  RunReport r = runScenario(referenceScenario(), RunOptions{});
  ASSERT_EQ(r.status, Status::kOk);
  r.samples.clear();
  double t = 0.0;
  for (std::size_t i = 0; i < r.path.waypoints.size(); ++i) {
    if (i) t += (r.path.waypoints[i] - r.path.waypoints[i - 1]).norm() / 0.5;
    TrajectoryState st;
    st.t = t;
    st.q = r.path.waypoints[i];
    ASSERT_TRUE(r.samples.pushBack(st));
  }
  const plot::PlotData d = plot::plotDataFrom(r);
  ASSERT_TRUE(d.timeline_is_trajectory);
  EXPECT_NEAR(d.duration, t, 1e-12);
  const XmlNode root = parseOrFail(plot::motionSvg(d), "motion.svg");
  EXPECT_EQ(*root.attr("data-source"), "trajectory");
  EXPECT_EQ(number(root, "data-frames"), static_cast<double>(r.samples.size()));
  const auto anims = root.all("animateTransform");
  ASSERT_EQ(anims.size(), 2u);
  const auto keys = split(*anims[0]->attr("keyTimes"), ';');
  ASSERT_EQ(keys.size(), r.samples.size());
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_NEAR(std::stod(keys[i]), r.samples[i].t / t, 2e-6) << i;
  EXPECT_NEAR(number(root, "data-duration-s"), t, 1e-4);
}

TEST(FiguresTrajectory, LongTrajectoriesAreThinnedToTheCap) {
  RunReport r = runScenario(referenceScenario(), RunOptions{});
  ASSERT_EQ(r.status, Status::kOk);
  r.samples.clear();
  const std::size_t n = 5000;
  for (std::size_t i = 0; i < n; ++i) {
    TrajectoryState st;
    st.t = 0.004 * static_cast<double>(i);
    const double u = static_cast<double>(i) / (n - 1);
    st.q = (1 - u) * r.scenario.start + u * r.goal;
    ASSERT_TRUE(r.samples.pushBack(st));
  }
  const plot::PlotData d = plot::plotDataFrom(r);
  const XmlNode root = parseOrFail(plot::motionSvg(d), "motion.svg");
  EXPECT_EQ(number(root, "data-frames"), static_cast<double>(plot::kMaxKeyFrames));
  EXPECT_EQ(number(root, "data-timeline-points"), static_cast<double>(n));
  const auto q1 = split(*root.all("animateTransform")[0]->attr("values"), ';');
  EXPECT_NEAR(std::stod(q1.back()), radToDeg(r.goal.x()), 1e-3);
}

TEST(WritePlots, WritesFourFilesThatReferToEachOther) {
  const RunReport r = runScenario(referenceScenario(), RunOptions{});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("scara_viz_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::string error;
  ASSERT_TRUE(writePlots(r, (dir / "sub").string(), &error)) << error;
  for (const char* f : {"cspace.svg", "workspace.svg", "motion.svg", "index.html"}) {
    std::ifstream in(dir / "sub" / f);
    ASSERT_TRUE(in) << f;
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    if (std::string(f) != "index.html") {
      parseOrFail(text, f);
    } else {
      for (const char* svg : {"cspace.svg", "workspace.svg", "motion.svg"})
        EXPECT_NE(text.find(std::string("data=\"") + svg + "\""), std::string::npos) << svg;
      EXPECT_NE(text.find(std::to_string(r.blocked_cells) + " of 1600"), std::string::npos);
      EXPECT_NE(text.find(std::to_string(r.path.cell_ids.size()) + " cells"), std::string::npos);
    }
  }
  // A directory that cannot be created is an error with a message, not a crash.
  std::ofstream(dir / "file") << "x";
  error.clear();
  EXPECT_FALSE(writePlots(r, (dir / "file" / "sub").string(), &error));
  EXPECT_FALSE(error.empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
