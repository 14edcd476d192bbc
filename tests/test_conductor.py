"""Conductor schema: shipped files, TOML round trip, every bad-input case (one line, exit 2)."""

from __future__ import annotations

import copy
import csv
import io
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
    assert set(SHIPPED) <= set(shipped_names())  # the paper's cables; the catalogue: test_catalogue.py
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
    ("layers.1.wire_diameter_mm", -3.32, ["layers[2].wire_diameter_mm = -3.32", "[0.05, 50] mm"]),
    ("layers.0.youngs_modulus_gpa", 0.0, ["layers[1].youngs_modulus_gpa = 0.0", "[1, 1000] GPa"]),
    ("layers.0.youngs_modulus_gpa", 207e9, ["layers[1].youngs_modulus_gpa = 207000000000.0", "[1, 1000] GPa"]),
    ("core.youngs_modulus_gpa", -1.0, ["core.youngs_modulus_gpa = -1.0", "GPa"]),
    ("layers.2.poisson_ratio", 0.5, ["layers[3].poisson_ratio = 0.5", "(0, 0.5)"]),
    ("core.poisson_ratio", 0.0, ["core.poisson_ratio = 0.0", "(0, 0.5)"]),
    ("layers.2.lay_angle_deg", 45.0, ["layers[3].lay_angle_deg = 45.0", "[1, 45) deg"]),
    ("layers.0.lay_angle_deg", 0.0, ["layers[1].lay_angle_deg = 0.0", "[1, 45) deg"]),
    ("layers.0.lay_angle_deg", 0.087, ["layers[1].lay_angle_deg = 0.087", "[1, 45) deg"]),
    ("layers.3.lay_angle_deg", -5.0, ["layers[4].lay_angle_deg = -5.0", "[1, 45) deg"]),
    ("layers.1.wire_count", 13, ["layers[2].wire_count = 13", "do not fit", "[3, 12]"]),
    ("layers.0.wire_count", 7, ["layers[1].wire_count = 7", "[3, 6]"]),
    ("layers.0.wire_count", 2, ["layers[1].wire_count = 2", "[3, 150]"]),
    ("layers.0.wire_count", "6", ["layers[1].wire_count = '6'", "valid integer"]),
    ("layers.0.youngs_modulus_gpa", True, ["layers[1].youngs_modulus_gpa = True", "valid number"]),
    (
        "layers.2.lay_direction",
        "right",
        ["layers[3].lay_direction = 'right'", "same-direction lay is outside the model"],
    ),
    ("layers.2.lay_direction", "up", ["layers[3].lay_direction = 'up'", "'left', 'right', 'S' or 'Z'"]),
    ("friction_coefficient", -0.1, ["friction_coefficient = -0.1", "[0, 10]"]),
    ("rated_tensile_strength_kn", 0.0, ["rated_tensile_strength_kn = 0.0", "[0.01, 100000] kN"]),
    ("rated_tensile_strength_kn", 15040.0, ["rated_tensile_strength_kn = 15040.0", "mean wire stress", "unit error"]),
    ("default_bearing_yield_mpa", 0.0, ["default_bearing_yield_mpa = 0.0", "[1, 20000] MPa"]),
    ("layers.1.colour", "red", ["layers[2].colour", "unknown key"]),
    ("colour", "red", ["colour", "unknown key"]),
    ("core.material", None, ["core.material", "required key is missing"]),
    ("layers.1.lay_angle_deg", None, ["layers[2]", "exactly one of lay_angle_deg, lay_length_mm or lay_ratio"]),
    ("layers.1.lay_length_mm", 100.0, ["layers[2]", "exactly one of lay_angle_deg, lay_length_mm or lay_ratio"]),
    ("layers.1.wire_count", "twelve", ["layers[2].wire_count = 'twelve'", "integer"]),
    ("layers.1.lay_radius_mm", 5.0, ["layers[2].lay_radius_mm = 5.0", "below the touching radius"]),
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
    with pytest.raises(InputError, match=r"layers\[4\]\.lay_length_mm = 50\.0 gives a lay angle of .* \[1, 45\) deg"):
        parse_conductor(data, "bad.toml")


