"""Unit strings of parameter files: parsed, checked against what a quantity needs, converted to SI.

A unit string is a product of unit symbols separated by spaces, each with an optional integer
exponent (``^2``, ``^-1``), and at most one ``/`` after which every symbol divides:
``"N/m"``, ``"N s/m"``, ``"kg m^2"``, ``"N m/rad"``, ``"kN/mm"``, ``"MN/m^3"``, ``"1"``.

The symbols are a small table (:data:`SYMBOLS`) of the SI units and the multiples met in railway
vehicle data (mm, kN, MN/m, t, GPa, deg, km/h, ...), each with its factor to SI and its dimension
in mass, length and time. A well-kept units library (pint) would do this too; its registry costs a
third of a second to build in every worker and brings no unit this field needs beyond the table,
so the table is written here. Radians count as dimensionless (``N m/rad`` is ``N m``), as in SI.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

__all__ = ["SYMBOLS", "Unit", "UnitError", "parse_unit"]


class UnitError(ValueError):
    """A unit string that cannot be read, or a unit of the wrong dimension."""


@dataclass(frozen=True)
class Unit:
    """A parsed unit: ``factor`` to SI and the ``dimension`` exponents of (kg, m, s)."""

    text: str
    factor: float
    dimension: tuple[int, int, int]

    @property
    def si(self) -> str:
        """The coherent SI spelling of this dimension (``"N/m"``, ``"kg m^2"``, ``"1"``)."""
        return si_spelling(self.dimension)

    def to_si(self, value: float) -> float:
        """``value`` given in this unit, in SI."""
        return value * self.factor


_N = (1, 1, -2)
_PA = (1, -1, -2)
#: symbol -> (factor to SI, (kg, m, s) exponents)
SYMBOLS: dict[str, tuple[float, tuple[int, int, int]]] = {
    "1": (1.0, (0, 0, 0)), "rad": (1.0, (0, 0, 0)), "mrad": (1e-3, (0, 0, 0)), "deg": (math.pi / 180, (0, 0, 0)),
    "%": (1e-2, (0, 0, 0)),
    "kg": (1.0, (1, 0, 0)), "g": (1e-3, (1, 0, 0)), "t": (1e3, (1, 0, 0)),
    "m": (1.0, (0, 1, 0)), "mm": (1e-3, (0, 1, 0)), "cm": (1e-2, (0, 1, 0)), "km": (1e3, (0, 1, 0)),
    "um": (1e-6, (0, 1, 0)),
    "s": (1.0, (0, 0, 1)), "ms": (1e-3, (0, 0, 1)), "min": (60.0, (0, 0, 1)), "h": (3600.0, (0, 0, 1)),
    "Hz": (1.0, (0, 0, -1)),
    "N": (1.0, _N), "kN": (1e3, _N), "MN": (1e6, _N),
    "Pa": (1.0, _PA), "kPa": (1e3, _PA), "MPa": (1e6, _PA), "GPa": (1e9, _PA),
    "J": (1.0, (1, 2, -2)), "W": (1.0, (1, 2, -3)), "kW": (1e3, (1, 2, -3)),
}
_TOKEN = re.compile(r"^([A-Za-z%]+|1)(?:\^(-?\d+))?$")

#: preferred SI spellings of the dimensions in the shipped parameter sets
_SPELLINGS = {(0, 0, 0): "1", (1, 0, 0): "kg", (0, 1, 0): "m", (0, 0, 1): "s", (1, 2, 0): "kg m^2",
              (1, 0, -2): "N/m", (1, 0, -1): "N s/m", (1, -2, -2): "N/m^3", (1, -2, -1): "N s/m^3",
              _N: "N", _PA: "Pa", (1, 2, -2): "N m", (1, 2, -1): "N m s", (1, 3, -2): "N m^2",
              (1, -3, 0): "kg/m^3", (0, 1, -1): "m/s", (0, 1, -2): "m/s^2", (0, 2, 0): "m^2", (0, 4, 0): "m^4",
              (0, 0, -1): "1/s", (1, -1, 0): "kg/m"}


def si_spelling(dimension: tuple[int, int, int]) -> str:
    """The SI spelling of a (kg, m, s) dimension."""
    if dimension in _SPELLINGS:
        return _SPELLINGS[dimension]
    parts = [(s, e) for s, e in zip(("kg", "m", "s"), dimension) if e]
    return " ".join(s if e == 1 else f"{s}^{e}" for s, e in parts)


def parse_unit(text: object, where: str = "unit") -> Unit:
    """The :class:`Unit` of a unit string; anything else raises :class:`UnitError` naming ``where``."""
    if not isinstance(text, str) or not text.strip():
        raise UnitError(f"{where} = {text!r}: expected a unit string such as \"N/m\", \"kg m^2\" or \"1\"")
    if text.count("/") > 1:
        raise UnitError(f"{where} = {text!r}: at most one '/' (write \"N s/m^2\", not \"N/m/s\")")
    num, _, den = text.partition("/")
    factor, dim = 1.0, [0, 0, 0]
    for part, sign in ((num, 1), (den, -1)):
        tokens = part.split()
        if sign == -1 and "/" in text and not tokens:
            raise UnitError(f"{where} = {text!r}: nothing after '/'")
        for tok in tokens:
            m = _TOKEN.match(tok)
            if m is None or m.group(1) not in SYMBOLS:
                sym = m.group(1) if m else tok
                from .parameters import did_you_mean

                raise UnitError(f"{where} = {text!r}: unknown unit {sym!r}; known: {' '.join(SYMBOLS)}"
                                + did_you_mean(sym, list(SYMBOLS)))
            f, d = SYMBOLS[m.group(1)]
            e = sign * int(m.group(2) or 1)
            factor *= f ** e
            dim = [a + e * b for a, b in zip(dim, d)]
    return Unit(text, factor, tuple(dim))
