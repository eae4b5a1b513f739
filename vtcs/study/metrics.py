"""Metrics of time-domain results, as a registry: what a study keeps of each co-simulation.

Contract: a metric is a function ``fn(result, case, spec) -> float | str`` of a
:class:`~vtcs.cosim.result.SimulationResult`, the resolved case it ran and its
:class:`~vtcs.cases.MetricSpec`, registered with :func:`register_metric` (name, unit,
description, whether it reads a channel and which ``options`` it takes). Samples before
``run.settle_m`` are left out. ``channel`` may be a pattern (:mod:`fnmatch`: ``"w*/*/Y_Q"``): the
metric is taken over every matching channel and the largest kept (Q/Y, unloading, axle force of
the worst wheel). A user's own metric is one function and one ``@register_metric`` in Python.

Shipped: ``rms``, ``max_abs`` (both with an optional band-pass ``band_hz``), ``psd_peak`` (PSD main
frequency in ``band_hz``), ``energy_concentration`` (paper 001 eq. 5), ``sperling`` (GB/T 5599,
worst or mean 5 s window), ``en12299_nmv`` (EN 12299 mean comfort of a point),
``hunting`` (bogie-frame criterion, 1 if triggered), ``least_damping_ratio`` and
``least_damped_mode`` (the linear analysis of the case's vehicle at the run speed).
"""

from __future__ import annotations

import fnmatch
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import CaseError

__all__ = ["METRICS", "Metric", "evaluate_metrics", "register_metric"]


@dataclass(frozen=True)
class Metric:
    """A registered metric: its function, unit (``"channel"``: the channel's), description, and the
    ``options`` it accepts."""

    name: str
    fn: Callable
    unit: str
    description: str
    channel: bool = True
    band: str = "optional"          # "optional", "required" or "none"
    options: tuple[str, ...] = ()

    def check(self, spec, where: str) -> None:
        """Refuse a ``[[study.metrics]]`` entry this metric cannot evaluate."""
        from track.parameters import did_you_mean

        if self.channel and not spec.channel:
            raise CaseError(f"{where}.channel: metric {self.name!r} needs a channel (e.g. 'carbody/floor_mid/acc_y')")
        if not self.channel and spec.channel:
            raise CaseError(f"{where}.channel = {spec.channel!r}: metric {self.name!r} reads no channel")
        if self.band == "required" and spec.band_hz is None:
            raise CaseError(f"{where}.band_hz: metric {self.name!r} needs a band [low, high] in Hz")
        if self.band == "none" and spec.band_hz is not None:
            raise CaseError(f"{where}.band_hz: metric {self.name!r} takes no band")
        if spec.band_hz is not None and (len(spec.band_hz) != 2 or not 0 <= spec.band_hz[0] < spec.band_hz[1]):
            raise CaseError(f"{where}.band_hz = {spec.band_hz}: expected [low, high] Hz with 0 <= low < high")
        for key in spec.options:
            if key not in self.options:
                raise CaseError(f"{where}.options: unknown option {key!r} of metric {self.name!r}; it takes "
                                f"{', '.join(self.options) or 'none'}" + did_you_mean(key, self.options))


METRICS: dict[str, Metric] = {}


def register_metric(name: str, unit: str, description: str, channel: bool = True, band: str = "optional",
                    options: tuple[str, ...] = ()) -> Callable:
    """Decorator adding ``fn(result, case, spec)`` to :data:`METRICS` under ``name``."""
    def deco(fn: Callable) -> Callable:
        METRICS[name] = Metric(name, fn, unit, description, channel, band, options)
        return fn
    return deco


def _settled(result, case) -> np.ndarray:
    """Samples after the settling distance."""
    return result.time >= case.run.settle_m / (case.run.speed_kmh / 3.6)


def _channels(result, pattern: str) -> list[str]:
    names = [n for n in result.channels if fnmatch.fnmatchcase(n, pattern)]
    if not names:
        from track.parameters import did_you_mean

        raise CaseError(f"metric channel {pattern!r}: no channel of the result matches"
                        + did_you_mean(pattern, list(result.channels)))
    return names


def _signals(result, case, spec):
    """``(signals, fs)``: each matching channel after settling, band-passed to ``spec.band_hz``."""
    from ..signals import bandpass, highpass, lowpass

    keep = _settled(result, case)
    fs = result.sampling_rate
    out = []
    for name in _channels(result, spec.channel):
        x = np.asarray(result[name])[keep]
        if spec.band_hz is not None:
            lo, hi = spec.band_hz
            nyq = 0.5 * fs
            x = (bandpass(x, fs, (lo, hi), name=name) if lo > 0 and hi < nyq else
                 highpass(x, fs, lo, name=name) if lo > 0 else lowpass(x, fs, hi, name=name) if hi < nyq else x)
        out.append(x)
    return out, fs


@register_metric("rms", "channel", "root mean square (band-passed to band_hz if given)")
def _rms(result, case, spec) -> float:
    signals, _ = _signals(result, case, spec)
    return max(float(np.sqrt(np.mean(x * x))) for x in signals)


@register_metric("max_abs", "channel", "largest absolute value (band-passed to band_hz if given); samples where "
                 "the channel is undefined (NaN: Y/Q of a lifted wheel) are left out")
def _max_abs(result, case, spec) -> float:
    signals, _ = _signals(result, case, spec)
    defined = [x[np.isfinite(x)] for x in signals]
    if not any(x.size for x in defined):
        raise CaseError(f"{spec.channel}: no defined sample after settling")
    return max(float(np.max(np.abs(x))) for x in defined if x.size)