def test_invalid_toml_and_unknown_name(tmp_path: Path) -> None:
    broken = tmp_path / "broken.toml"
    broken.write_text("name = 'x\n", encoding="utf-8")
    with pytest.raises(InputError, match="invalid TOML"):
        load_conductor(broken)
    with pytest.raises(InputError, match="not a shipped conductor"):
        load_conductor("no-such-cable")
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


def test_a_core_too_small_for_layer_1_is_one_problem_not_one_per_layer() -> None:
    """The outer layers' radii are built on layer 1: a core of 1 mm (Cardinal's is 3.34 mm) makes
    layer 1's 6 wires misfit, and that one line is the error (the outer layers, which then
    misfit too, are not reported as four more problems)."""
    data = cardinal_data()
    data["core"]["wire_diameter_mm"] = 1.0
    with pytest.raises(InputError) as raised:
        parse_conductor(data)
    lines = raised.value.lines
    assert len(lines) == 1
    assert "layers[1].wire_count = 6" in lines[0] and "do not fit" in lines[0]


# ------------------------------------------------ issue 12: lay ratio, S/Z, sources, messages
def test_lay_ratio_gives_the_angle_of_its_definition() -> None:
    """ASTM B232 / IEC 61089: lay ratio = lay length / outer diameter of the layer (2 R + d);
    independent value: tan(beta) = 2 pi R / (r (2 R + d)), R of the touching layers."""
    data = mutate("layers.3.lay_angle_deg", None)
    data["layers"][3]["lay_ratio"] = 11.0
    desc = parse_conductor(data)
    d = [3.34, 3.34, 3.32, 3.32, 3.32]
    radius = 0.0
    for i in range(1, 5):
        radius += 0.5 * (d[i - 1] + d[i])
    expected = math.atan(2.0 * math.pi * radius / (11.0 * (2.0 * radius + d[4])))
    assert desc.lay_angles_rad()[4] == pytest.approx(expected, rel=1e-14)
    # the same angle given in degrees gives the same cable
    back = mutate("layers.3.lay_angle_deg", math.degrees(expected))
    assert parse_conductor(back).to_cable().layers[4].lay_angle == pytest.approx(expected, rel=1e-14)
    data["layers"][3]["lay_ratio"] = 1000.0
    with pytest.raises(InputError, match=r"layers\[4\]\.lay_ratio = 1000\.0 is outside the allowed range \[2, 200\]"):
        parse_conductor(data, "bad.toml")


def test_lay_direction_accepts_s_z_and_defaults_to_alternation_with_outer_right_hand() -> None:
    data = tomllib.loads((shipped_directory() / "cardinal.toml").read_text(encoding="utf-8"))
    given = parse_conductor(data).lay_directions()
    assert given == ["left", "right", "left", "right"]  # the file's own directions
    letters = mutate("layers.0.lay_direction", "S")
    for i, letter in enumerate("SZSZ"):
        letters["layers"][i]["lay_direction"] = letter
    assert parse_conductor(letters).lay_directions() == given
    for lay in data["layers"]:
        del lay["lay_direction"]
    assert parse_conductor(data).lay_directions() == given  # outer right-hand (Z), alternating inwards
    data["layers"][2]["lay_direction"] = "Z"  # same as the outer layer: same-direction lay
    with pytest.raises(
        InputError, match=r"layers\[3\]\.lay_direction = 'Z' \(right-hand\) is the same as layers\[2\]"
    ) as info:
        parse_conductor(data, "bad.toml")
    assert len(info.value.lines) == 2 and "layers[4].lay_direction = None (right-hand)" in info.value.lines[1]


def test_flipping_every_lay_direction_changes_no_number() -> None:
    """The section model is mirror-symmetric: the direction only checks the alternation."""
    from cablebend.geometry import ei_max, ei_min

    data = tomllib.loads((shipped_directory() / "cardinal.toml").read_text(encoding="utf-8"))
    flipped = tomllib.loads((shipped_directory() / "cardinal.toml").read_text(encoding="utf-8"))
    for lay in flipped["layers"]:
        lay["lay_direction"] = {"left": "right", "right": "left"}[lay["lay_direction"]]
    a, b = parse_conductor(data).to_cable(), parse_conductor(flipped).to_cable()
    assert (ei_min(a), ei_max(a)) == (ei_min(b), ei_max(b))


