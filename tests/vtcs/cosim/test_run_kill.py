"""``vtcs run`` survives being stopped: interrupted in-process or killed (-9, SIGTERM) as a real
subprocess, the same command resumes from the last checkpoint and the result equals, bit for
bit, an uninterrupted run; nothing but the last write buffer is lost."""

import os
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

from vtcs.cosim.result_file import parts_folder
from vtcs.cosim.runner import run_case_file

IRREGULARITY = """
[irregularity]
spectrum = "china-ballastless"
seed = 5
"""


def _case(tmp_path, rigid_car_case):
    text = rigid_car_case("resume probe", rigid_car_case.run(60.0, speed_kmh=100.0, buffer_s=0.05) + IRREGULARITY).replace('[irregularity]\nspectrum = "none"\n', "")
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


def _channels(path):
    with h5py.File(path) as h5:
        out = {"time": h5["time"][()]}
        h5["channels"].visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
        return out, dict(h5.attrs)


def _assert_same(a, b):
    assert sorted(a) == sorted(b)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


@pytest.fixture(scope="module")
def reference(tmp_path_factory, rigid_car_case):
    tmp = tmp_path_factory.mktemp("ref")
    run_case_file(_case(tmp, rigid_car_case), tmp / "out", progress=False)
    return _channels(tmp / "out" / "run.h5")[0]


@pytest.mark.slow
def test_interrupted_run_resumes_bit_for_bit(tmp_path, rigid_car_case, reference, monkeypatch, capsys):
    from vtcs.cosim.simulation import CoSimulation

    case = _case(tmp_path, rigid_car_case)
    calls = {"n": 0}
    advance = CoSimulation.advance

    def stop_after_four(self, *args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 5:
            raise KeyboardInterrupt
        return advance(self, *args, **kwargs)

    monkeypatch.setattr(CoSimulation, "advance", stop_after_four)
    with pytest.raises(KeyboardInterrupt):
        run_case_file(case, tmp_path / "out", progress=False)
    monkeypatch.setattr(CoSimulation, "advance", advance)
    partial, attrs = _channels(tmp_path / "out" / "run.h5")
    assert attrs["status"] == "interrupted" and partial["time"].size == 4 * 250   # 4 chunks of 0.25 s at 1 kHz
    assert parts_folder(tmp_path / "out" / "run.h5").is_dir()
    capsys.readouterr()
    run_case_file(case, tmp_path / "out")
    assert "resuming from t = 1.000 s" in capsys.readouterr().err
    resumed, attrs = _channels(tmp_path / "out" / "run.h5")
    assert attrs["status"] == "complete" and not parts_folder(tmp_path / "out" / "run.h5").exists()
    _assert_same(resumed, reference)


@pytest.mark.slow
@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_killed_cli_run_resumes_bit_for_bit(tmp_path, rigid_car_case, reference, how):
    case = _case(tmp_path, rigid_car_case)
    out = tmp_path / "out"
    parts = parts_folder(out / "run.h5")
    cmd = [sys.executable, "-m", "vtcs", "run", str(case), "-o", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env={**os.environ})
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if parts.is_dir() and len(list(parts.glob("part-*.h5"))) >= 3:
            break
        time.sleep(0.02)
    assert proc.poll() is None, f"the run ended before it could be killed: {proc.stderr.read()!r}"
    proc.send_signal(how)
    proc.wait(timeout=60)
    if how == signal.SIGTERM:            # like Ctrl-C: an interrupted, readable file
        assert proc.returncode == 130
        assert _channels(out / "run.h5")[1]["status"] == "interrupted"
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert "resuming from t = " in done.stderr
    t_resume = float(done.stderr.split("resuming from t = ", 1)[1].split(" s", 1)[0])
    assert t_resume >= 0.5                # at least the 3 parts seen before the kill were kept
    resumed, attrs = _channels(out / "run.h5")
    assert attrs["status"] == "complete" and not parts.exists()
    assert not [p for p in out.iterdir() if p.name.endswith(".tmp")]      # no orphan temporaries
    _assert_same(resumed, reference)


@pytest.mark.slow
def test_a_full_disk_ends_the_run_cleanly_and_the_run_resumes(tmp_path, rigid_car_case, reference, monkeypatch):
    # issue 19: a full disk ended in 412 h5py errors and a segmentation fault, the file claiming
    # 12,000 rows of which the last 3,808 were zeros. A write failing with ENOSPC at the 4th part:
    import errno

    from vtcs.cosim.result_file import ResultWriter

    case = _case(tmp_path, rigid_car_case)
    append = ResultWriter.append

    def full_disk(self, *args, **kwargs):
        if self.parts == 3:
            raise OSError(errno.ENOSPC, "No space left on device")
        return append(self, *args, **kwargs)

    monkeypatch.setattr(ResultWriter, "append", full_disk)
    with pytest.raises(OSError, match="No space left"):
        run_case_file(case, tmp_path / "out", progress=False)
    partial, attrs = _channels(tmp_path / "out" / "run.h5")
    assert attrs["status"] == "failed" and "No space left" in attrs["message"]
    np.testing.assert_array_equal(partial["time"], reference["time"][:partial["time"].size])   # no zero rows
    assert partial["time"].size == 3 * 250 and np.all(np.diff(partial["time"]) > 0)
    monkeypatch.setattr(ResultWriter, "append", append)       # space again: the same command resumes
    run_case_file(case, tmp_path / "out", progress=False)
    _assert_same(_channels(tmp_path / "out" / "run.h5")[0], reference)
