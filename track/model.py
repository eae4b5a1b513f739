"""The slab-track model: parameters, mesh, per-fastener support arrays, per-slab values (immutable).

Coordinates (right-handed, Zhai's convention): ``s`` (x) [m] along the track in the
running direction from the start of the model, ``y`` lateral positive to the right,
``z`` vertical **downwards** positive: a downward wheel load gives a positive rail
deflection. Roll is positive about +x (the right side goes down). Rail 0 (left) lies
at ``y = -rail.half_spacing``, rail 1 (right) at ``y = +rail.half_spacing``.

Geometry. The structure is periodic with the slab period ``P = n_fasteners_per_slab *
fastener.spacing`` (slab length plus joint gap). Fastener ``i`` sits at
``(i + 1/2) * spacing``; each rail is meshed uniformly with ``elements_per_bay``
elements per fastener bay (length ``Le``), with a node at every fastener; the rail
ends lie ``(elements_per_bay // 2) * Le`` before the first and after the last fastener.
"""

from __future__ import annotations

import os
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property
from importlib import resources
from types import MappingProxyType

import numpy as np

from .errors import TrackError
from .parameters import ParameterSet, did_you_mean

__all__ = ["NODE_DOFS", "SLAB_FIELDS", "SUPPORT_FIELDS", "SlabArrays", "SlabTrack", "SupportArrays"]

#: rail node DOFs: vertical deflection, vertical-bending rotation, lateral deflection,
#: lateral-bending rotation, roll (torsion)
NODE_DOFS = ("w", "r_w", "v", "r_v", "roll")
RAIL_THEORIES = ("timoshenko", "euler-bernoulli")
#: per-fastener support fields (:class:`SupportArrays`)
SUPPORT_FIELDS = ("k_z", "c_z", "k_y", "c_y", "k_roll", "c_roll")
#: per-slab slab and foundation fields (:class:`SlabArrays`), named as their parameters
SLAB_FIELDS = ("slab.thickness", "slab.E", "slab.rho", "mortar.k_z", "mortar.c_z", "mortar.k_y", "mortar.c_y")
REQUIRED = ("rail.E", "rail.G", "rail.rho", "rail.A", "rail.I_y", "rail.I_z", "rail.J_t", "rail.shear_coefficient",
            "rail.shear_coefficient_lateral", "rail.half_spacing", "fastener.spacing",
            *(f"fastener.{f}" for f in SUPPORT_FIELDS), "slab.width", "slab.thickness", "slab.E", "slab.nu",
            "slab.rho", "slab.joint_k_z", "slab.joint_k_y", "mortar.k_z", "mortar.c_z", "mortar.k_y", "mortar.c_y")


@dataclass(frozen=True)
class SupportArrays:
    """Per-fastener support values, each of shape ``(2, n_fasteners)`` (rail, fastener).

    ``k_z, c_z, k_y, c_y`` in N/m and N s/m, ``k_roll, c_roll`` in N m/rad and
    N m s/rad. A hanging (voided) fastener has zero stiffness and damping.
    """

    k_z: np.ndarray
    c_z: np.ndarray
    k_y: np.ndarray
    c_y: np.ndarray
    k_roll: np.ndarray
    c_roll: np.ndarray

    def __post_init__(self):
        for f in SUPPORT_FIELDS:
            getattr(self, f).flags.writeable = False  # the model is immutable after build

    def is_uniform(self) -> bool:
        """True if every fastener of both rails has the same values (periodic track)."""
        return all(np.all(getattr(self, f) == getattr(self, f).flat[0]) for f in SUPPORT_FIELDS)


