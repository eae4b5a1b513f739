"""The metrics registry against signals with known answers (a synthetic result, no simulation)."""

import numpy as np
import pytest

from vtcs.cases import MetricSpec, RunSpec
from vtcs.cosim.result import SimulationResult
from vtcs.errors import CaseError
from vtcs.study.metrics import METRICS, evaluate_metrics, register_metric

FS = 1000.0
T = np.arange(0, 20.0, 1 / FS)


class _Case:
    """The two keys a metric reads of a case: settle 50 m at 180 km/h is the first 1 s."""

    run = RunSpec(speed_kmh=180.0, distance_m=1000.0, settle_m=50.0)


def _result(**channels) -> SimulationResult:
    return SimulationResult(T, {k.replace("__", "/"): v for k, v in channels.items()},
                            {k.replace("__", "/"): "m/s^2" for k in channels})


def _metric(result, **spec):
    values, problems = evaluate_metrics(result, _Case(), [MetricSpec(name="m", **spec)])
    assert not problems, problems
    return values["m"]


def test_rms_peak_and_band_of_sines():
    a = 2.0 * np.sin(2 * np.pi * 2.0 * T) + 0.5 * np.sin(2 * np.pi * 30.0 * T)
    r = _result(car__p__acc_y=a, car__p__acc_z=2.0 * np.sin(2 * np.pi * 2.0 * T) - 0.5)
    # RMS of a sum of sines: sqrt(sum A_i^2 / 2) (exact for whole periods: 19 s after settling)
    assert _metric(r, kind="rms", channel="car/p/acc_y") == pytest.approx(np.sqrt((4 + 0.25) / 2), rel=1e-9)
    # 4th-order Butterworth 20-40 Hz, zero phase: 30 Hz passes within 1 % (|H|^2 at mid-band)
    assert _metric(r, kind="rms", channel="car/p/acc_y", band_hz=[20.0, 40.0]) == pytest.approx(0.5 / np.sqrt(2),
                                                                                              rel=0.01)
    assert _metric(r, kind="max_abs", channel="car/p/acc_z") == pytest.approx(2.5, rel=1e-12)   # at sin = -1
    # PSD peak: within the Welch resolution (10 s segments: 0.1 Hz), parabolic refinement
    assert _metric(r, kind="psd_peak", channel="car/p/acc_y", band_hz=[0.5, 10.0]) == pytest.approx(2.0, abs=0.05)
    assert _metric(r, kind="psd_peak", channel="car/p/acc_y", band_hz=[10.0, 40.0]) == pytest.approx(30.0, abs=0.05)
    # paper 001 eq. 5: f*PSD share within 2 +- 0.5 Hz = 2 * 4 / (2 * 4 + 30 * 0.25) of the energy
    rate = _metric(r, kind="energy_concentration", channel="car/p/acc_y", band_hz=[0.5, 10.0])
    assert rate == pytest.approx(8.0 / (8.0 + 7.5), rel=0.02)


def test_a_pattern_takes_the_worst_channel_and_nan_samples_are_left_out_of_max():
    y_q = {f"w{i}__left__Y_Q": np.full(T.size, 0.1 * i) for i in range(1, 5)}
    y_q["w2__left__Y_Q"][5000] = np.nan      # a lifted wheel: Y/Q undefined there
    r = _result(**y_q)
    assert _metric(r, kind="max_abs", channel="w*/left/Y_Q") == pytest.approx(0.4)
    with pytest.raises(CaseError, match=r"no channel of the result matches.*did you mean"):
        METRICS["rms"].fn(r, _Case(), MetricSpec("m", "rms", "w*/rigth/Y_Q"))


def test_hunting_criterion_and_sperling_windows():
    r = _result(bogie__cg__acc_y=10.0 * np.sin(2 * np.pi * 6.0 * T), car__p__acc_y=0.3 * np.sin(2 * np.pi * T))
    # 10 m/s^2 at 6 Hz exceeds the 8 m/s^2 limit in every cycle (0.5-10 Hz band passes 6 Hz)
    assert _metric(r, kind="hunting", channel="bogie/cg/acc_y") == 1.0
    assert _metric(r, kind="hunting", channel="bogie/cg/acc_y", options={"limit": 12.0}) == 0.0
    w_max = _metric(r, kind="sperling", channel="car/p/acc_y", options={"direction": "lateral"})
    w_mean = _metric(r, kind="sperling", channel="car/p/acc_y", options={"direction": "lateral", "statistic": "mean"})
    assert w_max >= w_mean > 0


def test_a_metric_the_record_cannot_give_is_nan_with_its_reason():
    r = _result(car__p__acc_y=np.sin(T))
    short = SimulationResult(T[:3000], {"car/p/acc_y": np.sin(T[:3000])}, {"car/p/acc_y": "m/s^2"})
    values, problems = evaluate_metrics(short, _Case(), [MetricSpec("w", "sperling", "car/p/acc_y"),
                                                         MetricSpec("a", "rms", "car/p/acc_y")])
    assert np.isnan(values["w"]) and values["a"] > 0
    assert problems == ["w not computed: car/p/acc_y: 2 s is shorter than one Sperling window of 5 s"]
    assert _metric(r, kind="rms", channel="car/p/acc_y") > 0


def test_a_users_metric_is_one_function_and_one_registration():
    @register_metric("crest_factor", "1", "peak over RMS", band="none")
    def crest(result, case, spec):
        x = np.asarray(result[spec.channel])
        return float(np.max(np.abs(x)) / np.sqrt(np.mean(x * x)))

    try:
        r = _result(car__p__acc_y=np.sin(2 * np.pi * T))
        assert _metric(r, kind="crest_factor", channel="car/p/acc_y") == pytest.approx(np.sqrt(2), rel=1e-6)
        with pytest.raises(CaseError, match="takes no band"):
            METRICS["crest_factor"].check(MetricSpec("c", "crest_factor", "x", band_hz=[1.0, 2.0]), "m")
    finally:
        METRICS.pop("crest_factor")


def test_peaks_are_reported_to_the_resolution():
    """A 2.06 Hz sine over 19 s with 10 s Welch segments: resolution 0.1 Hz, main frequency 2.1 Hz
    (the interpolated peak rounded to a multiple of the resolution; issue 16: not 2.0593 Hz)."""
    from vtcs.signals import welch_psd

    s = welch_psd(np.sin(2 * np.pi * 2.06 * T), FS, segment_s=10.0)
    assert s.resolution == pytest.approx(0.1)
    assert s.main_frequency((0.5, 10.0)) == 2.1 and abs(s.peak((0.5, 10.0))[0] - 2.06) < 0.05
    short = welch_psd(np.sin(2 * np.pi * 2.06 * T[:2000]), FS, segment_s=1.6)
    assert short.main_frequency((0.5, 10.0)) == 1.9     # 3 x 0.625 Hz, with the one decimal 0.625 Hz allows
