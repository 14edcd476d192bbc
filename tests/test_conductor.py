"""Conductor schema: shipped files, TOML round trip, every bad-input case (one line, exit 2)."""

from __future__ import annotations

import copy
import math
import tomllib
from pathlib import Path
from typing import Any

import pytest
import tomli_w
from hypothesis import given, settings
from hypothesis import strategies as st
from support import SHIPPED

from cablebend.conductor import (
    Conductor,
    conductor_to_toml,
    load_conductor,
    parse_conductor,
    shipped_directory,
    shipped_names,
)
from cablebend.errors import InputError


def cardinal_data() -> dict[str, Any]:
    return tomllib.loads((shipped_directory() / "cardinal.toml").read_text(encoding="utf-8"))


def test_shipped_conductors_are_listed_and_valid() -> None:
    assert shipped_names() == sorted(SHIPPED)
    for name in SHIPPED:
        desc = load_conductor(name)
        assert desc.name == name
        assert desc.sources.rated_tensile_strength


def test_s32_assumptions_are_marked() -> None:
    desc = load_conductor("s32")
    assert "ASSUMPTION" in desc.sources.rated_tensile_strength
    assert "ASSUMPTION" in desc.sources.bearing_yield
    assert any("rated_tensile_strength_kn" in a for a in desc.sources.assumptions)


@pytest.mark.parametrize("name", SHIPPED)
def test_toml_round_trip_is_exact(name: str) -> None:
    desc = load_conductor(name)
    again = parse_conductor(tomllib.loads(conductor_to_toml(desc)))
    assert again == desc
    assert again.to_cable() == desc.to_cable()


def test_lay_length_gives_the_same_cable_as_the_lay_angle() -> None:
    data = cardinal_data()
    cable = parse_conductor(data).to_cable()
    for i, lay in enumerate(data["layers"]):
        del lay["lay_angle_deg"]
        lay["lay_length_mm"] = cable.layers[i + 1].lay_length * 1e3
    other = parse_conductor(data).to_cable()
    for a, b in zip(cable.layers, other.layers, strict=True):
        assert b.lay_angle == pytest.approx(a.lay_angle, rel=1e-12)


def test_frozen_model_rejects_mutation() -> None:
    desc = load_conductor("cardinal")
    with pytest.raises(Exception, match="frozen"):
        desc.name = "x"  # type: ignore[misc]


def test_bearing_yield_per_material_pair() -> None:
    data = cardinal_data()
    data["bearing_yield"] = [{"materials": ["aluminium", "steel"], "strength_mpa": 300.0}]
    cable = parse_conductor(data).to_cable()
    assert cable.bearing_yield[2] == pytest.approx(300e6)  # aluminium on steel
    assert cable.bearing_yield[3] == pytest.approx(240e6)  # aluminium on aluminium: default


def mutate(path: str, value: Any) -> dict[str, Any]:
    """Cardinal's data with one key set (``layers.2.lay_angle_deg``); value None deletes it."""
    data = copy.deepcopy(cardinal_data())
    *head, last = path.split(".")
    node: Any = data
    for part in head:
        node = node[int(part)] if part.isdigit() else node[part]
    if value is None:
        del node[int(last) if last.isdigit() else last]
    else:
        node[int(last) if last.isdigit() else last] = value
    return data