def _spectrum(result, case, spec, name: str):
    from ..signals import welch_psd

    keep = _settled(result, case)
    fs = result.sampling_rate
    x = np.asarray(result[name])[keep]
    seg = float(spec.options.get("segment_s", min(10.0, 0.5 * x.size / fs)))
    return welch_psd(x, fs, segment_s=seg, name=name)


@register_metric("psd_peak", "Hz", "main frequency: the PSD peak inside band_hz to the Welch resolution (segment_s "
                 "option, default min(10 s, half the record))", band="required", options=("segment_s",))
def _psd_peak(result, case, spec) -> float:
    name = _channels(result, spec.channel)[0]
    return _spectrum(result, case, spec, name).main_frequency(tuple(spec.band_hz))


@register_metric("energy_concentration", "1", "paper 001 eq. 5: share of f*PSD within the main frequency "
                 "+- half_width (default 0.5 Hz); the main frequency is the PSD peak in band_hz",
                 band="required", options=("segment_s", "half_width"))
def _energy_concentration(result, case, spec) -> float:
    from ..signals import energy_concentration_rate

    name = _channels(result, spec.channel)[0]
    s = _spectrum(result, case, spec, name)
    f0 = s.peak(tuple(spec.band_hz))[0]
    return energy_concentration_rate(s, f0, float(spec.options.get("half_width", 0.5))).rate


@register_metric("sperling", "1", "Sperling index (GB/T 5599) of a floor acceleration: the worst 5 s window "
                 "(statistic = 'max') or their mean ('mean'); direction 'lateral' or 'vertical'",
                 band="none", options=("direction", "statistic", "window_s"))
def _sperling(result, case, spec) -> float:
    from ..comfort.sperling import sperling_index

    keep = _settled(result, case)
    direction = spec.options.get("direction", "vertical" if spec.channel.endswith("_z") else "lateral")
    statistic = spec.options.get("statistic", "max")
    if statistic not in ("max", "mean"):
        raise CaseError(f"metric {spec.name!r}: options.statistic = {statistic!r}: expected 'max' or 'mean'")
    r = sperling_index(np.asarray(result[_channels(result, spec.channel)[0]])[keep], result.sampling_rate,
                       direction, window_s=float(spec.options.get("window_s", 5.0)), name=spec.channel)
    return float(r.index if statistic == "max" else np.mean(r.per_window))


@register_metric("en12299_nmv", "1", "EN 12299 simplified mean comfort N_MV of a point: channel names the "
                 "point (e.g. 'carbody/floor_mid'), its acc_x, acc_y, acc_z are used", band="none")
def _nmv(result, case, spec) -> float:
    from ..comfort.en12299 import mean_comfort

    keep = _settled(result, case)
    acc = {d: np.asarray(result[f"{spec.channel}/acc_{d}"])[keep] for d in "xyz"
           if f"{spec.channel}/acc_{d}" in result.channels}
    return mean_comfort(acc, result.sampling_rate).n_mv


@register_metric("hunting", "1", "bogie-frame lateral acceleration hunting criterion: 1 if n_cycles "
                 "consecutive cycles reach limit (m/s^2) in the 0.5-10 Hz band, else 0",
                 band="none", options=("limit", "n_cycles"))
def _hunting(result, case, spec) -> float:
    from ..comfort.hunting import hunting_criterion

    keep = _settled(result, case)
    hits = [hunting_criterion(np.asarray(result[n])[keep], result.sampling_rate,
                              limit=float(spec.options.get("limit", 8.0)),
                              n_cycles=int(spec.options.get("n_cycles", 6))).triggered
            for n in _channels(result, spec.channel)]
    return float(any(hits))


def _least_damped(case):
    from ..stability import growth_rate
    from ..stability.mode_labels import label_mode

    vehicle = case.build_vehicle()
    re, lam, shape = growth_rate(vehicle, case.run.speed_kmh / 3.6)
    return -re / abs(lam), label_mode(vehicle, lam, shape)


@register_metric("least_damping_ratio", "1", "damping ratio of the least damped mode of the linear model of the "
                 "case's vehicle at the run speed", channel=False, band="none")
def _least_damping_ratio(result, case, spec) -> float:
    return float(_least_damped(case)[0])


@register_metric("least_damped_mode", "", "label of that mode (by its energy)", channel=False, band="none")
def _least_damped_mode(result, case, spec) -> str:
    return str(_least_damped(case)[1])


def evaluate_metrics(result, case, specs) -> tuple[dict[str, float | str], list[str]]:
    """Every metric of ``specs`` on ``result`` and why any could not be computed: a metric the record
    does not allow (a record shorter than a Sperling window, a band above Nyquist) is NaN and its
    reason, naming the metric, is in the list; the other metrics of the run are kept."""
    out, problems = {}, []
    for spec in specs:
        try:
            out[spec.name] = METRICS[spec.kind].fn(result, case, spec)
        except (ValueError, KeyError, ArithmeticError) as exc:
            out[spec.name] = "" if METRICS[spec.kind].unit == "" else np.nan
            problems.append(f"{spec.name} not computed: {str(exc).strip(chr(34) + chr(39))}")
    return out, problems


def metric_unit(spec, result_units: dict[str, str] | None = None) -> str:
    """The unit of a metric's value (the channel's for ``rms`` and ``max_abs``)."""
    unit = METRICS[spec.kind].unit
    if unit == "channel":
        if result_units:
            for name, u in result_units.items():
                if fnmatch.fnmatchcase(name, spec.channel):
                    return u
        return ""
    return unit
