"""``ModalBody``: the reduced flexible body the co-simulation reads, with an
HDF5 file format (written atomically: temporary name, then rename)."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

__all__ = ["FORMAT_NAME", "FORMAT_VERSION", "ModalBody", "ModalBodyError", "mesh_cells"]

FORMAT_NAME = "fem_modes.ModalBody"
#: version of the HDF5 layout; ``load`` refuses newer files
FORMAT_VERSION = 1

_ARRAYS = ("frequencies_hz", "shapes", "node_labels", "node_coords", "interface_nodes", "modal_mass",
           "modal_stiffness", "modal_damping", "cg", "inertia", "mesh_points")


class ModalBodyError(ValueError):
    """A modal-body file is missing, of another format or version, or inconsistent."""


def mesh_cells(model) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Points and cells (by element kind, as 0-based point indices) of a model's mesh."""
    cells: dict[str, list[np.ndarray]] = {}
    for b in model.blocks:
        cells.setdefault(b.kind, []).append(b.conn)
    return np.asarray(model.nodes, dtype=float), {k: np.vstack(v) for k, v in cells.items()}


@dataclass(frozen=True)
class ModalBody:
    """A reduced flexible body (rigid-body modes first, then deformation modes).

    Attributes
    ----------
    frequencies_hz : (nm,) array
        Natural frequencies [Hz]; the first six (rigid-body) are zero.
    shapes : (nm, n_out, 6) array
        M-orthonormal mode shapes at the output nodes: ux, uy, uz [m/sqrt(kg)] and
        rx, ry, rz [rad/sqrt(kg)] per unit modal coordinate.
    node_labels, node_coords : (n_out,), (n_out, 3) arrays
        Output node labels of the source mesh and their coordinates [m].
    interface_nodes : (ni,) array
        Labels of the interface (boundary) nodes.
    modal_mass, modal_stiffness, modal_damping : (nm, nm) arrays
        Identity [-], diag(omega^2) [1/s2], damping [1/s] in modal coordinates.
    mass, cg, inertia : float, (3,), (3, 3)
        Total mass [kg], centre of gravity [m], inertia tensor about the CG [kg m2].
    invariants : dict of arrays
        Floating-frame inertia invariants of the deformation modes (see
        :func:`fem_modes.invariants.inertia_invariants`).
    mesh_points, mesh_cells : array, dict
        The source mesh (points [m] and cells by element kind), for rendering.
    mode_names : tuple of str
        A name per mode ("rigid", "1st vertical bending", ...; "" if unnamed).
    provenance : dict of str
        Method, source, date, versions and reduction settings.
    """

    frequencies_hz: np.ndarray
    shapes: np.ndarray
    node_labels: np.ndarray
    node_coords: np.ndarray
    interface_nodes: np.ndarray
    modal_mass: np.ndarray
    modal_stiffness: np.ndarray
    modal_damping: np.ndarray
    mass: float
    cg: np.ndarray
    inertia: np.ndarray
    invariants: dict = field(default_factory=dict)
    mesh_points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    mesh_cells: dict = field(default_factory=dict)
    mode_names: tuple = ()
    provenance: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        nm = self.frequencies_hz.size
        if self.shapes.shape != (nm, self.node_labels.size, 6):
            raise ModalBodyError(f"shapes have shape {self.shapes.shape}, expected ({nm}, {self.node_labels.size}, 6)")
        for name in ("modal_mass", "modal_stiffness", "modal_damping"):
            if getattr(self, name).shape != (nm, nm):
                raise ModalBodyError(f"{name} has shape {getattr(self, name).shape}, expected ({nm}, {nm})")
        if len(self.mode_names) != nm:
            raise ModalBodyError(f"{len(self.mode_names)} mode names for {nm} modes")

    # --------------------------------------------------------------- queries
    @property
    def n_modes(self) -> int:
        """Number of modes, rigid-body modes included."""
        return int(self.frequencies_hz.size)

    @property
    def deformation(self) -> slice:
        """Slice of the deformation modes (after the six rigid-body modes)."""
        return slice(6, self.n_modes)

    def node_shape(self, label: int) -> np.ndarray:
        """Mode shapes (nm, 6) at the node with ``label``."""
        hit = np.flatnonzero(self.node_labels == label)
        if hit.size != 1:
            raise ModalBodyError(f"node {label} is not an output node of this body "
                                 f"({self.node_labels.size} output nodes)")
        return self.shapes[:, hit[0], :]

    def require_full_mesh(self, what: str) -> None:
        """Raise :class:`ModalBodyError` (naming ``what``) unless the shapes are stored at every node
        of the source mesh (a reduction with ``output_nodes="all"``): renders and exports need them."""
        if self.mesh_points.shape[0] == 0:
            raise ModalBodyError(f"{what}: the body has no source mesh")
        if self.node_labels.size != self.mesh_points.shape[0] or not np.allclose(self.node_coords, self.mesh_points):
            raise ModalBodyError(f"{what}: mode shapes are stored at {self.node_labels.size} of "
                                 f"{self.mesh_points.shape[0]} mesh nodes; reduce with output_nodes='all'")

    def with_mode_names(self, names) -> ModalBody:
        """A copy with names for the deformation modes (or for all modes)."""
        names = tuple(str(n) for n in names)
        if len(names) == self.n_modes - 6:
            names = self.mode_names[:6] + names
        return replace(self, mode_names=names)

    def describe(self) -> str:
        """A short text table of the body (used by ``vtcs modes info``)."""
        lines = [f"ModalBody from {self.provenance.get('source', '?')} ({self.provenance.get('method', '?')})",
                 f"  mass {self.mass:.1f} kg, CG [{', '.join(f'{v:.3f}' for v in self.cg)}] m",
                 f"  inertia diag [{', '.join(f'{v:.4g}' for v in np.diag(self.inertia))}] kg m2",
                 f"  {self.n_modes} modes (6 rigid), {self.interface_nodes.size} interface nodes, "
                 f"{self.node_labels.size} output nodes",
                 "  mode  f [Hz]   name"]
        for k in range(self.n_modes):
            lines.append(f"  {k + 1:4d}  {self.frequencies_hz[k]:7.3f}  {self.mode_names[k]}")
        return "\n".join(lines)

    # ------------------------------------------------------------------ files
    def save(self, path) -> Path:
        """Write to HDF5 atomically (temporary file in the same folder, then rename)."""
        import h5py

        path = Path(path)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        try:
            with h5py.File(tmp, "w") as f:
                f.attrs["format"] = FORMAT_NAME
                f.attrs["format_version"] = FORMAT_VERSION
                f.attrs["mass"] = self.mass
                f.attrs["mode_names"] = json.dumps(list(self.mode_names))
                f.attrs["provenance"] = json.dumps(self.provenance)
                for name in _ARRAYS:
                    f.create_dataset(name, data=np.asarray(getattr(self, name)), compression="gzip")
                g = f.create_group("invariants")
                for k, v in self.invariants.items():
                    g.create_dataset(k, data=np.asarray(v))
                g = f.create_group("mesh_cells")
                for k, v in self.mesh_cells.items():
                    g.create_dataset(k, data=np.asarray(v))
            os.replace(tmp, path)
        finally:
            if tmp.exists():
                tmp.unlink()
        return path

    @classmethod
    def load(cls, path) -> ModalBody:
        """Read a file written by :meth:`save`."""
        import h5py

        path = Path(path)
        if not path.is_file():
            raise ModalBodyError(f"modal body file {str(path)!r} does not exist")
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != FORMAT_NAME:
                raise ModalBodyError(f"{str(path)!r} is not a {FORMAT_NAME} file (format = {f.attrs.get('format')!r})")
            version = int(f.attrs["format_version"])
            if version > FORMAT_VERSION:
                raise ModalBodyError(f"{str(path)!r} has format version {version}; this fem_modes reads "
                                     f"up to {FORMAT_VERSION}")
            arrays = {name: f[name][()] for name in _ARRAYS}
            inv = {k: f["invariants"][k][()] for k in f["invariants"]}
            cells = {k: f["mesh_cells"][k][()] for k in f["mesh_cells"]}
            return cls(**arrays, mass=float(f.attrs["mass"]), invariants=inv, mesh_cells=cells,
                       mode_names=tuple(json.loads(f.attrs["mode_names"])),
                       provenance=json.loads(f.attrs["provenance"]))
