"""Random irregularity samples from a spectrum, measured-data import, CSV/HDF5 export.

Sampling (random phases, components independent, each from its own child of the
seed's ``numpy.random.SeedSequence``):

- ``"ifft"``: on the sample grid ``s_j = j dx`` (``N`` points, period ``N dx``),
  ``x(s) = sum_k sqrt(2 S(f_k) df) cos(2 pi f_k s + theta_k)`` over the grid
  frequencies ``f_k = k / (N dx)`` inside the band, evaluated by an inverse real FFT;
- ``"trig"``: the same series over ``n_frequencies`` frequencies spaced evenly
  inside the band (midpoints), summed directly (not periodic).

Rails, in the track frame (z down, y to the right; :mod:`track.model`): ``vertical``
and ``alignment`` are the mean rail position deviations along z and y,
``cross_level`` the height of the left rail above the right one and ``gauge`` the
widening, so left/right vertical = vertical -/+ cross_level/2 and left/right lateral
= alignment -/+ gauge/2.
"""

from __future__ import annotations

import csv
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import atomic_write
from ..errors import TrackError
from ..parameters import did_you_mean
from .spectra import COMPONENTS, IrregularitySpectrum
from .spectra import spectrum as get_spectrum

__all__ = ["IrregularitySample", "generate", "read_csv"]

_UNITS = {"m": 1.0, "mm": 1e-3}


