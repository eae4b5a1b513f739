"""The inputs of a case beyond its text: every file it reads, and the one fingerprint that says
whether a stored result (a run, a study point, a bifurcation job) was computed from the same
inputs (:mod:`vtcs.results.fingerprint`)."""

from __future__ import annotations

from pathlib import Path

__all__ = ["case_files", "case_fingerprint"]


def case_files(case, out_dir: Path | None = None) -> dict[str, Path | None]:
    """The files a resolved case reads, by role: the vehicle set, profile files, the modal body (a
    relative path is relative to ``out_dir``), the track parameter file and the irregularity file."""
    from ..vehicle import vehicle_files

    files: dict[str, Path | None] = {**vehicle_files(case.vehicle_source()), **case.contact.profile_files()}
    flex = case.vehicle.flexible
    if flex is not None:
        path = Path(flex.modal_body)
        files["modal body"] = path if path.is_absolute() or out_dir is None else Path(out_dir) / path
    if case.track.name.endswith(".toml"):
        files["track parameters"] = Path(case.track.name)
    if case.irregularity.file:
        files["irregularity file"] = Path(case.irregularity.file)
    return files


def case_fingerprint(case, out_dir: Path | None = None, text: str | None = None):
    """The :class:`~vtcs.results.fingerprint.Fingerprint` of a resolved case: its text (``text``, by
    default the case's TOML), the code and the content of every file of :func:`case_files`."""
    from ..results.fingerprint import fingerprint

    return fingerprint(case.to_toml() if text is None else text, case_files(case, out_dir))
