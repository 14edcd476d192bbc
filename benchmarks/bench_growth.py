"""Cost growth: time of ei, loop and deflect against problem size, with fitted exponents.

Sizes: curvature points (ei), wires (a synthetic 1 + 6 + 12 ... family of 7 ... 91 wires, ei
and loop), points per cycle (loop), elements and steps (deflect, StS). Each time is the best
of 3 runs; the exponent is the slope of log(time) against log(size) (expected ~1: linear).

Run: python benchmarks/bench_growth.py
"""

from __future__ import annotations

import math
import time

import numpy as np

from cablebend.beam import Beam, load_path, make_mesh
from cablebend.conductor import load_conductor
from cablebend.geometry import Cable, Layer, touching_lay_radii
from cablebend.hysteresis import HysteresisLaw, cycle_path, run_history
from cablebend.section import SectionLaw, log_grid


def best(action: object, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        action()  # type: ignore[operator]
        times.append(time.perf_counter() - start)
    return min(times)


def synthetic(layers: int) -> Cable:
    diameters = [3.0e-3] * (layers + 1)
    radii = touching_lay_radii(diameters)
    out = [Layer(1, diameters[0], 69e9, 0.33, 0.0, 0.0, "aluminium")]
    for i in range(1, layers + 1):
        out.append(Layer(6 * i, diameters[i], 69e9, 0.33, math.radians(12.0), radii[i], "aluminium",
                         "left" if i % 2 else "right"))  # fmt: skip
    return Cable("synthetic", tuple(out), 1e5, 0.5, tuple([math.nan] + [240e6] * layers))


def report(label: str, sizes: list[int], times: list[float]) -> None:
    slope = np.polyfit(np.log(sizes), np.log(times), 1)[0]
    cells = ", ".join(f"{s}: {t * 1e3:.1f} ms" for s, t in zip(sizes, times, strict=True))
    print(f"{label:<34} exponent {slope:5.2f}   ({cells})")


def main() -> None:
    cable = load_conductor("cardinal").to_cable()
    tension = 0.26 * cable.rated_tensile_strength
    tc = SectionLaw(cable, tension, 0.5, "tc")
    points = [250, 1000, 4000, 16000]
    report("ei TC, curvature points", points, [best(lambda n=n: tc.evaluate(log_grid(1e-5, 0.3, n))) for n in points])
    layers = [1, 2, 3, 4, 5]
    wires = [1 + 3 * n * (n + 1) for n in layers]
    laws = [SectionLaw(synthetic(n), 0.26e5, 0.5, "tc") for n in layers]
    grid = log_grid(1e-5, 0.3, 2000)
    report("ei TC, wires (7 ... 91)", wires, [best(lambda s=s: s.evaluate(grid)) for s in laws])
    path = cycle_path(np.geomspace(1e-3, 0.1, 200), np.zeros(200), 1, 40)
    report("loop TC, wires (200 sections)", wires,
           [best(lambda s=s: run_history(HysteresisLaw(s), path.kappa)) for s in laws])  # fmt: skip
    hyst = HysteresisLaw(tc)
    ppc = [40, 80, 160, 320]
    cycles = {n: cycle_path(np.array([0.03]), np.zeros(1), 1, n).kappa for n in ppc}
    report("loop TC, points per cycle", ppc, [best(lambda n=n: run_history(hyst, cycles[n])) for n in ppc])
    sts = HysteresisLaw(SectionLaw(cable, tension, 0.5, "sts"))
    lam = math.sqrt(tension / sts.ei_max)
    force = 5.0 * sts.law.first_slip_curvature * sts.ei_max * lam / math.tanh(lam)
    elements = [20, 40, 80, 160]
    report("deflect StS, elements (20 steps)", elements,
           [best(lambda n=n: Beam(sts, tension, make_mesh(1.0, n, math.sqrt(sts.ei_min / tension))).run(
               load_path(force, 1, 20).force), 1) for n in elements])  # fmt: skip
    steps = [5, 10, 20, 40]
    report("deflect StS, steps (40 elements)", steps,
           [best(lambda n=n: Beam(sts, tension, make_mesh(1.0, 40, math.sqrt(sts.ei_min / tension))).run(
               load_path(force, 1, n).force), 1) for n in steps])  # fmt: skip


if __name__ == "__main__":
    main()
