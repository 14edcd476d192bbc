"""Measurements behind docs/hysteresis.md: convergence, shakedown, Masing, small-amplitude law.

Run: python docs/scripts/hysteresis_study.py   (Cardinal, 26 % RTS, mu = 0.5)
"""

from __future__ import annotations

import numpy as np

from cablebend.conductor import load_conductor
from cablebend.hysteresis import HysteresisLaw, cycle_path, loop_energy, masing_departure, run_history
from cablebend.section import ModelOptions, SectionLaw

MODELS = [
    ("StS local", "sts", ModelOptions(slip_criterion="local")),
    ("StS cumulative", "sts", ModelOptions(slip_criterion="cumulative")),
    ("TC paper", "tc", ModelOptions(tc_reading="paper", slip_criterion="local")),
    ("TC compatible (default)", "tc", ModelOptions()),
]
AMPLITUDES = np.array([1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3])


def law_for(model: str, options: ModelOptions) -> HysteresisLaw:
    cable = load_conductor("cardinal").to_cable()
    return HysteresisLaw(SectionLaw(cable, 0.26 * cable.rated_tensile_strength, 0.5, model, options))  # type: ignore[arg-type]


def energies(law: HysteresisLaw, amplitudes: np.ndarray, points: int, cycles: int = 2) -> np.ndarray:
    path = cycle_path(amplitudes, np.zeros_like(amplitudes), cycles, points)
    history = run_history(law, path.kappa)
    return np.array([loop_energy(history, rows) for rows in path.closed])


def main() -> None:
    print("## Energy convergence: |E(points)/E(12800) - 1|, cycle 2")
    print("| model | points | " + " | ".join(f"K={a:g}" for a in AMPLITUDES) + " |")
    print("|---|---|" + "---|" * AMPLITUDES.size)
    for label, model, options in MODELS:
        law = law_for(model, options)
        reference = energies(law, AMPLITUDES, 12800)[-1]
        for points in (100, 200, 400, 800, 1600):
            e = energies(law, AMPLITUDES, points)[-1]
            with np.errstate(invalid="ignore", divide="ignore"):
                err = np.where(reference > 1e-12, np.abs(e / reference - 1.0), 0.0)
            print(f"| {label} | {points} | " + " | ".join(f"{v:.1e}" for v in err) + " |")
    print()
    print("## Stabilised energy per cycle [J/m]; shakedown: M at +K after first loading and after each cycle")
    for label, model, options in MODELS:
        law = law_for(model, options)
        path = cycle_path(AMPLITUDES, np.zeros_like(AMPLITUDES), 3, 800)
        history = run_history(law, path.kappa)
        at_peak = np.array([history.moment[path.closed[0][0]]] + [history.moment[b] for _, b in path.closed])
        change = np.abs(np.diff(at_peak, axis=0)) / np.abs(at_peak[-1])
        e = loop_energy(history, path.closed[-1])
        print(f"{label}: E = " + ", ".join(f"{v:.4g}" for v in e))
        for c, row in enumerate(change, start=1):
            print(f"   |M(+K) change| in cycle {c}: " + ", ".join(f"{v:.1e}" for v in row))
    print()
    print("## Masing: max |M_branch - (M_r - 2 M_virgin((K - kappa)/2))| / M_peak on the first unloading")
    for label, model, options in MODELS:
        law = law_for(model, options)
        out = [masing_departure(law, float(amp)) for amp in AMPLITUDES]
        print(f"{label}: " + ", ".join(f"K={a:g}: {v:.2e}" for a, v in zip(AMPLITUDES, out, strict=True)))
    print()
    print("## Small amplitude: fitted exponent of E ~ K^n over 1e-5 ... 1e-4 (TC; StS has E = 0 there)")
    small = np.geomspace(1e-5, 1e-4, 6)
    for label, model, options in MODELS[2:]:
        e = energies(law_for(model, options), small, 800)[-1]
        slope = np.polyfit(np.log(small), np.log(e), 1)[0]
        print(f"{label} exponent {slope:.4f}; energies " + ", ".join(f"{v:.3e}" for v in e))


if __name__ == "__main__":
    main()
