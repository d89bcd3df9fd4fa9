#!/usr/bin/env python3
"""The scale record (docs/performance.md, "Scale record (issue 8)").

For each size (Props rows; terms = rows / 10) it generates a model with
sema-gen and measures, each in a child process of its own: load into a fresh
model, open + first view, dump, robot export (sema-bench --stage), the full
check and the incremental check after each kind of edit (sema-bench-check),
opening the model in the editor's window and filtering its terms
(sema-bench-gui, offscreen); and planning on grid apartments of about 250,
500 and 1,000 objects (sema-gen-planning, sema-cli plan). For each: wall
time, CPU time and peak RSS. It prints a markdown table with the growth
exponent between consecutive sizes, and writes a log-log SVG plot.

    bench/scale.py [--build DIR] [--sizes ROWS,...] [--work DIR] [--only REGEX]
                   [--repeat N] [--edits N] [--rooms N,...] [--svg FILE]

Progress goes to stderr, results to stdout. A step that fails is reported
and shown as "failed"; the others still run.
"""

import argparse
import json
import math
import os
import platform
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TIMEOUT = 1800.0  # s per child process: the 1M-row load takes about 20 s on a busy machine


class Failed(Exception):
    """A step that did not give a result: the table shows "failed", the run goes on."""


def log(msg):
    print(f"scale: {msg}", file=sys.stderr, flush=True)


GNU_TIME = "/usr/bin/time"


def run(cmd, env=None, timeout=TIMEOUT):
    """Runs cmd; returns (stdout, wall ms, CPU ms, peak RSS MB) of the child.

    Through GNU time when there is one: Linux keeps a process's peak RSS across
    exec, so a child forked from this Python would report Python's 14 MB as a
    floor; forked from time, its floor is time's 2 MB."""
    with tempfile.NamedTemporaryFile() as usage, tempfile.TemporaryFile() as out, \
            tempfile.TemporaryFile() as err:
        timed = os.access(GNU_TIME, os.X_OK)
        full = [GNU_TIME, "-f", "%U %S %M", "-o", usage.name, *cmd] if timed else cmd
        start = time.perf_counter()
        p = subprocess.Popen(full, stdout=out, stderr=err, env=env, start_new_session=True)
        killed = []

        def kill():
            killed.append(True)
            os.killpg(p.pid, signal.SIGKILL)  # time and the tool: one process group

        timer = threading.Timer(timeout, kill)
        timer.start()
        try:
            _, status, ru = os.wait4(p.pid, 0)
        finally:
            timer.cancel()
        p.returncode = code = os.waitstatus_to_exitcode(status)  # Popen must not wait again
        wall = (time.perf_counter() - start) * 1e3
        cpu, mb = (ru.ru_utime + ru.ru_stime) * 1e3, ru.ru_maxrss / 1024.0
        if timed and not killed:
            fields = (open(usage.name).read().strip().splitlines() or [""])[-1].split()
            if len(fields) == 3:
                cpu, mb = (float(fields[0]) + float(fields[1])) * 1e3, int(fields[2]) / 1024.0
        out.seek(0)
        err.seek(0)
        text, errors = out.read().decode("utf-8", "replace"), err.read().decode("utf-8", "replace")
    if killed:
        raise Failed(f"{os.path.basename(cmd[0])}: timeout after {timeout:.0f} s")
    if code != 0:
        tail = " ".join(errors.strip().splitlines()[-2:])[:300]
        raise Failed(f"{os.path.basename(cmd[0])} exit {code}: {tail}")
    return text, wall, cpu, mb


