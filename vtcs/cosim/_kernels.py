"""Numba kernels of the vehicle time loop: nonlinear suspension forces, Park's step,
series-damper states (see docs/theory/cosimulation.md)."""

from __future__ import annotations

import numpy as np
from numba import njit

from track._kernels import gather_rail_state, scatter_wheel_loads, structured_residual, zhai_substeps

from ..vehicle._kernels import bump_stop_force, odd_table, odd_table_inverse
from ._route_kernels import route_wheelset_forces
from ._wheel_rail_kernels import wheelset_forces

#: status codes returned by the chunk kernels
OK, NOT_FINITE, TOO_LARGE = 0, 1, 2


@njit(cache=True)
def _row_dot(row, x):
    acc = 0.0
    for j in range(x.shape[0]):
        acc += row[j] * x[j]
    return acc


@njit(cache=True)
def _sub_row(out, row, f):
    for j in range(out.shape[0]):
        out[j] -= row[j] * f


@njit(cache=True)
def suspension_forces(mx_rows, mx_k, mx_xs, mx_ys, mx_np, dp_rows, dp_xs, dp_ys, dp_np,
                      bs_rows, bs_clear, bs_xs, bs_ys, bs_np, x, v, s, out):
    """Generalised forces of the nonlinear elements, added to ``out``."""
    for i in range(mx_rows.shape[0]):
        _sub_row(out, mx_rows[i], mx_k[i] * (_row_dot(mx_rows[i], x) - s[i]))
    for i in range(dp_rows.shape[0]):
        k = dp_np[i]
        _sub_row(out, dp_rows[i], odd_table(_row_dot(dp_rows[i], v), dp_xs[i, :k], dp_ys[i, :k]))
    for i in range(bs_rows.shape[0]):
        k = bs_np[i]
        _sub_row(out, bs_rows[i], bump_stop_force(_row_dot(bs_rows[i], x), bs_clear[i], bs_xs[i, :k], bs_ys[i, :k]))


@njit(cache=True)
def _inverse_slope(force, xs, ys):
    """d(velocity)/d(force) of the odd table at ``force``."""
    a = abs(force)
    n = xs.shape[0]
    for j in range(1, n):
        if a < ys[j]:
            return (xs[j] - xs[j - 1]) / (ys[j] - ys[j - 1])
    return (xs[n - 1] - xs[n - 2]) / (ys[n - 1] - ys[n - 2])


@njit(cache=True)
def damper_states(mx_rows, mx_k, mx_xs, mx_ys, mx_np, x_new, rs, c0, dt, s_guess, out):
    """Implicit backward-difference update of the series-damper elongations.

    Solves ``c0 s - rs = dt g(k (delta - s))`` per damper (``g`` the inverse
    characteristic, ``delta`` the element elongation at ``x_new``) by Newton's method;
    the left side grows with ``s`` and ``g`` is increasing, so the root is unique.
    """
    for i in range(mx_rows.shape[0]):
        k = mx_k[i]
        npt = mx_np[i]
        xs, ys = mx_xs[i, :npt], mx_ys[i, :npt]
        delta = _row_dot(mx_rows[i], x_new)
        s1 = s_guess[i]
        for _ in range(50):
            f = k * (delta - s1)
            h = c0 * s1 - rs[i] - dt * odd_table_inverse(f, xs, ys)
            dh = c0 + dt * k * _inverse_slope(f, xs, ys)
            step = h / dh
            s1 -= step
            if abs(step) <= 1e-15 + 1e-12 * abs(s1):
                break
        out[i] = s1


@njit(cache=True)
def park_history(x_hist, v_hist, n_hist, coefs, rx, rv):
    """History terms ``rx, rv`` of Park's step (or its BDF1/BDF2 start-up); returns the stage."""
    stage = min(n_hist, 3) - 1
    for i in range(rx.shape[0]):
        sx = 0.0
        sv = 0.0
        for j in range(stage + 1):
            sx += coefs[stage, j] * x_hist[j, i]
            sv += coefs[stage, j] * v_hist[j, i]
        rx[i] = sx
        rv[i] = sv
    return stage


