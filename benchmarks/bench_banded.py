"""Dense against banded beam algebra, and the cost growth of the bending test in elements.

Part 1: one Newton iteration's linear algebra (assembly, Cholesky as the definiteness test,
solve) with the dense free-dof matrix (the previous method: ``np.linalg.cholesky`` then
``np.linalg.solve``) against the banded one (``Beam.band_stiffness``, LAPACK ``pbtrf/pbtrs``
through scipy), at 80 ... 1000 elements, median of 7 interleaved runs each; both solutions
are checked equal. Part 2: ``deflect`` StS (Cardinal 26 % RTS, L = 1 m, 10 steps, a load
into slip) at 20 ... 1000 elements, and the fitted growth exponent.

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


def algebra() -> None:
    print("elements | dense [ms] | banded [ms] | ratio | max |x_dense - x_band| / |x|")
    cable = load_conductor("cardinal").to_cable()
    tension = 0.26 * cable.rated_tensile_strength
    for elements in (80, 160, 320, 1000):
        beam = Beam(ConstantSection(1800.0), tension, make_mesh(1.0, elements, math.sqrt(28.3 / tension)))
        tangent = np.linspace(30.0, 1800.0, beam.weights.size)
        rhs = np.random.default_rng(0).standard_normal(beam.free.size)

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
    growth()
