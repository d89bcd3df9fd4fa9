#!/usr/bin/env python3
"""The planner benchmark (docs/performance.md, "Planner").

For each instance of bench/gen_planning.cpp (apartments: chain and grid,
4 to 64 rooms, navigation and fetching; gripper: 2 to 12 balls) it builds
the model database, times `sema-cli plan --task NAME --json` end to end
from the database file, exports the task with `export --pddl` and, when
FAST_DOWNWARD names fast-downward.py, runs Fast Downward on the export
with `--alias lama-first` and with `astar(lmcut())` (optimal); when
VAL_VALIDATE names VAL's Validate, checks Sema's plan (the export's
sema.plan) against the exported domain and problem. It prints
a markdown table on stdout, progress on stderr.

    bench/planner_bench.py [--build DIR] [--work DIR] [--only REGEX] [--timeout S]
                           [--sema-timeout S]

--build is a build directory with sema-cli and sema-gen-planning (default
build-release); --work keeps the generated files (default: a temporary
directory, removed afterwards).
"""

import argparse
import json
import os
import platform
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

TIMEOUT = 60.0


def instances():
    for task in ("navigate", "fetch"):
        for layout in ("chain", "grid"):
            for rooms in (4, 8, 16, 32, 64):
                name = f"{layout}-{rooms} {task}"
                args = ["apartment", "--layout", layout, "--rooms", str(rooms), "--task", task]
                yield name, args, "Навигация" if task == "navigate" else "Доставка"
    for balls in (2, 4, 6, 8, 10, 12):
        yield f"gripper-{balls}", ["gripper", "--balls", str(balls)], "Все-мячи-в-Б"


def run(cmd, timeout, cwd=None):
    """(exit code or None on a timeout, wall seconds, stdout)."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
        return p.returncode, time.perf_counter() - start, out.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)  # the planner and what it started
        p.communicate()
        return None, time.perf_counter() - start, ""


def plan_length(path):
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return sum(1 for line in f if line.strip() and not line.startswith(";"))


def fast_downward(fd, pddl, search, timeout):
    """(wall seconds or None, plan length or a reason)."""
    work = tempfile.mkdtemp(prefix="fd-", dir=pddl)
    plan = os.path.join(work, "plan")
    cmd = [sys.executable, fd, "--plan-file", plan, "--overall-time-limit", f"{int(timeout)}s"]
    cmd += ["--alias", "lama-first"] if search == "lama" else []
    cmd += [os.path.join(pddl, "domain.pddl"), os.path.join(pddl, "problem.pddl")]
    cmd += ["--search", "astar(lmcut())"] if search == "lmcut" else []
    code, wall, _ = run(cmd, timeout + 5, cwd=work)
    length = plan_length(plan)
    if code is None or code in (21, 23, 24):  # killed, or FD's own time limit
        return None, "timeout"
    if length is None:
        return wall, f"exit {code}"
    return wall, length


def seconds(s):
    return "—" if s is None else f"{s:.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build-release")
    ap.add_argument("--work")
    ap.add_argument("--only", default="")
    ap.add_argument("--timeout", type=float, default=TIMEOUT, help="per run of Fast Downward")
    ap.add_argument("--sema-timeout", type=float, default=TIMEOUT, help="per run of sema-cli plan")
    o = ap.parse_args()
    cli = os.path.join(o.build, "app", "sema-cli", "sema-cli")
    gen = os.path.join(o.build, "bench", "sema-gen-planning")
    for exe in (cli, gen):
        if not os.access(exe, os.X_OK):
            sys.exit(f"planner_bench: {exe}: not found (build sema-cli and sema-gen-planning "
                     f"in {o.build}, or pass --build DIR)")
    fd = os.environ.get("FAST_DOWNWARD")
    if fd and not os.path.isfile(fd):
        sys.exit(f"planner_bench: FAST_DOWNWARD={fd}: no such file (expected fast-downward.py)")
    val = os.environ.get("VAL_VALIDATE")
    if val and not os.access(val, os.X_OK):
        sys.exit(f"planner_bench: VAL_VALIDATE={val}: not an executable (expected VAL's Validate)")
    work = o.work or tempfile.mkdtemp(prefix="sema-planner-bench-")
    os.makedirs(work, exist_ok=True)

    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                if l.startswith("model name")), platform.processor())
    print(f"Machine: {os.cpu_count()} cores ({cpu}), {platform.system()} {platform.release()}, "
          f"load average before the run {os.getloadavg()[0]:.2f}. Timeouts: Sema "
          f"{o.sema_timeout:.0f} s, Fast Downward {o.timeout:.0f} s.\n")
    head = ["instance", "ground facts", "ground actions", "Sema s (planner ms)", "Sema steps"]
    if fd:
        head += ["FD lama-first s", "lama steps", "FD lmcut s", "lmcut steps (optimal)"]
    if val:
        head += ["VAL on Sema's plan"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for name, args, task in instances():
        if o.only and not re.search(o.only, name):
            continue
        print(f"planner_bench: {name}", file=sys.stderr)
        stem = os.path.join(work, name.replace(" ", "-"))
        db, txt, pddl = stem + ".db", stem + ".txt", stem + ".pddl"
        for p in (db, db + "-wal", db + "-shm"):
            if os.path.exists(p):
                os.remove(p)
        for cmd in ([gen] + args + ["-o", txt], [cli, "init", db], [cli, "load", db, txt]):
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        code, wall, out = run([cli, "plan", db, "--task", task, "--json"], o.sema_timeout)
        row = [name]
        if code is None:
            row += ["—", "—", f"> {o.sema_timeout:.0f} (timeout)", "—"]
        else:
            r = json.loads(out)
            steps = r["length"] if r["found"] else r["outcome"]
            row += [str(r["ground"]["facts"]), str(r["ground"]["actions"]),
                    f"{wall:.2f} ({r['time_ms']})", str(steps)]
        subprocess.run([cli, "export", db, "--pddl", pddl, "--task", task], check=True,
                       stdout=subprocess.DEVNULL)
        if fd:
            for search in ("lama", "lmcut"):
                s, length = fast_downward(fd, pddl, search, o.timeout)
                row += [seconds(s) if s is not None else f"> {o.timeout:.0f}", str(length)]
        if val:
            # export --pddl writes Sema's plan beside the files (none when it has none).
            plan = os.path.join(pddl, "sema.plan")
            if not os.path.exists(plan):
                row += ["no plan"]
            else:
                v = subprocess.run([val, os.path.join(pddl, "domain.pddl"),
                                    os.path.join(pddl, "problem.pddl"), plan],
                                   capture_output=True, text=True)
                row += ["valid" if "Plan valid" in v.stdout else "**invalid**"]
        print("| " + " | ".join(row) + " |", flush=True)
    if not o.work:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
