"""The rough edges a new user meets (issue 12): output formats (--format csv|json|table),
-h/-V, validate of several descriptions, `conductors --grep`, tension units, exact curvatures,
echoed inputs without round-off noise, loop's default tension."""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

from cablebend.cli import app

runner = CliRunner()


def run(*args: str) -> tuple[int, str, str]:
    result = runner.invoke(app, list(args))
    return result.exit_code, result.stdout, result.stderr


COMMANDS = [
    ["ei", "cardinal", "--points", "7", "--model", "both"],
    ["show", "cardinal"],
    ["loop", "cardinal", "--tension", "0.26", "--amplitude", "0.01", "--points-per-cycle", "8"],
    ["damping", "cardinal", "--amplitudes", "1e-3:1e-2:3", "--model", "sts"],
]


@pytest.mark.parametrize("args", COMMANDS, ids=lambda a: a[0])
def test_json_rows_are_the_csv_rows(args: list[str]) -> None:
    code, text, _ = run(*args, "-q")
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(text)))
    code, text, _ = run(*args, "-q", "--format", "json")
    assert code == 0
    records = json.loads(text)
    assert len(records) == len(rows) and list(records[0]) == list(rows[0])
    for record, row in zip(records, rows, strict=True):
        for name, value in record.items():
            cell = row[name]
            if value is None:
                assert cell == ""  # NaN: an empty CSV cell, null in JSON
            elif isinstance(value, bool):
                assert cell == str(value).lower()
            elif isinstance(value, float):
                assert float(cell) == value  # full precision: the same float
            else:
                assert str(value) == cell.removeprefix("'")


def test_table_lists_constant_columns_once_and_never_cuts_a_column() -> None:
    code, text, _ = run("ei", "cardinal", "--points", "5", "--tension", "0.13,0.26", "-q", "--format", "table")
    assert code == 0
    head, _, body = text.partition("\n\n")
    assert "conductor: cardinal" in head.splitlines() and "model: tc" in head.splitlines()
    assert "tension_n" not in head  # two tensions: a table column
    header = body.splitlines()[0].split()
    assert header[:2] == ["tension_n", "tension_rts"] and "ei_tangent_over_ei_max" in header
    assert "…" not in text
    assert len(body.strip().splitlines()) == 2 + 10  # header, rule, 10 rows
    code, text, _ = run("show", "cardinal", "-q", "--format", "table")
    assert code == 0 and "first_slip_curvature_1_per_m" in text and "…" not in text


def test_bad_format_and_too_long_table_are_exit_2_before_any_work(tmp_path: Path) -> None:
    target = tmp_path / "out.csv"
    code, out, err = run("ei", "cardinal", "--format", "xml", "-o", str(target))
    assert (
        code == 2
        and out == ""
        and err.strip() == "cablebend: error: --format = 'xml': allowed values are csv, json, table"
    )
    code, out, err = run("ei", "cardinal", "--points", "100000", "--format", "table", "-o", str(target))
    assert code == 2 and "more than the 10000" in err and "--format csv or json" in err
    assert not target.exists()
    # loop: a history or cycles too long for a terminal table are refused before the run (the
    # 12 101-step TC cycle path and a 30 000-step history would take minutes; the refusal is
    # immediate, and names the exact row count)
    code, out, err = run("loop", "cardinal", "--amplitude", "0.01", "--cycles", "30", "--points-per-cycle", "400",
                         "--format", "table")  # fmt: skip
    assert code == 2 and "12101 rows" in err
    history = tmp_path / "h.txt"
    history.write_text("\n".join(["0.01", "-0.01"] * 15000) + "\n", encoding="utf-8")
    code, out, err = run("loop", "cardinal", "--history", str(history), "--format", "table")
    assert code == 2 and "30001 rows" in err and out == ""


