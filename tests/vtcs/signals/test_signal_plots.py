"""Signal and comfort figures: files written, not blank, and drawing the numbers given."""

import numpy as np
import pytest

from vtcs.comfort import sperling_index
from vtcs.plotting.signals import cwt_map_figure, psd_comparison_figure, sperling_figure, time_history_figure
from vtcs.signals import cwt_morlet, welch_psd

FS = 100.0
T = np.arange(0, 20, 1 / FS)
A = 0.1 * np.sin(2 * np.pi * 7.7 * T)
B = 0.05 * np.sin(2 * np.pi * 1.5 * T)


def not_blank(path):
    import matplotlib.image

    image = matplotlib.image.imread(path)
    assert image.std() > 0.01, f"{path} looks blank"


def test_time_history_and_psd_figures(tmp_path):
    fig = time_history_figure(T, {"worn": A, "standard": B}, tmp_path / "t.png", overlay=False)
    not_blank(tmp_path / "t.png")
    assert len(fig.axes) == 2
    np.testing.assert_allclose(fig.axes[0].lines[0].get_ydata(), A)
    fig = psd_comparison_figure({"worn": welch_psd(A, FS, 10.0), "standard": welch_psd(B, FS, 10.0)},
                                tmp_path / "psd.png", band=(0.5, 20.0))
    not_blank(tmp_path / "psd.png")
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and len(ax.lines) == 2
    assert "peak 7.7 Hz, resolution 0.1 Hz" in ax.get_legend().get_texts()[0].get_text()   # to the resolution


def test_cwt_map_and_sperling_figures(tmp_path):
    fig = cwt_map_figure(cwt_morlet(A + B, FS, (0.5, 20.0), 32), tmp_path / "cwt.png")
    not_blank(tmp_path / "cwt.png")
    assert fig.axes[0].get_yscale() == "log"
    results = {"vertical": sperling_index(A, FS, "vertical"), "lateral": sperling_index(B, FS, "lateral")}
    fig = sperling_figure(results, tmp_path / "w.png")
    not_blank(tmp_path / "w.png")
    heights = [p.get_height() for p in fig.axes[0].patches]
    np.testing.assert_allclose(heights, np.concatenate([r.per_window for r in results.values()]))
    assert sorted(line.get_ydata()[0] for line in fig.axes[0].lines) == pytest.approx([2.5, 2.75, 3.0])
