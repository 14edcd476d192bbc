"""Plots of the command tables (matplotlib, headless Agg backend). Imported only for --plot.

Each function takes the table a command wrote and returns a matplotlib Figure whose lines
hold exactly the table's numbers (tests compare them with the CSV); :func:`save` writes it
as PNG or SVG.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from cablebend.errors import InputError
from cablebend.tables import KEY_COLUMNS, PROVENANCE_COLUMNS, Table

FORMATS = (".png", ".svg")


def check_target(path: Path) -> None:
    """Reject an unsupported image extension before any work is done (exit 2)."""
    if Path(path).suffix.lower() not in FORMATS:
        raise InputError(f"--plot = {str(path)!r}: the file name must end in .png or .svg")


def cases(table: Table, conductor: str = "") -> Iterator[tuple[str, dict[str, np.ndarray]]]:
    """Rows of each (model, tension, mu) case, in table order, with a legend label naming the
    conductor, model, tension and mu."""

    def same(value: object) -> object:  # NaN (an empty option cell) must group with itself
        return None if isinstance(value, float) and value != value else value

    keys = [tuple(same(table.data[k][i]) for k in KEY_COLUMNS) for i in range(table.rows)]
    seen: list[tuple[Any, ...]] = []
    for key in keys:
        if key not in seen:
            seen.append(key)
    for key in seen:
        rows = [i for i, k in enumerate(keys) if k == key]
        named = dict(zip(KEY_COLUMNS, key, strict=True))
        model, tension, fraction, mu = (str(named[k]) for k in ("model", "tension_n", "tension_rts", "mu"))
        prefix = f"{plain(conductor)} " if conductor else ""
        label = f"{prefix}{model}, H = {float(tension) / 1e3:.3g} kN ({float(fraction):.0%} RTS), mu = {float(mu):g}"
        columns = {
            name: np.array([table.data[name][i] for i in rows])
            for name in table.columns
            if name not in KEY_COLUMNS and name not in PROVENANCE_COLUMNS
        }
        yield label, columns


def stress_figure(table: Table, conductor: str) -> Figure:
    """Clamp stress against Y_b: the section law's total and bending stress, the
    Poffenberger–Swart lines (EI_min, EI_max) and the limit, if any."""
    fig, ax = plt.subplots(figsize=(7.0, 4.5))
    for label, col in cases(table, conductor):
        yb = col["yb_m"] * 1e3
        (line,) = ax.plot(yb, col["stress_total_mpa"], "o-", ms=3, label=f"{label}: section law, total")
        ax.plot(yb, col["stress_bending_mpa"], ":", color=line.get_color(), label=f"{label}: bending only")
        ax.plot(yb, col["stress_ps_ei_min_mpa"], "--", color=line.get_color(), lw=0.8, label=f"{label}: PS, EI_min")
        ax.plot(yb, col["stress_ps_ei_max_mpa"], "-.", color=line.get_color(), lw=0.8, label=f"{label}: PS, EI_max")
        limit = col["limit_stress_mpa"]
        if np.all(np.isfinite(limit)):
            ax.axhline(float(limit[0]), color="k", lw=1.0, label="limit (Safe Border Line)")
    ax.set_xlabel("bending amplitude Y_b, peak to peak [mm]")
    ax.set_ylabel("stress amplitude [MPa]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return _finish(fig, conductor)


def plain(text: str) -> str:
    """A user string (a conductor name) safe as a matplotlib label: control characters escaped
    and every ``$`` escaped, so that no mathtext is parsed (a name such as ``a$\\sqrt{$b`` would
    raise after the CSV was written)."""
    from cablebend.files import escape

    return escape(text).replace("$", r"\$")


def _finish(fig: Figure, conductor: str) -> Figure:
    fig.suptitle(f"cablebend — {plain(conductor)}")
    fig.tight_layout()
    return fig


def ei_figure(table: Table, conductor: str) -> Figure:
    """Tangent and secant EI against curvature (log axis), EI_min / EI_max marked."""
    fig, ax = plt.subplots(figsize=(11, 5))
    bounds: set[tuple[float, float]] = set()
    for label, col in cases(table, conductor):
        (line,) = ax.plot(col["curvature_1_per_m"], col["ei_tangent_n_m2"], label=f"{label}: tangent")
        ax.plot(col["curvature_1_per_m"], col["ei_secant_n_m2"], "--", color=line.get_color(), label=f"{label}: secant")
        bounds.add((float(col["ei_min_n_m2"][0]), float(col["ei_max_n_m2"][0])))
    ax.set_xscale("log")
    for lo, hi in sorted(bounds):
        for value, name in ((hi, "EI_max"), (lo, "EI_min")):
            ax.axhline(value, color="k", lw=0.8, ls=":")
            ax.text(
                0.005, value, f" {name} = {value:.4g} N m²", transform=ax.get_yaxis_transform(), va="bottom", fontsize=8
            )
    ax.set_xlabel("curvature κ [1/m]")
    ax.set_ylabel("bending stiffness EI [N m²]")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(True, which="both", alpha=0.3)
    return _finish(fig, conductor)


def loop_figure(table: Table, conductor: str) -> Figure:
    """Moment–curvature loops."""
    fig, ax = plt.subplots(figsize=(7, 5))
    for label, col in cases(table, conductor):
        ax.plot(col["curvature_1_per_m"], col["moment_n_m"], lw=1.0, label=label)
    ax.set_xlabel("curvature κ [1/m]")
    ax.set_ylabel("bending moment M [N m]")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.axvline(0.0, color="k", lw=0.5)
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    return _finish(fig, conductor)


def damping_figure(table: Table, conductor: str) -> Figure:
    """Energy dissipated per cycle against curvature amplitude, log–log (zeros omitted)."""
    fig, ax = plt.subplots(figsize=(7, 5))
    for label, col in cases(table, conductor):
        amp, energy = col["amplitude_1_per_m"], col["energy_j_per_m"]
        keep = energy > 0.0
        ax.plot(amp[keep], energy[keep], "o-", ms=3, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("curvature amplitude K [1/m]")
    ax.set_ylabel("energy per cycle [J/m]")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    return _finish(fig, conductor)


def deflect_figure(table: Table, shape: Table, conductor: str, near: float) -> Figure:
    """Load–deflection loops (left) and the deflected line near the clamp at the load peaks (right).

    Args:
        near: Extent of the right panel from the clamp [m].
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.8))
    for label, col in cases(table, conductor):
        left.plot(col["deflection_m"] * 1e3, col["force_n"], lw=1.0, label=label)
    left.set_xlabel("deflection at the load w(L) [mm]")
    left.set_ylabel("force F [N]")
    left.legend(fontsize=7)
    left.grid(True, alpha=0.3)
    for label, col in cases(shape, conductor):
        for step in np.unique(col["step"]):
            sel = (col["step"] == step) & (col["x_m"] <= near)
            force = col["force_n"][sel][0]
            right.plot(col["x_m"][sel] * 1e3, col["deflection_m"][sel] * 1e3, lw=1.0,
                       label=f"{label}, F = {force:g} N (step {int(step)})")  # fmt: skip
    right.set_xlabel("distance from the clamp x [mm]")
    right.set_ylabel("deflection w [mm]")
    right.legend(fontsize=6)
    right.grid(True, alpha=0.3)
    return _finish(fig, conductor)


def figure_bytes(fig: Figure, path: Path) -> bytes:
    """The figure rendered in memory (format from the extension of ``path``), closed: a
    rendering failure happens before any file is written."""
    import io

    buffer = io.BytesIO()
    kind = Path(path).suffix.lower().lstrip(".")
    # Reproducible files: a fixed SVG hash salt and no date in the metadata.
    metadata = {"Date": None} if kind == "svg" else {"Software": None}
    try:
        with plt.rc_context({"svg.hashsalt": "cablebend"}):
            fig.savefig(buffer, format=kind, dpi=120, metadata=metadata)
    finally:
        plt.close(fig)
    return buffer.getvalue()


def save(fig: Figure, path: Path) -> None:
    """Write the figure (format from the extension) and close it."""
    from cablebend.io import write_bytes

    write_bytes(figure_bytes(fig, path), path)


def line_data(fig: Figure) -> Sequence[tuple[np.ndarray, np.ndarray]]:
    """(x, y) of every plotted data line of a figure, for tests."""
    out = []
    for ax in fig.axes:
        for line in ax.get_lines():
            x, y = line.get_xdata(), line.get_ydata()
            if np.size(x) > 2:
                out.append((np.asarray(x, dtype=float), np.asarray(y, dtype=float)))
    return out