@njit(cache=True)
def predict(hist, n_hist, rate0, dt, out):
    """Extrapolate the next value from up to three past ones (second order)."""
    for i in range(out.shape[0]):
        if n_hist >= 3:
            out[i] = 3.0 * hist[0, i] - 3.0 * hist[1, i] + hist[2, i]
        elif n_hist == 2:
            out[i] = 2.0 * hist[0, i] - hist[1, i]
        else:
            out[i] = hist[0, i] + dt * rate0[i]


@njit(cache=True)
def push(hist, value):
    """Shift a (3, n) history down and put ``value`` first."""
    for i in range(hist.shape[1]):
        hist[2, i] = hist[1, i]
        hist[1, i] = hist[0, i]
        hist[0, i] = value[i]


@njit(cache=True)
def state_status(x, limit):
    """OK, NOT_FINITE or TOO_LARGE for a state vector."""
    for i in range(x.shape[0]):
        if not np.isfinite(x[i]):
            return NOT_FINITE
        if abs(x[i]) > limit[i]:
            return TOO_LARGE
    return OK


@njit(cache=True)
def vehicle_step(vd, st, n_hist, dt, f_ext):
    """Advance the vehicle by one Park step with the external forces ``f_ext``.

    ``vd`` = (W(3, n, 3n), c0s(3), coefs(3, 3), mx_rows, mx_k, mx_xs, mx_ys, mx_np,
    dp_rows, dp_xs, dp_ys, dp_np, bs_rows, bs_clear, bs_xs, bs_ys, bs_np), where
    ``W[stage] = S^-1 [I, c0/dt^2 M + C/dt, M/dt]`` with ``S = c0^2/dt^2 M + c0/dt C + K``
    of each start-up stage (:class:`vtcs.cosim.vehicle_integrator.VehicleIntegrator`);
    ``st`` = (x_hist(3, n), v_hist(3, n), s_hist(3, m), a(n), work(4, n), swork(3, m), u(3n)).
    Nonlinear suspension forces are taken at the second-order prediction of the new
    state; the linear part is implicit: ``x_new = W [f, rx, rv]`` (one matrix-vector
    product). Histories are shifted in place.
    """
    (W, c0s, coefs, mx_rows, mx_k, mx_xs, mx_ys, mx_np, dp_rows, dp_xs, dp_ys, dp_np,
     bs_rows, bs_clear, bs_xs, bs_ys, bs_np) = vd
    x_hist, v_hist, s_hist, a, work, swork, u = st
    n = a.shape[0]
    xp, vp, x_new, v_new = work[0], work[1], work[2], work[3]
    f, rx, rv = u[:n], u[n:2 * n], u[2 * n:]
    sp, rs, s_new = swork[0], swork[1], swork[2]
    predict(x_hist, n_hist, v_hist[0], dt, xp)
    predict(v_hist, n_hist, a, dt, vp)
    m = s_hist.shape[1]
    if m:
        predict(s_hist, n_hist, s_hist[0], 0.0, sp)
    for i in range(n):
        f[i] = f_ext[i]
    suspension_forces(mx_rows, mx_k, mx_xs, mx_ys, mx_np, dp_rows, dp_xs, dp_ys, dp_np,
                      bs_rows, bs_clear, bs_xs, bs_ys, bs_np, xp, vp, sp, f)
    stage = park_history(x_hist, v_hist, n_hist, coefs, rx, rv)
    c0 = c0s[stage]
    np.dot(W[stage], u, x_new)
    for i in range(n):
        v_new[i] = (c0 * x_new[i] - rx[i]) / dt
        a[i] = (c0 * v_new[i] - rv[i]) / dt
    if m:
        for i in range(m):
            acc = 0.0
            for j in range(stage + 1):
                acc += coefs[stage, j] * s_hist[j, i]
            rs[i] = acc
        damper_states(mx_rows, mx_k, mx_xs, mx_ys, mx_np, x_new, rs, c0, dt, sp, s_new)
        push(s_hist, s_new)
    push(x_hist, x_new)
    push(v_hist, v_new)