@dataclass(frozen=True, eq=False)
class SlabArrays:
    """Per-slab slab and foundation values, keyed by parameter name, each of shape ``(n_slabs,)``.

    Keys are :data:`SLAB_FIELDS`: ``slab.thickness`` [m], ``slab.E`` [Pa], ``slab.rho``
    [kg/m^3], ``mortar.k_z, mortar.k_y`` [N/m^3] and ``mortar.c_z, mortar.c_y`` [N s/m^3]
    (per unit area of the slab's underside). Slab ``j`` spans ``[j P, (j + 1) P]`` (``P``
    the slab period). The slab width, Poisson's ratio and the joints stay uniform.
    """

    values: Mapping[str, np.ndarray]

    def __post_init__(self):
        if set(self.values) != set(SLAB_FIELDS):
            raise TrackError(f"SlabArrays: fields {sorted(self.values)}; expected {list(SLAB_FIELDS)}")
        frozen = {}
        for f in SLAB_FIELDS:
            arr = np.array(self.values[f], dtype=float)
            arr.flags.writeable = False  # the model is immutable after build
            frozen[f] = arr
        object.__setattr__(self, "values", MappingProxyType(frozen))

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.values:
            raise TrackError(f"SlabArrays: unknown field {name!r}; fields: {', '.join(SLAB_FIELDS)}"
                             + did_you_mean(name, SLAB_FIELDS))
        return self.values[name]

    def is_uniform(self) -> bool:
        """True if every slab has the same values."""
        return all(np.all(self.values[f] == self.values[f][0]) for f in SLAB_FIELDS)