def test_sources_are_optional_and_missing_ones_are_a_warning() -> None:
    from cablebend.checks import plausibility_warnings

    data = tomllib.loads((shipped_directory() / "cardinal.toml").read_text(encoding="utf-8"))
    assert plausibility_warnings(parse_conductor(data)) == []
    del data["sources"]
    warnings = plausibility_warnings(parse_conductor(data))
    assert len(warnings) == 1 and "no source for geometry, youngs_modulus" in warnings[0]


PLAUSIBILITY_CASES = [
    ("layers.1.youngs_modulus_gpa", 207.0, ["layers[2].youngs_modulus_gpa = 207.0", "55-75 GPa of aluminium"]),
    ("layers.3.wire_diameter_mm", 0.45, ["layers[4].wire_diameter_mm = 0.45", "inches written as mm"]),
    ("rated_tensile_strength_kn", 33.8, ["rated_tensile_strength_kn = 33.8", "mean wire stress", "lbf or N"]),
    ("layers.2.material", "alumnium", ["layers[3].material = 'alumnium'", "did you mean 'aluminium'"]),
    ("layers.3.lay_angle_deg", 2.0, ["layers[4]: lay angle 2 deg", "3-25 deg"]),
    ("layers.2.poisson_ratio", 0.45, ["layers[3].poisson_ratio = 0.45"]),
    ("layers.3.wire_count", 12, ["layers[4].wire_count = 12", "has gaps"]),
    ("description", "TEMPLATE: x", ["TEMPLATE placeholders"]),
]


@pytest.mark.parametrize(("path", "value", "fragments"), PLAUSIBILITY_CASES)
def test_plausibility_warnings_name_the_likely_unit_slip(path: str, value: Any, fragments: list[str]) -> None:
    from cablebend.checks import plausibility_warnings

    warnings = plausibility_warnings(parse_conductor(mutate(path, value)))
    assert 1 <= len(warnings) <= 2, warnings  # thin outer wires also leave gaps: two warnings
    assert any(all(fragment in warning for fragment in fragments) for warning in warnings), warnings


def test_every_error_at_once_with_its_toml_line_and_did_you_mean(tmp_path: Path) -> None:
    text = (shipped_directory() / "cardinal.toml").read_text(encoding="utf-8")
    text = text.replace(
        "wire_diameter_mm = 3.34\nyoungs_modulus_gpa = 180.0", "wire_diamter_mm = 3.34\nyoungs_modulus_gpa = 180.0"
    )
    text = text.replace("lay_angle_deg = 11.80", "lay_angle_deg = 50.0")
    text = text.replace('poisson_ratio = 0.3\nmaterial = "steel"', 'poisson_ratio = 0.7\nmaterial = "steel"', 1)
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputError) as info:
        load_conductor(path)
    lines = info.value.lines
    assert len(lines) == 3, lines  # the typo is one problem: no "wire_diameter_mm missing" as well
    source = text.splitlines()
    expected = [
        ("core.poisson_ratio = 0.7", "poisson_ratio = 0.7"),
        ("layers[1].wire_diamter_mm: unknown key; did you mean 'wire_diameter_mm'?", "wire_diamter_mm = 3.34"),
        ("layers[3].lay_angle_deg = 50.0 is outside the allowed range", "lay_angle_deg = 50.0"),
    ]
    for line, (fragment, source_line) in zip(lines, expected, strict=True):
        assert line.startswith(f"{path}: line ")
        number = int(line.split(": line ")[1].split(":")[0])
        assert fragment in line
        assert source[number - 1] == source_line


def test_layers_are_counted_the_same_in_messages_and_in_show() -> None:
    """layers[1] in a message is the first [[layers]] table, which show calls layer 1."""
    from typer.testing import CliRunner

    from cablebend.cli import app

    result = CliRunner().invoke(app, ["show", "cardinal", "-q"])
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    assert [int(r["layer"]) for r in rows] == [1, 2, 3, 4] and rows[0]["wire_count"] == "6"
    with pytest.raises(InputError, match=r"layers\[1\]\.wire_count = 7"):
        parse_conductor(mutate("layers.0.wire_count", 7))