@njit(cache=True)
def rigid_track_chunk(vd, st, n_hist, dt, n_steps, decimate, limit, out_x, out_v, out_a, out_s):
    """``n_steps`` vehicle steps with no external force (rigid track, linear contact in
    ``C`` and ``K``); every ``decimate``-th state goes to the outputs, and a diverged one to the
    row after the last (outputs need ``ceil(n_steps / decimate)`` rows). Returns
    ``(status, steps done, history length)``."""
    x_hist, v_hist, s_hist, a = st[0], st[1], st[2], st[3]
    f0 = np.zeros(x_hist.shape[1])
    row = 0
    for i in range(n_steps):
        vehicle_step(vd, st, n_hist, dt, f0)
        n_hist = min(n_hist + 1, 3)
        status = state_status(x_hist[0], limit)
        if status != OK or (i + 1) % decimate == 0:   # a diverged state is stored too (next row)
            out_x[row] = x_hist[0]
            out_v[row] = v_hist[0]
            out_a[row] = a
            out_s[row] = s_hist[0]
            row += 1
        if status != OK:
            return status, i + 1, n_hist
    return OK, n_steps, n_hist


@njit(cache=True)
def _interp_irregularity(irr, s0, ds, s, out):
    """Irregularity rows (z_left, z_right, y_left, y_right) [m] and their s-derivatives at ``s``."""
    n = irr.shape[1]
    u = (s - s0) / ds
    i = int(np.floor(u))
    if i < 0:
        i, t = 0, 0.0
    elif i > n - 2:
        i, t = n - 2, 1.0
    else:
        t = u - i
    for r in range(4):
        out[r] = (1.0 - t) * irr[r, i] + t * irr[r, i + 1]
        out[4 + r] = (irr[r, i + 1] - irr[r, i]) / ds


@njit(cache=True)
def relative_state(dofs, z_ref, half_track, x, v, resp_left, resp_right, s, irr_data, V, q6, qd6, irv, rel):
    """State ``rel = [y, z, roll, yaw, yd, zd, rolld, yawd]`` of one wheelset relative to the track
    (:func:`vtcs.cosim.wheel_rail.wheelset_forces`) from the vehicle state ``x, v``, the rail
    response under its wheels (track frame: w down, v right, roll) and the irregularity at
    route position ``s``; ``q6, qd6, irv`` are scratch (6, 6, 8)."""
    irr, irr_s0, irr_ds = irr_data
    for j in range(6):
        k = dofs[j]
        q6[j] = x[k] if k >= 0 else 0.0
        qd6[j] = v[k] if k >= 0 else 0.0
    _interp_irregularity(irr, irr_s0, irr_ds, s, irv)
    # rail tops (up) and lateral positions (left) in the vehicle frame; the track's
    # frame has y to the right and z down (track.model)
    zl, zr = -resp_left[0] + irv[0], -resp_right[0] + irv[1]
    yl, yr = -resp_left[1] + irv[2], -resp_right[1] + irv[3]
    zld, zrd = V * irv[4], V * irv[5]
    yld, yrd = V * irv[6], V * irv[7]
    rel[0] = q6[1] - 0.5 * (yl + yr)
    rel[1] = z_ref + q6[2] - 0.5 * (zl + zr)
    rel[2] = q6[3] - (zl - zr) / (2.0 * half_track)
    rel[3] = q6[5] - 0.5 * (irv[6] + irv[7])
    rel[4] = qd6[1] - 0.5 * (yld + yrd)
    rel[5] = qd6[2] - 0.5 * (zld + zrd)
    rel[6] = qd6[3] - (zld - zrd) / (2.0 * half_track)
    rel[7] = qd6[5]


