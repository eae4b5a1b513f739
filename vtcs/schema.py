"""Typed, validated tables for case and study files.

A file section is a frozen dataclass; :func:`from_table` builds it from a TOML
table, checking every key (unknown keys are errors with "did you mean") and
every value's type, and :func:`to_table` turns it back into a table so that
files round-trip. Field types supported: ``bool, int, float, str``, ``list[T]``,
``dict[str, float]``, ``dict`` (an untyped table), ``T | None`` and nested dataclasses.
"""

from __future__ import annotations

import dataclasses
import math
import re
import types
import typing
from collections.abc import Mapping

from track.parameters import did_you_mean

from .errors import CaseError

__all__ = ["check_choice", "check_file_name", "check_gauge_mm", "check_positive", "check_range", "from_table", "inclination_ratio", "to_table"]


def _type_name(tp) -> str:
    return getattr(tp, "__name__", str(tp).replace("typing.", ""))


def _convert(value, tp, where: str):
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        options = [a for a in typing.get_args(tp) if a is not type(None)]
        if value is None and type(None) in typing.get_args(tp):
            return None
        errors = []
        for opt in options:
            try:
                return _convert(value, opt, where)
            except CaseError as exc:
                errors.append(str(exc))
        raise CaseError(errors[0])
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, Mapping):
            raise CaseError(f"{where} = {value!r}: expected a table")
        return from_table(tp, value, where)
    if origin is list:
        (item,) = typing.get_args(tp)
        if not isinstance(value, list):
            raise CaseError(f"{where} = {value!r}: expected a list of {_type_name(item)}")
        return [_convert(v, item, f"{where}[{i}]") for i, v in enumerate(value)]
    if origin is dict:
        _, item = typing.get_args(tp)
        if not isinstance(value, Mapping):
            raise CaseError(f"{where} = {value!r}: expected a table")
        return {str(k): _convert(v, item, f"{where}.{k}") for k, v in value.items()}
    if tp is dict:      # an untyped table, validated by whoever merges it
        if not isinstance(value, Mapping):
            raise CaseError(f"{where} = {value!r}: expected a table")
        return dict(value)
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CaseError(f"{where} = {value!r}: expected a number")
        if not math.isfinite(value):   # nan and inf pass every "> 0" check that follows: refused here
            raise CaseError(f"{where} = {value!r}: expected a finite number")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise CaseError(f"{where} = {value!r}: expected an integer")
        return value
    if tp in (bool, str):
        if not isinstance(value, tp):
            raise CaseError(f"{where} = {value!r}: expected {'true/false' if tp is bool else 'a string'}")
        return value
    raise TypeError(f"schema type {tp!r} not supported")  # a programming error, not user input


def from_table(cls, table: Mapping, where: str):
    """An instance of dataclass ``cls`` from ``table``; errors name ``where.key``."""
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    if not isinstance(table, Mapping):
        raise CaseError(f"{where} = {table!r}: expected a table")
    for key in table:
        if key not in fields:
            raise CaseError(f"{where}: unknown key {key!r}" + did_you_mean(key, fields))
    kwargs = {}
    for name, f in fields.items():
        if name in table:
            kwargs[name] = _convert(table[name], hints[name], f"{where}.{name}")
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise CaseError(f"{where}: missing key {name!r}")
    obj = cls(**kwargs)
    check = getattr(obj, "validate", None)
    if check:
        check(where)
    return obj


def to_table(obj) -> dict:
    """The TOML table of a schema dataclass (``None`` values are left out)."""
    out = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if v is None:
            continue
        if dataclasses.is_dataclass(v):
            v = to_table(v)
        elif isinstance(v, list):
            v = [to_table(x) if dataclasses.is_dataclass(x) else x for x in v]
        out[f.name] = v
    return out


_PLAIN_NAME = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.+-]*$")


def check_file_name(where: str, name: str, suffixes: tuple[str, ...] = ()) -> None:
    """Refuse a name that becomes a file in the output folder unless it is a plain name (letters,
    digits, ``_ . + -``; no path, no ``..``, no leading dot): a case cannot write outside ``-o``."""
    if not (isinstance(name, str) and _PLAIN_NAME.match(name) and ".." not in name):
        raise CaseError(f"{where} = {name!r}: expected a plain file name (letters, digits, _ . + -, not starting "
                        f"with a dot, no folders), since it names a file in the output folder")
    if suffixes and not name.lower().endswith(suffixes):
        raise CaseError(f"{where} = {name!r}: expected a name ending in {' or '.join(suffixes)}")


def check_range(where: str, value: float, low: float, high: float, low_open: bool = True,
                high_open: bool = False, unit: str = "") -> None:
    """Refuse ``value`` outside ``low .. high`` (open or closed ends) with a message naming ``where``."""
    above = value > low if low_open else value >= low
    below = value < high if high_open else value <= high
    if not (above and below):
        u = f" {unit}" if unit else ""
        raise CaseError(f"{where} = {value!r}{u}: expected {'(' if low_open else '['}{low:g}, {high:g}"
                        f"{')' if high_open else ']'}{u}")


def inclination_ratio(text: str, where: str) -> float:
    """The rail inclination ``'a:b'`` of a case file (e.g. ``'1:40'``) as the number ``a / b``.

    Raises :class:`~vtcs.errors.CaseError` naming ``where`` (the key) if ``text`` is not two
    positive numbers separated by a colon.
    """
    try:
        a, b = (float(v) for v in str(text).split(":"))
        if not (0 < a < math.inf and 0 < b < math.inf):
            raise ValueError
    except ValueError:
        raise CaseError(f"{where} = {text!r}: expected 'a:b' like '1:40'") from None
    return a / b


def check_gauge_mm(value: float, where: str) -> None:
    """Raise :class:`~vtcs.errors.CaseError` naming ``where`` unless ``value`` is a track gauge in mm
    (1300..1700: metres or another unit given by mistake are caught)."""
    if not 1300 < value < 1700:
        raise CaseError(f"{where} = {value}: expected a gauge in mm (e.g. 1435)")


def check_choice(where: str, value: str, options) -> None:
    """Refuse ``value`` unless it is one of ``options``, with "did you mean" for a near miss."""
    if value not in options:
        raise CaseError(f"{where} = {value!r}: expected one of {', '.join(options)}" + did_you_mean(value, options))


def check_positive(where: str, value: float, unit: str = "") -> None:
    """Refuse ``value`` unless it is > 0 (``unit`` is named in the message)."""
    if not value > 0:
        raise CaseError(f"{where} = {value!r}{' ' + unit if unit else ''}: must be > 0")