def test_secondary_tables_take_the_format_too(tmp_path: Path) -> None:
    energy = tmp_path / "energy.json"
    code, text, _ = run("loop", "cardinal", "--tension", "0.26", "--amplitude", "0.01", "--cycles", "2",
                        "--points-per-cycle", "8", "--energy-out", str(energy), "--format", "json", "-q")  # fmt: skip
    assert code == 0
    cycles = json.loads(energy.read_text(encoding="utf-8"))
    assert len(cycles) == 2 and all(math.isfinite(c["energy_j_per_m"]) for c in cycles)
    assert json.loads(text)[0]["cycle"] == 0


def test_short_help_and_version_options() -> None:
    code, text, _ = run("-V")
    assert code == 0 and text.startswith("cablebend ")
    code, text, _ = run("ei", "-h")
    assert code == 0 and "Usage: cablebend ei [OPTIONS] {CONDUCTOR}..." in text and "--format" in text
    code, text, _ = run("--help")
    assert "--install-completion" in text


def test_validate_checks_every_file_and_shipped_names(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\n', encoding="utf-8")
    code, _, err = run("validate", "cardinal", str(bad), "petunia")
    assert code == 2
    lines = err.strip().splitlines()
    assert lines[0].startswith("cardinal: valid: cardinal, 61 wires in 4 layers")
    assert lines[1].startswith("petunia: valid:")
    errors = [line for line in lines if line.startswith("cablebend: error: ")]
    assert len(errors) >= 4 and all(str(bad) in line for line in errors)  # every missing key, one line each


def test_conductors_lists_construction_and_filters() -> None:
    code, text, _ = run("conductors")
    assert code == 0
    rows = {row["name"]: row for row in csv.DictReader(io.StringIO(text))}
    assert rows["cardinal"]["construction"] == "54/7" and rows["cardinal"]["wire_count"] == "61"
    assert float(rows["cardinal"]["diameter_mm"]) == pytest.approx(29.94, abs=0.005)
    code, text, _ = run("conductors", "--grep", "AAC")
    names = [row["name"] for row in csv.DictReader(io.StringIO(text))]
    assert "petunia" in names and "cardinal" not in names


@pytest.mark.parametrize(
    ("text", "tension"),
    [("26%", 39104.0), ("0.26RTS", 39104.0), ("0.26", 39104.0), ("39kn", 39000.0), ("39KN", 39000.0),
     ("39000n", 39000.0), ("0.039MN", 39000.0), ("39 kN", 39000.0)],
)  # fmt: skip
def test_tension_units_people_write(text: str, tension: float) -> None:
    from cablebend.cases import parse_tensions

    assert parse_tensions(text, 150.4e3) == [(tension, tension / 150.4e3)]


@pytest.mark.parametrize("text", ["39mN", "26 %%", "0.26 rts x", "39kNN"])
def test_unknown_tension_units_are_named(text: str) -> None:
    code, out, err = run("ei", "cardinal", "--tension", text)
    assert code == 2 and out == ""
    assert "expected a fraction of RTS (0.26, 26%, 0.26RTS) or a force with unit" in err


def test_exact_curvatures_from_a_list_or_a_file(tmp_path: Path) -> None:
    code, text, _ = run("ei", "cardinal", "--kappa", "0.1,0.001", "-q")
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(text)))
    assert [r["curvature_1_per_m"] for r in rows] == ["0.1", "0.001"]  # exactly, in the order given
    grid = list(csv.DictReader(io.StringIO(run("ei", "cardinal", "--points", "2", "--kappa-min", "0.001",
                                               "--kappa-max", "0.1", "-q")[1])))  # fmt: skip
    assert rows[1]["moment_n_m"] == grid[0]["moment_n_m"]  # a curvature's values do not depend on the grid
    file = tmp_path / "k.txt"
    file.write_text("# curvatures\n0.001\n\n0.01\n", encoding="utf-8")
    code, text, _ = run("ei", "cardinal", "--kappa", str(file), "-q")
    assert code == 0 and [r["curvature_1_per_m"] for r in csv.DictReader(io.StringIO(text))] == ["0.001", "0.01"]
    for bad, fragment in (("0,1", "--kappa = 0.0: outside the allowed range (0, 1000] 1/m"),
                          ("1e9", "outside the allowed range"), (str(tmp_path / "none.txt"), "cannot read")):  # fmt: skip
        code, out, err = run("ei", "cardinal", "--kappa", bad)
        assert code == 2 and out == "" and fragment in err


