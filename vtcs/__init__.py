"""vtcs: rigid-flexible vehicle-track co-simulation of railway vehicles.

The top-level names load lazily (PEP 562), so ``import vtcs`` stays light and
never imports pyvista or meshio.
"""

from __future__ import annotations

import importlib

from ._version import __version__

_LAZY = {
    "ParameterSet": ("track.parameters", "ParameterSet"),
    "Parameter": ("track.parameters", "Parameter"),
    "load_vehicle": ("vtcs.vehicle.library", "load_vehicle"),
    "Vehicle": ("vtcs.vehicle.model", "Vehicle"),
    "load_case": ("vtcs.cases", "load_case"),
    "Case": ("vtcs.cases", "Case"),
}
_SUBMODULES = {"stability", "contact", "cosim", "integrators", "study", "results", "vehicle", "errors", "cases",
               "signals", "comfort"}

__all__ = ["__version__", *_LAZY, *sorted(_SUBMODULES)]


def __dir__() -> list[str]:
    """The module's names with the lazy ones, so ``dir(vtcs)`` and tab completion show them."""
    return sorted(set(globals()) | set(__all__))


def __getattr__(name: str):
    if name in _LAZY:
        module, attr = _LAZY[name]
        return getattr(importlib.import_module(module), attr)
    if name in _SUBMODULES:
        return importlib.import_module(f"vtcs.{name}")
    raise AttributeError(f"module 'vtcs' has no attribute {name!r}")
