"""Helpers shared by the tests (imported as ``support``: pytest puts tests/ on sys.path)."""

from __future__ import annotations

from pathlib import Path

from cablebend.conductor import load_conductor
from cablebend.geometry import Cable
from cablebend.section import ModelOptions

#: The shared folder beside the project (paper text and notes); tests that read it skip
#: when it is absent.
SHARED = Path(__file__).resolve().parents[1].parent / "shared"
PAPER = SHARED / "seed" / "tangential-compliance-paper.txt"

SHIPPED = ("cardinal", "petunia", "s32")


def shipped_cable(name: str) -> Cable:
    """The SI cable of a shipped conductor."""
    return load_conductor(name).to_cable()


#: The paper's own model (TC paper reading, local slip criterion Eq. (12)), no longer the
#: default: tests of the paper's numbers and of the legacy laws name it explicitly.
PAPER_OPTIONS = ModelOptions(tc_reading="paper", slip_criterion="local")
#: StS with the local criterion (the paper's StS).
LOCAL_OPTIONS = ModelOptions(slip_criterion="local")
