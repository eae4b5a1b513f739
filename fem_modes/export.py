"""A ModalBody's mode shapes and a deformation time series as VTK files that ParaView, pyvista
and meshio open: ``.vtu`` (meshio) for the mode shapes as point data, ``.vtu`` per time step plus
a ``.pvd`` index (ParaView's time-series collection, written here: meshio has no PVD writer) for
a deformation history.

Displacements are in metres at the FE mesh's nodes (mode shapes: per unit modal coordinate,
m/sqrt(kg), M-orthonormal); the body must have been reduced with ``output_nodes="all"``.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from .modal_body import ModalBody, ModalBodyError

__all__ = ["export_deformation", "export_modes"]

#: fem_modes element kinds -> meshio cell types
MESHIO_CELLS = {"quad4": "quad", "tri3": "triangle", "beam2": "line", "hex8": "hexahedron", "tet4": "tetra"}


def _mesh(body: ModalBody, what: str):
    import meshio

    body.require_full_mesh(what)
    cells = [meshio.CellBlock(MESHIO_CELLS[kind], np.asarray(conn, dtype=np.int64))
             for kind, conn in body.mesh_cells.items()]
    return np.asarray(body.mesh_points, float), cells


def _write(mesh, path: Path) -> Path:
    """``mesh`` to ``path`` (VTU, binary) atomically: a temporary file in the same folder, renamed."""
    from track.atomic import atomic_path

    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        mesh.write(tmp, file_format="vtu")
    return path


def mode_field_name(body: ModalBody, mode: int) -> str:
    """Point-data name of a mode: ``mode07 8.760 Hz 1st diamond`` (1-based, as ``vtcs modes info``)."""
    name = body.mode_names[mode]
    return f"mode{mode + 1:02d} {body.frequencies_hz[mode]:.3f} Hz" + (f" {name}" if name else "")


def export_modes(body: ModalBody, path) -> Path:
    """Every mode shape of ``body`` as point data of one ``.vtu`` file (translations [m/sqrt(kg)]).

    Returns the path. ParaView: colour by a mode, "Warp By Vector" to see its shape.
    """
    import meshio

    path = Path(path)
    if path.suffix != ".vtu":
        raise ModalBodyError(f"export: {path.name}: expected a .vtu file")
    points, cells = _mesh(body, "export")
    data = {mode_field_name(body, k): body.shapes[k, :, :3] for k in range(body.n_modes)}
    return _write(meshio.Mesh(points, cells, point_data=data), path)


def export_deformation(body: ModalBody, times, coordinates, folder, name: str = "deformation") -> Path:
    """A deformation history as ``folder/name.pvd`` with one ``name_NNNN.vtu`` per time.

    Parameters
    ----------
    body : ModalBody
    times : (nt,) array
        Times [s].
    coordinates : (nt, nq) array
        Deformation-mode coordinates (the modes after the six rigid ones, in order) at each time.
    folder : path
        Output folder (created).
    name : str
        File stem.

    Returns
    -------
    Path
        The ``.pvd`` file (open it in ParaView: the time steps play as an animation). Point data
        ``displacement`` [m] and ``|u| [mm]``.
    """
    import meshio

    times = np.asarray(times, float)
    q = np.atleast_2d(np.asarray(coordinates, float))
    if times.ndim != 1 or q.shape[0] != times.size:
        raise ModalBodyError(f"export: {times.size} times for {q.shape[0]} rows of coordinates")
    if not 1 <= q.shape[1] <= body.n_modes - 6:
        raise ModalBodyError(f"export: {q.shape[1]} coordinates for {body.n_modes - 6} deformation modes")
    if not np.all(np.isfinite(q)):
        raise ModalBodyError("export: the coordinates are not all finite")
    points, cells = _mesh(body, "export")
    shapes = body.shapes[6:6 + q.shape[1], :, :3]
    folder = Path(folder)
    entries = []
    for k, (t, qk) in enumerate(zip(times, q)):
        u = np.tensordot(qk, shapes, axes=1)
        file = f"{name}_{k:04d}.vtu"
        _write(meshio.Mesh(points, cells, point_data={"displacement": u, "|u| [mm]": 1e3 * np.linalg.norm(u, axis=1)}),
               folder / file)
        entries.append(f'    <DataSet timestep="{float(t)!r}" part="0" file={quoteattr(file)}/>')
    text = ('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n'
            + "\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")
    from track.atomic import atomic_write

    pvd = folder / f"{name}.pvd"
    atomic_write(pvd, lambda tmp: tmp.write_text(text))
    return pvd
