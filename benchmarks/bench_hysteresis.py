"""Benchmark: one curvature update of 10 000 sections x 61 wires (Cardinal, 26 % RTS).

Prints the time per section-update of the vectorised state update for StS and TC, and, in
the same run, of slower references:

* StS: a Python loop over sections and wires applying the same elastic-perfectly-plastic
  return map wire by wire (``reference_sts_update``; its result is checked equal);
* TC: a Python loop over sections, each a one-section call of the vectorised update (the
  Mindlin–Deresiewicz contact logic has no scalar twin), measured on 200 sections.

The sections start from a cyclic state (loaded to K_i, reversed to -K_i/2) so that the
update meets stuck, micro-slipping, slipping and reversing wires. Not a test: timings are
printed, not asserted.

Run: python benchmarks/bench_hysteresis.py
"""

from __future__ import annotations

import time

import numpy as np

from cablebend.conductor import load_conductor
from cablebend.hysteresis import HysteresisLaw, SectionState
from cablebend.section import SectionLaw

SECTIONS = 10_000
TC_REFERENCE_SECTIONS = 200


def reference_sts_update(law: HysteresisLaw, state: SectionState, kappa_new: np.ndarray) -> np.ndarray:
    """Moments of the StS update with a Python loop per section and per wire [N m]."""
    n, wires = state.delta.shape
    moment = np.empty(n)
    for i in range(n):
        dk = float(kappa_new[i] - state.kappa[i])
        total = law.ei_min * float(kappa_new[i])
        for j in range(wires):
            trial = float(state.delta[i, j]) + float(law.stick[j]) * dk
            trial = min(max(trial, -float(law.down[j])), float(law.up[j]))
            total += trial * float(law.lever[j])
        moment[i] = total
    return moment


def prepared(model: str, n: int) -> tuple[HysteresisLaw, SectionState, np.ndarray]:
    cable = load_conductor("cardinal").to_cable()
    law = HysteresisLaw(SectionLaw(cable, 0.26 * cable.rated_tensile_strength, 0.5, model))  # type: ignore[arg-type]
    peak = np.geomspace(1e-4, 0.1, n)
    state = law.initial_state(n)
    for target in (peak, -0.5 * peak):
        state = law.update(state, target).state
    return law, state, 0.25 * peak


def best_of(repeat: int, action: object) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        action()  # type: ignore[operator]
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    print(f"one update of {SECTIONS} sections x 61 wires (Cardinal, 26 % RTS, mu = 0.5); best of runs")
    law, state, target = prepared("sts", SECTIONS)
    fast = best_of(5, lambda: law.update(state, target))
    ref_moment = reference_sts_update(law, state, target)
    assert np.allclose(ref_moment, law.update(state, target).moment, rtol=1e-12, atol=1e-9)
    slow = best_of(1, lambda: reference_sts_update(law, state, target))
    print(f"StS vectorised      : {fast / SECTIONS * 1e6:8.3f} us per section-update ({fast * 1e3:.1f} ms)")
    print(f"StS Python per wire : {slow / SECTIONS * 1e6:8.3f} us per section-update  -> speed-up {slow / fast:.0f}x")
    # No more model than a section needs: sections in full stick use the closed form.
    from dataclasses import replace

    import numpy as np_

    law_s = prepared("sts", 1)[0]
    small = np_.linspace(-0.5, 0.5, SECTIONS) * law_s.stick_limit
    fresh = law_s.initial_state(SECTIONS)
    forced = replace(fresh, full_stick=np_.zeros(SECTIONS, dtype=bool))
    closed = best_of(5, lambda: law_s.update(fresh, small))
    wired = best_of(5, lambda: law_s.update(forced, small))
    same = np_.max(np_.abs(law_s.update(fresh, small).moment - law_s.update(forced, small).moment))
    print(f"StS full stick, closed form : {closed / SECTIONS * 1e6:8.3f} us per section-update")
    print(f"StS full stick, wire by wire: {wired / SECTIONS * 1e6:8.3f} us per section-update  -> saves "
          f"{100 * (1 - closed / wired):.0f} %, max |dM| {same:.1e} N m")  # fmt: skip
    law, state, target = prepared("tc", SECTIONS)
    fast = best_of(3, lambda: law.update(state, target))
    law_r, state_r, target_r = prepared("tc", TC_REFERENCE_SECTIONS)

    def rows(value: object, i: int) -> object:
        if value is None:
            return None
        if isinstance(value, np.ndarray):
            return value[i : i + 1]
        return type(value)(**{k: rows(v, i) for k, v in value.__dict__.items()})  # a nested state

    def per_section() -> None:
        for i in range(TC_REFERENCE_SECTIONS):
            single = SectionState(**{k: rows(v, i) for k, v in state_r.__dict__.items()})
            law_r.update(single, target_r[i : i + 1])

    slow = best_of(1, per_section) / TC_REFERENCE_SECTIONS
    print(f"TC vectorised       : {fast / SECTIONS * 1e6:8.3f} us per section-update ({fast * 1e3:.1f} ms)")
    print(f"TC loop per section : {slow * 1e6:8.3f} us per section-update  -> speed-up {slow / (fast / SECTIONS):.0f}x")


if __name__ == "__main__":
    main()