def test_echoed_inputs_carry_no_round_off_noise() -> None:
    code, text, _ = run("show", "cardinal", "-q")
    rows = list(csv.DictReader(io.StringIO(text)))
    assert [r["wire_diameter_mm"] for r in rows] == ["3.34", "3.32", "3.32", "3.32"]
    assert [r["lay_angle_deg"] for r in rows] == ["6.06", "11.99", "11.8", "13.1"]
    assert rows[1]["lay_radius_mm"] == "6.67"
    code, text, _ = run("deflect", "cardinal", "--length", "1", "--force", "350", "--model", "ei-max",
                        "--steps", "10", "--cycles", "1", "-q")  # fmt: skip
    assert code == 0
    forces = [r["force_n"] for r in csv.DictReader(io.StringIO(text))]
    assert "315.0" in forces and all(len(f) <= 6 for f in forces), forces


def test_loop_has_the_default_tension_of_every_command() -> None:
    code, text, _ = run("loop", "cardinal", "--amplitude", "0.01", "--cycles", "1", "--points-per-cycle", "8", "-q")
    assert code == 0
    assert {r["tension_rts"] for r in csv.DictReader(io.StringIO(text))} == {"0.26"}


def test_several_conductors_in_one_ei_run_stack_on_the_conductor_key() -> None:
    code, text, err = run("ei", "cardinal", "petunia", "--points", "3")
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(text)))
    assert [r["conductor"] for r in rows] == ["cardinal"] * 3 + ["petunia"] * 3
    single = list(csv.DictReader(io.StringIO(run("ei", "petunia", "--points", "3", "-q")[1])))
    assert rows[3:] == single  # the same rows as a run of its own
    assert "cardinal, petunia" in err


def test_a_reader_that_leaves_early_ends_the_run_quietly() -> None:
    """`cablebend ei ... | head -1`: exit 141 (as for SIGPIPE), no error message, no traceback."""
    import subprocess
    import sys

    proc = subprocess.Popen(
        [sys.executable, "-m", "cablebend", "ei", "cardinal", "--points", "200000", "-q"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.readline()
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141
    assert err == ""


def test_metadata_sidecar_holds_the_full_inputs(tmp_path: Path) -> None:
    import hashlib

    from cablebend import __version__
    from cablebend.conductor import shipped_directory

    sidecar, table = tmp_path / "m.json", tmp_path / "ei.csv"
    code, _, _ = run("ei", "cardinal", "--points", "3", "--slip-criterion", "local", "-q", "-o", str(table),
                     "--metadata", str(sidecar))  # fmt: skip
    assert code == 0
    data = json.loads(sidecar.read_text(encoding="utf-8"))
    assert data["cablebend_version"] == __version__ and data["command"] == "ei"
    assert data["options"]["slip_criterion"] == "local" and data["options"]["format"] == "csv"
    assert data["options"]["points"] == 3 and data["options"]["tension"] == "0.26"
    shipped = (shipped_directory() / "cardinal.toml").read_bytes()
    assert data["conductors"] == [{"argument": "cardinal", "name": "cardinal",
                                   "file": str(shipped_directory() / "cardinal.toml"),
                                   "sha256": hashlib.sha256(shipped).hexdigest()}]  # fmt: skip
    assert {"python", "numpy", "scipy", "platform", "created_utc"} <= set(data)
    # bad input: neither the table nor the sidecar is written
    sidecar.unlink()
    table.unlink()
    code, _, _ = run("ei", "cardinal", "--points", "1", "-q", "-o", str(table), "--metadata", str(sidecar))
    assert code == 2 and not sidecar.exists() and not table.exists()
    code, _, err = run("ei", "cardinal", "-q", "-o", str(table), "--metadata", str(table))
    assert code == 2 and "--metadata = " in err and "the same file as -o" in err
