"""Regression comparison of two cablebend CSV tables (``cablebend compare``). No printing.

Rows are matched on the key columns (``tables.KEY_COLUMNS``: conductor, model, tension, mu
and every model option, those present; ``cablebend_version`` is neither matched nor compared)
and, within a key, by their order (the n-th row of a key in one file against the n-th in
the other): every cablebend table lists the rows of a case in a fixed order. A value is
within tolerance when |new - ref| <= atol + rtol |ref| (numpy.isclose); text cells must be
equal. The two files must have the same columns and the same rows per key.
"""

from __future__ import annotations

import csv
import math
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from cablebend.errors import InputError
from cablebend.tables import KEY_COLUMNS, PROVENANCE_COLUMNS


@dataclass(frozen=True)
class Deviation:
    """One compared cell outside (or closest to) the tolerance."""

    column: str
    key: str
    row: int
    new: str
    reference: str
    absolute: float
    relative: float
    excess: float  # |new - ref| / (atol + rtol |ref|); > 1 is outside the tolerance


@dataclass
class Comparison:
    """Result: number of values compared, the failures and the worst deviations."""

    compared: int = 0
    failures: int = 0
    worst: list[Deviation] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when every value is within tolerance."""
        return self.failures == 0


def _read(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    try:
        with open(path, encoding="utf-8", newline="") as handle:
            reader = csv.DictReader(handle)
            rows = list(reader)
            return list(reader.fieldnames or []), rows
    except OSError as error:
        raise InputError(f"{path}: cannot read the file ({error.strerror})") from None
    except csv.Error as error:
        raise InputError(f"{path}: not a CSV table ({error})") from None


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def compare_tables(
    new: Path,
    reference: Path,
    rtol: float = 1e-6,
    atol: float = 1e-12,
    columns: list[str] | None = None,
    keep: int = 10,
) -> Comparison:
    """Compare ``new`` against ``reference``; raises InputError when shapes or columns differ."""
    if not (rtol >= 0.0 and atol >= 0.0 and math.isfinite(rtol) and math.isfinite(atol)):
        raise InputError(f"--rtol = {rtol!r}, --atol = {atol!r}: both must be finite and >= 0")
    new_cols, new_rows = _read(new)
    ref_cols, ref_rows = _read(reference)
    if new_cols != ref_cols:
        only_new = sorted(set(new_cols) - set(ref_cols))
        only_ref = sorted(set(ref_cols) - set(new_cols))
        raise InputError(
            f"columns differ: only in {new}: {only_new or '-'}; only in {reference}: {only_ref or '-'}"
            + ("" if only_new or only_ref else " (same names, different order)")
        )
    keys = [c for c in KEY_COLUMNS if c in new_cols]
    # Rows match on every key column (conductor, case and options); provenance (the version)
    # is neither a key nor a value: a table from another build compares on its numbers.
    chosen = columns if columns else [c for c in new_cols if c not in keys and c not in PROVENANCE_COLUMNS]
    missing = [c for c in chosen if c not in new_cols]
    if missing:
        raise InputError(f"--columns: {missing} not in the tables (columns: {', '.join(new_cols)})")

    def groups(rows: list[dict[str, str]]) -> dict[tuple[str, ...], list[dict[str, str]]]:
        out: dict[tuple[str, ...], list[dict[str, str]]] = defaultdict(list)
        for row in rows:
            out[tuple(row[k] for k in keys)].append(row)
        return out

    new_groups, ref_groups = groups(new_rows), groups(ref_rows)
    if set(new_groups) != set(ref_groups):
        extra = sorted(set(new_groups) ^ set(ref_groups))[:3]
        raise InputError(f"the files hold different cases ({', '.join(keys)}): e.g. {extra}")
    result = Comparison()
    deviations: list[Deviation] = []
    for key, ref_list in ref_groups.items():
        new_list = new_groups[key]
        if len(new_list) != len(ref_list):
            raise InputError(f"case {key}: {len(new_list)} rows in {new}, {len(ref_list)} in {reference}")
        label = ",".join(key)
        for index, (a, b) in enumerate(zip(new_list, ref_list, strict=True)):
            for column in chosen:
                x, y = a[column], b[column]
                result.compared += 1
                fx, fy = _number(x), _number(y)
                if fx is None or fy is None:
                    if x != y:
                        result.failures += 1
                        deviations.append(Deviation(column, label, index, x, y, math.inf, math.inf, math.inf))
                    continue
                if math.isnan(fx) and math.isnan(fy):
                    continue
                diff = abs(fx - fy)
                bound = atol + rtol * abs(fy)
                excess = diff / bound if bound > 0.0 else (0.0 if diff == 0.0 else math.inf)
                if not (diff <= bound):
                    result.failures += 1
                relative = diff / abs(fy) if fy != 0.0 else (0.0 if diff == 0.0 else math.inf)
                deviations.append(Deviation(column, label, index, x, y, diff, relative, excess))
    deviations.sort(key=lambda d: d.excess, reverse=True)
    result.worst = deviations[:keep]
    return result
