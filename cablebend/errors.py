"""Exceptions that the command line maps to exit codes (2 bad input, 1 analysis failure)."""

from __future__ import annotations


class CablebendError(Exception):
    """Base class of the errors cablebend reports to people."""

    exit_code = 1


class InputError(CablebendError):
    """Bad input or usage: a one-line message naming the field, value and allowed range."""

    exit_code = 2


class AnalysisError(CablebendError):
    """The analysis could not produce a trustworthy result (e.g. non-finite values)."""

    exit_code = 1
