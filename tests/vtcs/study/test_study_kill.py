"""A killed ``vtcs study`` (the real CLI in a subprocess): no worker outlives it, every point
finished before the kill is kept on disk, and the rerun computes only the rest."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import pytest

from vtcs.cases import load_case
from vtcs.study import run_study

STUDY = """
[study]
name = "kill"

[vehicle]
name = "single_wheelset"

[critical_speed]
range_kmh = [5.0, 1500.0]
tol_kmh = 0.001

[[study.parameters]]
name = "conicity"
lower = 0.05
upper = 0.4
count = 80
"""


def _outputs(result) -> dict:
    """The records without their wall time (which differs from run to run)."""
    return {k: {f: v for f, v in r.items() if f != "wall_s"} for k, r in result.records.items()}


def _children(pid: int) -> list[int]:
    out = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        text = (task / "children").read_text().split()
        out += [int(c) for c in text]
    return out


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] not in ("Z", "X")
    except FileNotFoundError:
        return False


@pytest.mark.slow
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_killed_study_leaves_no_workers_and_loses_no_finished_point(tmp_path, how):
    (tmp_path / "study.toml").write_text(STUDY)
    out = tmp_path / "out"
    journal = out / "study.h5.journal"
    cmd = [sys.executable, "-m", "vtcs", "study", str(tmp_path / "study.toml"), "-o", str(out), "-j", "2",
           "--no-progress"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env={**os.environ})
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and proc.poll() is None:
        if journal.is_file() and len(journal.read_text().splitlines()) >= 4:
            break
        time.sleep(0.05)
    assert proc.poll() is None, f"the study ended before it could be killed: {proc.stderr.read()!r}"
    workers = _children(proc.pid)
    assert workers, "no worker processes found"
    t_kill = time.monotonic()
    proc.send_signal(how)
    proc.wait(timeout=30)
    answered = time.monotonic() - t_kill
    time.sleep(1.0)
    assert not [w for w in workers if _alive(w)], "workers outlived the study"
    if how == signal.SIGTERM:   # handled like Ctrl-C: the study file is rewritten, within a second
        assert proc.returncode == 130 and answered < 5.0
    kept = set()
    for line in journal.read_text().splitlines() if journal.exists() else ():
        try:
            kept.add(json.loads(line)["key"])
        except ValueError:      # a line torn by the kill is not a finished point
            pass
    if (out / "study.h5").exists():
        with h5py.File(out / "study.h5") as h5:
            kept |= {k.decode() for k in h5["points/key"][()]}
    assert len(kept) >= 4
    spec = load_case(tmp_path / "study.toml")
    resumed = run_study(spec, out, executor="serial", progress=False)
    assert len(resumed.records) == 80 and not resumed.failures
    # every point finished before the kill was on disk: only the others are computed again
    assert resumed.computed == 80 - len(kept)
    fresh = run_study(spec, tmp_path / "fresh", executor="serial", progress=False)
    assert _outputs(resumed) == _outputs(fresh)          # bit for bit: same code, same inputs


def _finished(out: Path) -> set[str]:
    """Points on disk: in the study file or journaled (a line torn by a kill does not count)."""
    done = set()
    journal = out / "study.h5.journal"
    for line in journal.read_text().splitlines() if journal.exists() else ():
        try:
            done.add(json.loads(line)["key"])
        except ValueError:
            pass
    if (out / "study.h5").exists():
        with h5py.File(out / "study.h5") as h5:
            done |= {k.decode() for k in h5["points/key"][()]}
    return done


@pytest.mark.slow
def test_three_kills_at_random_points_resume_to_the_uninterrupted_study(tmp_path):
    """kill -9 of the real CLI three times, each after a random number of new points (seeded), then
    the same command to the end: every point once, equal to the uninterrupted study bit for bit."""
    import random

    (tmp_path / "study.toml").write_text(STUDY)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "vtcs", "study", str(tmp_path / "study.toml"), "-o", str(out), "-j", "2",
           "--no-progress"]
    rng = random.Random(14)
    for _ in range(3):
        before = len(_finished(out))
        wait_for = before + rng.randint(1, 12)
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env={**os.environ})
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and proc.poll() is None and len(_finished(out)) < wait_for:
            time.sleep(0.02)
        assert proc.poll() is None, "the study ended before it could be killed"
        proc.kill()
        proc.wait(timeout=30)
        assert len(_finished(out)) >= before          # nothing finished before is lost
    kept = len(_finished(out))
    assert kept < 80
    done = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ}, timeout=600)
    assert done.returncode == 0, done.stderr
    assert f"80 points in {out / 'study.h5'} ({80 - kept} computed now, {kept} from the file)" in done.stdout
    case = load_case(tmp_path / "study.toml")
    resumed = run_study(case, out, executor="serial", progress=False)
    assert resumed.computed == 0 and len(resumed.records) == 80
    fresh = run_study(case, tmp_path / "fresh", executor="serial", progress=False)
    assert _outputs(resumed) == _outputs(fresh)
