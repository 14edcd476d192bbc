"""A Fig.-7-like study of Papailiou's bending test (docs/beam.md, "Study").

Cardinal at 13 / 26 / 40 % RTS, load at L = 1 m and 2.65 m, free end, StS (both criteria),
TC (paper reading and the default compatible one), and the constant-EI bounds. The load amplitude puts the clamp well into slip: F is the
force whose constant-EI_max clamp curvature is 5 x the first-slip curvature. Cycle 2 (stable)
gives the average slope (F_max - F_min)/(w_max - w_min) and the loop area.

Run: python docs/scripts/bending_test_study.py
"""

from __future__ import annotations

import math
import time

from cablebend.beam import Beam, load_path, loop_area, make_mesh
from cablebend.conductor import load_conductor
from cablebend.section import ModelOptions, SectionLaw
from cablebend.tables import beam_section

MODELS = [
    ("StS local", "sts", ModelOptions(slip_criterion="local")),
    ("StS cumulative", "sts", ModelOptions(slip_criterion="cumulative")),
    ("TC paper", "tc", ModelOptions(tc_reading="paper", slip_criterion="local")),
    ("TC compatible (default)", "tc", ModelOptions()),
    ("EI_max", "ei-max", ModelOptions()),
    ("EI_min", "ei-min", ModelOptions()),
]


def main() -> None:
    cable = load_conductor("cardinal").to_cable()
    print("| RTS | L [m] | F [N] | model | slope [N/mm] | loop area [mJ] | time [s] |")
    print("|---|---|---|---|---|---|---|")
    for fraction in (0.13, 0.26, 0.40):
        tension = fraction * cable.rated_tensile_strength
        for length in (1.0, 2.65):
            base = SectionLaw(cable, tension, 0.5, "sts")
            lam = math.sqrt(tension / base.ei_max)
            force = 5.0 * base.first_slip_curvature * base.ei_max * lam / math.tanh(lam * length)
            path = load_path(force, 2, 20)
            for label, model, options in MODELS:
                law = SectionLaw(cable, tension, 0.5, "sts" if model.startswith("ei") else model, options)  # type: ignore[arg-type]
                section = beam_section(law, model)
                mesh = make_mesh(length, 40, math.sqrt(law.ei_min / tension))
                start = time.perf_counter()
                result = Beam(section, tension, mesh).run(path.force)
                elapsed = time.perf_counter() - start
                a, b = path.closed[-1]
                w = result.deflection[a - 1 : b]
                f = result.force[a - 1 : b]
                slope = (f.max() - f.min()) / (w.max() - w.min())
                area = loop_area(result.force, result.deflection, path.closed[-1])
                print(
                    f"| {fraction:.0%} | {length:g} | {force:.0f} | {label} | {slope / 1e3:.2f} | {area * 1e3:.2f} | {elapsed:.1f} |"
                )


if __name__ == "__main__":
    main()
