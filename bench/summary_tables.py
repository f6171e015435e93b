#!/usr/bin/env python3
"""Prints the summary tables of doc/performance.md from bench/results.json (Markdown).

Usage: bench/summary_tables.py [bench/results.json]
One row per (problem, step): C-space, the default search (jump points) and plain A* against
Boost.Graph and the flood fill, end to end, pipeline, memory, costs; then OMPL, the paired
time-to-first-path rounds (the planner and RRTConnect alternating in one process) and the targets.
"""
import json
import sys


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "bench/results.json"
    rows = json.load(open(path))
    groups, order = {}, []
    for r in rows:
        if r["peer"] in ("bench", "target"):
            continue
        key = (r["problem"], r["step_deg"])
        if key not in groups:
            groups[key] = {}
            order.append(key)
        groups[key][r["peer"] + "/" + r["phase"]] = r

    def med(g, k):
        r = g.get(k)
        return r["median_ms"] if r and r.get("median_ms") is not None else None

    def f(v, spec="%.3g"):
        return "-" if v is None else spec % v

    print("| problem @ step | cells | C-space ms (conservative / centre / per-cell) | search ms: scara (jump points) / "
          "scara A* / Boost / flood fill | expanded: jump points / A* / Boost | Boost / scara | Boost / scara A* | "
          "end to end ms (default / deferral off) | pipeline ms | peak RSS MB (reused / fresh) | cost deg | grid / shortened length deg |")
    print("|---|---:|---|---|---|---:|---:|---:|---:|---|---:|---|")
    for key in order:
        g = groups[key]
        s = g.get("scara/search")
        if not s:
            continue
        b = med(g, "boost/search")
        ours, astar = med(g, "scara/search"), med(g, "scara/search_astar")
        e2e = g.get("scara/end_to_end", {})
        fresh = g.get("scara/end_to_end_fresh", {})
        sh = g.get("scara/shorten", {})
        rss = lambda r: f(r.get("peak_rss_kb") / 1024.0, "%.1f") if r.get("peak_rss_kb") else "-"
        print("| %s @ %g | %s | %s / %s / %s | %s / %s / %s / %s | %s / %s / %s | %s | %s | %s / %s | %s | %s / %s | %s | %s / %s |" % (
            key[0], key[1], s.get("cells", "-"),
            f(med(g, "scara/cspace")), f(med(g, "scara/cspace_center")), f(med(g, "boost/cspace_per_cell")),
            f(ours), f(astar), f(b), f(med(g, "flood_fill/sweep")),
            s.get("expanded", "-"), g.get("scara/search_astar", {}).get("expanded", "-"),
            g.get("boost/search", {}).get("expanded", "-"),
            f(b / ours if b and ours else None, "%.1f"), f(b / astar if b and astar else None, "%.2f"),
            f(med(g, "scara/end_to_end")), f(med(g, "scara/end_to_end_eager")), f(med(g, "scara/pipeline")), rss(e2e), rss(fresh),
            f(s.get("cost_deg"), "%.3f"), f(e2e.get("length_deg"), "%.2f"), f(sh.get("length_deg"), "%.2f")))

    print()
    print("| problem | OMPL RRTConnect first path ms (median, min-max) | its length deg / after simplify | "
          "RRT* 0.1 s length deg | RRT* 1 s length deg (min-max) |")
    print("|---|---|---|---|---|")
    for key in order:
        g = groups[key]
        c = g.get("ompl_rrtconnect/first_path")
        if not c:
            continue
        simp = g.get("ompl_rrtconnect/simplified", {})
        s01 = g.get("ompl_rrtstar/budget_0.1s", {})
        s1 = g.get("ompl_rrtstar/budget_1s", {})
        print("| %s @ %g | %s (%s-%s) | %s / %s | %s | %s |" % (
            key[0], key[1], f(c["median_ms"]), f(c.get("min_ms")), f(c.get("max_ms")),
            f(c.get("length_deg"), "%.1f"), f(simp.get("length_deg"), "%.1f"), f(s01.get("length_deg"), "%.1f"),
            f(s1.get("length_deg"), "%.2f") +
            (" (%s-%s)" % (f(s1.get("length_min_deg"), "%.2f"), f(s1.get("length_max_deg"), "%.2f")) if s1 else "")))

    paired = [key for key in order if groups[key].get("scara/end_to_end_paired")]
    if paired:
        print()
        print("| problem @ step | scara end to end ms (median, min-max) | RRTConnect first path ms (median, min-max) | "
              "RRTConnect / scara |")
        print("|---|---|---|---:|")
        for key in paired:
            g = groups[key]
            o, c = g["scara/end_to_end_paired"], g.get("ompl_rrtconnect/first_path_paired", {})
            ratio = c["median_ms"] / o["median_ms"] if c.get("median_ms") and o.get("median_ms") else None
            print("| %s @ %g | %s (%s-%s) | %s (%s-%s) | %s |" % (
                key[0], key[1], f(o["median_ms"]), f(o.get("min_ms")), f(o.get("max_ms")), f(c.get("median_ms")),
                f(c.get("min_ms")), f(c.get("max_ms")), f(ratio, "%.2f")))

    for r in rows:
        if r["peer"] == "ros":
            print()
            break
    for r in rows:
        if r["peer"] == "ros":
            print("ROS %s: median %s ms (min %s, max %s)" % (r["phase"], f(r.get("median_ms")), f(r.get("min_ms")),
                                                           f(r.get("max_ms"))))

    targets = [r for r in rows if r["peer"] == "target"]
    if targets:
        met = sum(1 for r in targets if r["status"] == "met")
        print()
        print("%d of %d targets met." % (met, len(targets)))
        print()
        print("| target | where | measured | verdict |")
        print("|---|---|---|---|")
        for r in targets:
            print("| %s | %s | %s | %s |" % (r["phase"], r["problem"], r.get("note", ""), r["status"]))


if __name__ == "__main__":
    main()
