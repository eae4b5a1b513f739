"""Frequency response (receptance), static deflection and the highest track frequencies."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from . import _kernels
from .errors import TrackError
from .model import SlabTrack

__all__ = ["highest_modes", "load_vector", "point_receptances", "receptance", "static_deflection"]

_DIRECTIONS = {"vertical": 0, "lateral": 1, "roll": 2}


def geometry(model: SlabTrack) -> np.ndarray:
    """Rail geometry array of the kernels: ``(s_start, Le, n_elements, n_nodes, Phi_v, Phi_l)``."""
    phi_v, phi_l = model.shear_parameters()
    return np.array([model.rail_start, model.element_length, model.n_elements, model.n_nodes, phi_v, phi_l])


def _check_positions(model: SlabTrack, s: np.ndarray, what: str) -> np.ndarray:
    s = np.atleast_1d(np.asarray(s, dtype=float))
    lo, hi = model.rail_start, model.rail_start + model.n_elements * model.element_length
    if not (s.min() >= lo and s.max() <= hi):  # also catches NaN
        bad = s[~((s >= lo) & (s <= hi))]
        raise TrackError(f"{what} = {bad[0]!r} m: outside the rail, which spans [{lo:.4g}, {hi:.4g}] m")
    return s


def load_vector(model: SlabTrack, rail: int, position: float, direction: str = "vertical") -> np.ndarray:
    """Consistent nodal load of a unit force (or moment, ``"roll"``) on ``rail`` at ``position`` [m].

    By reciprocity the same vector ``b`` reads the rail displacement there: ``u(s) = b . x``.
    """
    if direction not in _DIRECTIONS:
        raise TrackError(f"direction = {direction!r}: expected one of {', '.join(_DIRECTIONS)}")
    if rail not in (0, 1):
        raise TrackError(f"rail = {rail!r}: expected 0 (left) or 1 (right)")
    s = _check_positions(model, position, "position")
    unit = np.zeros((3, 1))
    unit[_DIRECTIONS[direction], 0] = 1.0
    f = np.zeros(model.n_dofs)
    _kernels.scatter_wheel_loads(geometry(model), np.array([rail]), s[:1], unit[0], unit[1], unit[2], f)
    return f


def receptance(track_model: SlabTrack, position: float, frequencies, direction: str = "vertical",
               rail: int = 0) -> np.ndarray:
    """Point receptance of the rail [m/N] (or [rad/(N m)] for ``"roll"``).

    Solves ``(K - omega**2 M + i omega C) x = b`` at each frequency with a sparse
    LU factorisation and returns ``b . x`` (load and response at the same point).

    Parameters
    ----------
    track_model : SlabTrack
        The track (finite: keep ``position`` several wavelengths from the ends).
    position : float
        ``s`` [m] of the load and response point.
    frequencies : array_like
        Frequencies [Hz], >= 0.
    direction : {"vertical", "lateral", "roll"}
        Load and response direction.
    rail : int
        0 (left) or 1 (right).
    """
    return point_receptances(track_model, [position], frequencies, direction, rail)[0]


def point_receptances(track_model: SlabTrack, positions, frequencies, direction: str = "vertical", rail: int = 0,
                      progress: Callable[[int], None] | None = None) -> np.ndarray:
    """Point receptances at several positions, ``(len(positions), len(frequencies))`` complex:
    one LU factorisation per frequency serves every position (:func:`receptance` for one);
    ``progress(1)`` is called after each frequency (e.g. a tqdm bar's ``update``)."""
    f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    if np.any(f < 0) or not np.all(np.isfinite(f)):
        raise TrackError("receptance: frequencies must be finite and >= 0 Hz")
    loads = np.column_stack([load_vector(track_model, rail, s, direction) for s in positions]).astype(complex)
    m, k, c = track_model.matrices
    mm = sp.diags(m)
    out = np.empty((loads.shape[1], len(f)), dtype=complex)
    for i, fi in enumerate(f):
        w = 2.0 * np.pi * fi
        x = spla.splu((k - w**2 * mm + 1j * w * c).tocsc()).solve(loads)
        out[:, i] = np.einsum("nj,nj->j", loads.real, x)
        if progress is not None:
            progress(1)
    return out


def static_deflection(track_model: SlabTrack, position: float, force: float, at, direction: str = "vertical",
                      rail: int = 0) -> np.ndarray:
    """Static rail displacement [m] at positions ``at`` under a point ``force`` [N] at ``position``."""
    b = load_vector(track_model, rail, position, direction)
    x = spla.splu(track_model.matrices[1].tocsc()).solve(force * b)
    s = _check_positions(track_model, at, "at")
    out = np.empty((len(s), 3))
    _kernels.gather_rail_response(geometry(track_model), np.full(len(s), rail), s, x, out)
    return out[:, _DIRECTIONS[direction]]


def highest_modes(track_model: SlabTrack, k: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """Circular frequencies [rad/s] and damping ratios [-] of the ``k`` highest modes.

    Lanczos (ARPACK) on ``M^-1/2 K M^-1/2``; the damping ratio of a mode is
    ``phi^T C phi / (2 omega)`` with the mass-normalised undamped shape.
    """
    omega, zeta, _ = _highest_modes(track_model, k)
    return omega, zeta


def _highest_modes(track_model: SlabTrack, k: int = 6, v0: np.ndarray | None = None):
    """:func:`highest_modes` plus the eigenvectors of ``M^-1/2 K M^-1/2``; ``v0`` starts Lanczos
    (the previous vectors' sum, when a window's model changed a little, converges ~5x faster)."""
    m, kk, c = track_model.matrices
    d = sp.diags(1.0 / np.sqrt(m))
    # tol 1e-6 (relative, on omega^2): the Zhai limit of the 6 modes agrees with tol 1e-8 to 7 digits
    # on the shipped tracks, and the clustered top of a long track's spectrum converges 5x faster
    vals, vecs = spla.eigsh(d @ kk @ d, k=k, which="LA", tol=1e-6, v0=v0)
    omega = np.sqrt(np.maximum(vals, 0.0))
    phi = d @ vecs
    zeta = np.einsum("ij,ij->j", phi, c @ phi) / (2.0 * omega)
    return omega, zeta, vecs
