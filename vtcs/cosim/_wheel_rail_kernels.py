"""Numba kernels of the wheelset-track contact forces for time stepping (private).

:func:`wheelset_forces` is meant to be called from inside another ``@njit`` time loop. It looks
the rigid contact geometry up in a contact table (:func:`vtcs.contact._geometry_kernels.table_lookup`),
turns the difference between the rigid and the actual wheel height into a penetration per contact
slot and sends every slot through the per-wheel Kik-Piotrowski + strip-wise FASTSIM kernel
(:func:`vtcs.contact._kernels.kp_normal` and :func:`~vtcs.contact._kernels.patch_loads`, the parts of
:func:`~vtcs.contact._kernels.wheel_contact`). Method and sources: ``docs/theory/wheel-rail-time-domain.md``.

``data`` is the tuple built by :meth:`vtcs.cosim.wheel_rail.WheelsetContactModel.new_kernel_data`
(the order of :data:`DATA_FIELDS`): read-only tables and parameters, then scratch arrays.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from vtcs.contact._geometry_kernels import table_lookup
from vtcs.contact._kernels import STATUS_PATCH_AT_GRID_END, STATUS_RATIO_CLAMPED, _interp, kp_normal, patch_loads

__all__ = ["DATA_FIELDS", "DIAG_COLUMNS", "FLAG_BEYOND_PROFILE", "FLAG_INVALID_STATE", "FLAG_LIFT", "FLAG_OFF_TABLE",
           "FLAG_RATIO_CLAMPED", "PARAMS", "add_wheel_loads", "contact_forces", "table_pose", "valid_state",
           "wheelset_forces"]

#: entries of the kernel data tuple, in order
DATA_FIELDS = (
    "y_grid", "yaw_grid", "table", "table_present", "table_scalars", "params", "g_fun", "dg_fun", "kalker_u",
    "kalker_C", "look", "look_present", "look_scalars", "patch_y", "patch_xl", "patch_w", "patch_info", "px",
    "py", "pz", "slip", "out_patch", "out_total", "s", "g", "inv_r", "r_roll", "kin", "zero3", "acc", "patch_work",
)
_ACC = DATA_FIELDS.index("acc")
#: entries of the ``params`` array
PARAMS = ("epsilon", "e_star", "G", "mu", "spin_radius", "n_cells", "bound", "n_s", "n_fields", "g_t0", "g_dt",
          "rail_origin_left", "rail_origin_right", "three_flexibilities")
#: columns of ``out_diag`` (per wheel)
DIAG_COLUMNS = ("Q", "Y", "normal_force", "y_rail", "xi", "eta", "phi", "n_patches", "flags", "penetration")

#: flag bits in ``out_diag[:, 8]``
FLAG_LIFT = 1
FLAG_BEYOND_PROFILE = 2
FLAG_RATIO_CLAMPED = 4
FLAG_INVALID_STATE = 8
#: the relative lateral position or yaw lies beyond the contact table's grid (clamped to it): the
#: flange climbed past the table, or the table is too narrow for the motion (a run stops, derailed)
FLAG_OFF_TABLE = 16

# table columns (vtcs.contact.contact_table.FIELDS)
_C_Y_RAIL = 1
_C_Y_TRACK = 2
_C_GAP = 7


@njit(cache=True)
def _slot_arrays(row, side, nf, n_s, s, g, inv_r, r_roll):
    """Separation function of one table slot on a grid along the contact frame's ``ey``.

    The table's ``s`` runs along the tangent towards the rail's field side; ``ey`` points to the
    track's left, so the right wheel's grid is mirrored (``s -> -s``, order reversed). The
    contact angle is the slot's on the whole grid and the lateral position along the axle is
    ``l0 + s cos(gamma)``: :func:`_wheel` takes both at the patch reference point directly.
    """
    for j in range(n_s):
        src = j if side > 0 else n_s - 1 - j
        rad = row[nf + 2 * n_s + src]
        s[j] = row[nf + src] if side > 0 else -row[nf + src]
        g[j] = row[nf + n_s + src]
        r_roll[j] = rad
        inv_r[j] = 1.0 / rad


@njit(cache=True)
def _slot_kinematics(rel_state, V, r_c, l0, spin_radius, kin):
    """``kin = [V, ydot, zdot, psi, psidot, Omega]`` of :func:`vtcs.contact._kernels.creepages` for a
    contact at rolling radius ``r_c`` and lateral arm ``l0``: the roll rate adds
    ``rolld x (0, l0, -r_c) = (0, rolld r_c, rolld l0)``; the spin is constrained to ``V / spin_radius``."""
    kin[0] = V
    kin[1] = rel_state[4] + rel_state[6] * r_c
    kin[2] = rel_state[5] + rel_state[6] * l0
    kin[3] = rel_state[3]
    kin[4] = rel_state[7]
    kin[5] = V / spin_radius


@njit(cache=True)
def _wheel(data, w, rel_state, V, base_flags, acc, diag_row):
    """All contact slots of wheel ``w`` (0 left, 1 right): loads on the wheelset into ``acc`` (6)."""
    (_, _, _, _, _, params, g_fun, dg_fun, ku, kC, look, look_present, look_scalars, patch_y, patch_xl, patch_w,
     patch_info, px, py, pz, slip, out_patch, out_total, s, g, inv_r, r_roll, kin, zero3, _, work) = data
    side = 1 - 2 * w
    nf = int(params[8])
    n_s = int(params[7])
    z_rigid = look_scalars[0]
    roll_rigid = look_scalars[1]
    y = rel_state[0]
    z = rel_state[1]
    roll = rel_state[2]
    for m in range(6):
        acc[m] = 0.0
    flags = base_flags
    n_total = 0
    n_sum = 0.0
    best = -1.0
    main_y_rail = np.nan
    main_xi = np.nan
    main_eta = np.nan
    main_phi = np.nan
    main_pen = np.nan
    for k in range(look_present.shape[1]):
        if not look_present[w, k]:
            continue
        row = look[w, k]
        gam = row[4]
        l0 = row[_C_Y_TRACK] - y
        # vertical interpenetration at the contact: rigid wheel height minus actual, less the slot's gap
        dv = (z_rigid + roll_rigid * l0) - (z + roll * l0) - row[_C_GAP]
        delta = dv * math.cos(gam)
        if delta <= 0.0:
            continue
        if not row[nf + n_s - 1] > row[nf]:  # empty separation window (contact at a profile end)
            flags |= FLAG_BEYOND_PROFILE
            continue
        _slot_arrays(row, side, nf, n_s, s, g, inv_r, r_roll)
        _slot_kinematics(rel_state, V, row[3], l0, params[4], kin)
        # vtcs.contact._kernels.wheel_contact with the slot's constant contact angle and linear l_c
        n_p, status = kp_normal(s, g, inv_r, delta, params[0], params[1], params[9], params[10], g_fun, dg_fun,
                                patch_y, patch_xl, patch_w, patch_info)
        for m in range(6):
            out_total[m] = 0.0
        c = math.cos(gam)
        for q in range(n_p):
            y_ref = patch_info[q, 2]
            rr, _ = _interp(s, r_roll, y_ref, 0)
            if patch_loads(q, gam, rr, l0 + y_ref * c, side, kin, zero3, zero3, params[2], params[3], int(params[5]),
                           int(params[6]), params[13] != 0.0, ku, kC, patch_y, patch_xl, patch_w, patch_info, px, py,
                           pz, slip, work, out_patch[q], out_total):
                status |= STATUS_RATIO_CLAMPED
        if status & STATUS_PATCH_AT_GRID_END:
            flags |= FLAG_BEYOND_PROFILE
        if status & STATUS_RATIO_CLAMPED:
            flags |= FLAG_RATIO_CLAMPED
        for m in range(6):
            acc[m] += out_total[m]
        for q in range(n_p):
            N = out_patch[q, 0]
            n_sum += N
            if N > best:
                best = N
                main_y_rail = row[_C_Y_RAIL]
                main_xi = out_patch[q, 4]
                main_eta = out_patch[q, 5]
                main_phi = out_patch[q, 6]
                main_pen = out_patch[q, 10]
        n_total += n_p
    if n_total == 0:
        flags |= FLAG_LIFT
    diag_row[0] = acc[2]
    diag_row[1] = -side * acc[1]
    diag_row[2] = n_sum
    diag_row[3] = main_y_rail
    diag_row[4] = main_xi
    diag_row[5] = main_eta
    diag_row[6] = main_phi
    diag_row[7] = n_total
    diag_row[8] = flags
    diag_row[9] = main_pen


@njit(cache=True)
def contact_forces(data, rel_state, V, flags_left, flags_right, out_wheelset, out_rail, out_diag):
    """Forces from the contact state already in the lookup scratch arrays of ``data``.

    Shared by the tabulated path (:func:`wheelset_forces`) and the on-line path (the Python
    wrapper fills the scratch arrays from :meth:`vtcs.contact.geometry.ContactGeometry.solve`).
    Arguments as :func:`wheelset_forces`; ``flags_left/right`` are flag bits set beforehand.
    """
    acc = data[_ACC]
    for m in range(6):
        out_wheelset[m] = 0.0
    for w in range(2):
        _wheel(data, w, rel_state, V, flags_left if w == 0 else flags_right, acc, out_diag[w])
        add_wheel_loads(data[5], w, rel_state, acc, out_wheelset, out_rail)


@njit(cache=True)
def add_wheel_loads(params, w, rel_state, acc, out_wheelset, out_rail):
    """Add the loads ``acc`` (6) of wheel ``w`` on the wheelset to ``out_wheelset`` and write the
    opposite force system on rail ``w`` into ``out_rail[w]``."""
    for m in range(6):
        out_wheelset[m] += acc[m]
    # the rail receives -F; its roll moment about the rail-head origin O = (y_O, 0) of the same
    # force system: M_O = -(M_C + (C - O) x F), C = (0, y, z) the wheelset centre
    y_o = params[11 + w]
    out_rail[w, 0] = -acc[2]
    out_rail[w, 1] = -acc[1]
    out_rail[w, 2] = -(acc[3] + (rel_state[0] - y_o) * acc[2] - rel_state[1] * acc[1])


@njit(cache=True)
def _invalid(out_wheelset, out_rail, out_diag):
    out_wheelset[:] = np.nan
    out_rail[:, :] = np.nan
    out_diag[:, :] = np.nan
    for w in range(2):
        out_diag[w, 8] = FLAG_INVALID_STATE


@njit(cache=True)
def wheelset_forces(data, rel_state, V, out_wheelset, out_rail, out_diag):
    """Wheel-rail forces of one wheelset from its state relative to the track (tabulated path).

    Parameters
    ----------
    data : tuple
        Kernel data (:data:`DATA_FIELDS`), from ``WheelsetContactModel.kernel_data``.
    rel_state : float64[8]
        ``[y, z, roll, yaw, yd, zd, rolld, yawd]`` of the wheelset relative to the track centre
        line (rail displacement and irregularity subtracted): lateral displacement [m], height of
        the wheelset centre above the rail-top plane [m], roll [rad], yaw [rad] and their rates.
    V : float
        Forward speed [m/s] (> 0).
    out_wheelset : float64[6]
        Force (Fx, Fy, Fz) [N] and moment (Mx, My, Mz) [N m] on the wheelset about its centre,
        track axes.
    out_rail : float64[2, 3]
        Left / right rail: vertical force, lateral force [N] (track axes, on the rail) and roll
        moment about the rail-head origin [N m]; equal and opposite to the wheel's.
    out_diag : float64[2, len(DIAG_COLUMNS)]
        Per wheel the :data:`DIAG_COLUMNS`.

    Notes
    -----
    Never raises: a non-finite state or a non-positive speed writes NaN and
    :data:`FLAG_INVALID_STATE`; a lateral displacement or yaw outside the table is clamped to it
    and flagged :data:`FLAG_BEYOND_PROFILE`.
    """
    if not valid_state(rel_state, V):
        _invalid(out_wheelset, out_rail, out_diag)
        return
    y, yaw, flags = table_pose(data[0], data[1], rel_state)
    table_lookup(data[0], data[1], data[2], data[3], data[4], y, yaw, data[10], data[11], data[12])
    contact_forces(data, rel_state, V, flags, flags, out_wheelset, out_rail, out_diag)


@njit(cache=True)
def valid_state(rel_state, V):
    """True when the speed is positive and finite and the relative state finite."""
    ok = V > 0.0 and math.isfinite(V)
    for m in range(8):
        if not math.isfinite(rel_state[m]):
            ok = False
    return ok


@njit(cache=True)
def table_pose(y_grid, yaw_grid, rel_state):
    """``(y, yaw, flags)``: the table query of a relative state, clamped to the grids
    (:data:`FLAG_BEYOND_PROFILE` and :data:`FLAG_OFF_TABLE` when clamped)."""
    flags = 0
    y = rel_state[0]
    if y < y_grid[0] or y > y_grid[-1]:
        y = min(max(y, y_grid[0]), y_grid[-1])
        flags = FLAG_BEYOND_PROFILE | FLAG_OFF_TABLE
    yaw = yaw_grid[0]
    if yaw_grid.shape[0] > 1:
        yaw = rel_state[3]
        if yaw < yaw_grid[0] or yaw > yaw_grid[-1]:
            yaw = min(max(yaw, yaw_grid[0]), yaw_grid[-1])
            flags = FLAG_BEYOND_PROFILE | FLAG_OFF_TABLE
    return y, yaw, flags
