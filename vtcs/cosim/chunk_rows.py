"""Which output rows of a chunk kernel hold states, and their times.

The chunk kernels (:func:`vtcs.cosim._kernels.cosim_chunk`, ``rigid_track_chunk``) store every
``decimate``-th state; when the vehicle state diverges they store that state too, in the next
row, so a result's last row is the last state computed (not zeros). A wheel-rail force that is
not finite stops the chunk before the vehicle step: nothing new is stored then.
"""

from __future__ import annotations

import numpy as np

__all__ = ["output_rows", "stored_rows"]


def output_rows(steps: int, decimate: int) -> int:
    """Rows to allocate for a chunk of ``steps`` steps: ``ceil(steps / decimate)``."""
    return -(-steps // decimate)


def stored_rows(code: int, ran: int, decimate: int, stopped_before_step: bool, t0: float, dt: float):
    """``(k, times)``: the rows a chunk filled and their times [s].

    Parameters
    ----------
    code : int
        The kernel's status (0: the chunk ran to its end).
    ran : int
        Steps done.
    decimate : int
        Steps per output row.
    stopped_before_step : bool
        The chunk stopped before the vehicle step of step ``ran`` (a non-finite wheel-rail force):
        no diverged state was stored.
    t0, dt : float
        Time at the chunk's start and the step [s].
    """
    k = ran // decimate
    times = t0 + decimate * (np.arange(k) + 1) * dt
    if code != 0 and not stopped_before_step and ran % decimate:
        k += 1
        times = np.append(times, t0 + ran * dt)
    return k, times
