"""What a result was computed from, so that it is reused only for the very same computation.

A :class:`Fingerprint` maps each input of a computation to the SHA-256 of its content:

- ``"case"``: the resolved case (every default filled in, as the analysis reads it);
- ``"code"``: the source and data files of the installed packages ``vtcs``, ``track``,
  ``turnouts`` and ``fem_modes`` (:func:`code_digest`), so an edit of a working tree counts,
  not only a new version number;
- one entry per file the computation reads (vehicle set, profiles, irregularity, modal body,
  track parameters), keyed by its role (``"vehicle parameters.toml"``), hashed by content: a
  file edited in place is a different input, a file moved unchanged is the same.

A stored result is reusable when its stored fingerprint equals the one its inputs give now; when
they differ, :meth:`Fingerprint.changes` says which inputs changed, for the log. Names (a
vehicle set's name, a case title) are never the key: see docs/reliability.md.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["Fingerprint", "code_digest", "file_digest", "fingerprint"]

#: packages whose files make up "the code"
PACKAGES = ("vtcs", "track", "turnouts", "fem_modes")
#: file kinds of a package that can change a result (sources and shipped data)
CODE_SUFFIXES = (".py", ".toml", ".csv", ".dat", ".prw", ".prr")
#: digest recorded for a file that does not exist (it differs from every real file's digest)
MISSING = "missing"


def file_digest(path: str | os.PathLike) -> str:
    """SHA-256 (hex) of the content of ``path``, or :data:`MISSING` if there is no such file."""
    h = hashlib.sha256()
    try:
        with open(path, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
    except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
        return MISSING
    return h.hexdigest()


@functools.cache
def code_digest() -> str:
    """SHA-256 (hex) over the relative paths and contents of the source and data files of
    :data:`PACKAGES`, in sorted order (computed once per process: about 0.02 s for 2 MB)."""
    import importlib.util

    h = hashlib.sha256()
    for name in PACKAGES:
        spec = importlib.util.find_spec(name)     # located, not imported
        root = Path(spec.origin).parent
        files = sorted(p for p in root.rglob("*") if p.suffix in CODE_SUFFIXES and "__pycache__" not in p.parts)
        for p in files:
            h.update(f"{name}/{p.relative_to(root).as_posix()}\0".encode())
            h.update(p.read_bytes())
            h.update(b"\0")
    return h.hexdigest()


def _text_digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


@dataclass(frozen=True)
class Fingerprint:
    """The inputs of one computation, each by the SHA-256 of its content.

    Attributes
    ----------
    parts : dict
        ``input -> digest`` (``"case"``, ``"code"``, one per file read).
    sources : dict
        ``input -> path`` of the files, for messages only (not part of the key).
    """

    parts: Mapping[str, str]
    sources: Mapping[str, str] = field(default_factory=dict, compare=False)

    @property
    def digest(self) -> str:
        """One SHA-256 (hex) over all parts."""
        return _text_digest(json.dumps(dict(sorted(self.parts.items()))))

    def to_json(self) -> str:
        """The parts and sources as a JSON object (stored with a result)."""
        return json.dumps({"parts": dict(sorted(self.parts.items())), "sources": dict(self.sources)}, sort_keys=True)

    @classmethod
    def from_json(cls, text: str | bytes) -> Fingerprint | None:
        """A fingerprint stored by :meth:`to_json`; None for anything else (a result without one,
        or a damaged one, is never reused)."""
        try:
            data = json.loads(text)
            parts, sources = data["parts"], data.get("sources", {})
        except (TypeError, ValueError, KeyError):
            return None
        if not (isinstance(parts, dict) and all(isinstance(k, str) and isinstance(v, str) for k, v in parts.items())
                and isinstance(sources, dict)):
            return None
        return cls(parts, {str(k): str(v) for k, v in sources.items()})

    def changes(self, stored: Fingerprint | None) -> list[str]:
        """What differs between ``stored`` (the inputs of a stored result) and these inputs, one
        phrase per input, e.g. ``["the vehicle parameters.toml changed (vehicles/x/parameters.toml)"]``;
        empty when they are the same computation."""
        if stored is None:
            return ["the stored result records no input fingerprint"]
        out = []
        for k in sorted(set(self.parts) | set(stored.parts)):
            source = self.sources.get(k) or stored.sources.get(k)
            where = f" ({source})" if source else ""
            if k not in stored.parts:
                out.append(f"the {k} is a new input{where}")
            elif k not in self.parts:
                out.append(f"the {k} is no longer an input{where}")
            elif self.parts[k] != stored.parts[k]:
                if self.parts[k] == MISSING:
                    out.append(f"the {k} is missing now{where}")
                elif k == "code":
                    out.append("the code changed (vtcs version or an edited source file)")
                elif k == "case":
                    out.append("the case settings changed")
                else:
                    out.append(f"the {k} changed{where}")
        return out


def fingerprint(case: str, files: Mapping[str, str | os.PathLike | None] | None = None) -> Fingerprint:
    """The fingerprint of a computation.

    Parameters
    ----------
    case : str
        The resolved case as text (e.g. its TOML with every default filled in).
    files : mapping, optional
        ``role -> path`` of every file the computation reads (None entries are skipped); a path
        that does not exist is recorded as missing.

    Returns
    -------
    Fingerprint
    """
    parts = {"case": _text_digest(case), "code": code_digest()}
    sources = {}
    for role, path in (files or {}).items():
        if path is None:
            continue
        parts[role] = file_digest(path)
        sources[role] = str(path)
    return Fingerprint(parts, sources)
