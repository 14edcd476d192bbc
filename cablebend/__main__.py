"""``python -m cablebend``: the command line."""

from cablebend.cli import app

app(prog_name="cablebend")
