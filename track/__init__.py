"""track: slab track (Timoshenko rails, fasteners, slabs on CA mortar), rail profiles,
track irregularities, and the shared parameter machinery (:mod:`track.parameters`).

Public entry points: :class:`SlabTrack`, :func:`receptance`, :func:`static_deflection`,
:class:`TrackSimulation`, :mod:`track.irregularity`.
"""

from __future__ import annotations

import importlib

_LAZY = {
    "SlabTrack": ("track.model", "SlabTrack"),
    "SupportArrays": ("track.model", "SupportArrays"),
    "SlabArrays": ("track.model", "SlabArrays"),
    "receptance": ("track.response", "receptance"),
    "point_receptances": ("track.response", "point_receptances"),
    "static_deflection": ("track.response", "static_deflection"),
    "highest_modes": ("track.response", "highest_modes"),
    "TrackSimulation": ("track.simulation", "TrackSimulation"),
    "TrackError": ("track.errors", "TrackError"),
    "TrackStabilityError": ("track.errors", "TrackStabilityError"),
}
_SUBMODULES = {"irregularity", "zhai", "elements", "slab", "parameters"}

__all__ = [*_LAZY, *sorted(_SUBMODULES)]


def __getattr__(name: str):
    if name in _LAZY:
        module, attr = _LAZY[name]
        return getattr(importlib.import_module(module), attr)
    if name in _SUBMODULES:
        return importlib.import_module(f"track.{name}")
    raise AttributeError(f"module 'track' has no attribute {name!r}")