@dataclass(frozen=True)
class SlabTrack:
    """A finite slab track of ``n_slabs`` slab periods built from a parameter set.

    Build with :meth:`default` or :meth:`from_toml`; change with
    :meth:`with_parameters`, :meth:`with_supports`, :meth:`with_hanging_fasteners`,
    :meth:`with_slabs`, :meth:`with_options` (each returns a new model).

    Attributes
    ----------
    parameters : ParameterSet
        Physical parameters (names ``component.quantity``, SI units).
    n_slabs : int
        Number of slab periods along the model.
    n_fasteners_per_slab : int
        Fasteners per rail and slab period.
    elements_per_bay : int
        Rail finite elements per fastener bay.
    rail_theory : {"timoshenko", "euler-bernoulli"}
        Rail bending theory.
    slab_terms : (int, int)
        Beam functions of the slab plate along and across the slab.
    rotational_mass_scale : float
        Mass scaling factor (>= 1) of the rail's lumped rotational inertias.
    mortar_voids : tuple of (float, float)
        Intervals ``(s_start, s_end)`` [m] without CA-mortar contact under the slabs.
    supports : SupportArrays or None
        Per-fastener values; None means uniform values from the parameters.
    slabs : SlabArrays or None
        Per-slab slab and foundation values; None means uniform values from the parameters.
    """

    parameters: ParameterSet
    n_slabs: int = 20
    n_fasteners_per_slab: int = 10
    elements_per_bay: int = 3
    rail_theory: str = "timoshenko"
    slab_terms: tuple[int, int] = (5, 3)
    rotational_mass_scale: float = 1.0
    mortar_voids: tuple[tuple[float, float], ...] = ()
    supports: SupportArrays | None = field(default=None, repr=False)
    slabs: SlabArrays | None = field(default=None, repr=False)

    def __post_init__(self):
        self.parameters.require(REQUIRED, "SlabTrack")
        checks = [("n_slabs", self.n_slabs, 1), ("n_fasteners_per_slab", self.n_fasteners_per_slab, 1),
                  ("elements_per_bay", self.elements_per_bay, 1)]
        for name, val, lo in checks:
            if not isinstance(val, (int, np.integer)) or val < lo:
                raise TrackError(f"SlabTrack.{name} = {val!r}: expected an integer >= {lo}")
        if self.rail_theory not in RAIL_THEORIES:
            raise TrackError(f"SlabTrack.rail_theory = {self.rail_theory!r}: expected one of {', '.join(RAIL_THEORIES)}")
        nx, ny = self.slab_terms
        if not (2 <= nx <= 7 and 2 <= ny <= 7):
            raise TrackError(f"SlabTrack.slab_terms = {self.slab_terms!r}: each must be in 2..7")
        if not self.rotational_mass_scale >= 1.0:
            raise TrackError(f"SlabTrack.rotational_mass_scale = {self.rotational_mass_scale!r}: must be >= 1")
        for lo, hi in self.mortar_voids:
            if not (0 <= lo < hi <= self.length):
                raise TrackError(f"SlabTrack.mortar_voids: ({lo!r}, {hi!r}) must satisfy 0 <= start < end <= {self.length}")
        if self.supports is not None:
            for f in SUPPORT_FIELDS:
                arr = getattr(self.supports, f)
                if arr.shape != (2, self.n_fasteners) or np.any(arr < 0) or not np.all(np.isfinite(arr)):
                    raise TrackError(f"SlabTrack.supports.{f}: shape {arr.shape}, expected (2, {self.n_fasteners}) "
                                     "finite values >= 0")
        if self.slabs is not None:
            self._check_slabs(self.slabs)

    def _check_slabs(self, slabs: SlabArrays) -> None:
        for f in SLAB_FIELDS:
            arr, par = slabs[f], self.parameters[f]
            if arr.shape != (self.n_slabs,):
                raise TrackError(f"SlabTrack.slabs[{f!r}]: shape {arr.shape}, expected ({self.n_slabs},) (one per slab)")
            bad = [j for j, v in enumerate(arr) if not par.bounds.contains(float(v))]
            if bad:
                raise TrackError(f"SlabTrack.slabs[{f!r}]: slab {bad[0]} = {float(arr[bad[0]])!r} {par.unit}: "
                                 f"must lie in {par.bounds}")

    # construction -------------------------------------------------------------
    @classmethod
    def from_toml(cls, path_or_name: str | os.PathLike = "crts2", **options) -> SlabTrack:
        """Model from a TOML parameter file, or a shipped set by name (``"crts2"``)."""
        path_or_name = os.fspath(path_or_name)
        if path_or_name.endswith(".toml"):
            with open(path_or_name, "rb") as fh:
                data = tomllib.load(fh)
        else:
            shipped = resources.files("track") / "data" / f"{path_or_name}.toml"
            if not shipped.is_file():
                raise TrackError(f"track parameter set {path_or_name!r} not found; shipped: crts2")
            data = tomllib.loads(shipped.read_text())
        where = f"{path_or_name}: "
        for key in data:
            if key not in ("name", "description", "source", "parameters"):
                raise TrackError(f"{where}unknown top-level key {key!r}"
                                 + did_you_mean(key, ["name", "description", "source", "parameters"]))
        if not isinstance(data.get("parameters"), dict):
            raise TrackError(f"{where}parameters = {data.get('parameters')!r}: expected tables [parameters.\"NAME\"]")
        for key in ("name", "description", "source"):
            if not isinstance(data.get(key, ""), str):
                raise TrackError(f"{where}{key} = {data[key]!r}: expected a string")
        params = ParameterSet.from_dict(data.get("name", path_or_name), data["parameters"],
                                        data.get("description", ""), data.get("source", ""), where=where)
        return cls(params, **options)

    @classmethod
    def default(cls, **options) -> SlabTrack:
        """CRTS II slab track (:file:`track/data/crts2.toml`), 20 slab periods (130 m)."""
        return cls.from_toml("crts2", **options)

    def with_parameters(self, **values: float) -> SlabTrack:
        """New model with parameter values replaced, e.g. ``**{"rail.E": 2.1e11}``.

        Per-fastener arrays set by :meth:`with_supports` are kept only if no
        ``fastener.*`` value changes, per-slab arrays set by :meth:`with_slabs` only if no
        value of :data:`SLAB_FIELDS` changes (otherwise the uniform values apply again).
        """
        params = self.parameters.with_values(**values)
        names = [params.resolve(k) for k in values]
        touched = any(n.startswith("fastener.") for n in names)
        slabs_touched = any(n in SLAB_FIELDS for n in names)
        return replace(self, parameters=params, supports=None if touched else self.supports,
                       slabs=None if slabs_touched else self.slabs)

    def with_options(self, **options) -> SlabTrack:
        """New model with discretisation options changed (``n_slabs``, ``elements_per_bay``, ...).

        Per-fastener (per-slab) arrays are dropped when the number of fasteners (slabs) changes.
        """
        allowed = {"n_slabs", "n_fasteners_per_slab", "elements_per_bay", "rail_theory", "slab_terms",
                   "rotational_mass_scale", "mortar_voids"}
        for k in options:
            if k not in allowed:
                raise TrackError(f"SlabTrack option {k!r} unknown" + did_you_mean(k, allowed))
        n_slabs = options.get("n_slabs", self.n_slabs)
        n_fasteners = n_slabs * options.get("n_fasteners_per_slab", self.n_fasteners_per_slab)
        if n_fasteners != self.n_fasteners:
            options["supports"] = None  # per-fastener arrays no longer fit: uniform values again
        if n_slabs != self.n_slabs:
            options["slabs"] = None
        return replace(self, **options)

    def with_supports(self, **arrays: np.ndarray) -> SlabTrack:
        """New model with per-fastener arrays (``k_z=..., c_z=...``, shape ``(2, n)`` or ``(n,)``)."""
        current = self.support_arrays()
        new = {}
        for key, val in arrays.items():
            if key not in SUPPORT_FIELDS:
                raise TrackError(f"with_supports: unknown field {key!r}; fields: {', '.join(SUPPORT_FIELDS)}")
            arr = np.asarray(val, dtype=float)
            if arr.shape not in ((2, self.n_fasteners), (self.n_fasteners,), ()):
                raise TrackError(f"SlabTrack.supports.{key}: shape {arr.shape}, expected (2, {self.n_fasteners}) "
                                 f"or ({self.n_fasteners},)")
            new[key] = np.broadcast_to(arr, (2, self.n_fasteners)).copy()
        return replace(self, supports=replace(current, **new))

    def with_slabs(self, **arrays) -> SlabTrack:
        """New model with per-slab values, e.g. ``**{"slab.thickness": h, "mortar.k_z": k}``.

        Parameters
        ----------
        **arrays : array_like
            Fields of :data:`SLAB_FIELDS` (SI units of the parameter of the same name), each of
            shape ``(n_slabs,)`` or a scalar; fields not given keep their current values. Each
            value must lie in its parameter's bounds.

        Raises
        ------
        TrackError
            For an unknown field, ``slab.width`` (it fixes the plate functions under the fasteners,
            so it is uniform; change it with :meth:`with_parameters`), a wrong shape or a value out
            of bounds.
        """
        current = self.slab_arrays()
        new = dict(current.values)
        for key, val in arrays.items():
            if key == "slab.width":
                raise TrackError("with_slabs: 'slab.width' cannot vary per slab: the slab width fixes the plate "
                                 "functions under the fasteners (one geometry for all slabs); change it for the "
                                 "whole track with with_parameters")
            if key not in SLAB_FIELDS:
                raise TrackError(f"with_slabs: unknown field {key!r}; fields: {', '.join(SLAB_FIELDS)}"
                                 + did_you_mean(key, SLAB_FIELDS))
            arr = np.asarray(val, dtype=float)
            if arr.shape not in ((self.n_slabs,), ()):
                raise TrackError(f"SlabTrack.slabs[{key!r}]: shape {arr.shape}, expected ({self.n_slabs},) "
                                 "(one per slab) or a scalar")
            new[key] = np.broadcast_to(arr, (self.n_slabs,))
        return replace(self, slabs=SlabArrays(new))

    def with_hanging_fasteners(self, indices, rail: int | None = None) -> SlabTrack:
        """New model where fasteners ``indices`` (of ``rail``, or both) carry nothing (voids)."""
        idx = np.atleast_1d(np.asarray(indices, dtype=int))
        if np.any((idx < 0) | (idx >= self.n_fasteners)):
            raise TrackError(f"with_hanging_fasteners: indices {idx.tolist()} outside 0..{self.n_fasteners - 1}")
        if rail not in (None, 0, 1):
            raise TrackError(f"with_hanging_fasteners: rail = {rail!r}; expected 0, 1 or None")
        rails = [0, 1] if rail is None else [rail]
        arrays = {}
        for f in SUPPORT_FIELDS:
            arr = getattr(self.support_arrays(), f).copy()
            arr[np.ix_(rails, idx)] = 0.0
            arrays[f] = arr
        return self.with_supports(**arrays)

    # geometry -------------------------------------------------------------------
    def p(self, name: str) -> float:
        """Parameter value in SI units."""
        return self.parameters.value(name)

    @property
    def spacing(self) -> float:
        return self.p("fastener.spacing")

    @property
    def period(self) -> float:
        """Slab period [m] (slab plus joint)."""
        return self.n_fasteners_per_slab * self.spacing

    @property
    def length(self) -> float:
        """Model length [m]."""
        return self.n_slabs * self.period

    @property
    def n_fasteners(self) -> int:
        """Fasteners per rail."""
        return self.n_slabs * self.n_fasteners_per_slab

    @property
    def element_length(self) -> float:
        return self.spacing / self.elements_per_bay

    @property
    def rail_start(self) -> float:
        """``s`` [m] of the first rail node."""
        return 0.5 * self.spacing - (self.elements_per_bay // 2) * self.element_length

    @property
    def n_elements(self) -> int:
        """Rail elements per rail."""
        return (self.n_fasteners - 1) * self.elements_per_bay + 2 * (self.elements_per_bay // 2)

    @property
    def n_nodes(self) -> int:
        return self.n_elements + 1

    @property
    def slab_dofs(self) -> int:
        """DOFs per slab: plate Ritz terms plus lateral translation and yaw."""
        return self.slab_terms[0] * self.slab_terms[1] + 2

    @property
    def n_dofs(self) -> int:
        return 2 * 5 * self.n_nodes + self.n_slabs * self.slab_dofs

    def fastener_positions(self) -> np.ndarray:
        """``s`` [m] of the fasteners (the same for both rails)."""
        return (np.arange(self.n_fasteners) + 0.5) * self.spacing

    def fastener_nodes(self) -> np.ndarray:
        """Rail node index of each fastener."""
        return (self.elements_per_bay // 2) + np.arange(self.n_fasteners) * self.elements_per_bay

    def node_positions(self) -> np.ndarray:
        """``s`` [m] of the rail nodes."""
        return self.rail_start + np.arange(self.n_nodes) * self.element_length

    def support_arrays(self) -> SupportArrays:
        """Per-fastener support values (uniform from the parameters unless set)."""
        if self.supports is not None:
            return self.supports
        return SupportArrays(**{f: np.full((2, self.n_fasteners), self.p(f"fastener.{f}")) for f in SUPPORT_FIELDS})

    def slab_arrays(self) -> SlabArrays:
        """Per-slab slab and foundation values (uniform from the parameters unless set)."""
        if self.slabs is not None:
            return self.slabs
        return SlabArrays({f: np.full(self.n_slabs, self.p(f)) for f in SLAB_FIELDS})

    def slab_centres(self) -> np.ndarray:
        """``s`` [m] of the slab centres (the middle of each slab period)."""
        return (np.arange(self.n_slabs) + 0.5) * self.period

    def rail_dof(self, rail: int, node, which: str):
        """Global index of DOF ``which`` (one of :data:`NODE_DOFS`) of ``rail`` at ``node``."""
        return (rail * self.n_nodes + np.asarray(node)) * 5 + NODE_DOFS.index(which)

    def slab_dof(self, slab: int) -> int:
        """Global index of the first DOF of ``slab``."""
        return 2 * 5 * self.n_nodes + slab * self.slab_dofs

    def shear_parameters(self) -> tuple[float, float]:
        """``Phi`` of the vertical and lateral bending elements (0 for Euler-Bernoulli)."""
        if self.rail_theory == "euler-bernoulli":
            return 0.0, 0.0
        from .elements import shear_parameter

        e, g, a, le = self.p("rail.E"), self.p("rail.G"), self.p("rail.A"), self.element_length
        return (shear_parameter(e, g, self.p("rail.shear_coefficient"), a, self.p("rail.I_y"), le),
                shear_parameter(e, g, self.p("rail.shear_coefficient_lateral"), a, self.p("rail.I_z"), le))

    @cached_property
    def matrices(self):
        """Assembled ``(m_diag, K, C)`` (diagonal mass, CSR stiffness and damping)."""
        from .assembly import assemble

        return assemble(self)
