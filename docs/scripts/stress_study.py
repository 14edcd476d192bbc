"""The table of docs/stress.md: Poffenberger–Swart (EI_min) against the section law at the
clamp, Cardinal, a Drake-like ACSR (docs/conductors/drake_like.toml) and Petunia at 15 / 20 /
25 % RTS, Y_b = 0.2 / 0.5 / 1.0 mm at 89 mm, default model (TC compatible, cumulative).

Run: OPENBLAS_NUM_THREADS=1 python docs/scripts/stress_study.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cablebend.cases import build_cases
from cablebend.conductor import load_conductor
from cablebend.section import ModelOptions
from cablebend.stress import MEASURING_POINT
from cablebend.tables import stress_table

CONDUCTORS = ["cardinal", str(Path(__file__).resolve().parents[1] / "conductors" / "drake_like.toml"), "petunia"]
YB = np.array([0.2e-3, 0.5e-3, 1.0e-3])


def main() -> None:
    print(
        "| conductor | RTS | Y_b [mm] | PS EI_min | PS EI_max | PS secant | bending | axial | total | total / PS EI_min |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for spec in CONDUCTORS:
        desc = load_conductor(spec)
        cable = desc.to_cable()
        rts = cable.rated_tensile_strength
        cases = build_cases(["tc"], [(f * rts, f) for f in (0.15, 0.20, 0.25)], [desc.friction_coefficient])
        table = stress_table(cable, cases, ModelOptions(), YB, MEASURING_POINT)
        d = table.data
        for i in range(table.rows):
            ratio = d["stress_total_mpa"][i] / d["stress_ps_ei_min_mpa"][i]  # type: ignore[operator]
            print(
                f"| {desc.name} | {d['tension_rts'][i]:.0%} | {d['yb_m'][i] * 1e3:.1f} | "  # type: ignore[operator]
                f"{d['stress_ps_ei_min_mpa'][i]:.2f} | {d['stress_ps_ei_max_mpa'][i]:.2f} | "
                f"{d['stress_ps_secant_mpa'][i]:.2f} | {d['stress_bending_mpa'][i]:.2f} | "
                f"{d['stress_axial_mpa'][i]:.2f} | {d['stress_total_mpa'][i]:.2f} | {ratio:.2f} |"
            )


if __name__ == "__main__":
    main()
