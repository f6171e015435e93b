#!/usr/bin/env python3
"""The jerk-limited building blocks against ruckig (PyPI), an independent time-optimal
trajectory generator: rest-to-rest times of one axis over many distances and limits, and the
time of a straight two-joint motion (ruckig with phase synchronisation keeps the motion on the
straight line, so its time is the time-optimal one for that path).

Usage: ruckig_reference_test.py PROBE   (PROBE: the jerk_probe executable)
Prints "N passed, M failed"; exit status 1 on any failure.
"""
import math
import random
import subprocess
import sys

from ruckig import InputParameter, Result, Ruckig, Synchronization, Trajectory

DEG = math.pi / 180.0
JOINT_LIMITS = [(360 * DEG, 1440 * DEG, 28800 * DEG), (540 * DEG, 2160 * DEG, 43200 * DEG)]


def ruckig_time(targets, limits, phase=False):
    n = len(targets)
    inp = InputParameter(n)
    inp.current_position = [0.0] * n
    inp.target_position = list(targets)
    inp.max_velocity = [l[0] for l in limits]
    inp.max_acceleration = [l[1] for l in limits]
    inp.max_jerk = [l[2] for l in limits]
    if phase:
        inp.synchronization = Synchronization.Phase
    traj = Trajectory(n)
    result = Ruckig(n).calculate(inp, traj)
    if result not in (Result.Working, Result.Finished):
        raise RuntimeError(f"ruckig: {result}")
    return traj.duration


def main():
    probe = sys.argv[1]
    rng = random.Random(5)
    cases, expected, names = [], [], []
    for _ in range(300):
        d = 10 ** rng.uniform(-5, 1)
        v, a, j = 10 ** rng.uniform(-1, 1), 10 ** rng.uniform(0, 2), 10 ** rng.uniform(1, 3.5)
        cases.append(f"axis {d!r} {v!r} {a!r} {j!r}")
        expected.append(ruckig_time([d], [(v, a, j)]))
        names.append(cases[-1])
    for d in (0.001, 0.025, 0.305, 2.0):  # the Z axis with its defaults
        cases.append(f"axis {d!r} 1.0 10.0 200.0")
        expected.append(ruckig_time([d], [(1.0, 10.0, 200.0)]))
        names.append(cases[-1])
    for _ in range(100):
        x, y = rng.uniform(-3, 3), rng.uniform(-3, 3)
        cases.append(f"line {x!r} {y!r}")
        expected.append(ruckig_time([x, y], JOINT_LIMITS, phase=True))
        names.append(cases[-1])
    out = subprocess.run([probe], input="\n".join(cases) + "\n", capture_output=True, text=True, check=True)
    got = [float(s) for s in out.stdout.split()]
    if len(got) != len(cases):
        print(f"probe printed {len(got)} values for {len(cases)} cases")
        print("0 passed, 1 failed")
        return 1
    passed = failed = 0
    worst = 0.0
    for name, e, g in zip(names, expected, got):
        rel = abs(g - e) / e
        worst = max(worst, rel)
        if rel <= 1e-6:
            passed += 1
        else:
            failed += 1
            print(f"FAIL {name}: scara_planner {g:.12g} s, ruckig {e:.12g} s (relative {rel:.3g})")
    print(f"largest relative difference {worst:.3g}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
