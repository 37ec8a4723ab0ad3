#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""cspace-bench's outputs, checked with the tools that read them:

  check-bench.py database BENCH WORK       the log through Debian's ompl_benchmark_statistics:
                                            the SQLite database's runs, columns and planners
  check-bench.py browser BENCH WORK        index.html in headless Chromium: every plot drawn,
                                            nothing on the console; and a broken copy must fail
  check-bench.py shards BENCH WORK         shards 1/3, 2/3, 3/3 merged = one run of all seeds
  check-bench.py scenes BENCH WORK DATA    the built-in horn and write-up scenes = data/'s files
"""
import csv
import filecmp
import json
import os
import re
import shutil
import sqlite3
import subprocess
import sys

PLANNERS = "RRTConnect,RTP,KPIECE1"
RUNS = 4


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def bench(binary, *args):
    r = subprocess.run([binary, *args], capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        fail(f"{' '.join(args)} exited {r.returncode}:\n{r.stderr}")
    return r


def point_bench(binary, out, *extra, planners=PLANNERS, time="2"):
    return bench(binary, "point", "env1", "--planners", planners, "--runs", str(RUNS), "--time", time, "--seed", "7",
                 "-q", "-o", out, *extra)


# For the database: planners with progress properties too (PRM, RRTstar: OMPL samples them during
# each run), and RRTstar runs to its limit.
DB_PLANNERS = "RRTConnect,RTP,KPIECE1,PRM,RRTstar"


def database(binary, work):
    out = os.path.join(work, "db")
    point_bench(binary, out, planners=DB_PLANNERS, time="0.5")
    db = os.path.join(work, "benchmark.db")
    if os.path.exists(db):
        os.remove(db)
    tool = shutil.which("ompl_benchmark_statistics")
    if tool is None:
        fail("ompl_benchmark_statistics is not installed (Debian package ompl-demos; scripts/install-deps installs it)")
    r = subprocess.run([tool, os.path.join(out, "benchmark.log"), "-d", db], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        fail("ompl_benchmark_statistics failed:\n" + r.stdout + r.stderr)
    c = sqlite3.connect(db)
    columns = [row[1] for row in c.execute("pragma table_info(runs)")]
    for want in ["time", "memory", "status", "solved", "graph_states", "graph_motions", "solution_length", "seed",
                 "collision_checks", "certified_motion_checks", "state_checks", "motion_checks", "certified",
                 "optimality_ratio", "valid_segment_fraction"]:
        if want not in columns:
            fail(f"the runs table has no column {want}: {columns}")
    planners = dict(c.execute("select id, name from plannerConfigs"))
    names = sorted(planners.values())
    if names != sorted("geometric_" + p for p in DB_PLANNERS.split(",")):
        fail(f"planner configurations {names}")
    total = c.execute("select count(*) from runs").fetchone()[0]
    if total != RUNS * len(DB_PLANNERS.split(",")):
        fail(f"{total} runs in the database, want {RUNS * len(DB_PLANNERS.split(','))}")
    # Progress samples: RRTstar's best cost over time, in the progress table.
    progress_columns = [row[1] for row in c.execute("pragma table_info(progress)")]
    for want in ["runid", "time", "best_cost", "iterations"]:
        if want not in progress_columns:
            fail(f"the progress table has no column {want}: {progress_columns}")
    samples = c.execute("select count(*) from progress").fetchone()[0]
    if samples < RUNS:
        fail(f"{samples} progress samples")
    # Run i of every planner used seed 7 + i; each run's values match runs.csv.
    with open(os.path.join(out, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    by_key = {(r["planner"], int(r["seed"])): r for r in rows}
    for pid, name in planners.items():
        seeds = sorted(s for (s,) in c.execute("select seed from runs where plannerid = ?", (pid,)))
        if seeds != list(range(7, 7 + RUNS)):
            fail(f"{name}: seeds {seeds}")
        for seed, states, checks, length, status in c.execute(
                "select seed, graph_states, collision_checks, solution_length, status from runs where plannerid = ?", (pid,)):
            row = by_key[(name[len("geometric_"):], seed)]
            if int(row["graph_states"]) != states or int(row["collision_checks"]) != checks:
                fail(f"{name} seed {seed}: database {states} states / {checks} checks, runs.csv {row['graph_states']} / {row['collision_checks']}")
            if status == 6 and abs(float(row["solution_length"]) - length) > 1e-9 * max(1, length):
                fail(f"{name} seed {seed}: lengths differ")
            if status == 6 and not os.path.exists(os.path.join(out, row["path_file"])):
                fail(f"{name} seed {seed}: no path file {row['path_file']}")
    exp = [(n, r, t, int(s)) for n, r, t, s in c.execute("select name, runcount, timelimit, seed from experiments")]
    if exp != [("env1-point", RUNS, 0.5, 7)]:
        fail(f"experiments table {exp}")
    ratios = [r for (r,) in c.execute("select optimality_ratio from runs where status = 6")]
    if not ratios or min(ratios) < 1 - 1e-9:
        fail(f"optimality ratios {ratios}: each is at least 1 (the exact shortest length is the least)")
    print(f"ok: {total} runs, {len(columns)} run columns, {samples} progress samples, planners {names}")


def chromium(page, work):
    profile = os.path.join(work, "chromium-profile")
    r = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
                        "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0", "--virtual-time-budget=5000",
                        "--dump-dom", "file://" + os.path.abspath(page)],
                       capture_output=True, text=True, timeout=180)
    console = [line for line in r.stderr.splitlines() if "CONSOLE" in line]
    m = re.search(r'data-rendered="(\d+)/(\d+)"', r.stdout)
    return m, console


def browser(binary, work):
    out = os.path.join(work, "page")
    point_bench(binary, out)
    m, console = chromium(os.path.join(out, "index.html"), work)
    if not m:
        fail("the page's load handler did not run (no data-rendered in the DOM)")
    drawn, total = int(m.group(1)), int(m.group(2))
    if total != 4 or drawn != total:
        fail(f"{drawn} of {total} plots drawn")
    if console:
        fail("console messages:\n" + "\n".join(console))
    # The check must be able to fail: a page with a broken plot and a console error.
    broken = os.path.join(out, "broken.html")
    with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
        text = f.read()
    text = text.replace('src="states.svg"', 'src="missing.svg"').replace("<script>", "<script>console.error('boom');", 1)
    with open(broken, "w", encoding="utf-8") as f:
        f.write(text)
    m2, console2 = chromium(broken, work)
    if not m2 or m2.group(1) == m2.group(2) or not console2:
        fail(f"the broken page passed: {m2 and m2.group(0)}, console {console2}")
    print(f"ok: {drawn}/{total} plots drawn, no console messages; the broken page shows {m2.group(0)} and {len(console2)} console line(s)")


# Columns and log values that are measured, not decided by the seed.
MEASURED = {"time", "memory", "simplification_time"}


def comparable_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [{k: v for k, v in r.items() if k not in MEASURED} for r in rows]


def comparable_log(path):
    with open(path) as f:
        lines = f.read().split("\n")
    out, props = [], None
    for line in lines:
        # Header lines that say when and how long; setup text (it prints memory addresses).
        if line.startswith(("Starting at", "Running on")) or line.endswith("seconds spent to collect the data"):
            continue
        out.append(line)
    text = "\n".join(out)
    text = re.sub(r"<<<\|.*?\|>>>", "<<<|setup|>>>", text, flags=re.S)
    # Measured run values: blank them by column.
    result, names = [], []
    state = None
    for line in text.split("\n"):
        if re.match(r"^\d+ properties for each run$", line):
            names, state = [], "names"
            count = int(line.split()[0])
            result.append(line)
            continue
        if state == "names":
            names.append(line.rsplit(" ", 1)[0])
            if len(names) == count:
                state = "runs-header"
            result.append(line)
            continue
        if state == "runs-header":
            state = "runs"
            result.append(line)
            continue
        if state == "runs" and line.endswith("; "):
            values = line.split("; ")[:-1]
            values = ["*" if n in ("time", "memory", "simplification time") else v for n, v in zip(names, values)]
            result.append("; ".join(values) + "; ")
            continue
        if state == "runs":
            state = None
        if re.match(r"^\d+ progress properties for each run$", line):
            state = "progress"
        elif state == "progress" and re.match(r"^\d+ runs$", line):
            state = "progress-runs"
        elif state == "progress-runs":
            if line == ".":
                state = None
            else:
                line = "<progress>"  # sampled on a clock
        result.append(line)
    return result


def shards(binary, work):
    single = os.path.join(work, "single")
    point_bench(binary, single)
    parts = []
    for k in (1, 2, 3):
        part = os.path.join(work, f"shard{k}")
        point_bench(binary, part, "--shard", f"{k}/3")
        parts.append(part)
    merged = os.path.join(work, "merged")
    bench(binary, "merge", *parts, "-o", merged)
    a, b = comparable_csv(os.path.join(single, "runs.csv")), comparable_csv(os.path.join(merged, "runs.csv"))
    if a != b:
        fail("runs.csv of the merged shards differs from the single run's:\n" + "\n".join(
            f"{x}\n{y}" for x, y in zip(a, b) if x != y))
    la, lb = comparable_log(os.path.join(single, "benchmark.log")), comparable_log(os.path.join(merged, "benchmark.log"))
    if la != lb:
        diff = [f"- {x}\n+ {y}" for x, y in zip(la, lb) if x != y][:5]
        fail("the merged log differs from the single run's:\n" + "\n".join(diff))
    for name in os.listdir(os.path.join(single, "paths")):
        if not filecmp.cmp(os.path.join(single, "paths", name), os.path.join(merged, "paths", name), shallow=False):
            fail(f"path {name} differs")
    if sorted(os.listdir(os.path.join(single, "paths"))) != sorted(os.listdir(os.path.join(merged, "paths"))):
        fail("different path files")
    for f in ("index.html", "time.svg", "length.svg", "states.svg", "solved.svg"):
        if not os.path.exists(os.path.join(merged, f)):
            fail(f"merge wrote no {f}")
    # Each shard ran only its share.
    sizes = [len(comparable_csv(os.path.join(p, "runs.csv"))) for p in parts]
    if sorted(sizes) != [4, 4, 4] or sum(sizes) != len(a):
        fail(f"shard sizes {sizes}")
    # Merging shards of different experiments, a shard twice, a missing shard: errors, no output.
    other = os.path.join(work, "other")
    bench(binary, "point", "env1", "--planners", PLANNERS, "--runs", str(RUNS), "--time", "2", "--seed", "8", "-q",
          "--shard", "2/3", "-o", other)
    for dirs, message in (([parts[0], other, parts[2]], "different experiments"),
                          ([parts[0], parts[0], parts[1], parts[2]], "given twice"),
                          ([parts[0], parts[2]], "shard 2/3 is missing")):
        target = os.path.join(work, "bad-merge")
        shutil.rmtree(target, ignore_errors=True)
        r = subprocess.run([binary, "merge", *dirs, "-o", target], capture_output=True, text=True, timeout=300)
        if r.returncode != 1 or message not in r.stderr or os.path.exists(target):
            fail(f"merge {dirs}: exit {r.returncode}, stderr {r.stderr!r}, output {'left' if os.path.exists(target) else 'absent'}")
    # Merging into a shard's own directory would overwrite its record: refused.
    r = subprocess.run([binary, "merge", *parts, "-o", parts[0]], capture_output=True, text=True, timeout=300)
    if r.returncode != 2 or "is one of the shards merged" not in r.stderr:
        fail(f"merge into a shard: exit {r.returncode}, {r.stderr!r}")
    # A dangling symbolic link as DIR: refused before any run, and left in place.
    link = os.path.join(work, "dangling")
    os.symlink(os.path.join(work, "nowhere"), link)
    r = subprocess.run([binary, "point", "env1", "--planners", "RRT", "--runs", "1", "--time", "1", "-o", link],
                       capture_output=True, text=True, timeout=300)
    if r.returncode != 1 or "symbolic link to nothing" not in r.stderr or "run 1 of 1" in r.stderr or not os.path.islink(link):
        fail(f"dangling link: exit {r.returncode}, {r.stderr!r}, link {'kept' if os.path.islink(link) else 'removed'}")
    # Rewriting a directory removes only the path files cspace-bench wrote.
    reuse = os.path.join(work, "reuse")
    os.makedirs(os.path.join(reuse, "paths"))
    for name in ("notes-2024.txt", "RTP-0099.txt"):
        open(os.path.join(reuse, "paths", name), "w").close()
    bench(binary, "point", "env1", "--planners", "RRT", "--runs", "1", "--time", "1", "-q", "-o", reuse)
    left = sorted(os.listdir(os.path.join(reuse, "paths")))
    if left != ["RRT-0000.txt", "notes-2024.txt"]:
        fail(f"paths/ after a rewrite: {left}")
    print(f"ok: 3 shards ({sizes} runs) merged = the single run of {len(a)} runs (log, CSV, paths); bad merges refused")


def scenes(binary, work, data):
    for n in (10, 20):
        out = os.path.join(work, f"horn{n}.scene")
        bench(binary, "chain", "--links", str(n), "--write-scene", out)
        if not filecmp.cmp(out, os.path.join(data, f"chain-horn-{n}.scene"), shallow=False):
            fail(f"the generated {n}-link horn differs from data/chain-horn-{n}.scene")
    for world in ("env1", "env2"):
        out = os.path.join(work, world + ".scene")
        bench(binary, "box", world, "--write-scene", out)
        if not filecmp.cmp(out, os.path.join(data, world + ".scene"), shallow=False):
            fail(f"the built-in {world} differs from data/{world}.scene")
    print("ok: horn 10 and 20, env1 and env2 equal data/'s files")


def main():
    what, binary, work = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    if what == "database":
        database(binary, work)
    elif what == "browser":
        browser(binary, work)
    elif what == "shards":
        shards(binary, work)
    elif what == "scenes":
        scenes(binary, work, sys.argv[4])
    else:
        fail("unknown check " + what)


if __name__ == "__main__":
    main()
