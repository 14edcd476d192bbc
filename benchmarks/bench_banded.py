"""Dense against banded beam algebra, and the cost growth of the bending test in elements.

Part 1: one Newton iteration's linear algebra (assembly, Cholesky as the definiteness test,
solve) with the dense free-dof matrix (the previous method: ``np.linalg.cholesky`` then
``np.linalg.solve``) against the banded one (``Beam.band_stiffness``, LAPACK ``pbtrf/pbtrs``
through scipy), at 80 ... 1000 elements, median of 7 interleaved runs each; both solutions
are checked equal. Part 1b: at beam size (10 ... 64 elements) ``cablebend.banded``'s paths,
numpy's bundled LAPACK through ctypes (the default where numpy has it) and the pure-Python
band Cholesky (its fallback), against the same LAPACK call through scipy, and what the first
two save: the import of scipy.linalg, timed in subprocesses against ``python -c "import numpy"``. Part 2: ``deflect``
StS (Cardinal 26 % RTS, L = 1 m, 10 steps, a load into slip) at 20 ... 1000 elements, and the
fitted growth exponent.

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_banded.py
"""

from __future__ import annotations

import math
import statistics
import time

import numpy as np
from scipy.linalg import cho_solve_banded, cholesky_banded

from cablebend.beam import Beam, ConstantSection, load_path, make_mesh
from cablebend.conductor import load_conductor
from cablebend.hysteresis import HysteresisLaw
from cablebend.section import SectionLaw


def system(elements: int) -> tuple[Beam, np.ndarray, np.ndarray]:
    """A Cardinal beam at 26 % RTS with a tangent spread over [EI_min, EI_max] and a random
    right-hand side: the linear system of one Newton iteration."""
    cable = load_conductor("cardinal").to_cable()
    tension = 0.26 * cable.rated_tensile_strength
    beam = Beam(ConstantSection(1800.0), tension, make_mesh(1.0, elements, math.sqrt(28.3 / tension)))
    tangent = np.linspace(30.0, 1800.0, beam.weights.size)
    return beam, tangent, np.random.default_rng(0).standard_normal(beam.free.size)


def algebra() -> None:
    print("elements | dense [ms] | banded [ms] | ratio | max |x_dense - x_band| / |x|")
    for elements in (80, 160, 320, 1000):
        beam, tangent, rhs = system(elements)

        def dense(beam: Beam = beam, tangent: np.ndarray = tangent, rhs: np.ndarray = rhs) -> np.ndarray:
            k = beam.dense_stiffness(tangent)
            np.linalg.cholesky(k)
            return np.asarray(np.linalg.solve(k, rhs))

        def banded(beam: Beam = beam, tangent: np.ndarray = tangent, rhs: np.ndarray = rhs) -> np.ndarray:
            factor = cholesky_banded(beam.band_stiffness(tangent))
            return np.asarray(cho_solve_banded((factor, False), rhs))

        times: dict[str, list[float]] = {"dense": [], "banded": []}
        for _ in range(7):
            for name, action in (("dense", dense), ("banded", banded)):
                start = time.perf_counter()
                action()
                times[name].append(time.perf_counter() - start)
        xd, xb = dense(), banded()
        td, tb = statistics.median(times["dense"]), statistics.median(times["banded"])
        print(f"{elements:8d} | {td * 1e3:10.2f} | {tb * 1e3:11.3f} | {td / tb:5.1f} | "
              f"{np.max(np.abs(xd - xb)) / np.max(np.abs(xd)):.1e}")  # fmt: skip


def small() -> None:
    import subprocess
    import sys

    from cablebend import banded

    print("\nelements | unknowns | numpy's LAPACK [us] | pure Python [us] | LAPACK (scipy) [us] | agree to")
    native = banded._numpy_lapack()
    for elements in (10, 20, 40, 64):
        beam, tangent, rhs = system(elements)
        band = beam.band_stiffness(tangent)
        times: dict[str, list[float]] = {"native": [], "python": [], "lapack": []}
        for _ in range(7):
            if native is not None:
                start = time.perf_counter()
                for _ in range(20):
                    xn = banded.solve(banded.cholesky(band), rhs)
                times["native"].append((time.perf_counter() - start) / 20)
            banded._LAPACK[:] = [None]  # the pure-Python path
            start = time.perf_counter()
            for _ in range(20):
                xp = banded.solve(banded.cholesky(band), rhs)
            times["python"].append((time.perf_counter() - start) / 20)
            banded._LAPACK[:] = [native]
            start = time.perf_counter()
            for _ in range(20):
                xl = cho_solve_banded((cholesky_banded(band), False), rhs)
            times["lapack"].append((time.perf_counter() - start) / 20)
        tn = statistics.median(times["native"]) * 1e6 if native is not None else math.nan
        tp, tl = statistics.median(times["python"]), statistics.median(times["lapack"])
        agree = np.max(np.abs(xp - xl)) / np.max(np.abs(xl))
        if native is not None:
            agree = max(agree, np.max(np.abs(xn - xl)) / np.max(np.abs(xl)))
        print(f"{elements:8d} | {beam.free.size:8d} | {tn:19.0f} | {tp * 1e6:16.0f} | {tl * 1e6:19.0f} | {agree:.1e}")
    runs: dict[str, list[float]] = {"numpy": [], "numpy+scipy.linalg": []}
    for _ in range(5):
        for name, code in (("numpy", "import numpy"), ("numpy+scipy.linalg", "import numpy, scipy.linalg")):
            start = time.perf_counter()
            subprocess.run([sys.executable, "-c", code], check=True)
            runs[name].append(time.perf_counter() - start)
    base, both = statistics.median(runs["numpy"]), statistics.median(runs["numpy+scipy.linalg"])
    print(
        f"import numpy {base * 1e3:.0f} ms, with scipy.linalg {both * 1e3:.0f} ms: "
        f"scipy.linalg costs {(both - base) * 1e3:.0f} ms (medians of 5 interleaved)"
    )


def growth() -> None:
    cable = load_conductor("cardinal").to_cable()
    tension = 0.26 * cable.rated_tensile_strength
    section = SectionLaw(cable, tension, 0.5, "sts")
    lam = math.sqrt(tension / section.ei_max)
    force = 5.0 * section.first_slip_curvature * section.ei_max * lam / math.tanh(lam)
    path = load_path(force, 1, 10)
    sizes = [20, 40, 80, 160, 320, 640, 1000]
    medians = []
    print("\nelements | deflect StS one cycle [s] (median of 3)")
    for elements in sizes:
        runs = []
        for _ in range(3):
            beam = Beam(HysteresisLaw(section), tension, make_mesh(1.0, elements, math.sqrt(section.ei_min / tension)))
            start = time.perf_counter()
            beam.run(path.force)
            runs.append(time.perf_counter() - start)
        medians.append(statistics.median(runs))
        print(f"{elements:8d} | {medians[-1]:.3f} (range {min(runs):.3f}-{max(runs):.3f})")
    slope = np.polyfit(np.log(sizes), np.log(medians), 1)[0]
    print(f"fitted growth exponent 20 ... 1000 elements: {slope:.2f}")


if __name__ == "__main__":
    algebra()
    small()
    growth()
