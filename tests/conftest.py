"""Shared fixtures: shipped cables, and the optional ../shared/ folder of the project."""

from __future__ import annotations

import pytest
from support import PAPER, SHIPPED, shipped_cable

from cablebend.geometry import Cable


@pytest.fixture(params=SHIPPED)
def cable(request: pytest.FixtureRequest) -> Cable:
    """Each shipped cable in turn."""
    return shipped_cable(request.param)


@pytest.fixture
def paper_text() -> str:
    """Text of the TC paper in ../shared/seed/ (skips when ../shared/ is absent)."""
    if not PAPER.is_file():
        pytest.skip("../shared/ is not present beside the project")
    return PAPER.read_text(encoding="utf-8")
