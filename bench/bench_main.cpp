// scara_bench: one run of every peer on every problem (see bench/README.md).
//
//   scara_bench [--quick] [--only NAME] [--out results.json] [--md table.md]
//               [--extra-rows rows.json] [--no-ompl]
//
// The parent process runs each (problem, peer) pair in a child process (this same program with
// --child PEER INDEX) so that every configuration's peak RSS is its own, collects the rows the
// children print, checks that every grid search found the same optimal cost (exit status 1 and
// a loud message otherwise), adds the ratios and the target verdicts, prints the table and
// writes the JSON.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "bench_common.hpp"

namespace scara_bench {
namespace {

struct Options {
  bool quick = false;
  bool ompl = true;
  std::string only;
  std::string out = "results.json";
  std::string md;
  std::string extra_rows;
};

/// Runs `self --child peer index [--quick]`, returns its rows with peak_rss_kb filled in.
Json runChild(const std::string& peer, std::size_t index, bool quick) {
  int fd[2];
  if (pipe(fd) != 0) {
    std::perror("pipe");
    std::exit(2);
  }
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("fork");
    std::exit(2);
  }
  if (pid == 0) {
    dup2(fd[1], STDOUT_FILENO);
    close(fd[0]);
    close(fd[1]);
    const std::string idx = std::to_string(index);
    const char* argv[] = {"scara_bench", "--child", peer.c_str(), idx.c_str(), quick ? "--quick" : nullptr, nullptr};
    execv("/proc/self/exe", const_cast<char* const*>(argv));
    std::perror("execv");
    _exit(127);
  }
  close(fd[1]);
  std::string out;
  char buf[65536];
  ssize_t k;
  while ((k = read(fd[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(k));
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  std::memset(&ru, 0, sizeof ru);
  if (wait4(pid, &status, 0, &ru) < 0) {
    std::perror("wait4");
    std::exit(2);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "scara_bench: FAILED: child '%s' for problem %zu ended with status %d\n", peer.c_str(),
                 index, status);
    std::exit(1);
  }
  Json rows = Json::parse(out);
  for (Json& r : rows) r["peak_rss_kb"] = ru.ru_maxrss;  // Linux: kilobytes
  return rows;
}

int childMain(const std::string& peer, std::size_t index, bool quick) {
  Json rows = Json::array();
  if (peer != "baseline") {
    const std::vector<Problem> problems = allProblems();
    if (index >= problems.size()) return 2;
    const Problem& pr = problems[index];
    if (peer == "scara") rows = runScaraChild(pr, quick);
    else if (peer == "scara_fresh") rows = runScaraFreshChild(pr, quick);
    else if (peer == "boost") rows = runBoostChild(pr, quick);
    else if (peer == "flood") rows = runFloodChild(pr, quick);
    else if (peer == "dijkstra") rows = runDijkstraChild(pr, quick);
    else if (peer == "ompl") rows = runOmplChild(pr, quick);
    else if (peer == "paired") rows = runPairedChild(pr, quick);
    else return 2;
  }
  const std::string s = rows.dump();
  std::fwrite(s.data(), 1, s.size(), stdout);
  return 0;
}

// ---------------------------------------------------------------------------------------------

double num(const Json& v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

std::string keyOf(const Json& r) {
  std::ostringstream s;
  s << r["problem"].get<std::string>() << "@" << num(r["step_deg"]);
  return s.str();
}

/// Rows of one (problem, step), addressed by "peer/phase".
using Group = std::map<std::string, Json*>;

Json* find(Group& g, const std::string& peer_phase) {
  auto it = g.find(peer_phase);
  return it == g.end() ? nullptr : it->second;
}

double med(Group& g, const std::string& pp) {
  Json* r = find(g, pp);
  return r ? num((*r)["median_ms"]) : std::numeric_limits<double>::quiet_NaN();
}

std::string fmt(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

bool sameCost(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a)); }

struct Verdict {
  std::string target, where, measured;
  bool met;
  bool measured_ok;
};

}  // namespace
}  // namespace scara_bench

int main(int argc, char** argv) {
  using namespace scara_bench;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "scara_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--child") {
      const std::string peer = next();
      const std::size_t index = std::stoul(next());
      const bool quick = i + 1 < argc && std::string(argv[i + 1]) == "--quick";
      return childMain(peer, index, quick);
    }
    if (a == "--quick") o.quick = true;
    else if (a == "--no-ompl") o.ompl = false;
    else if (a == "--only") o.only = next();
    else if (a == "--out") o.out = next();
    else if (a == "--md") o.md = next();
    else if (a == "--extra-rows") o.extra_rows = next();
    else {
      std::fprintf(stderr, "usage: scara_bench [--quick] [--only NAME] [--out FILE] [--md FILE] "
                           "[--extra-rows FILE] [--no-ompl]\n");
      return 2;
    }
  }

  const auto t_begin = Clock::now();
  const std::vector<Problem> problems = allProblems();
  Json all = Json::array();
  {
    Json base = runChild("baseline", 0, o.quick);
    Problem none;
    none.name = "(none)";
    Json r = makeRow(none, "bench", "baseline_rss");
    r["step_deg"] = nullptr;
    r["note"] = "peak RSS of an idle child (program and libraries only); subtract to see a peer's own memory";
    struct rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    r["peak_rss_kb"] = ru.ru_maxrss;
    all.push_back(r);
  }
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& pr = problems[i];
    if (!o.only.empty() && pr.name != o.only) continue;
    std::vector<std::string> peers = {"scara", "scara_fresh", "boost", "dijkstra", "flood"};
    if (o.ompl && pr.run_ompl) peers.push_back("ompl");
    if (o.ompl) peers.push_back("paired");
    for (const std::string& peer : peers) {
      std::fprintf(stderr, "[%6.1f s] %s @ %g deg: %s\n", msBetween(t_begin, Clock::now()) / 1000.0, pr.name.c_str(),
                   pr.step_deg, peer.c_str());
      for (Json& r : runChild(peer, i, o.quick)) all.push_back(r);
    }
  }
  if (!o.extra_rows.empty()) {
    std::ifstream in(o.extra_rows);
    if (in) {
      Json extra = Json::parse(in, nullptr, false);
      if (extra.is_array())
        for (Json& r : extra) all.push_back(r);
      else
        std::fprintf(stderr, "scara_bench: ignoring %s: not a JSON array\n", o.extra_rows.c_str());
    }
  }

  // Group rows by (problem, step); OMPL rows of a scenario measured once apply to every step.
  std::map<std::string, Group> groups;
  std::vector<std::string> order;
  std::map<std::string, std::vector<Json*>> ompl_by_problem;
  for (Json& r : all) {
    if (r["peer"] == "bench" || r["peer"] == "target") continue;
    const std::string k = keyOf(r);
    if (!groups.count(k)) order.push_back(k);
    groups[k][r["peer"].get<std::string>() + "/" + r["phase"].get<std::string>()] = &r;
    const std::string phase = r["phase"].get<std::string>();
    const bool paired = phase.size() > 7 && phase.compare(phase.size() - 7, 7, "_paired") == 0;
    if (r["peer"].get<std::string>().rfind("ompl", 0) == 0 && !paired)
      ompl_by_problem[r["problem"].get<std::string>()].push_back(&r);
  }

  // Cost agreement and ratios.
  bool mismatch = false;
  std::vector<Verdict> verdicts;
  for (const std::string& k : order) {
    Group& g = groups[k];
    Json* ours = find(g, "scara/search");
    if (!ours) continue;
    const double c = num((*ours)["cost_deg"]);
    for (const char* other : {"boost/search", "dijkstra/search", "scara/end_to_end", "scara/end_to_end_eager",
                              "scara/end_to_end_paired", "scara/search_astar"}) {
      Json* r = find(g, other);
      if (!r) continue;
      const double oc = num((*r)["cost_deg"]);
      if (!sameCost(c, oc)) {
        mismatch = true;
        std::fprintf(stderr, "\n*** COST MISMATCH on %s: scara/search %.12g deg vs %s %.12g deg ***\n\n", k.c_str(), c,
                     other, oc);
        (*r)["status"] = "COST_MISMATCH";
      }
    }
    if (Json* r = find(g, "boost/search_center"); r && (*r)["status"] == "COST_MISMATCH") {
      mismatch = true;
      std::fprintf(stderr, "\n*** COST MISMATCH on %s (centre grid): %s ***\n\n", k.c_str(),
                   (*r)["note"].get<std::string>().c_str());
    }
    const double s = med(g, "scara/search");
    (*ours)["ratio_boost"] = jnum(med(g, "boost/search") / s);
    (*ours)["ratio_flood"] = jnum(s / med(g, "flood_fill/sweep"));
    if (Json* r = find(g, "scara/cspace_center")) (*r)["ratio_per_cell"] = jnum(med(g, "boost/cspace_per_cell") / med(g, "scara/cspace_center"));
    if (Json* r = find(g, "scara/cspace")) (*r)["ratio_per_cell"] = jnum(med(g, "boost/cspace_per_cell") / med(g, "scara/cspace"));
    if (Json* r = find(g, "scara/end_to_end")) (*r)["ratio_boost"] = jnum(med(g, "boost/end_to_end") / med(g, "scara/end_to_end"));
    if (Json* r = find(g, "scara/search_astar")) {
      (*r)["ratio_boost"] = jnum(med(g, "boost/search") / med(g, "scara/search_astar"));
      (*r)["ratio_flood"] = jnum(med(g, "scara/search_astar") / med(g, "flood_fill/sweep"));
    }
  }

  // Target verdicts, from the figures of this run.
  auto verdict = [&](const std::string& target, const std::string& where, double value, const std::string& unit,
                     bool met) {
    verdicts.push_back(Verdict{target, where, std::isfinite(value) ? fmt(value) + " " + unit : "not measured",
                               std::isfinite(value) && met, std::isfinite(value)});
  };
  for (const std::string& k : order) {
    Group& g = groups[k];
    if (!find(g, "scara/search")) continue;
    const double ratio = med(g, "boost/search") / med(g, "scara/search");
    const bool same = find(g, "boost/search") && (*find(g, "boost/search"))["status"] == "ok";
    verdict("search >= 5x faster than Boost astar_search, same cost", k, ratio, "x", ratio >= 5.0 && same);
  }
  for (const std::string& k : order) {
    Group& g = groups[k];
    Json* r = find(g, "scara/cspace");
    if (!r || std::fabs(num((*r)["step_deg"]) - 0.1) > 1e-12) continue;
    const double ms = med(g, "scara/cspace");
    verdict("exact C-space at 0.1 deg < 20 ms (conservative)", k, ms, "ms", ms < 20.0);
    const double rc = med(g, "boost/cspace_per_cell") / med(g, "scara/cspace_center");
    verdict("C-space >= 10x faster than the per-cell test (centre vs centre)", k, rc, "x", rc >= 10.0);
    const double rk = med(g, "boost/cspace_per_cell") / ms;
    verdict("C-space >= 10x faster than the per-cell test (conservative vs centre)", k, rk, "x", rk >= 10.0);
    const double e2e = med(g, "scara/end_to_end");
    verdict("0.1 deg end to end < 300 ms", k, e2e, "ms", e2e < 300.0);
    const double rss = num((*find(g, "scara/end_to_end"))["peak_rss_kb"]) / 1024.0;
    verdict("0.1 deg peak memory < 100 MB (whole child process, reused planner)", k, rss, "MB", rss < 100.0);
    if (Json* f = find(g, "scara/end_to_end_fresh")) {
      const double frss = num((*f)["peak_rss_kb"]) / 1024.0;
      verdict("0.1 deg peak memory < 100 MB (whole child process, one fresh planner)", k, frss, "MB", frss < 100.0);
    }
  }
  {
    Group& g = groups["reference_mr401@6"];
    const double us = med(g, "scara/end_to_end") * 1000.0;
    verdict("reference case end to end (C-space + search + path) < 25 us", "reference_mr401@6", us, "us", us < 25.0);
    const double pipe = med(g, "scara/pipeline");
    verdict("reference case whole pipeline (with shortening and timing) < 1 ms", "reference_mr401@6", pipe, "ms",
            pipe < 1.0);
  }
  for (const std::string& k : order) {
    Group& g = groups[k];
    Json* e2e = find(g, "scara/end_to_end");
    if (!e2e) continue;
    const std::string problem = (*e2e)["problem"];
    // The OMPL rows of this (problem, step); those it lacks from the problem's own OMPL child
    // (run at its first step only when the start and goal do not depend on the step).
    Group og;
    for (auto& [pp, r] : g)
      if (pp.rfind("ompl", 0) == 0) og[pp] = r;
    for (Json* r : ompl_by_problem[problem]) {
      const std::string pp = (*r)["peer"].get<std::string>() + "/" + (*r)["phase"].get<std::string>();
      if (!og.count(pp)) og[pp] = r;
    }
    if (og.empty()) continue;
    // Time to a first path: from the paired child (ours and RRTConnect alternating in one
    // process, so that both see the same machine) when it ran, else from the separate children.
    const bool paired = find(g, "scara/end_to_end_paired") && find(og, "ompl_rrtconnect/first_path_paired");
    const double ours_ms = paired ? med(g, "scara/end_to_end_paired") : med(g, "scara/end_to_end");
    const double rrtc = paired ? med(og, "ompl_rrtconnect/first_path_paired") : med(og, "ompl_rrtconnect/first_path");
    verdict(std::string("time to a first path below RRTConnect's (ratio RRTConnect / ours") +
                (paired ? ", paired)" : ")"),
            k, rrtc / ours_ms, "x", ours_ms < rrtc);
    double ours_len = num((*e2e)["length_deg"]);
    std::string which = "grid path";
    if (Json* sh = find(g, "scara/shorten"); sh && (*sh)["status"] == "ok") {
      ours_len = num((*sh)["length_deg"]);
      which = "shortened path";
    }
    Json* star = find(og, "ompl_rrtstar/budget_1s");
    const double star_len = star ? num((*star)["length_deg"]) : std::numeric_limits<double>::quiet_NaN();
    // Equal within 1e-6 relative is a tie (both found the same, e.g. straight, path), not shorter.
    const bool tie = std::fabs(ours_len - star_len) <= 1e-6 * star_len;
    verdicts.push_back(Verdict{"final path shorter than RRT* after 1 s", k,
                               fmt(ours_len, "%.3f") + " deg (" + which + ") vs " + fmt(star_len, "%.3f") + " deg" +
                                   (tie ? " (a tie)" : ""),
                               std::isfinite(ours_len) && std::isfinite(star_len) && ours_len < star_len && !tie,
                               std::isfinite(star_len)});
  }
  {
    double ros = std::numeric_limits<double>::quiet_NaN();
    for (Json& r : all)
      if (r["peer"] == "ros" && r["phase"] == "plan_service") ros = num(r["median_ms"]);
    verdict("ROS plan service round trip, reference case, median < 2 ms", "reference_mr401@6", ros, "ms", ros < 2.0);
  }
  for (const Verdict& v : verdicts) {
    Problem none;
    none.name = v.where;
    Json r = makeRow(none, "target", v.target);
    r["step_deg"] = nullptr;
    r["status"] = v.met ? "met" : (v.measured_ok ? "NOT_MET" : "not_measured");
    r["note"] = v.measured;
    all.push_back(r);
  }

  // The table.
  std::ostringstream md;
  md << "| problem @ step | peer | phase | median ms | min ms | max ms | reps | expanded | ns/exp | cost deg | "
        "length deg | peak RSS MB | ratios |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  std::printf("\n%-22s %-16s %-18s %10s %10s %10s %5s %9s %7s %9s %9s %7s  %s\n", "problem@step", "peer", "phase",
              "median_ms", "min_ms", "max_ms", "reps", "expanded", "ns/exp", "cost_deg", "len_deg", "RSS_MB", "ratios");
  for (const std::string& k : order) {
    for (Json& r : all) {
      if (r["peer"] == "bench" || r["peer"] == "target" || keyOf(r) != k) continue;
      std::string ratios;
      if (r.contains("ratio_boost") && r["ratio_boost"].is_number()) ratios += "Boost/ours " + fmt(num(r["ratio_boost"]), "%.1f") + "x ";
      if (r.contains("ratio_flood") && r["ratio_flood"].is_number()) ratios += "ours/flood " + fmt(num(r["ratio_flood"]), "%.2f") + "x ";
      if (r.contains("ratio_per_cell") && r["ratio_per_cell"].is_number()) ratios += "per-cell/ours " + fmt(num(r["ratio_per_cell"]), "%.1f") + "x ";
      if (r["status"] != "ok") ratios += "[" + r["status"].get<std::string>() + "] ";
      if (r["status"] == "not_measured") ratios += r["note"].get<std::string>();
      const double rss = num(r["peak_rss_kb"]) / 1024.0;
      std::printf("%-22s %-16s %-18s %10s %10s %10s %5s %9s %7s %9s %9s %7s  %s\n", k.c_str(),
                  r["peer"].get<std::string>().c_str(), r["phase"].get<std::string>().c_str(),
                  fmt(num(r["median_ms"])).c_str(), fmt(num(r["min_ms"])).c_str(), fmt(num(r["max_ms"])).c_str(),
                  fmt(num(r["reps"]), "%.0f").c_str(), fmt(num(r["expanded"]), "%.0f").c_str(),
                  fmt(num(r["ns_per_expansion"]), "%.1f").c_str(), fmt(num(r["cost_deg"]), "%.2f").c_str(),
                  fmt(num(r["length_deg"]), "%.2f").c_str(), fmt(rss, "%.1f").c_str(), ratios.c_str());
      md << "| " << k << " | " << r["peer"].get<std::string>() << " | " << r["phase"].get<std::string>() << " | "
         << fmt(num(r["median_ms"])) << " | " << fmt(num(r["min_ms"])) << " | " << fmt(num(r["max_ms"])) << " | "
         << fmt(num(r["reps"]), "%.0f") << " | " << fmt(num(r["expanded"]), "%.0f") << " | "
         << fmt(num(r["ns_per_expansion"]), "%.1f") << " | " << fmt(num(r["cost_deg"]), "%.2f") << " | "
         << fmt(num(r["length_deg"]), "%.2f") << " | " << fmt(rss, "%.1f") << " | " << ratios << " |\n";
    }
  }
  std::printf("\nbaseline RSS of an idle child: %.1f MB\n", num(all[0]["peak_rss_kb"]) / 1024.0);
  std::printf("\nTargets (measured in this run):\n");
  md << "\n| target | where | measured | verdict |\n|---|---|---|---|\n";
  for (const Verdict& v : verdicts) {
    const char* s = v.met ? "met" : (v.measured_ok ? "NOT MET" : "not measured");
    std::printf("  %-8s %-78s %-24s %s\n", s, v.target.c_str(), v.where.c_str(), v.measured.c_str());
    md << "| " << v.target << " | " << v.where << " | " << v.measured << " | " << s << " |\n";
  }
  const double total_s = msBetween(t_begin, Clock::now()) / 1000.0;
  std::printf("\nwhole run: %.1f s\n", total_s);

  std::ofstream(o.out) << all.dump(1) << "\n";
  if (!o.md.empty()) std::ofstream(o.md) << md.str();
  std::fprintf(stderr, "wrote %s%s%s\n", o.out.c_str(), o.md.empty() ? "" : " and ", o.md.c_str());
  if (mismatch) {
    std::fprintf(stderr, "scara_bench: FAILED: the grid searches disagree on the optimal cost (see above)\n");
    return 1;
  }
  return 0;
}
