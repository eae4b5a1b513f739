"""Arithmetic expressions over parameter names, as written in topology files.

``"c.half_length + b1.half_wheelbase"`` evaluates against a :class:`ParameterSet`.
Only numbers, dotted parameter names, ``+ - * / **``, unary minus and the
functions in :data:`FUNCTIONS` are allowed; anything else is an error naming the text.
:func:`dimension` gives the physical dimension of an expression from the units of its
parameters, so a topology field can refuse a parameter of the wrong kind (a mass as a stiffness).
"""

from __future__ import annotations

import ast
import math
import operator

from track.parameters import ParameterSet

from ..errors import ModelError

__all__ = ["FUNCTIONS", "dimension", "evaluate", "names_in"]

FUNCTIONS = {"sqrt": math.sqrt, "abs": abs, "min": min, "max": max}
_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
           ast.Div: operator.truediv, ast.Pow: operator.pow}


def _dotted(node: ast.AST) -> str | None:
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        head = _dotted(node.value)
        return None if head is None else f"{head}.{node.attr}"
    return None


def _parse(text: str, where: str) -> ast.AST:
    try:
        return ast.parse(text, mode="eval").body
    except SyntaxError as exc:
        raise ModelError(f"{where}: cannot parse expression {text!r}: {exc.msg}") from None


def names_in(text: str | float, where: str = "expression") -> set[str]:
    """Parameter names an expression refers to."""
    if not isinstance(text, str):
        return set()
    out: set[str] = set()

    def visit(node: ast.AST) -> None:
        name = _dotted(node)
        if name is not None:
            out.add(name)
            return
        if isinstance(node, ast.Call):
            for a in node.args:
                visit(a)
            return
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(_parse(text, where))
    return out


def evaluate(text: str | float | int, params: ParameterSet, where: str = "expression") -> float:
    """Value of ``text`` (a number or an expression string) in SI units."""
    if isinstance(text, bool):
        raise ModelError(f"{where} = {text!r}: expected a number or an expression")
    if isinstance(text, (int, float)):
        return float(text)
    if not isinstance(text, str):
        raise ModelError(f"{where} = {text!r}: expected a number or an expression string")

    def ev(node: ast.AST) -> float:
        name = _dotted(node)
        if name is not None:
            try:
                return params.value(name)
            except ValueError as exc:
                raise ModelError(f"{where} = {text!r}: {exc}") from None
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            return _BINARY[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = ev(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS:
            return float(FUNCTIONS[node.func.id](*(ev(a) for a in node.args)))
        raise ModelError(f"{where} = {text!r}: only numbers, parameter names, + - * / ** and "
                         f"{', '.join(FUNCTIONS)} are allowed")

    try:
        return float(ev(_parse(text, where)))
    except (ZeroDivisionError, OverflowError, ValueError, TypeError) as exc:
        if isinstance(exc, ModelError):
            raise
        raise ModelError(f"{where} = {text!r}: cannot be evaluated ({exc})") from None


Dimension = tuple[int, int, int]


def dimension(text: str | float | int, params: ParameterSet, where: str = "expression") -> Dimension | None:
    """The (kg, m, s) dimension of ``text`` from the units of the parameters it names (radians count
    as 1), or None when it cannot be judged: numbers only, or a product with a literal number (the
    number may carry a unit, as 9.81 in ``"9.81 * mass"``); a literal added to a term takes its
    dimension. A parameter whose unit is not a unit string (possible only for parameters built in
    code: files are checked when read) is not judged either.

    Raises :class:`~vtcs.errors.ModelError` when terms of different dimensions are added
    (``"k + mass"``) or a dimensioned quantity is raised to a non-constant power.
    """
    from track.units import UnitError, parse_unit

    if not isinstance(text, str):
        return None

    def add(a, b, op):
        if a is not None and b is not None and a != b:
            from track.units import si_spelling

            raise ModelError(f"{where} = {text!r}: {op} of {si_spelling(a)} and {si_spelling(b)}")
        return a if a is not None else b

    def dim(node: ast.AST):
        name = _dotted(node)
        if name is not None:
            try:
                return parse_unit(params[params.resolve(name)].unit).dimension
            except UnitError:   # a parameter built in code with a free-text unit (files are checked on reading)
                return None
        if isinstance(node, ast.Constant):
            return None
        if isinstance(node, ast.UnaryOp):
            return dim(node.operand)
        if isinstance(node, ast.BinOp):
            a, b = dim(node.left), dim(node.right)
            if isinstance(node.op, (ast.Add, ast.Sub)):
                return add(a, b, "sum")
            if isinstance(node.op, ast.Pow):
                if b is not None or (a is not None and not isinstance(node.right, ast.Constant)):
                    raise ModelError(f"{where} = {text!r}: exponents must be plain numbers")
                return None if a is None else tuple(int(round(x * node.right.value)) for x in a)
            if a is None or b is None:     # a literal factor may carry a unit (9.81 * mass): not judged
                return None
            return tuple(x + y if isinstance(node.op, ast.Mult) else x - y for x, y in zip(a, b))
        if isinstance(node, ast.Call):
            args = [dim(a) for a in node.args]
            if node.func.id == "sqrt":
                return None if args[0] is None else tuple(x // 2 for x in args[0])
            out = None
            for a in args:
                out = add(out, a, node.func.id)
            return out
        return None

    return dim(_parse(text, where))
