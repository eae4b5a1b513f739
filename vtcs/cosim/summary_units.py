"""Units of the numbers in a run's ``summary.json`` (issue 16: the file had none).

Each key of a variant's summary gets its unit from the first rule of :data:`RULES` that its name
matches; a key no rule covers is a programming error (a test runs every key of the shipped
reports through :func:`summary_units`).
"""

from __future__ import annotations

import re

__all__ = ["RULES", "summary_units"]

#: (regular expression on the key, unit): "1" dimensionless, "" text or a flag
RULES: tuple[tuple[str, str], ...] = (
    (r"^(variant|carbody_mode_at_floor_peak|hunting_criterion_triggered)$", ""),
    (r"^sperling_", "1"),
    (r"_hz$", "Hz"), (r"_kmh$", "km/h"), (r"_deg$", "deg"), (r"_mb$", "MB"), (r"_seconds$", "s"),
    (r"^distance_m$", "m"),
    (r"^(floor_rms_|floor_peak_|bogie_lateral_peak_filtered)", "m/s^2"),
    (r"_Q_(min|max)$|_Y_max_abs$", "N"),
    (r"(conicity|share|real_time_factor)", "1"),
    (r"^route_(stations|tables|skipped_stations|table_cache_hits|table_cache_misses)$", "1"),
)


def _unit(key: str) -> str:
    for pattern, unit in RULES:
        if re.search(pattern, key):
            return unit
    raise KeyError(f"summary key {key!r} has no unit rule in vtcs.cosim.summary_units.RULES")


def summary_units(summary: dict) -> dict[str, str]:
    """``key -> unit`` of every key of the variants of ``summary``."""
    keys = {k for v in summary["variants"] for k in v}
    return {k: _unit(k) for k in sorted(keys)}
