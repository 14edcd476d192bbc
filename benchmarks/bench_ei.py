"""Benchmark: wall time of the main `ei` job against the interpreter-plus-import floor.

Measured in one run, alternating the two commands so that machine load affects both:

    job   = cablebend ei cardinal --tension 0.13,0.26,0.40 --model both -o <tmp>
    floor = python -c "import numpy"

It prints the median of each and their ratio (target <= 1.5, issue "Section model"), and
the in-process time of the library call alone. Not a test: timings are not asserted.

Run: python benchmarks/bench_ei.py [--repeat N]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def wall(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15)
    args = parser.parse_args()
    exe = shutil.which("cablebend")
    base = [exe] if exe else [sys.executable, "-m", "cablebend"]
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "ei.csv")
        job = [*base, "ei", "cardinal", "--tension", "0.13,0.26,0.40", "--model", "both", "-o", out, "-q"]
        floor = [sys.executable, "-c", "import numpy"]
        wall(job)
        wall(floor)  # warm the file cache
        jobs, floors = [], []
        for _ in range(args.repeat):
            jobs.append(wall(job))
            floors.append(wall(floor))
    from cablebend.cases import build_cases
    from cablebend.conductor import load_conductor
    from cablebend.section import ModelOptions
    from cablebend.tables import curvature_grid, ei_table

    desc = load_conductor("cardinal")
    cable = desc.to_cable()
    rts = cable.rated_tensile_strength
    cases = build_cases(["sts", "tc"], [(f * rts, f) for f in (0.13, 0.26, 0.40)], [0.5])
    grid = curvature_grid()
    start = time.perf_counter()
    loops = 20
    for _ in range(loops):
        ei_table(cable, cases, grid, ModelOptions())
    library = (time.perf_counter() - start) / loops
    job_s, floor_s = statistics.median(jobs), statistics.median(floors)
    print(f"job   (cablebend ei cardinal x3 tensions x2 models, 121 points): median {job_s * 1e3:7.1f} ms")
    print(f"floor (python -c 'import numpy'):                 median {floor_s * 1e3:7.1f} ms")
    print(f"ratio job/floor: {job_s / floor_s:.2f}  (target <= 1.5; {args.repeat} alternating runs)")
    print(f"library call ei_table alone (in process): {library * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
