"""The library API: every name cablebend exports resolves (imported lazily)."""

from __future__ import annotations

import importlib

import pytest

import cablebend


@pytest.mark.parametrize("name", [n for n in cablebend.__all__ if n != "__version__"])
def test_every_exported_name_resolves_in_its_module(name: str) -> None:
    value = getattr(cablebend, name)
    module = importlib.import_module(cablebend._EXPORTS[name])
    assert value is getattr(module, name)


def test_an_unknown_name_is_an_attribute_error() -> None:
    with pytest.raises(AttributeError, match="no_such_name"):
        _ = cablebend.no_such_name  # type: ignore[attr-defined]