def last_json(text):
    for line in reversed(text.strip().splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    raise Failed("no JSON in the output")


def table_rows(text):
    """The cells of a markdown table's rows, keyed by the first cell."""
    rows = {}
    for line in text.splitlines():
        if line.startswith("|") and not line.startswith("|---"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            rows[cells[0]] = cells[1:]
    return rows


def median_run(runs):
    """The run with the median time (each run a dict with "ms")."""
    runs = sorted(runs, key=lambda r: r["ms"])
    return runs[(len(runs) - 1) // 2]


def number(cell):
    try:
        return float(cell)
    except ValueError:
        raise Failed(f"not a number: {cell!r}") from None


class Scale:
    def __init__(self, o):
        self.o = o
        self.gen, self.bench, self.check, self.gui, self.genplan = (
            os.path.join(o.build, "bench", name) for name in
            ("sema-gen", "sema-bench", "sema-bench-check", "sema-bench-gui", "sema-gen-planning"))
        self.cli = os.path.join(o.build, "app", "sema-cli", "sema-cli")
        self.results = {}  # op -> {n: dict(ms, cpu, mb, detail) or dict(error)}
        self.labels = {}  # op -> label, in the order first measured
        self.guienv = dict(os.environ, QT_QPA_PLATFORM="offscreen", LC_ALL="C.UTF-8")
        # The editor keeps settings (recent files, geometry); keep the user's untouched.
        self.guienv["XDG_CONFIG_HOME"] = os.path.join(o.work, "config")
        self.guienv.setdefault("XDG_RUNTIME_DIR", os.path.join(o.work, "runtime"))
        os.makedirs(self.guienv["XDG_RUNTIME_DIR"], mode=0o700, exist_ok=True)

    def wanted(self, op):
        return not self.o.only or re.search(self.o.only, op)

    def record(self, op, n, fn):
        """Runs fn() -> dict(ms, cpu, mb, detail) for (op, n); a failure is recorded."""
        if not self.wanted(op):
            return
        label = self.labels.setdefault(op, dict(OPS)[op])
        log(f"{label}, n = {n:,}")
        try:
            r = fn()
            log(f"  {r['ms']:.1f} ms, {r['mb']:.0f} MB" + (f"; {r['detail']}" if r.get("detail") else ""))
        except (Failed, OSError, ValueError, KeyError, IndexError) as e:
            log(f"  failed: {e}")
            r = {"error": str(e)}
        self.results.setdefault(op, {})[n] = r

    def repeat(self, cmd, pick, env=None):
        """Runs cmd --repeat times; pick(stdout, wall ms) -> dict(ms, detail). The median run."""
        runs = []
        for _ in range(self.o.repeat):
            out, wall, cpu, mb = run(cmd, env)
            runs.append({"cpu": cpu, "mb": mb, "detail": "", **pick(out, wall)})
        return median_run(runs)

    def once(self, what, cmd, env=None):
        """One run shared by several operations: its output, or the error each one reports."""
        log(what)
        try:
            return run(cmd, env)
        except Failed as e:
            return e

    def model(self, rows):
        """The model's text (kept from an earlier run in --work: the generator is deterministic)."""
        stem = os.path.join(self.o.work, f"m{rows}")
        if not os.path.exists(stem + ".txt"):
            log(f"generating {rows // 10:,} terms, {rows:,} Props rows")
            run([self.gen, "--terms", str(max(1, rows // 10)), "--prop-rows", str(rows),
                 "--seed", "1", "-o", stem + ".part"])
            os.replace(stem + ".part", stem + ".txt")  # a killed run leaves no half file
        return stem + ".txt", stem + ".db"

    def load_into(self, txt, db):
        remove_db(db)
        out, _, cpu, mb = run([self.bench, "--stage", "load", "--db", db, "--file", txt])
        j = last_json(out)
        return {"ms": j["total"], "cpu": cpu, "mb": mb,
                "detail": f"parse {j['parse']:.0f} + load {j['load']:.0f} ms; "
                          f"{j['stats']['terms']} terms, {j['stats']['propRows']} Props rows"}

    def size(self, rows):
        try:
            txt, db = self.model(rows)
        except (Failed, OSError) as e:
            for op, _ in OPS[:-1]:
                self.record(op, rows, lambda: raise_(e))
            return

        def load():  # the first load's file is the model the other operations read
            runs = [self.load_into(txt, db if i == 0 else f"{db}.{i}") for i in range(self.o.repeat)]
            for i in range(1, self.o.repeat):
                remove_db(f"{db}.{i}")
            return median_run(runs)

        self.record("load", rows, load)
        if not os.path.exists(db) and any(self.wanted(op) for op, _ in OPS[1:-1]):
            try:
                log("loading the model (untimed)")
                self.load_into(txt, db)
            except Failed as e:
                log(f"cannot load the model: {e}")

        def stage(name, *extra):
            return lambda: self.repeat([self.bench, "--stage", name, "--db", db, *extra],
                                       lambda out, _: {"ms": last_json(out)["total"]})

        self.record("open", rows, stage("open"))
        self.record("dump", rows,
                    stage("dump", "--out", os.path.join(self.o.work, f"dump{rows}.txt")))
        self.record("export", rows,
                    stage("export", "--out", os.path.join(self.o.work, f"robot{rows}.db")))
        # No edit kind contains "none": the process does the full check only (its RSS is the
        # check's), and a fresh process's first check is what opening a model costs.
        self.record("check", rows, lambda: self.repeat(
            [self.check, "--db", db, "--repeat", "1", "--only", "none"],
            lambda out, _: {"ms": number(row_of(out, "full check")[1])}))

        if any(self.wanted(op) for op in KINDS):
            inc = self.once(f"incremental checks, n = {rows:,}",
                            [self.check, "--db", db, "--repeat", "1", "--edits", str(self.o.edits)])
            for op, kind in KINDS.items():
                def one(kind=kind):
                    out, _, _, mb = raise_(inc) if isinstance(inc, Exception) else inc
                    row = row_of(out, f"incremental: {kind}")
                    # The process's peak: the full check the edits need comes first.
                    return {"ms": number(row[1]), "cpu": None, "mb": mb,
                            "detail": f"median of {row[0]}, p95 {number(row[2]):.3g} ms"}
                self.record(op, rows, one)

        if any(self.wanted(op) for op in GUI_STEPS):
            gui = self.once(f"editor window, n = {rows:,}",
                            [self.gui, "--db", db, "--repeat", str(self.o.repeat), "--edits", "1",
                             "--only", "filter"], self.guienv)
            for op, (row_start, rss_index) in GUI_STEPS.items():
                def step(row_start=row_start, rss_index=rss_index):
                    out = (raise_(gui) if isinstance(gui, Exception) else gui)[0]
                    row = row_of(out, row_start)
                    # Its own report: the peak after the first open, and after the filters.
                    m = re.search(r"Peak RSS: ([\d.]+) MB after the first open, ([\d.]+) MB", out)
                    if not m:
                        raise Failed("no peak RSS in sema-bench-gui's output")
                    cpu = number(row[5]) if row[5] not in ("–", "-") else None
                    return {"ms": number(row[2]), "cpu": cpu, "mb": float(m.group(rss_index))}
                self.record(op, rows, step)

    def planning(self, rooms):
        """Fetching a cup across a grid apartment: the largest generated instances."""
        stem = os.path.join(self.o.work, f"plan-grid{rooms}")
        txt, db = stem + ".txt", stem + ".db"
        try:
            run([self.genplan, "apartment", "--layout", "grid", "--rooms", str(rooms),
                 "--task", "fetch", "-o", txt])
            with open(txt, encoding="utf-8") as f:
                terms = f.read().split("\nТермы:\n", 1)[1].split("\n\n", 1)[0]
            # n: the terms (rooms, positions, doors, the cup, the manipulator and the types).
            n = sum(1 for line in terms.splitlines() if line.strip())
        except (Failed, OSError, IndexError) as e:
            # Without the instance its n is unknown: the row is keyed by the rooms instead.
            self.record("plan", rooms, lambda: raise_(Failed(f"{rooms} rooms: {e}")))
            return

        def pick(out, wall):
            j = json.loads(out)
            if not j.get("found"):
                raise Failed(f"no plan: {j.get('outcome')}")
            return {"ms": wall, "detail": f"{rooms} rooms, plan of {j['length']} steps, planner "
                                          f"{j['time_ms']} ms; {j['ground']['facts']} facts, "
                                          f"{j['ground']['actions']} actions"}

        def plan():
            remove_db(db)
            run([self.cli, "init", db])
            run([self.cli, "load", db, txt])
            # End to end from the file, as a user runs it: reading, grounding, planning.
            return self.repeat([self.cli, "plan", db, "--task", "Доставка", "--json"], pick)

        self.record("plan", n, plan)


def raise_(e):
    raise e


def remove_db(path):
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(path + suffix):
            os.remove(path + suffix)


def row_of(text, start):
    """The cells after the first of the table row whose first cell starts with start."""
    for first, cells in table_rows(text).items():
        if first.startswith(start):
            return cells
    raise Failed(f"no row {start!r} in the output")


OPS = [
    ("load", "load into a fresh model"),
    ("open", "open + first view"),
    ("dump", "dump (the text notation)"),
    ("export", "robot export"),
    ("check", "full check (a fresh process)"),
    ("inc-rename", "incremental check: rename a leaf"),
    ("inc-superclass", "incremental check: add a superclass"),
    ("inc-validity", "incremental check: set a validity"),
    ("inc-create", "incremental check: create a term"),
    ("gui-open", "GUI: open → navigator painted"),
    ("gui-filter-rare", "GUI: filter, a rare name"),
    ("gui-filter-common", "GUI: filter, a common stem"),
    ("plan", "planning, grid apartment (n = terms)"),
]
KINDS = {"inc-rename": "rename a leaf term", "inc-superclass": "add a superclass to a leaf",
         "inc-validity": "set a validity", "inc-create": "create a term"}
GUI_STEPS = {"gui-open": ("**open: loadFile → navigator painted", 1),
             "gui-filter-rare": ("**filter: a rare name", 2),
             "gui-filter-common": ("**filter: a common fragment", 2)}


def fmt_ms(v):
    return "–" if v is None else f"{v:,.0f}" if v >= 100 else f"{v:.3g}"


def exponent(a, b, na, nb):
    if not a or not b or "error" in a or "error" in b or a["ms"] <= 0 or b["ms"] <= 0:
        return None
    return math.log(b["ms"] / a["ms"]) / math.log(nb / na)


def verdict(exps):
    """By the largest exponent: n log n from 10k to 1M is an exponent of 1.04-1.08."""
    worst = max((e for e in exps if e is not None), default=None)
    if worst is None:
        return "–"
    return ("sublinear" if worst < 0.5 else "≈ n or n log n" if worst <= 1.15
            else "faster than n log n — see note")


def size_name(n):
    for div, suffix in ((1_000_000, "M"), (1000, "k")):
        if n >= div and n % div == 0:
            return f"{n // div}{suffix}"
    return f"{n:,}"


def print_table(s, sizes):
    """One table for the model operations (n = Props rows), one for planning (n = terms)."""
    groups = [([op for op in s.labels if op != "plan"], sizes, "Props rows"),
              (["plan"] if "plan" in s.labels else [], sorted(s.results.get("plan", {})), "terms")]
    for ops, ns, unit in groups:
        if not ops or not ns:
            continue
        head = ["operation"]
        for n in ns:
            head += [f"{size_name(n)}: ms (CPU)", f"{size_name(n)}: MB"]
        head += [f"exponent {size_name(a)}→{size_name(b)}" for a, b in zip(ns, ns[1:])]
        head += ["growth"]
        print(f"n = {unit}. Time: wall ms of the operation as the tool times it (CPU ms of the "
              f"process, or of the GUI thread, in parentheses); MB: peak RSS of the process.\n")
        print("| " + " | ".join(head) + " |")
        print("|---|" + "---:|" * (len(head) - 2) + "---|")
        for op in ops:
            res = s.results.get(op, {})
            row = [s.labels[op]]
            for n in ns:
                r = res.get(n)
                if r is None:
                    row += ["–", "–"]
                elif "error" in r:
                    row += ["failed", "–"]
                else:
                    cpu = f" ({fmt_ms(r['cpu'])})" if r.get("cpu") is not None else ""
                    row += [fmt_ms(r["ms"]) + cpu, f"{r['mb']:.0f}"]
            exps = [exponent(res.get(a), res.get(b), a, b) for a, b in zip(ns, ns[1:])]
            row += ["–" if e is None else f"{e:.2f}" for e in exps]
            row += [verdict(exps)]
            print("| " + " | ".join(row) + " |")
        print()
    for key, head, tail in (("error", "Failed steps:\n", ""),
                            ("detail", "<details><summary>Details</summary>\n", "\n</details>")):
        lines = [f"- {s.labels[op]}, n = {n:,}: {r[key]}" for op, res in s.results.items()
                 for n, r in sorted(res.items()) if r.get(key)]
        if lines:
            print("\n".join([head, *lines, tail]) + "\n")


COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
          "#7f7f7f", "#bcbd22", "#17becf"]


def marker(i, x, y, col):
    """Circles, squares, triangles in turn: with ten colours, every series is told apart."""
    if i % 3 == 0:
        return f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{col}"/>'
    if i % 3 == 1:
        return f'<rect x="{x - 3.5:.1f}" y="{y - 3.5:.1f}" width="7" height="7" fill="{col}"/>'
    return (f'<polygon points="{x:.1f},{y - 4.5:.1f} {x + 4.5:.1f},{y + 3.5:.1f} '
            f'{x - 4.5:.1f},{y + 3.5:.1f}" fill="{col}"/>')


def svg_plot(s, path):
    """A log-log plot: one polyline per operation, a dashed line of slope 1."""
    series = []
    for op, label in s.labels.items():
        pts = sorted((n, r["ms"]) for n, r in s.results.get(op, {}).items()
                     if "error" not in r and r["ms"] > 0)
        if pts:
            series.append((label, pts))
    if not series:
        log("nothing to plot")
        return
    xs, ys = [n for _, p in series for n, _ in p], [t for _, p in series for _, t in p]
    x0, x1 = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    x1, y1 = max(x1, x0 + 1), max(y1, y0 + 1)
    W, H, left, top, pw, ph = 900, 560, 70, 20, 500, 480
    X = lambda n: left + (math.log10(n) - x0) / (x1 - x0) * pw
    Y = lambda t: top + ph - (math.log10(t) - y0) / (y1 - y0) * ph
    e = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H + 30}" '
         f'font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H + 30}" fill="white"/>']
    line = lambda x1, y1, x2, y2, style: (f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" '
                                          f'y2="{y2:.1f}" {style}/>')
    grey = lambda m: f'stroke="{"#ccc" if m == 1 else "#eee"}"'  # decades darker than 2 and 5
    for d in range(x0, x1 + 1):
        e += [line(X(m * 10 ** d), top, X(m * 10 ** d), top + ph, grey(m))
              for m in ((1, 2, 5) if d < x1 else (1,))]
        e.append(f'<text x="{X(10 ** d):.1f}" y="{top + ph + 16}" text-anchor="middle">'
                 f'{size_name(10 ** d) if d >= 3 else 10 ** d}</text>')
    for d in range(y0, y1 + 1):
        e += [line(left, Y(m * 10 ** d), left + pw, Y(m * 10 ** d), grey(m))
              for m in ((1, 2, 5) if d < y1 else (1,))]
        label = f"{10.0 ** d:g}" if d < 0 else f"{10 ** d:,}"
        e.append(f'<text x="{left - 6}" y="{Y(10 ** d) + 4:.1f}" text-anchor="end">{label}</text>')
    e.append(f'<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="#333"/>')
    e.append(f'<text x="{left + pw / 2}" y="{top + ph + 36}" text-anchor="middle">n: Props rows '
             f'(planning: terms)</text>')
    e.append(f'<text transform="translate(16,{top + ph / 2}) rotate(-90)" '
             f'text-anchor="middle">wall time, ms</text>')
    # Slope 1 through the geometric mean of the points, clipped to the plot.
    c = (sum(map(math.log10, ys)) / len(ys)) - (sum(map(math.log10, xs)) / len(xs))
    a, b = max(x0, y0 - c), min(x1, y1 - c)
    dashed = 'stroke="#000" stroke-dasharray="6,4"'
    if a < b:
        e.append(line(X(10 ** a), Y(10 ** (a + c)), X(10 ** b), Y(10 ** (b + c)), dashed))
    for i, (label, pts) in enumerate(series):
        col = COLORS[i % len(COLORS)]
        coords = " ".join(f"{X(n):.1f},{Y(t):.1f}" for n, t in pts)
        e.append(f'<polyline points="{coords}" fill="none" stroke="{col}" stroke-width="2"/>')
        e += [marker(i, X(n), Y(t), col) for n, t in pts]
        ly = top + 10 + i * 20
        e += [line(left + pw + 20, ly, left + pw + 44, ly, f'stroke="{col}" stroke-width="2"'),
              marker(i, left + pw + 32, ly, col),
              f'<text x="{left + pw + 50}" y="{ly + 4}">{esc(label)}</text>']
    ly = top + 10 + len(series) * 20
    e += [line(left + pw + 20, ly, left + pw + 44, ly, dashed),
          f'<text x="{left + pw + 50}" y="{ly + 4}">slope 1 (time ∝ n)</text>']
    e.append("</svg>")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(e) + "\n")
    log(f"wrote {path}")


def esc(text):
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def machine():
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                if l.startswith("model name")), platform.processor())
    mem = next((int(l.split()[1]) // 1048576 for l in open("/proc/meminfo")
                if l.startswith("MemTotal")), 0)
    return (f"{os.cpu_count()} cores ({cpu}), {mem} GB RAM, {platform.system()} "
            f"{platform.release()}, load average {os.getloadavg()[0]:.2f}")


