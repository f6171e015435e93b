#!/usr/bin/env python3
"""Flash and RAM of the example's minimal images (examples/firmware/minimal_*.cpp).

  check_sizes.py --size arm-none-eabi-size --qemu QEMU --machine M --dir BUILD
                 [--max-text BYTES] [--max-ram BYTES]

scara_plan_minimal.elf holds configure + setObstacles + plan of the reference case on
Planner<1600, 8> with a PathResult<128> (-Os, no printf); scara_trajectory_minimal.elf adds the
trajectory layer. Prints text (code + read-only data), static RAM (.data + .bss, the stack
apart) and the trajectory layer's extra text; runs both images under QEMU (each exits 0 only
when its plan gives the reference path). Fails when the planning image's text exceeds
--max-text (0: not checked) or its static RAM --max-ram.
"""
import argparse
import subprocess
import sys


def sections(size_tool, elf):
    out = subprocess.run([size_tool, "-A", elf], capture_output=True, text=True, check=True).stdout
    s = {}
    for line in out.splitlines():
        w = line.split()
        if len(w) >= 3 and w[0].startswith("."):
            s[w[0]] = int(w[1])
    return s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", required=True)
    ap.add_argument("--qemu", required=True)
    ap.add_argument("--machine", required=True)
    ap.add_argument("--dir", required=True)
    ap.add_argument("--max-text", type=int, default=0)
    ap.add_argument("--max-ram", type=int, default=0)
    a = ap.parse_args()
    failures = []
    rows = {}
    for image in ("scara_plan_minimal.elf", "scara_trajectory_minimal.elf"):
        elf = f"{a.dir}/{image}"
        try:
            s = sections(a.size, elf)
        except (OSError, subprocess.CalledProcessError) as e:
            print(f"FAIL: {a.size} on {elf}: {e}")
            return 1
        text = s.get(".text", 0) + s.get(".ARM.exidx", 0) + s.get(".data", 0)
        ram = s.get(".data", 0) + s.get(".bss", 0)
        rows[image] = (text, ram)
        cmd = [a.qemu, "-M", a.machine, "-nographic", "-monitor", "none", "-serial", "none",
               "-semihosting-config", "enable=on,target=native", "-kernel", elf]
        try:
            rc = subprocess.run(cmd, capture_output=True, text=True, timeout=120).returncode
        except (OSError, subprocess.TimeoutExpired) as e:
            rc = str(e)
        if rc != 0:
            failures.append(f"{image} under QEMU: exit {rc} (the reference plan failed)")
    (pt, pr), (tt, tr) = rows["scara_plan_minimal.elf"], rows["scara_trajectory_minimal.elf"]
    print(f"{'image':32} {'flash bytes':>12} {'static RAM bytes':>17}")
    print(f"{'scara_plan_minimal.elf':32} {pt:12} {pr:17}")
    print(f"{'scara_trajectory_minimal.elf':32} {tt:12} {tr:17}")
    print(f"trajectory layer: +{tt - pt} bytes of flash")
    if a.max_text and pt > a.max_text:
        failures.append(f"planning flash {pt} bytes > {a.max_text}")
    if a.max_ram and pr > a.max_ram:
        failures.append(f"planning static RAM {pr} bytes > {a.max_ram}")
    for f in failures:
        print("FAIL:", f)
    print(f"sizes: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