#: Every rejected case: (key path, value, fragments the one-line message must contain).
BAD_CASES = [
    ("core.wire_diameter_mm", 0.0, ["core.wire_diameter_mm = 0.0", "[0.05, 50] mm"]),
    ("layers.1.wire_diameter_mm", -3.32, ["layers[1].wire_diameter_mm = -3.32", "[0.05, 50] mm"]),
    ("layers.0.youngs_modulus_gpa", 0.0, ["layers[0].youngs_modulus_gpa = 0.0", "[1, 1000] GPa"]),
    ("layers.0.youngs_modulus_gpa", 207e9, ["layers[0].youngs_modulus_gpa = 207000000000.0", "[1, 1000] GPa"]),
    ("core.youngs_modulus_gpa", -1.0, ["core.youngs_modulus_gpa = -1.0", "GPa"]),
    ("layers.2.poisson_ratio", 0.5, ["layers[2].poisson_ratio = 0.5", "(0, 0.5)"]),
    ("core.poisson_ratio", 0.0, ["core.poisson_ratio = 0.0", "(0, 0.5)"]),
    ("layers.2.lay_angle_deg", 45.0, ["layers[2].lay_angle_deg = 45.0", "[1, 45) deg"]),
    ("layers.0.lay_angle_deg", 0.0, ["layers[0].lay_angle_deg = 0.0", "[1, 45) deg"]),
    ("layers.0.lay_angle_deg", 0.087, ["layers[0].lay_angle_deg = 0.087", "[1, 45) deg"]),
    ("layers.3.lay_angle_deg", -5.0, ["layers[3].lay_angle_deg = -5.0", "[1, 45) deg"]),
    ("layers.1.wire_count", 13, ["layers[1].wire_count = 13", "do not fit", "[3, 12]"]),
    ("layers.0.wire_count", 7, ["layers[0].wire_count = 7", "[3, 6]"]),
    ("layers.0.wire_count", 2, ["layers[0].wire_count = 2", "[3, 150]"]),
    ("layers.0.wire_count", "6", ["layers[0].wire_count = '6'", "valid integer"]),
    ("layers.0.youngs_modulus_gpa", True, ["layers[0].youngs_modulus_gpa = True", "valid number"]),
    (
        "layers.2.lay_direction",
        "right",
        ["layers[2].lay_direction = 'right'", "same-direction lay is outside the model"],
    ),
    ("layers.2.lay_direction", "up", ["layers[2].lay_direction = 'up'", "'left' or 'right'"]),
    ("friction_coefficient", -0.1, ["friction_coefficient = -0.1", "[0, 10]"]),
    ("rated_tensile_strength_kn", 0.0, ["rated_tensile_strength_kn = 0.0", "[0.01, 100000] kN"]),
    ("rated_tensile_strength_kn", 15040.0, ["rated_tensile_strength_kn = 15040.0", "mean wire stress", "unit error"]),
    ("default_bearing_yield_mpa", 0.0, ["default_bearing_yield_mpa = 0.0", "[1, 20000] MPa"]),
    ("layers.1.colour", "red", ["layers[1].colour", "unknown key"]),
    ("colour", "red", ["colour", "unknown key"]),
    ("core.material", None, ["core.material", "required key is missing"]),
    ("layers.1.lay_angle_deg", None, ["layers[1]", "exactly one of lay_angle_deg or lay_length_mm"]),
    ("layers.1.lay_length_mm", 100.0, ["layers[1]", "exactly one of lay_angle_deg or lay_length_mm"]),
    ("layers.1.wire_count", "twelve", ["layers[1].wire_count = 'twelve'", "integer"]),
    ("layers.1.lay_radius_mm", 5.0, ["layers[1].lay_radius_mm = 5.0", "below the touching radius"]),
    ("layers", [], ["layers", "at least 1"]),
]


@pytest.mark.parametrize(("path", "value", "fragments"), BAD_CASES)
def test_bad_input_is_one_clear_line(path: str, value: Any, fragments: list[str]) -> None:
    with pytest.raises(InputError) as info:
        parse_conductor(mutate(path, value), "bad.toml")
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith("bad.toml: ")
    for fragment in fragments:
        assert fragment in message


def test_lay_length_outside_angle_range_is_rejected() -> None:
    data = mutate("layers.3.lay_angle_deg", None)
    data["layers"][3]["lay_length_mm"] = 50.0  # 2 pi R = 83.6 mm: angle above 45 deg
    with pytest.raises(InputError, match=r"layers\[3\]\.lay_length_mm = 50\.0 gives a lay angle of .* \[1, 45\) deg"):
        parse_conductor(data, "bad.toml")


def test_invalid_toml_and_unknown_name(tmp_path: Path) -> None:
    broken = tmp_path / "broken.toml"
    broken.write_text("name = 'x\n", encoding="utf-8")
    with pytest.raises(InputError, match="invalid TOML"):
        load_conductor(broken)
    with pytest.raises(InputError, match="not a shipped conductor"):
        load_conductor("drake")
    with pytest.raises(InputError, match="cannot read the file"):
        load_conductor(tmp_path / "missing.toml")


positive = st.floats(min_value=0.5, max_value=6.0)


@settings(max_examples=40, deadline=None)
@given(
    d_core=positive,
    d=positive,
    angles=st.lists(st.floats(min_value=1.0, max_value=44.0), min_size=1, max_size=4),
    mu=st.floats(min_value=0.0, max_value=3.0),
)
def test_property_toml_round_trip_of_generated_conductors(
    d_core: float, d: float, angles: list[float], mu: float
) -> None:
    layers = []
    radius = 0.0
    previous = d_core
    for i, angle in enumerate(angles):
        radius += 0.5 * (previous + d)
        previous = d
        count = max(3, min(60, math.floor(math.pi / math.asin(min(1.0, d / (2.0 * radius))))))
        layers.append(
            {
                "wire_count": count,
                "wire_diameter_mm": d,
                "youngs_modulus_gpa": 70.0,
                "poisson_ratio": 0.33,
                "lay_angle_deg": angle,
                "lay_direction": "left" if i % 2 else "right",
                "material": "aluminium",
            }
        )
    data = cardinal_data()
    area = math.pi / 4.0 * (d_core**2 + sum(lay["wire_count"] * d**2 for lay in layers))  # type: ignore[operator]
    data.update(friction_coefficient=mu, layers=layers, rated_tensile_strength_kn=0.3 * area)  # 300 MPa
    data["core"]["wire_diameter_mm"] = d_core
    try:
        desc = parse_conductor(data)
    except InputError as error:
        assert "do not fit" in str(error)  # only when d_core is too small for 3 wires
        return
    text = tomli_w.dumps(desc.model_dump(mode="json", exclude_none=True))
    assert Conductor.model_validate(tomllib.loads(text)) == desc
