"""--plot: every plot renders to a valid image of sensible size, and its lines are the CSV's numbers."""

from __future__ import annotations

import csv
import io
import struct
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from cablebend.cli import app
from cablebend.plots import line_data

runner = CliRunner()


def run(*args: str) -> tuple[int, str, str]:
    result = runner.invoke(app, list(args))
    return result.exit_code, result.stdout, result.stderr


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def columns(path: Path) -> dict[str, np.ndarray]:
    rows = list(csv.DictReader(io.StringIO(path.read_text(encoding="utf-8"))))
    out = {}
    for name in rows[0]:
        try:
            out[name] = np.array([float(r[name]) for r in rows])
        except ValueError:
            out[name] = np.array([r[name] for r in rows])
    return out


COMMANDS = [
    (
        "ei",
        ["ei", "cardinal", "--tension", "0.13,0.26", "--model", "both", "--points", "30"],
        "curvature_1_per_m",
        "ei_tangent_n_m2",
    ),
    (
        "loop",
        ["loop", "cardinal", "--tension", "0.26", "--amplitude", "0.02", "--cycles", "1", "--model", "sts"],
        "curvature_1_per_m",
        "moment_n_m",
    ),
    (
        "damping",
        ["damping", "cardinal", "--amplitudes", "1e-4:1e-1:8", "--model", "tc"],
        "amplitude_1_per_m",
        "energy_j_per_m",
    ),
    (
        "deflect",
        ["deflect", "cardinal", "--length", "1", "--force", "300", "--model", "sts", "--steps", "5"],
        "deflection_m",
        "force_n",
    ),
]


@pytest.mark.parametrize(("name", "args", "x", "y"), COMMANDS, ids=[c[0] for c in COMMANDS])
def test_plot_is_a_valid_png_of_sensible_size(tmp_path: Path, name: str, args: list[str], x: str, y: str) -> None:
    image = tmp_path / f"{name}.png"
    table = tmp_path / f"{name}.csv"
    code, _, err = run(*args, "--plot", str(image), "-o", str(table), "-q")
    assert code == 0, err
    width, height = png_size(image)
    assert 600 <= width <= 2000
    assert 400 <= height <= 1200
    assert image.stat().st_size > 20_000
    data = columns(table)
    assert np.all(np.isfinite(data[x]))
    assert np.all(np.isfinite(data[y]))


def test_svg_plot(tmp_path: Path) -> None:
    image = tmp_path / "ei.svg"
    code, _, _ = run("ei", "cardinal", "--points", "10", "--plot", str(image), "-q")
    assert code == 0
    assert "<svg" in image.read_text(encoding="utf-8")


def test_bad_plot_extension_is_exit_2_before_any_output(tmp_path: Path) -> None:
    table = tmp_path / "ei.csv"
    code, out, err = run("ei", "cardinal", "--plot", str(tmp_path / "ei.jpg"), "-o", str(table))
    assert code == 2
    assert "must end in .png or .svg" in err
    assert out == ""
    assert not table.exists()


def test_plot_lines_are_the_table_numbers() -> None:
    """The library figures draw exactly the columns the CSV holds."""
    from cablebend.cases import build_cases
    from cablebend.conductor import load_conductor
    from cablebend.plots import damping_figure, ei_figure
    from cablebend.section import ModelOptions
    from cablebend.tables import curvature_grid, damping_table, ei_table

    cable = load_conductor("cardinal").to_cable()
    cases = build_cases(["sts", "tc"], [(39104.0, 0.26)], [0.5])
    table = ei_table(cable, cases, curvature_grid(points=25), ModelOptions())
    lines = line_data(ei_figure(table, "cardinal"))
    kappa = np.array(table.data["curvature_1_per_m"])
    tangent = np.array(table.data["ei_tangent_n_m2"])
    secant = np.array(table.data["ei_secant_n_m2"])
    assert np.array_equal(lines[0][0], kappa[:25])
    assert np.array_equal(lines[0][1], tangent[:25])
    assert np.array_equal(lines[1][1], secant[:25])
    assert np.array_equal(lines[2][1], tangent[25:])
    damping = damping_table(cable, cases[1:], ModelOptions(), np.geomspace(1e-4, 1e-2, 6), 2, 40)
    ((amp, energy),) = line_data(damping_figure(damping, "cardinal"))
    assert np.array_equal(amp, np.array(damping.data["amplitude_1_per_m"]))
    assert np.array_equal(energy, np.array(damping.data["energy_j_per_m"]))


def test_loop_and_deflect_plot_lines_are_the_table_numbers() -> None:
    from cablebend.cases import build_cases
    from cablebend.conductor import load_conductor
    from cablebend.plots import deflect_figure, loop_figure
    from cablebend.section import ModelOptions
    from cablebend.tables import deflect_tables, loop_tables

    cable = load_conductor("cardinal").to_cable()
    cases = build_cases(["sts"], [(39104.0, 0.26)], [0.5])
    table, _ = loop_tables(cable, cases, ModelOptions(), 0.02, 0.0, 1, 40)
    ((k, m),) = line_data(loop_figure(table, "cardinal"))
    assert np.array_equal(k, np.array(table.data["curvature_1_per_m"]))
    assert np.array_equal(m, np.array(table.data["moment_n_m"]))
    deflect, shape, _ = deflect_tables(cable, cases, "sts", ModelOptions(), 1.0, 300.0, 1, None, 10, 4)
    lines = line_data(deflect_figure(deflect, shape, "cardinal", near=1.0))
    assert np.array_equal(lines[0][0], np.array(deflect.data["deflection_m"]) * 1e3)
    assert np.array_equal(lines[0][1], np.array(deflect.data["force_n"]))
    first_peak = np.array(shape.data["step"]) == shape.data["step"][0]
    assert np.array_equal(lines[1][0], np.array(shape.data["x_m"])[first_peak] * 1e3)