def source():
    try:
        head = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", HERE, "status", "--porcelain", "--", "../core",
                                "../ui", "../app"], capture_output=True, text=True).stdout.strip()
        return f"commit {head}" + (", core/ui/app modified" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown commit"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(HERE, "..", "build-bench"),
                    help="build directory with bench/ and app/sema-cli/ (default build-bench)")
    ap.add_argument("--sizes", default="10000,100000,1000000", help="Props rows, comma-separated")
    ap.add_argument("--rooms", default="42,84,168",
                    help="planning: rooms of the grid apartments (about 6 terms per room)")
    ap.add_argument("--work", help="keep the files here (default: a temporary directory)")
    ap.add_argument("--only", default="", help="operations to run: a regular expression over "
                    + ", ".join(op for op, _ in OPS))
    ap.add_argument("--repeat", type=int, default=3, help="runs per operation; the median is kept")
    ap.add_argument("--edits", type=int, default=100, help="edits per kind (incremental check)")
    ap.add_argument("--svg", default=os.path.join(HERE, "..", "docs", "scale.svg"))
    o = ap.parse_args()
    o.repeat = max(1, o.repeat)
    try:
        sizes = sorted(int(x) for x in o.sizes.split(",") if x)
        rooms = sorted(int(x) for x in o.rooms.split(",") if x)
    except ValueError:
        sys.exit("scale: --sizes and --rooms take comma-separated numbers")
    temp = None
    if not o.work:
        o.work = temp = tempfile.mkdtemp(prefix="sema-scale-")
    os.makedirs(o.work, exist_ok=True)
    s = Scale(o)
    if missing := [p for p in (s.gen, s.bench, s.check, s.gui, s.genplan, s.cli)
                   if not os.access(p, os.X_OK)]:
        log("not built (those steps will fail): " + ", ".join(missing))

    print(f"Machine: {machine()} before the run.\n")
    print(f"Source: {source()}; binaries from {os.path.abspath(o.build)}.\n")
    print("Command: `bench/scale.py " + " ".join(sys.argv[1:]) + "`\n")
    print(f"Models: sema-gen --seed 1, terms = Props rows / 10; {o.repeat} run(s) per operation "
          f"(the median), {o.edits} edits of each kind.\n")
    try:
        for rows in sizes:
            s.size(rows)
        if s.wanted("plan"):
            for r in rooms:
                s.planning(r)
    except KeyboardInterrupt:
        log("interrupted: the table shows what was measured")
    print(f"Load average after the run: {os.getloadavg()[0]:.2f}.\n")
    print_table(s, sizes)
    svg_plot(s, o.svg)
    if temp:
        shutil.rmtree(temp, ignore_errors=True)


if __name__ == "__main__":
    main()
