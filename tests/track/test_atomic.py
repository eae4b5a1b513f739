"""The atomic writer: whole file or old file, no temporary left behind, the umask honoured."""

import os
import stat

import pytest

from track.atomic import atomic_path, atomic_write, set_aside


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_written_file_has_the_mode_open_would_give(tmp_path, umask, mode):
    # issue 16: mkstemp's 0600 was kept, so colleagues could not read results in a shared folder
    old = os.umask(umask)
    try:
        atomic_write(tmp_path / "a.json", lambda tmp: tmp.write_text("{}"))
        with open(tmp_path / "b.json", "w") as fh:
            fh.write("{}")
    finally:
        os.umask(old)
    assert stat.S_IMODE(os.stat(tmp_path / "a.json").st_mode) == mode
    assert stat.S_IMODE(os.stat(tmp_path / "b.json").st_mode) == mode


def test_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "r.txt"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("disk gone")
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.txt"]


def test_set_aside_keeps_every_copy_under_a_free_name(tmp_path):
    (tmp_path / "study.h5").write_text("1")
    first = set_aside(tmp_path / "study.h5")
    (tmp_path / "study.h5").write_text("2")
    second = set_aside(tmp_path / "study.h5")      # same second: a counter makes the name free
    assert first != second and first.suffix == second.suffix == ".h5"
    assert sorted(p.read_text() for p in tmp_path.iterdir()) == ["1", "2"]
    (tmp_path / "runs").mkdir()
    (tmp_path / "runs" / "a.json").write_text("{}")
    kept = set_aside(tmp_path / "runs")
    assert (kept / "a.json").is_file() and kept.name.startswith("runs.stale-")
