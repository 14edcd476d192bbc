"""Thread oversubscription: `deflect` with the environment's default threads against
`OPENBLAS_NUM_THREADS=1`, interleaved, while another job keeps one core busy.

cablebend sets one BLAS thread itself (cablebend/__init__.py), so the two must match; before
it did, the default-threads run took 17.7 s median (1.4-55 s) against 1.2 s (issue 10).

Run: python benchmarks/bench_threads.py   (prints medians and ranges of 5 runs each)
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time

SCENE = ["deflect", "cardinal", "--tension", "0.26", "--length", "1", "--force", "350", "--elements", "80",
         "--steps", "40", "-q", "-o", os.devnull]  # fmt: skip
RUNS = 5


def timed(model: str, env: dict[str, str]) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "cablebend", *SCENE, "--model", model], env=env, check=True)
    return time.perf_counter() - start


def main() -> None:
    base = {k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")}
    one = base | {"OPENBLAS_NUM_THREADS": "1"}
    load = subprocess.Popen([sys.executable, "-c", "while True: pass"])  # the other job
    try:
        for model in ("sts", "tc"):
            default_t, one_t = [], []
            for _ in range(RUNS):
                default_t.append(timed(model, base))
                one_t.append(timed(model, one))
            d, o = statistics.median(default_t), statistics.median(one_t)
            print(f"{model}: default threads {d:.2f} s ({min(default_t):.2f}-{max(default_t):.2f}), "
                  f"one thread {o:.2f} s ({min(one_t):.2f}-{max(one_t):.2f}), ratio {d / o:.2f}")  # fmt: skip
    finally:
        load.kill()


if __name__ == "__main__":
    main()
