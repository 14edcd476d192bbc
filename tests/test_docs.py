"""Reference docs generated from the code must be current."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_schema_reference_is_current() -> None:
    script = ROOT / "docs" / "scripts" / "schema_doc.py"
    if not script.is_file():
        pytest.skip("docs/ not present (installed package only)")
    spec = importlib.util.spec_from_file_location("schema_doc", script)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    text = (ROOT / "docs" / "schema.md").read_text(encoding="utf-8")
    assert text == module.render() + "\n", "run: python docs/scripts/schema_doc.py > docs/schema.md"


def test_cli_reference_lists_every_column() -> None:
    from cablebend.tables import (
        DAMPING_COLUMNS,
        DEFLECT_COLUMNS,
        EI_COLUMNS,
        ENERGY_COLUMNS,
        LOOP_COLUMNS,
        SHAPE_COLUMNS,
        SHOW_COLUMNS,
    )

    text = (ROOT / "docs" / "cli.md").read_text(encoding="utf-8")
    for column in (
        EI_COLUMNS + SHOW_COLUMNS + LOOP_COLUMNS + ENERGY_COLUMNS + DAMPING_COLUMNS + DEFLECT_COLUMNS + SHAPE_COLUMNS
    ):
        assert f"`{column}`" in text or column in text
