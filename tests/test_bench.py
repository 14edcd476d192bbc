"""`cablebend bench --quick`: the accuracy-against-cost table and chart (structure, not timings)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from typer.testing import CliRunner

from cablebend.bench import BENCH_COLUMNS, Run, pareto
from cablebend.cli import app


def test_bench_quick_writes_table_and_chart(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["bench", "--quick", "-o", str(tmp_path / "b"), "-q"])
    assert result.exit_code == 0, result.stderr
    rows = list(csv.DictReader(io.StringIO((tmp_path / "b" / "bench.csv").read_text(encoding="utf-8"))))
    assert list(rows[0]) == list(BENCH_COLUMNS)
    scenes = {r["scene"] for r in rows}
    assert {"ei-tc", "ei-sts", "loop-tc", "loop-sts", "deflect-sts"} <= scenes
    for scene in scenes:
        mine = [r for r in rows if r["scene"] == scene]
        assert any(r["on_front"] == "true" for r in mine)
    defaults = [r for r in rows if r["is_default"] == "true"]
    assert defaults
    # The chosen defaults keep the error below 0.5 % of the converged answer.
    assert all(float(r["error_rel"]) < 5e-3 for r in defaults)
    assert all(float(r["wall_time_s"]) > 0.0 and float(r["error_rel"]) >= 0.0 for r in rows)
    assert (tmp_path / "b" / "bench.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_pareto_front() -> None:
    runs = [Run("s", "k", 1, 1.0, 1e-2, False), Run("s", "k", 2, 2.0, 1e-3, True), Run("s", "k", 3, 3.0, 1e-2, False)]
    assert pareto(runs) == [True, True, False]
