"""Helpers shared by the tests (imported as ``support``: pytest puts tests/ on sys.path)."""

from __future__ import annotations

from pathlib import Path

from cablebend.conductor import load_conductor
from cablebend.geometry import Cable

#: The shared folder beside the project (paper text and notes); tests that read it skip
#: when it is absent.
SHARED = Path(__file__).resolve().parents[1].parent / "shared"
PAPER = SHARED / "seed" / "tangential-compliance-paper.txt"

SHIPPED = ("cardinal", "petunia", "s32")


def shipped_cable(name: str) -> Cable:
    """The SI cable of a shipped conductor."""
    return load_conductor(name).to_cable()
