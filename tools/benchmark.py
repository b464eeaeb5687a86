"""Benchmark of the quick start: the report command, the test command and the explorers.

Usage (from the project root, with the environment built by ``make venv``)::

    .venv/bin/python tools/benchmark.py                 # reports twice, tests once, explorers
    .venv/bin/python tools/benchmark.py --reports 3 --no-tests
    .venv/bin/python tools/benchmark.py --browser       # explorer latency in Chromium too

For each command it prints the wall time and the processor time it used (its own and its
children's: kernels, workers, the browser), with the machine's cores and load, so a slow
run on a busy machine can be told from a slow command. The report command is run as
``make reports`` runs it; after each run the checkout is compared with the one before
(``git status --porcelain`` and the hashes of the tracked files it writes): a second run
must leave it byte-identical. The targets the workbook sets itself are printed beside the
measured values.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

#: Targets (s): the report command, the test command, one explorer update.
TARGETS = {"reports": 30.0, "tests": 75.0, "explorer": 0.100}


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(command: list[str]) -> tuple[float, float]:
    """Run ``command`` in the project root; return (wall, processor) seconds."""
    cpu, start = _children_cpu(), time.perf_counter()
    subprocess.run(command, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start, _children_cpu() - cpu


def tree_state() -> tuple[str, dict[str, str]]:
    """``git status --porcelain`` and the hash of every tracked file under notebooks/, figures/."""
    status = subprocess.run(["git", "status", "--porcelain"], cwd=ROOT, check=True,
                            capture_output=True, text=True).stdout
    files = subprocess.run(["git", "ls-files", "notebooks", "figures", "README.md"], cwd=ROOT,
                           check=True, capture_output=True, text=True).stdout.split()
    return status, {f: hashlib.sha256((ROOT / f).read_bytes()).hexdigest() for f in files}


def line(label: str, values: list[float], unit: str = "s", target: float | None = None) -> str:
    shown = ", ".join(f"{v:.1f}" for v in values)
    verdict = "" if target is None else \
        f"   target < {target:g} {unit}: {'met' if max(values) < target else 'NOT met'}"
    return f"{label:<34} {shown} {unit}{verdict}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reports", type=int, default=2, help="runs of the report command")
    parser.add_argument("--no-tests", action="store_true", help="skip the test command")
    parser.add_argument("--browser", action="store_true", help="explorer latency in Chromium")
    args = parser.parse_args(argv)
    python = sys.executable
    print(f"machine: {os.cpu_count()} cores, load average "
          + " ".join(f"{x:.2f}" for x in os.getloadavg()))

    walls, cpus, identical = [], [], []
    before = tree_state()
    for _ in range(args.reports):
        subprocess.run([python, "-m", "compileall", "-q", "lg_avc"], cwd=ROOT, check=True)
        wall, cpu = timed([python, "tools/build_reports.py"])
        walls.append(wall)
        cpus.append(cpu)
        after = tree_state()
        identical.append(after == before)
        before = after
    if walls:
        print(line("report command, wall", walls, target=TARGETS["reports"]))
        print(line("report command, processor", cpus))
        print(f"{'checkout unchanged by each run':<34} {identical}")

    if not args.no_tests:
        wall, cpu = timed([python, "-m", "pytest", "-q", "-p", "no:warnings"])
        print(line("test command, wall", [wall], target=TARGETS["tests"]))
        print(line("test command, processor", [cpu]))

    import bench_explorer

    kernel = bench_explorer.kernel_benchmark()
    for key, timings in kernel.items():
        values = [total for total, _ in timings]
        print(f"{'explorer ' + key + ', one update':<34} median "
              f"{1e3 * statistics.median(values):.0f} ms, range {1e3 * min(values):.0f}-"
              f"{1e3 * max(values):.0f} ms over {len(values)}   target < "
              f"{1e3 * TARGETS['explorer']:.0f} ms: "
              f"{'met' if statistics.median(values) < TARGETS['explorer'] else 'NOT met'}")
    if args.browser:
        browser = bench_explorer.browser_benchmark()
        values = [v for vs in browser.values() for v in vs]
        print(f"{'explorers in Chromium, key to paint':<34} median {statistics.median(values):.0f} "
              f"ms, range {min(values):.0f}-{max(values):.0f} ms over {len(values)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
