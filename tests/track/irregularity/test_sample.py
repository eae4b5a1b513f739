"""Irregularity samples: Welch PSD vs spectrum inside the band, seeds, rails, CSV/HDF5 round trips."""

import numpy as np
import pytest
import scipy.signal as ss

from track import irregularity as ir


def band_ratios(sample, spec, component, n_bins=6):
    dx = sample.metadata["dx_m"]
    f, p = ss.welch(sample.components[component], fs=1 / dx, nperseg=8192)
    lam_min, lam_max = sample.metadata["band_m"]
    inside = (f > 2 / lam_max) & (f < 0.7 / lam_min)  # away from the band edges (Welch leakage)
    edges = np.geomspace(f[inside][0], f[inside][-1], n_bins + 1)
    return np.array([p[(f >= a) & (f < b)].mean() / spec.psd(component, f[(f >= a) & (f < b)]).mean()
                     for a, b in zip(edges[:-1], edges[1:])])


@pytest.mark.parametrize("name", ["china-ballastless", "german-high", "fra-5"])
@pytest.mark.parametrize("method", ["ifft", pytest.param("trig", marks=pytest.mark.slow)])
def test_welch_psd_matches_spectrum_inside_band(name, method):
    spec = ir.spectrum(name)
    length = 12000.0 if method == "ifft" else 6000.0  # the direct series costs O(N n_frequencies)
    sample = ir.generate(spec, length, seed=11, method=method, n_frequencies=1500)
    for component in spec.components:
        # random-phase samples: Welch estimate within 10 % in log bins (Hann leakage at steep slopes)
        np.testing.assert_allclose(band_ratios(sample, spec, component), 1.0, atol=0.10)


def test_band_limits_the_content():
    spec = ir.spectrum("china-ballastless")
    sample = ir.generate(spec, 8000.0, seed=2, band=(5.0, 50.0))
    f = np.fft.rfftfreq(len(sample.s), 0.25)
    amp = np.abs(np.fft.rfft(sample.components["vertical"]))
    assert amp[(f < 1 / 50.0 * 0.99) | (f > 1 / 5.0 * 1.01)].max() < 1e-9 * amp.max()


def test_seed_reproduces_and_differs():
    spec = ir.spectrum("german-low")
    a, b = ir.generate(spec, 1000.0, seed=5), ir.generate(spec, 1000.0, seed=5)
    c = ir.generate(spec, 1000.0, seed=6)
    for n in spec.components:
        np.testing.assert_array_equal(a.components[n], b.components[n])
        assert not np.allclose(a.components[n], c.components[n])
    assert ir.generate(spec, 100.0).metadata["seed"] > 0  # a drawn seed is recorded


def test_rails_from_components():
    sample = ir.generate(ir.spectrum("china-ballastless"), 500.0, seed=1)
    c = sample.components
    # z down, y right: a higher left rail has smaller z, a wider gauge moves the left rail to -y
    np.testing.assert_allclose(sample.right_vertical - sample.left_vertical, c["cross_level"])
    np.testing.assert_allclose(sample.right_lateral - sample.left_lateral, c["gauge"])
    np.testing.assert_allclose(0.5 * (sample.left_vertical + sample.right_vertical), c["vertical"])
    rails = sample.rails([10.0, 10.125])
    np.testing.assert_allclose(rails[0, 0], sample.left_vertical[40])
    with pytest.raises(ValueError, match="outside the sample"):
        sample.rails([600.0])


def test_fra_has_no_gauge_and_rails_use_zero():
    sample = ir.generate(ir.spectrum("fra-4"), 500.0, seed=1)
    assert "gauge" not in sample.components
    np.testing.assert_array_equal(sample.left_lateral, sample.right_lateral)


def test_csv_round_trip_and_measured_import(tmp_path):
    sample = ir.generate(ir.spectrum("china-ballastless"), 200.0, seed=4)
    path = tmp_path / "irr.csv"
    sample.to_csv(path)
    back = ir.read_csv(path)
    np.testing.assert_allclose(back.s, sample.s)
    for n, v in sample.components.items():
        np.testing.assert_allclose(back.components[n], v, rtol=1e-8, atol=1e-12)
    measured = tmp_path / "measured.csv"
    measured.write_text("s [m],vertical [m]\n0,0.001\n1,0.002\n2.5,0.0\n")
    m = ir.read_csv(measured)
    np.testing.assert_allclose(m.rails([1.0])[0], 0.002)
    bad = tmp_path / "bad.csv"
    bad.write_text("s [m],vertical\n0,1\n1,2\n")
    with pytest.raises(ValueError, match="unit in brackets"):
        ir.read_csv(bad)


def test_hdf5_round_trip_is_atomic(tmp_path):
    sample = ir.generate(ir.spectrum("german-high"), 300.0, seed=9)
    path = tmp_path / "irr.h5"
    sample.to_hdf5(path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["irr.h5"]  # no temporary left behind
    back = ir.IrregularitySample.from_hdf5(path)
    assert back.metadata["seed"] == 9 and back.metadata["spectrum"] == "german-high"
    np.testing.assert_array_equal(back.components["gauge"], sample.components["gauge"])


def test_drawn_128_bit_seed_round_trips_through_hdf5(tmp_path):
    # seed=None draws a 128-bit entropy, which HDF5 has no integer type for (issue 16: the README's
    # `vtcs track irregularity` failed on it); it is stored as digits and read back as the same int
    sample = ir.generate("china-ballastless", 100.0)
    assert sample.metadata["seed"] > 2**64
    sample.to_hdf5(tmp_path / "irr.h5")
    back = ir.IrregularitySample.from_hdf5(tmp_path / "irr.h5")
    assert back.metadata["seed"] == sample.metadata["seed"]
    again = ir.generate("china-ballastless", 100.0, seed=back.metadata["seed"])
    np.testing.assert_array_equal(again.components["vertical"], sample.components["vertical"])


@pytest.mark.parametrize("text, match", [("", "empty file"), ("s [m],vertical [mm]\n", "0 rows"),
                                         ("s [m],vertical [mm]\n0,1\n1,x\n", "comma-separated numbers"),
                                         ("s [m],vertical [mm]\n0,1\n1,nan\n", "row 2 holds a non-finite"),
                                         ("s [m],vertical [mm]\n0,1\n1\n", "comma-separated numbers")])
def test_broken_csv_is_refused_with_the_file_named(tmp_path, text, match):
    bad = tmp_path / "irr.csv"
    bad.write_text(text)
    with pytest.raises(ValueError, match=match) as err:
        ir.read_csv(bad)
    assert str(bad) in str(err.value)


def test_bad_requests_are_named():
    spec = ir.spectrum("china-ballastless")
    with pytest.raises(ValueError, match="band"):
        ir.generate(spec, 100.0, dx=2.0)
    with pytest.raises(ValueError, match="method"):
        ir.generate(spec, 100.0, method="fft")


def test_name_and_item_access():
    sample = ir.generate("china-ballastless", 100.0, seed=3)
    np.testing.assert_array_equal(sample["vertical"], sample.components["vertical"])
    np.testing.assert_array_equal(sample["right_lateral"], sample.right_lateral)
    with pytest.raises(ValueError, match="did you mean 'alignment'"):
        sample["alignmnt"]
