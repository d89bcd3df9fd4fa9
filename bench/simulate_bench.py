#!/usr/bin/env python3
"""The simulator benchmark (docs/performance.md, "Simulator").

Times `sema-cli simulate --task NAME --runs K --json` (Monte Carlo over K
seeds: the Monitor, the simulated agent, events, replanning) for every
sample task that has a plan, and for generated apartments of 16 and 64 rooms
(bench/gen_planning.cpp). Prints a markdown table on stdout: the success
rate, mean steps and replans, the simulator's own time (time_ms, without
opening the model), the wall time of the whole command and its peak memory.

    bench/simulate_bench.py [--build DIR] [--runs K] [--work DIR]

--build is a build directory with sema-cli, sema-gen-planning and the
sample database (default build-release).
"""

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time


def timed(cmd):
    """(exit code, wall seconds, peak RSS in MB, stdout) of one command."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    return os.waitstatus_to_exitcode(status), wall, usage.ru_maxrss / 1024, out.decode()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build-release")
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--work")
    o = ap.parse_args()
    cli = os.path.join(o.build, "app", "sema-cli", "sema-cli")
    gen = os.path.join(o.build, "bench", "sema-gen-planning")
    sample = os.path.join(o.build, "samples", "apartment.db")
    for f in (cli, gen, sample):
        if not os.path.exists(f):
            sys.exit(f"simulate_bench: {f}: not found (build sema-cli, sema-gen-planning and "
                     f"sample_db in {o.build}, or pass --build DIR)")
    work = o.work or tempfile.mkdtemp(prefix="sema-simulate-bench-")
    os.makedirs(work, exist_ok=True)

    cases = []
    tasks = json.loads(subprocess.run([cli, "test", sample, "--json"], capture_output=True,
                                      check=False).stdout)["tasks"]
    for t in tasks:
        if t["found"]:
            cases.append((f"sample: {t['name']}", sample, t["name"]))
    for layout, rooms in (("chain", 16), ("grid", 16), ("chain", 64)):
        db = os.path.join(work, f"{layout}-{rooms}.db")
        txt = db[:-3] + ".txt"
        if os.path.exists(db):
            os.remove(db)
        subprocess.run([gen, "apartment", "--layout", layout, "--rooms", str(rooms),
                        "--task", "navigate", "-o", txt], check=True, stdout=subprocess.DEVNULL)
        subprocess.run([cli, "init", db], check=True)
        subprocess.run([cli, "load", db, txt], check=True, stdout=subprocess.DEVNULL)
        cases.append((f"{layout}-{rooms} navigate", db, "Навигация"))

    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                if l.startswith("model name")), platform.processor())
    print(f"Machine: {os.cpu_count()} cores ({cpu}), {platform.system()} {platform.release()}, "
          f"load average before the run {os.getloadavg()[0]:.2f}. {o.runs} runs per task "
          f"(seeds 1..{o.runs}).\n")
    head = ["task", "success", "mean steps", "mean replans", "facts found false",
            "plans handed over / made", "simulator ms", "wall s", "peak MB"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for name, db, task in cases:
        print(f"simulate_bench: {name}", file=sys.stderr)
        code, wall, rss, out = timed([cli, "simulate", db, "--task", task, "--runs",
                                      str(o.runs), "--json"])
        if code not in (0, 4):
            print(f"| {name} | exit {code} | | | | | | {wall:.2f} | {rss:.0f} |")
            continue
        s = json.loads(out)
        print(f"| {name} | {100 * s['success_rate']:.1f}% | {s['mean_steps']:.2f} | "
              f"{s['mean_replans']:.2f} | {sum(f['failures'] for f in s['failures'])} | "
              f"{s['hand_overs']} / {s['plans_made']} | "
              f"{s['time_ms']} | {wall:.2f} | {rss:.0f} |")


if __name__ == "__main__":
    main()
