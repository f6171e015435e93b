#!/usr/bin/env python3
"""Runs the example firmware under QEMU and compares every plan it prints with the host CLI.

  compare_with_host.py --qemu QEMU --machine mps2-an500 --kernel scara_firmware.elf \
      --cli scara_plan [--timeout S] [--max-stack BYTES] SCENARIO.yaml...

The firmware prints one line per plan (examples/firmware/main.cpp): first the reference case
on the RAM-budget planner, then every scenario in the order given here (the order of
scenarios_data.hpp). Each must have the CLI's status, and where a path exists the same cost
(bit for bit, in degrees) and the same cells; with no_path the same count of reachable cells.
Exits 1 on any difference, a QEMU failure or timeout, or a plan() stack deeper than
--max-stack.
"""
import argparse
import json
import os
import struct
import subprocess
import sys


def parse_plan(line):
    words = line.split()
    out = {"name": words[1]}
    i = 2
    while i < len(words):
        key = words[i]
        if key == "cells":
            n = int(words[i + 1])
            out["cells"] = [int(w) for w in words[i + 2:i + 2 + n]]
            i += 2 + n
        else:
            out[key] = words[i + 1]
            i += 2
    out["cost_deg"] = struct.unpack(">d", bytes.fromhex(out["cost_bits"]))[0]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--qemu", required=True)
    ap.add_argument("--machine", required=True)
    ap.add_argument("--kernel", required=True)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--max-stack", type=int, default=4096)
    ap.add_argument("scenarios", nargs="+")
    a = ap.parse_args()

    cmd = [a.qemu, "-M", a.machine, "-nographic", "-monitor", "none", "-serial", "none",
           "-semihosting-config", "enable=on,target=native", "-icount", "shift=0", "-kernel", a.kernel]
    print("running:", " ".join(cmd), flush=True)
    try:
        # QEMU writes the semihosting output to its stderr.
        run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=a.timeout)
    except FileNotFoundError:
        print(f"FAIL: {a.qemu} not found (install qemu-system-arm: scripts/install_deps.sh)")
        return 1
    except subprocess.TimeoutExpired:
        print(f"FAIL: QEMU did not finish within {a.timeout} s")
        return 1
    sys.stdout.write(run.stdout)
    failures = []
    if run.returncode != 0:
        failures.append(f"QEMU exited with {run.returncode} (the firmware reports failure)")
    lines = run.stdout.splitlines()
    if "done ok" not in lines:
        failures.append("the firmware did not print 'done ok'")
    plans = [parse_plan(l) for l in lines if l.startswith("plan ")]
    if len(plans) != len(a.scenarios) + 1:
        failures.append(f"{len(plans)} plans printed, expected {len(a.scenarios) + 1}")
        plans += [None] * (len(a.scenarios) + 1 - len(plans))

    budget = plans[0]
    if budget is not None:
        stack = int(budget.get("stack_bytes", "-1"))
        if not 0 < stack <= a.max_stack:
            failures.append(f"plan() stack {stack} bytes, limit {a.max_stack}")
    pairs = [(a.scenarios[0], budget)] + list(zip(a.scenarios, plans[1:]))
    print(f"{'scenario':28} {'status':12} {'cells':>5} {'instructions':>12}")
    for path, fw in pairs:
        name = os.path.splitext(os.path.basename(path))[0]
        host = subprocess.run([a.cli, path, "--json"], capture_output=True, text=True)
        try:
            h = json.loads(host.stdout)
        except json.JSONDecodeError:
            failures.append(f"{name}: the CLI printed no JSON ({host.stderr.strip()})")
            continue
        if fw is None:
            continue
        label = f"{name} ({'budget planner' if fw is budget else 'scenario planner'})"
        if fw["name"] != name:
            failures.append(f"{label}: the firmware printed {fw['name']}")
        if fw["status"] != h["status"]:
            failures.append(f"{label}: status {fw['status']}, host {h['status']}")
        elif h["status"] == "ok":
            if fw["cost_deg"] != h["cost_deg"]:
                failures.append(f"{label}: cost_deg {fw['cost_deg']!r}, host {h['cost_deg']!r}")
            if fw["cells"] != h["cell_ids"]:
                failures.append(f"{label}: cells {fw['cells']}, host {h['cell_ids']}")
        elif h["status"] == "no_path" and int(fw["reachable"]) != h["reachable_cells"]:
            failures.append(f"{label}: reachable {fw['reachable']}, host {h['reachable_cells']}")
        # -icount shift=0: one instruction per virtual nanosecond, 40 ns per SysTick tick.
        print(f"{name:28} {fw['status']:12} {len(fw.get('cells', [])):5} {int(fw['ticks']) * 40:12}")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(pairs)} plans compared, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
