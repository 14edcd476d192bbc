"""Geometry and EI bounds (TC paper Eqs. (11), (19); notes/physics.md §1–2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from support import shipped_cable

from cablebend.geometry import ei_max, ei_min, touching_lay_radii, wire_phases

#: TC paper Table 1, written out again here as an independent source:
#: (wire count, diameter [mm], Young's modulus [GPa], lay angle [deg]) from core to outer.
TABLE_1 = {
    "cardinal": [
        (1, 3.34, 210, 0),
        (6, 3.34, 180, 6.06),
        (12, 3.32, 65, 11.99),
        (18, 3.32, 65, 11.80),
        (24, 3.32, 65, 13.10),
    ],
    "s32": [
        (1, 3.72, 200, 0),
        (6, 3.54, 180, 14.2),
        (12, 3.54, 180, 13.7),
        (18, 3.54, 180, 14.0),
        (24, 3.54, 180, 14.0),
    ],
    "petunia": [(1, 3.62, 69, 0), (6, 3.62, 69, 6.0), (12, 3.62, 69, 15.0), (18, 3.62, 69, 15.0)],
}
#: EI bounds quoted to 4–5 significant figures in notes/physics.md §2 [N m^2] (checked there
#: with an independent script); compared at the precision they are quoted to.
NOTES_BOUNDS = {"cardinal": (28.29, 1800.1), "s32": (82.68, 6261.9), "petunia": (20.91, 929.0)}
QUOTED_RTOL = 5e-4
#: Two floating-point evaluations of the same sums in a different order.
ROUNDING_RTOL = 1e-12


def independent_bounds(rows: list[tuple[int, float, float, float]]) -> tuple[float, float]:
    """EI_min, EI_max by wire-by-wire summation over explicit wire angles [N m^2]."""
    lo = 0.0
    stick = 0.0
    radius = 0.0
    previous = None
    for n, d_mm, e_gpa, beta_deg in rows:
        d, e, beta = d_mm * 1e-3, e_gpa * 1e9, math.radians(beta_deg)
        radius = 0.0 if previous is None else radius + (previous + d) / 2.0
        previous = d
        area = math.pi * d * d / 4.0
        for j in range(n):
            phi = 2.0 * math.pi * (j + 0.37) / n  # any phase: the sum of sin^2 is n/2
            lo += e * math.pi * d**4 / 64.0 * math.cos(beta)
            stick += e * area * (radius * math.sin(phi)) ** 2 * math.cos(beta) ** 3
    return lo, lo + stick


@pytest.mark.parametrize("name", sorted(TABLE_1))
def test_ei_bounds_against_wire_by_wire_sum_of_table_1(name: str) -> None:
    cable = shipped_cable(name)
    lo, hi = independent_bounds(TABLE_1[name])
    assert ei_min(cable) == pytest.approx(lo, rel=ROUNDING_RTOL)
    assert ei_max(cable) == pytest.approx(hi, rel=ROUNDING_RTOL)


@pytest.mark.parametrize("name", sorted(NOTES_BOUNDS))
def test_ei_bounds_match_values_quoted_in_physics_notes(name: str) -> None:
    cable = shipped_cable(name)
    lo, hi = NOTES_BOUNDS[name]
    assert ei_min(cable) == pytest.approx(lo, rel=QUOTED_RTOL)
    assert ei_max(cable) == pytest.approx(hi, rel=QUOTED_RTOL)


def test_touching_radii_cardinal() -> None:
    radii = touching_lay_radii([3.34, 3.34, 3.32, 3.32, 3.32])
    assert radii == pytest.approx([0.0, 3.34, 6.67, 9.99, 13.31], rel=ROUNDING_RTOL)


@pytest.mark.parametrize("n", [3, 6, 7, 12, 18, 24])
def test_default_phase_is_symmetric_about_the_neutral_axis(n: int) -> None:
    phi = wire_phases(n)
    mirrored = np.sort(np.mod(-phi, 2.0 * math.pi))
    assert np.allclose(np.sort(np.mod(phi, 2.0 * math.pi)), mirrored, rtol=0.0, atol=1e-12)
    assert np.sum(np.sin(phi) ** 2) == pytest.approx(n / 2.0, rel=ROUNDING_RTOL)
    assert np.min(np.abs(np.sin(phi))) > 0.0 or n % 2 == 1


def test_lay_length_of_cardinal_outer_layer() -> None:
    outer = shipped_cable("cardinal").layers[-1]
    assert outer.lay_length == pytest.approx(
        2.0 * math.pi * 13.31e-3 / math.tan(math.radians(13.10)), rel=ROUNDING_RTOL
    )