@njit(cache=True)
def wheel_rail_loads(dofs, z_ref, half_track, x, v, resp, s_w, irr_data, V, cd, route, diag_index,
                     f_ext, fz, fy, mx, k_n, diag_all):
    """Wheel-rail forces of every wheelset from the vehicle state ``x, v`` and the rail
    response ``resp`` (track frame: w down, v right, roll) under each wheel at route
    positions ``s_w``: adds the wheelset loads to ``f_ext``, writes the rail loads
    ``fz`` (down), ``fy`` (right), ``mx`` and the contacts' tangent normal stiffness ``k_n``
    per wheel, and the diagnostics. Returns -1, or the index of a wheelset whose forces are
    not finite.

    The wheelset state relative to the track subtracts the rail heads' position (track
    displacement plus irregularity); rates include the irregularity passing under the wheel
    (``V d/ds``) but not the rails' own velocities (explicit creep damping on the light rail
    nodes would be unstable at the co-simulation step; docs/theory/cosimulation.md).
    """
    i_q, i_pen = diag_index[0], diag_index[1]
    q6 = np.zeros(6)
    qd6 = np.zeros(6)
    rel = np.empty(8)
    out_ws = np.empty(6)
    orail = np.empty((2, 3))
    irv = np.empty(8)
    for i in range(dofs.shape[0]):
        relative_state(dofs[i], z_ref[i], half_track, x, v, resp[2 * i], resp[2 * i + 1], s_w[2 * i], irr_data, V,
                       q6, qd6, irv, rel)
        if route[0].shape[0] > 0:
            route_wheelset_forces(cd, route, s_w[2 * i], s_w[2 * i + 1], rel, V, out_ws, orail, diag_all[i])
        else:
            wheelset_forces(cd, rel, V, out_ws, orail, diag_all[i])
        if not np.isfinite(out_ws[2]):
            return i
        for j in range(6):
            k = dofs[i, j]
            if k >= 0 and j != 4:
                f_ext[k] += out_ws[j]
        for w in range(2):
            fz[2 * i + w] = -orail[w, 0]
            fy[2 * i + w] = -orail[w, 1]
            mx[2 * i + w] = orail[w, 2]
            pen = diag_all[i, w, i_pen]
            k_n[2 * i + w] = 1.5 * diag_all[i, w, i_q] / pen if pen > 0.0 else 0.0
    return -1


