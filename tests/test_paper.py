"""Shipped data and quoted figures against the paper text in ../shared/ (skipped without it)."""

from __future__ import annotations

import math
import re

import pytest
from support import shipped_cable

#: Table 1 lists three cables side by side, five columns each, in this order.
TABLE_ORDER = ("cardinal", "s32", "petunia")


def table_1(text: str) -> dict[str, list[tuple[int, float, float, float | None]]]:
    """Parse Table 1 of the TC paper: per cable, (wires, diameter mm, E GPa, lay angle deg)."""
    start = text.index("TABLE 1")
    rows: dict[str, list[tuple[int, float, float, float | None]]] = {name: [] for name in TABLE_ORDER}
    for line in text[start:].splitlines()[1:40]:
        cells = [c.strip() for c in line.split("\t")]
        if not cells or not (cells[0] == "core" or cells[0].isdigit()):
            continue
        for k, name in enumerate(TABLE_ORDER):
            group = cells[5 * k : 5 * k + 5]
            if len(group) < 5 or group[1] == "--":
                continue
            angle = None if group[4] == "--" else float(group[4])
            rows[name].append((int(group[1]), float(group[2]), float(group[3]), angle))
    return rows


def test_shipped_conductors_match_table_1(paper_text: str) -> None:
    parsed = table_1(paper_text)
    for name in TABLE_ORDER:
        cable = shipped_cable(name)
        assert len(parsed[name]) == len(cable.layers)
        for (n, d, e, angle), layer in zip(parsed[name], cable.layers, strict=True):
            assert layer.wire_count == n
            assert layer.wire_diameter == pytest.approx(d * 1e-3, rel=1e-12)
            assert layer.youngs_modulus == pytest.approx(e * 1e9, rel=1e-12)
            assert math.degrees(layer.lay_angle) == pytest.approx(0.0 if angle is None else angle, rel=1e-12)


def test_quoted_initial_values_are_in_the_paper(paper_text: str) -> None:
    """The figures test_section checks against are the paper's words."""
    flat = re.sub(r"\s+", " ", paper_text)
    for quoted in (
        "0.68EI_{max}$ and $0.80EI_{max}",
        "0.75EI_{max}$ and $0.82EI_{max}",
        "0.55EI_{max}$ and $0.61EI_{max}",
    ):
        assert quoted in flat
    assert "13%, 26% and 40% RTS" in flat
    assert "17% RTS and 34% RTS" in flat
    assert "between 18% RTS and 28% RTS" in flat


def test_paper_bearing_strength_is_240_mpa(paper_text: str) -> None:
    assert "R_{cY} = 240" in paper_text
    assert shipped_cable("cardinal").bearing_yield[2] == pytest.approx(240e6)
