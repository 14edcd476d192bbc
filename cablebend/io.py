"""Writing tables: CSV at full precision (shortest round-trip repr), atomically to files.

A file is written to a temporary sibling and renamed only once complete, so a failure
never leaves a half-written CSV that looks valid.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import TextIO

from cablebend.tables import Table


def format_value(value: object) -> str:
    """A CSV cell: floats as ``repr`` (shortest round trip), booleans as true/false.

    NaN marks "not applicable" (e.g. point-contact columns of a line contact) and is
    written as an empty cell; analysis results are checked finite before they get here.
    """
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isnan(value):
            return ""
        return repr(value)
    return str(value)


def column_cells(values: list[object]) -> list[str]:
    """The cells of one column (``format_value`` of each), column-wise: a column of floats, the
    common case, is formatted by one ``repr`` per value without per-cell type dispatch."""
    if values and all(type(v) is float for v in values):
        return ["" if v != v else repr(v) for v in values]  # v != v: NaN, an empty cell
    return [format_value(v) for v in values]


def rows_text(table: Table) -> str:
    """The CSV rows of a table (no header), ``\\n`` line ends, formatted column by column."""
    columns = [column_cells(table.data[name]) for name in table.columns]
    if not columns or not columns[0]:
        return ""
    return "\n".join(map(",".join, zip(*columns, strict=True))) + "\n"


def table_text(table: Table) -> str:
    """The CSV text of a table, header first, ``\\n`` line ends."""
    return ",".join(table.columns) + "\n" + rows_text(table)


def write_table(table: Table, path: Path | None, stdout: TextIO) -> None:
    """Write the CSV to ``path`` atomically (a complete file or none), or to ``stdout``."""
    write_blocks(iter([table]), path, stdout)


def write_blocks(blocks: Iterator[Table], path: Path | None, stdout: TextIO) -> list[Table]:
    """Write a table given as consecutive blocks with the same columns: the header once, then
    each block as it comes, so that memory stays that of one block. To ``path`` atomically
    (a failure while a later block is computed leaves no file); to ``stdout`` block by block
    (a failure there ends the output early and the exit code says so). Returns the blocks'
    shells (columns, notes, warnings; their rows dropped) for the caller's messages."""
    shells: list[Table] = []

    def chunks() -> Iterator[bytes]:
        for number, block in enumerate(blocks):
            text = rows_text(block)
            if number == 0:
                text = ",".join(block.columns) + "\n" + text
            shells.append(Table(block.columns, notes=block.notes, warnings=block.warnings))
            yield text.encode("utf-8")

    if path is None:
        for data in chunks():
            stdout.write(data.decode("utf-8"))
        stdout.flush()
    else:
        write_chunks(chunks(), path)
    return shells


def write_text(text: str, path: Path) -> None:
    """Write ``text`` to ``path`` atomically; into non-regular files directly."""
    write_bytes(text.encode("utf-8"), path)


def write_bytes(data: bytes, path: Path) -> None:
    """Write ``data`` to ``path`` atomically; into non-regular files directly."""
    write_chunks(iter([data]), path)


def write_chunks(chunks: Iterator[bytes], path: Path) -> None:
    """Write the concatenated ``chunks`` to ``path`` atomically; into non-regular files directly."""
    # Write through symlinks to their target, and straight into anything that is not a
    # regular file (/dev/null, /dev/stdout, a FIFO): replacing those would destroy them.
    path = Path(os.path.realpath(path))
    if path.exists() and not path.is_file():
        if path.is_dir():
            raise IsADirectoryError(21, "Is a directory", str(path))
        with open(path, "wb") as raw:
            for data in chunks:
                raw.write(data)
        return
    directory = path.parent
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(handle, "wb") as binary:
            for data in chunks:
                binary.write(data)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def read_history(path: Path) -> list[float]:
    """Curvatures from a text file, one per line [1/m]; blank lines and ``#`` comments skipped.

    Raises:
        InputError: unreadable file, a line that is not a finite number, or no value.
    """
    from cablebend.errors import InputError

    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError as error:
        raise InputError(f"--history = {str(path)!r}: cannot read the file ({error.strerror})") from None
    values = []
    for number, line in enumerate(lines, start=1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not math.isfinite(value):
            raise InputError(f"{path}:{number}: {text!r} is not a finite curvature [1/m]")
        values.append(value)
    if not values:
        raise InputError(f"--history = {str(path)!r}: the file holds no curvature")
    return values
