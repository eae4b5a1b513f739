"""Named physical parameters with SI units, bounds, descriptions and sources.

This is the one parameter machinery of the project. It lives in the leaf package
``track`` because ``track``, ``turnouts`` and ``vtcs`` all build models from
parameter sets and nothing may import ``vtcs`` back (see ``docs/architecture.md``);
``vtcs`` re-exports it as ``vtcs.ParameterSet``.

A parameter set is data: a TOML table per parameter::

    [parameters."w1.conicity"]
    value = 0.15
    unit = "1"
    bounds = "[0, 1]"
    description = "equivalent conicity of wheelset 1"
    source = "Wickens (2003), Table 2.1"

``bounds`` uses interval notation: ``(`` / ``)`` exclude the end point, ``[`` / ``]``
include it, ``inf`` is allowed.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field, replace

from .units import parse_unit

__all__ = ["Bounds", "Parameter", "ParameterError", "ParameterSet", "did_you_mean"]


class ParameterError(ValueError):
    """A parameter is missing, unknown, ambiguous or out of its bounds."""


def did_you_mean(name: str, candidates: Iterable[str]) -> str:
    """Return ``"; did you mean 'x'?"`` for the closest candidates, or ``""``."""
    close = difflib.get_close_matches(name, list(candidates), n=3, cutoff=0.6)
    if not close:
        return ""
    return "; did you mean " + " or ".join(repr(c) for c in close) + "?"


@dataclass(frozen=True)
class Bounds:
    """An interval ``lower .. upper`` with open or closed ends."""

    lower: float = -math.inf
    upper: float = math.inf
    lower_open: bool = False
    upper_open: bool = False

    @classmethod
    def parse(cls, text: str, where: str = "bounds") -> Bounds:
        """Parse interval notation such as ``"(0, inf)"`` or ``"[0, 1]"``."""
        if not isinstance(text, str):
            raise ParameterError(f"{where} = {text!r}: expected a string in interval notation like '(0, inf)'")
        s = text.strip()
        if len(s) < 5 or s[0] not in "([" or s[-1] not in ")]" or "," not in s:
            raise ParameterError(f"{where} = {text!r}: expected interval notation like '(0, inf)' or '[0, 1]'")
        lo_text, hi_text = s[1:-1].split(",", 1)
        try:
            lower, upper = float(lo_text), float(hi_text)
        except ValueError:
            raise ParameterError(f"{where} = {text!r}: end points must be numbers or inf") from None
        if lower > upper:
            raise ParameterError(f"{where} = {text!r}: lower end is above upper end")
        return cls(lower, upper, s[0] == "(", s[-1] == ")")

    def scaled(self, factor: float) -> Bounds:
        """The interval with both ends multiplied by ``factor`` > 0 (a unit conversion)."""
        return replace(self, lower=self.lower * factor, upper=self.upper * factor)

    def contains(self, value: float) -> bool:
        """True if ``value`` lies in the interval."""
        if math.isnan(value):
            return False
        above = value > self.lower if self.lower_open else value >= self.lower
        below = value < self.upper if self.upper_open else value <= self.upper
        return above and below

    def __str__(self) -> str:
        def fmt(v: float) -> str:
            return "inf" if v == math.inf else "-inf" if v == -math.inf else repr(v)

        return f"{'(' if self.lower_open else '['}{fmt(self.lower)}, {fmt(self.upper)}{')' if self.upper_open else ']'}"


@dataclass(frozen=True)
class Parameter:
    """One named physical quantity.

    Attributes
    ----------
    name : str
        Dotted name, e.g. ``"w1.conicity"`` or ``"rail.E"``.
    value : float
        Value in SI units.
    unit : str
        SI unit, ``"1"`` for dimensionless.
    bounds : Bounds
        Admissible interval.
    description : str
        What the parameter is.
    source : str
        Where the value comes from (paper, standard, measurement).
    derived_from : tuple of str
        Names of the parameters this one was computed from (empty if given).
    """

    name: str
    value: float
    unit: str
    bounds: Bounds = field(default_factory=Bounds)
    description: str = ""
    source: str = ""
    derived_from: tuple[str, ...] = ()

    def checked(self, where: str = "") -> Parameter:
        """Return self after checking the value against the bounds."""
        label = f"{where}.{self.name}" if where else self.name
        if not isinstance(self.value, (int, float)) or isinstance(self.value, bool):
            raise ParameterError(f"{label} = {self.value!r}: expected a number in {self.unit}")
        if not self.bounds.contains(float(self.value)):
            raise ParameterError(f"{label} = {self.value!r} {self.unit}: must lie in {self.bounds}")
        return self


class ParameterSet(Mapping[str, Parameter]):
    """An immutable, ordered collection of :class:`Parameter` objects.

    Parameters
    ----------
    name : str
        Name of the set, e.g. ``"railhunt17"``.
    parameters : iterable of Parameter
        The parameters; names must be unique.
    description, source : str
        What the set models and where its values come from.
    """

    def __init__(self, name: str, parameters: Iterable[Parameter], description: str = "", source: str = ""):
        self.name = name
        self.description = description
        self.source = source
        items: dict[str, Parameter] = {}
        for p in parameters:
            if p.name in items:
                raise ParameterError(f"parameter set {name!r}: parameter {p.name!r} defined twice")
            items[p.name] = p.checked(name)
        self._items = items

    # Mapping protocol -------------------------------------------------------
    def __getitem__(self, key: str) -> Parameter:
        return self._items[self.resolve(key)]

    def __iter__(self) -> Iterator[str]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __repr__(self) -> str:
        return f"ParameterSet({self.name!r}, {len(self)} parameters)"

    # Lookup -----------------------------------------------------------------
    def resolve(self, key: str) -> str:
        """Full name for ``key``, accepting an unambiguous dotted suffix.

        ``"k_y"`` resolves to ``"primary.k_y"`` if that is the only name ending in
        ``.k_y``. Raises :class:`ParameterError` with suggestions otherwise.
        """
        if key in self._items:
            return key
        matches = [n for n in self._items if n.endswith("." + key)]
        if len(matches) == 1:
            return matches[0]
        if len(matches) > 1:
            raise ParameterError(
                f"parameter set {self.name!r}: {key!r} is ambiguous; it matches {', '.join(matches)}"
            )
        raise ParameterError(
            f"parameter set {self.name!r}: unknown parameter {key!r}" + did_you_mean(key, self._items)
        )

    def value(self, key: str) -> float:
        """Value of parameter ``key`` in SI units."""
        return float(self[key].value)

    def values(self) -> dict[str, float]:  # type: ignore[override]
        """All values as a plain ``{name: value}`` dict."""
        return {n: float(p.value) for n, p in self._items.items()}

    def require(self, names: Iterable[str], where: str) -> None:
        """Raise a :class:`ParameterError` listing the names in ``names`` that are missing."""
        missing = [n for n in names if n not in self._items]
        if missing:
            raise ParameterError(f"{where}: parameter set {self.name!r} lacks {', '.join(missing)}")

    # Pure transformations -----------------------------------------------------
    def with_values(self, **values: float) -> ParameterSet:
        """Return a new set with the given values replaced (short names allowed)."""
        new = dict(self._items)
        for key, val in values.items():
            full = self.resolve(key)
            new[full] = replace(self._items[full], value=val, source="user override", derived_from=())
        return ParameterSet(self.name, new.values(), self.description, self.source)

    def with_derived(self, name: str, value: float, unit: str, derived_from: Iterable[str],
                     description: str, method: str) -> ParameterSet:
        """Return a new set with a computed parameter that records its inputs."""
        inputs = tuple(derived_from)
        for n in inputs:
            self.resolve(n)
        p = Parameter(name, float(value), unit, Bounds(), description, f"derived: {method}", inputs)
        items = [q for q in self._items.values() if q.name != name] + [p]
        return ParameterSet(self.name, items, self.description, self.source)

    # TOML -----------------------------------------------------------------------
    @classmethod
    def from_dict(cls, name: str, table: Mapping[str, Mapping], description: str = "", source: str = "",
                  where: str = "") -> ParameterSet:
        """Build a set from ``{name: {value, unit, bounds, description, source}}`` tables."""
        allowed = {"value", "unit", "bounds", "description", "source", "derived_from"}
        params = []
        for pname, entry in table.items():
            loc = f"{where}parameters.{pname}"
            if not isinstance(entry, Mapping):
                raise ParameterError(f"{loc}: expected a table with value, unit, bounds, description, source")
            for key in entry:
                if key not in allowed:
                    raise ParameterError(f"{loc}: unknown key {key!r}" + did_you_mean(key, allowed))
            for key in ("value", "unit"):
                if key not in entry:
                    raise ParameterError(f"{loc}: missing key {key!r}")
            for key in ("description", "source"):
                if not isinstance(entry.get(key, ""), str):
                    raise ParameterError(f"{loc}.{key} = {entry[key]!r}: expected a string")
            derived = entry.get("derived_from", [])
            if not (isinstance(derived, list) and all(isinstance(d, str) for d in derived)):
                raise ParameterError(f"{loc}.derived_from = {derived!r}: expected a list of parameter names")
            bounds = Bounds.parse(entry["bounds"], f"{loc}.bounds") if "bounds" in entry else Bounds()
            value, unit, source = entry["value"], parse_unit(entry["unit"], f"{loc}.unit"), entry.get("source", "")
            unit_text = unit.text
            if unit.factor != 1.0:   # given in a multiple (kN/mm, t, GPa): stored in SI, the conversion noted
                if isinstance(value, (int, float)) and not isinstance(value, bool):
                    source = (f"{source}; " if source else "") + f"given as {value!r} {unit.text}"
                    value = unit.to_si(float(value))
                bounds, unit_text = bounds.scaled(unit.factor), unit.si
            params.append(Parameter(pname, value, unit_text, bounds, entry.get("description", ""), source,
                                    tuple(entry.get("derived_from", ()))))
        return cls(name, params, description, source)

    def to_dict(self) -> dict[str, dict]:
        """Tables in the form :meth:`from_dict` reads (round-trips)."""
        out = {}
        for p in self._items.values():
            entry = {"value": p.value, "unit": p.unit, "bounds": str(p.bounds)}
            if p.description:
                entry["description"] = p.description
            if p.source:
                entry["source"] = p.source
            if p.derived_from:
                entry["derived_from"] = list(p.derived_from)
            out[p.name] = entry
        return out
