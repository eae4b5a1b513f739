"""Atomic file output: write under a fresh temporary name in the target folder, flush it to disk,
then rename over the target (``os.replace``), so a reader sees the old file or the whole new one."""

from __future__ import annotations

import contextlib
import os
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path

__all__ = ["atomic_path", "atomic_write", "set_aside"]


def _umask() -> int:
    """The process's umask, read without changing it (Linux ``/proc``; elsewhere set and restored)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except OSError:
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path next to ``path`` (unique: several writers of one target never share it);
    when the block ends without error, flush it to disk and rename it to ``path``. On an error the
    temporary file is removed and ``path`` is left as it was."""
    path = Path(path)
    fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, 0o666 & ~_umask())  # mkstemp makes 0600; the file gets the mode open() would give
    finally:
        os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())  # the data on disk before the rename makes it visible
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def atomic_write(path: str | os.PathLike, write: Callable[[Path], None]) -> None:
    """Call ``write(tmp)`` and rename ``tmp`` to ``path`` (:func:`atomic_path`); a failed write leaves no file behind."""
    with atomic_path(path) as tmp:
        write(tmp)


def set_aside(path: str | os.PathLike, why: str = "stale") -> Path:
    """Rename the file or folder ``path`` to a free name beside it, ``NAME.<why>-<time>[-k]SUFFIX``,
    and return the new path: results that can no longer be used are kept, never deleted."""
    path = Path(path)
    stamp = time.strftime("%Y%m%dT%H%M%S")
    suffix = path.suffix if path.is_file() else ""
    stem = path.name[:-len(suffix)] if suffix else path.name
    for k in range(1000):
        target = path.with_name(f"{stem}.{why}-{stamp}{'' if k == 0 else f'-{k}'}{suffix}")
        if not target.exists():
            path.rename(target)
            return target
    raise FileExistsError(f"{path}: no free name to set it aside ({target} and 999 others exist)")
