"""Welch power spectral density and integrals of spectra."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .peaks import interpolated_peak
from .validation import SignalError, as_signal, check_fs, samples_in, window_array

__all__ = ["Spectrum", "band_integral", "welch_psd"]


@dataclass(frozen=True)
class Spectrum:
    """One-sided power spectral density.

    Attributes
    ----------
    frequencies : numpy.ndarray
        Frequencies [Hz], from 0 to fs/2.
    density : numpy.ndarray
        PSD [unit^2/Hz]; its integral over frequency is the signal's variance.
    unit : str
        Unit of the signal (e.g. ``"m/s^2"``); the density is in ``unit^2/Hz``.
    fs : float
        Sampling rate [Hz].
    segment_s : float
        Welch segment length [s]; the frequency resolution is ``1/segment_s``.
    """

    frequencies: np.ndarray
    density: np.ndarray
    unit: str
    fs: float
    segment_s: float

    @property
    def resolution(self) -> float:
        """Frequency resolution [Hz]: ``1 / segment_s``."""
        return 1.0 / self.segment_s

    def main_frequency(self, band: tuple[float, float] | None = None) -> float:
        """The peak frequency [Hz] in ``band`` to the resolution it is known to: the interpolated
        peak rounded to a multiple of :attr:`resolution`, with the decimals of the resolution
        (a 10 s segment: 8.7 Hz, not 8.6947 Hz)."""
        res = self.resolution
        decimals = max(0, int(-np.floor(np.log10(res))))
        return float(round(round(self.peak(band)[0] / res) * res, decimals))

    def peak(self, band: tuple[float, float] | None = None) -> tuple[float, float]:
        """Frequency [Hz] and density [unit^2/Hz] of the highest PSD line in ``band``
        (whole range if ``None``), refined by parabolic interpolation."""
        f, p = self.frequencies, self.density
        if band is not None:
            lo, hi = band
            inside = (f >= lo) & (f <= hi)
            if inside.sum() == 0:
                raise SignalError(f"band = ({lo:g}, {hi:g}) Hz contains no PSD line (lines every "
                                  f"{f[1] - f[0]:g} Hz up to {f[-1]:g} Hz)")
            f, p = f[inside], p[inside]
        position, height = interpolated_peak(p, f)
        return float(position), float(height)

    def integral(self, low: float = 0.0, high: float = np.inf, weight_power: int = 0) -> float:
        """``integral of f^weight_power * PSD(f) df`` from ``low`` to ``high`` [Hz]
        (piecewise-linear PSD; the variance for the whole range and ``weight_power = 0``)."""
        return band_integral(self.frequencies, self.frequencies ** weight_power * self.density, low, high)


def band_integral(x: np.ndarray, y: np.ndarray, low: float, high: float) -> float:
    """Exact integral of the piecewise-linear interpolant of ``y(x)`` over ``[low, high]``
    (clipped to the range of ``x``)."""
    lo, hi = max(low, x[0]), min(high, x[-1])
    if hi <= lo:
        return 0.0
    inside = (x > lo) & (x < hi)
    grid = np.concatenate(([lo], x[inside], [hi]))
    return float(np.trapezoid(np.interp(grid, x, y), grid))


def welch_psd(x, fs: float, segment_s: float = 10.0, window: str = "hann", overlap: float = 0.5,
              unit: str = "m/s^2", name: str = "signal") -> Spectrum:
    """Welch estimate of the one-sided PSD of ``x`` (``scipy.signal.welch``, mean removed per segment).

    Parameters
    ----------
    x : array_like
        Samples [unit].
    fs : float
        Sampling rate [Hz].
    segment_s : float
        Segment length [s] (frequency resolution ``1/segment_s`` Hz).
    window : str
        Window name understood by ``scipy.signal.get_window``.
    overlap : float
        Fraction of a segment shared with the next one, in [0, 1).
    unit : str
        Unit of ``x``, stored with the result.

    Returns
    -------
    Spectrum
    """
    from scipy.signal import welch

    fs = check_fs(fs)
    signal = as_signal(x, name)
    nperseg = samples_in(segment_s, fs, "segment_s")
    if signal.size < nperseg:
        raise SignalError(f"{name}: {signal.size / fs:g} s ({signal.size} samples) is shorter than one "
                          f"Welch segment of {segment_s:g} s ({nperseg} samples)")
    if not 0.0 <= overlap < 1.0:
        raise SignalError(f"overlap = {overlap!r}: must be a fraction in [0, 1)")
    f, p = welch(signal, fs=fs, window=window_array(window, nperseg), nperseg=nperseg, noverlap=int(round(overlap * nperseg)),
                 detrend="constant", scaling="density")
    return Spectrum(f, p, unit, fs, nperseg / fs)