@njit(cache=True)
def cosim_chunk(vd, st, n_hist, dt, n_steps, decimate, limit, f_static, ws, cd, route, V, track, irr_data,
                diag_index, out_x, out_v, out_a, out_diag, out_rail):
    """``n_steps`` co-simulation steps: wheel-rail contact, vehicle (Park), track (Zhai).

    Exchange of rail displacement and wheel-rail force every step (paper 002, sec. 3.3),
    by prediction: the wheel-rail forces of ``t_n+1`` come from the vehicle state and the
    rail state predicted at ``t_n+1`` (second order); the vehicle (Park) and the track
    (Zhai, whose new accelerations need the new loads) then advance with them.

    ``ws`` = (dofs(nw, 6) int, x_offset(nw), z_ref(nw), half_track, s_route, origin): the
    vehicle centre is at route position ``s_route + V * step * dt``, the track window starts
    at route position ``origin``;
    ``cd`` = contact kernel data (:func:`vtcs.cosim.wheel_rail.wheelset_forces`); ``route`` = route
    kernel data (:mod:`vtcs.cosim.route_contact`; no stations on plain line);
    ``track`` = (n_sub, h, psi, phi, op, minv, f, xv, a, a_prev, geom, started(1,) bool);
    ``irr_data`` = (irr(4, N), s0, ds); ``diag_index`` = columns of Q and penetration in the
    contact diagnostics. Every ``decimate``-th state goes to the outputs, and a diverged one to the
    row after the last (outputs need ``ceil(n_steps / decimate)`` rows; :func:`.chunk_rows.stored_rows`).
    Returns ``(status, steps done, history length, index of the failing wheelset or -1)``.
    """
    dofs, x_off, z_ref, half_track, s_route, origin = ws
    n_sub, h, psi, phi, op, minv, f_tr, xv, a_tr, a_prev_tr, geom, started = track
    x_hist, v_hist, a = st[0], st[1], st[3]
    n = x_hist.shape[1]
    nw = dofs.shape[0]
    n_track = minv.shape[0]
    rails = np.empty(2 * nw, dtype=np.int64)
    for i in range(nw):
        rails[2 * i] = 0
        rails[2 * i + 1] = 1
    s_w = np.empty(2 * nw)
    s_loc = np.empty(2 * nw)
    resp = np.empty((2 * nw, 3))
    fz, fy, mx = np.empty(2 * nw), np.empty(2 * nw), np.empty(2 * nw)
    fz_sub, k_n, w0 = np.empty(2 * nw), np.zeros(2 * nw), np.empty(2 * nw)
    g = np.empty((4, 2 * nw, 3))
    g_x, g_v, g_a, g_ap = g[0], g[1], g[2], g[3]
    f_ext = np.empty(n)
    xp_c, vp_c = np.empty(n), np.empty(n)
    diag_all = np.empty((nw, 2, out_diag.shape[3]))
    row = 0
    for step in range(n_steps):
        # positions and rail state predicted at t_n+1 by Zhai's displacement formula over dt (exact
        # for one sub-step)
        for i in range(nw):
            s_w[2 * i] = s_route + V * (step + 1) * dt + x_off[i]
            s_w[2 * i + 1] = s_w[2 * i]
            s_loc[2 * i] = s_w[2 * i] - origin
            s_loc[2 * i + 1] = s_loc[2 * i]
        p_ = psi if started[0] else 0.0
        gather_rail_state(geom, rails, s_loc, xv[:n_track], xv[n_track:], a_tr, a_prev_tr if started[0] else a_tr, g)
        for j in range(2 * nw):
            for c in range(3):
                resp[j, c] = g_x[j, c] + dt * g_v[j, c] + ((0.5 + p_) * g_a[j, c] - p_ * g_ap[j, c]) * dt * dt
        # vehicle state predicted at t_n+1 by its Taylor series (not the three-point
        # extrapolation of vehicle_step, which amplifies the kHz wheel-rail content)
        for i in range(n):
            xp_c[i] = x_hist[0, i] + dt * v_hist[0, i] + 0.5 * dt * dt * a[i]
            vp_c[i] = v_hist[0, i] + dt * a[i]
        f_ext[:] = f_static
        bad = wheel_rail_loads(dofs, z_ref, half_track, xp_c, vp_c, resp, s_w, irr_data, V, cd, route, diag_index,
                               f_ext, fz, fy, mx, k_n, diag_all)
        if bad >= 0:
            return NOT_FINITE, step, n_hist, bad
        if (step + 1) % decimate == 0:
            for i in range(nw):
                out_diag[row, i] = diag_all[i]
                out_rail[row, i, 0] = resp[2 * i]
                out_rail[row, i, 1] = resp[2 * i + 1]
        # track: Zhai sub-steps with the loads of t_n+1; lateral loads held, the vertical load
        # follows the rail's motion within the step with the contact's tangent stiffness
        # 1.5 Q / delta (Hertz) about the predicted end-of-step displacement, evaluated at the
        # displacement each sub-step reaches (Zhai's acceleration uses the load there)
        for j in range(2 * nw):
            w0[j] = resp[j, 0]
        for sub in range(n_sub):
            p_ = psi if started[0] else 0.0
            if sub > 0:    # at sub-step 0 the track is where g was gathered for the prediction
                gather_rail_state(geom, rails, s_loc, xv[:n_track], xv[n_track:], a_tr,
                                  a_prev_tr if started[0] else a_tr, g)
            for j in range(2 * nw):
                # with one sub-step (h = dt) this is the prediction w0 itself, to the last bit
                w_next = g_x[j, 0] + g_v[j, 0] * h + ((0.5 + p_) * g_a[j, 0] - p_ * g_ap[j, 0]) * h * h
                fz_sub[j] = max(0.0, fz[j] - k_n[j] * (w_next - w0[j]))
            f_tr[:] = 0.0
            scatter_wheel_loads(geom, rails, s_loc, fz_sub, fy, mx, f_tr)
            if not started[0]:
                structured_residual(op, minv, f_tr, xv, a_tr)
            started[0] = zhai_substeps(1, h, psi, phi, started[0], op, minv, f_tr, xv, a_tr, a_prev_tr)
        vehicle_step(vd, st, n_hist, dt, f_ext)
        n_hist = min(n_hist + 1, 3)
        status = state_status(x_hist[0], limit)
        if status != OK or (step + 1) % decimate == 0:
            # the state of a divergence is stored too, in the next row (off the decimation grid):
            # the last row of the result is the last state computed
            out_x[row] = x_hist[0]
            out_v[row] = v_hist[0]
            out_a[row] = a
            if (step + 1) % decimate != 0:
                for i in range(nw):
                    out_diag[row, i] = diag_all[i]
                    out_rail[row, i, 0] = resp[2 * i]
                    out_rail[row, i, 1] = resp[2 * i + 1]
            row += 1
        if status != OK:
            return status, step + 1, n_hist, -1
    return OK, n_steps, n_hist, -1