@dataclass(frozen=True)
class IrregularitySample:
    """Irregularity components along the track.

    Attributes
    ----------
    s : ndarray
        Positions [m], strictly increasing.
    components : dict
        ``{component: ndarray [m]}`` for the components present (see ``COMPONENTS``).
    metadata : dict
        Spectrum name, wavelength band [m], seed, method, or the source file.
    """

    s: np.ndarray
    components: dict = field(repr=False)
    metadata: dict = field(default_factory=dict)

    def __post_init__(self):
        for name, vals in self.components.items():
            if name not in COMPONENTS:
                raise TrackError(f"irregularity component {name!r} unknown; expected {', '.join(COMPONENTS)}")
            if np.shape(vals) != np.shape(self.s):
                raise TrackError(f"irregularity component {name!r}: {np.shape(vals)} values for {len(self.s)} positions")
        if len(self.s) < 2 or np.any(np.diff(self.s) <= 0):
            raise TrackError("irregularity sample: s must have >= 2 strictly increasing positions")

    _RAILS = ("left_vertical", "right_vertical", "left_lateral", "right_lateral")

    def __getitem__(self, name: str) -> np.ndarray:
        """A component (``"vertical"``, ...) or a rail (``"left_vertical"``, ...) [m]."""
        if name in self._RAILS:
            return getattr(self, name)
        return self.component(name)

    def component(self, name: str) -> np.ndarray:
        """Values [m] of ``name``; zeros if the sample does not have it."""
        if name not in COMPONENTS:
            raise TrackError(f"irregularity component {name!r} unknown; expected one of "
                             f"{', '.join(COMPONENTS + self._RAILS)}" + did_you_mean(name, COMPONENTS + self._RAILS))
        return self.components.get(name, np.zeros_like(self.s))

    @property
    def left_vertical(self) -> np.ndarray:
        """Left rail z [m] (down): a higher left rail (positive cross-level) has smaller z."""
        return self.component("vertical") - 0.5 * self.component("cross_level")

    @property
    def right_vertical(self) -> np.ndarray:
        """Right rail z [m] (down)."""
        return self.component("vertical") + 0.5 * self.component("cross_level")

    @property
    def left_lateral(self) -> np.ndarray:
        """Left rail y [m] (to the right): a wider gauge moves the left rail to -y."""
        return self.component("alignment") - 0.5 * self.component("gauge")

    @property
    def right_lateral(self) -> np.ndarray:
        """Right rail y [m] (to the right)."""
        return self.component("alignment") + 0.5 * self.component("gauge")

    def rails(self, s) -> np.ndarray:
        """``(4, len(s))`` array [m]: left vertical, right vertical, left lateral, right lateral at ``s``."""
        s = np.asarray(s, dtype=float)
        if np.any((s < self.s[0]) | (s > self.s[-1])):
            raise TrackError(f"irregularity requested outside the sample [{self.s[0]:.6g}, {self.s[-1]:.6g}] m")
        return np.stack([np.interp(s, self.s, v) for v in
                         (self.left_vertical, self.right_vertical, self.left_lateral, self.right_lateral)])

    # export ---------------------------------------------------------------------------
    def to_csv(self, path: str | os.PathLike) -> None:
        """Write ``s [m]`` and the components in mm (labelled header), atomically."""
        names = list(self.components)
        rows = np.column_stack([self.s] + [1e3 * self.components[n] for n in names])
        atomic_write(Path(path), lambda tmp: np.savetxt(tmp, rows, delimiter=",", fmt="%.9g", comments="",
                                                    header=",".join(["s [m]"] + [f"{n} [mm]" for n in names])))

    def to_hdf5(self, path: str | os.PathLike) -> None:
        """Write datasets ``s`` and ``components/<name>`` [m] with metadata attributes, atomically."""
        import h5py

        def write(tmp):
            with h5py.File(tmp, "w") as h5:
                h5.attrs["format"] = "vtcs-irregularity-1"
                for k, v in self.metadata.items():
                    # a drawn 128-bit seed has no HDF5 integer type: it is stored as its decimal digits
                    h5.attrs[k] = str(v) if k == "seed" and not -2**63 <= v < 2**63 else v
                h5.create_dataset("s", data=self.s).attrs["unit"] = "m"
                for n, v in self.components.items():
                    h5.create_dataset(f"components/{n}", data=v).attrs["unit"] = "m"

        atomic_write(Path(path), write)

    @classmethod
    def from_hdf5(cls, path: str | os.PathLike) -> IrregularitySample:
        """Read a file written by :meth:`to_hdf5`."""
        import h5py

        with h5py.File(path, "r") as h5:
            if h5.attrs.get("format") != "vtcs-irregularity-1":
                raise TrackError(f"{path}: not a vtcs irregularity file (attribute format missing)")
            meta = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in h5.attrs.items() if k != "format"}
            if "seed" in meta:
                meta["seed"] = int(meta["seed"])
            return cls(h5["s"][()], {n: d[()] for n, d in h5["components"].items()}, meta)

    def plot(self, path: str | os.PathLike) -> None:
        """Save a figure of the components [mm] along ``s`` [m]."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        names = list(self.components)
        fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(9, 1.8 * len(names) + 0.6), squeeze=False)
        for ax, n in zip(axes[:, 0], names):
            ax.plot(self.s, 1e3 * self.components[n], lw=0.6)
            ax.set_ylabel(f"{n} [mm]")
            ax.grid(alpha=0.3)
        axes[-1, 0].set_xlabel("s [m]")
        axes[0, 0].set_title(str(self.metadata.get("spectrum", self.metadata.get("source", ""))))
        fig.tight_layout()
        atomic_write(Path(path), lambda tmp: fig.savefig(tmp, dpi=110, format=Path(path).suffix.lstrip(".") or "png"))
        plt.close(fig)


def generate(spectrum: IrregularitySpectrum | str, length: float, seed: int | None = None, dx: float = 0.25,
             band: tuple[float, float] | None = None, method: str = "ifft", n_frequencies: int = 2000,
             ) -> IrregularitySample:
    """Random irregularity sample of ``spectrum`` over ``[0, length]``.

    Parameters
    ----------
    spectrum : IrregularitySpectrum or str
        From :func:`track.irregularity.spectrum`, or its registered name.
    length : float
        Sample length [m].
    seed : int or None
        Seed; the same seed reproduces the sample. None draws one and records it.
    dx : float
        Sample spacing [m].
    band : (float, float) or None
        Shortest and longest wavelength [m]; default the spectrum's validity band.
    method : {"ifft", "trig"}
        Inverse FFT on the grid or a directly summed trigonometric series.
    n_frequencies : int
        Terms of the ``"trig"`` series.
    """
    if isinstance(spectrum, str):
        spectrum = get_spectrum(spectrum)
    if not (length > 0 and dx > 0 and length / dx >= 8):
        raise TrackError(f"generate: length = {length!r} m, dx = {dx!r} m: need length > 0, dx > 0, length >= 8 dx")
    lam_min, lam_max = spectrum.wavelength_band if band is None else band
    if not 2 * dx <= lam_min < lam_max:
        raise TrackError(f"generate: band = ({lam_min!r}, {lam_max!r}) m: need 2*dx = {2 * dx} <= shortest < longest")
    if method not in ("ifft", "trig"):
        raise TrackError(f"generate: method = {method!r}; expected 'ifft' or 'trig'")
    seq = np.random.SeedSequence(seed)
    children = dict(zip(COMPONENTS, seq.spawn(len(COMPONENTS))))
    n = int(round(length / dx)) + 1
    s = np.arange(n) * dx
    f_lo, f_hi = 1.0 / lam_max, 1.0 / lam_min
    comps = {}
    for name, psd in spectrum.components.items():
        rng = np.random.default_rng(children[name])
        comps[name] = (_ifft_series if method == "ifft" else _trig_series)(psd, s, dx, f_lo, f_hi, rng, n_frequencies)
    meta = {"spectrum": spectrum.name, "source": spectrum.source, "band_m": [lam_min, lam_max],
            "seed": int(seq.entropy), "method": method, "dx_m": dx}
    return IrregularitySample(s, comps, meta)


def _ifft_series(psd, s, dx, f_lo, f_hi, rng, _n_freq):
    n = len(s)
    f = np.fft.rfftfreq(n, dx)
    inside = (f >= f_lo) & (f <= f_hi) & (f < 0.5 / dx)
    amp = np.zeros(len(f))
    amp[inside] = np.sqrt(2.0 * psd(f[inside]) / (n * dx))
    spec = 0.5 * n * amp * np.exp(1j * rng.uniform(0, 2 * np.pi, len(f)))
    return np.fft.irfft(spec, n)


def _trig_series(psd, s, _dx, f_lo, f_hi, rng, n_freq):
    df = (f_hi - f_lo) / n_freq
    f = f_lo + (np.arange(n_freq) + 0.5) * df
    amp = np.sqrt(2.0 * psd(f) * df)
    theta = rng.uniform(0, 2 * np.pi, n_freq)
    out = np.empty(len(s))
    for i in range(0, len(s), 4096):
        out[i:i + 4096] = np.cos(2 * np.pi * np.outer(s[i:i + 4096], f) + theta) @ amp
    return out


def read_csv(path: str | os.PathLike) -> IrregularitySample:
    """Import a measured irregularity: header ``s [m], <component> [mm|m], ...``, then rows.

    Component names are those of ``COMPONENTS`` with the signs of the module docstring
    (z down, y to the right, cross-level = left rail higher); units in brackets are required.
    """
    path = Path(path)
    with open(path, newline="") as fh:
        header = next(csv.reader(fh), None)
    if not header:
        raise TrackError(f"{path}: empty file; expected a header 's [m], <component> [mm|m], ...' and rows")
    names, scales = [], []
    for col in header:
        col = col.strip()
        if "[" not in col or not col.endswith("]"):
            raise TrackError(f"{path}: column {col!r} needs a unit in brackets, e.g. 'vertical [mm]'")
        name, unit = col[:-1].split("[", 1)
        name, unit = name.strip(), unit.strip()
        if unit not in _UNITS:
            raise TrackError(f"{path}: column {col!r}: unit {unit!r} not one of {', '.join(_UNITS)}")
        names.append(name)
        scales.append(_UNITS[unit])
    if names[0] != "s":
        raise TrackError(f"{path}: first column must be 's [m]', found {header[0]!r}")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "input contained no data": refused below
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except ValueError as err:
        raise TrackError(f"{path}: rows must be {len(names)} comma-separated numbers ({err})") from None
    if data.shape[0] < 2 or data.shape[1] != len(names):
        raise TrackError(f"{path}: {data.shape[0]} rows of {data.shape[1] if data.size else 0} columns; expected at "
                         f"least 2 rows of {len(names)} ({', '.join(header)})")
    if not np.all(np.isfinite(data)):
        row = int(np.argwhere(~np.isfinite(data))[0, 0])
        raise TrackError(f"{path}: data row {row + 1} holds a non-finite value: {data[row].tolist()}")
    data = data * np.array(scales)
    return IrregularitySample(data[:, 0], {n: data[:, i + 1] for i, n in enumerate(names[1:])}, {"source": str(path)})
