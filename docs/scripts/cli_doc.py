"""Generate docs/cli-reference.md from the commands' --help (a test checks it is current).

Run: python docs/scripts/cli_doc.py > docs/cli-reference.md
"""

from __future__ import annotations

import typer

from cablebend.cli import app

WIDTH = 100


def render() -> str:
    group = typer.main.get_command(app)
    root = group.make_context("cablebend", [], resilient_parsing=True, terminal_width=WIDTH, max_content_width=WIDTH)
    lines = [
        "# Command-line reference",
        "",
        "Generated from `cablebend COMMAND --help` by `python docs/scripts/cli_doc.py`; do not edit.",
        "Columns and units of every table: docs/cli.md.",
        "",
        "## cablebend",
        "",
        "```",
        group.get_help(root).rstrip(),
        "```",
        "",
    ]
    for name in group.list_commands(root):  # type: ignore[attr-defined]
        command = group.get_command(root, name)  # type: ignore[attr-defined]
        ctx = command.make_context(
            name, [], parent=root, resilient_parsing=True, terminal_width=WIDTH, max_content_width=WIDTH
        )
        lines += [f"## cablebend {name}", "", "```", command.get_help(ctx).rstrip(), "```", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    print(render())
