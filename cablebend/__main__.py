"""``python -m cablebend``: the command line."""

from cablebend.cli import run

run()
