"""Several receptance points from one factorisation per frequency equal one point at a time."""

import numpy as np

import track
from track import point_receptances, receptance


def test_point_receptances_equal_receptance_one_point_at_a_time():
    model = track.SlabTrack.from_toml("crts2", n_slabs=4)
    s = model.fastener_positions()[model.n_fasteners // 2]
    f = np.array([5.0, 120.0, 900.0])
    calls = []
    both = point_receptances(model, [s, s + 0.5 * model.spacing], f, progress=calls.append)
    assert both.shape == (2, 3) and calls == [1, 1, 1]
    for j, position in enumerate((s, s + 0.5 * model.spacing)):
        np.testing.assert_allclose(both[j], receptance(model, position, f), rtol=1e-13, atol=0)
