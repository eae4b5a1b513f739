"""Loading vehicles: shipped sets under ``vtcs/data/vehicles/`` or user files."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from track.parameters import ParameterSet, did_you_mean

from ..cases.files import read_toml
from ..errors import ModelError
from .model import Vehicle

__all__ = ["load_vehicle", "read_parameter_file", "shipped_vehicles", "vehicle_files", "vehicle_folder"]


def shipped_vehicles() -> list[str]:
    """Names of the vehicle sets shipped with vtcs."""
    root = resources.files("vtcs") / "data" / "vehicles"
    return sorted(p.name for p in root.iterdir() if (p / "topology.toml").is_file())


def read_parameter_file(path: Path, name: str) -> ParameterSet:
    """A :class:`ParameterSet` from a TOML file with ``[set]`` and ``[parameters.*]`` tables."""
    data = read_toml(path)
    for key in data:
        if key not in ("set", "parameters"):
            raise ModelError(f"{path}: unknown top-level key {key!r}" + did_you_mean(key, ["set", "parameters"]))
    meta = data.get("set", {})
    for key, want in (("set", dict), ("parameters", dict)):
        if not isinstance(data.get(key, {}), want):
            raise ModelError(f"{path}: {key} = {data[key]!r}: expected a table")
    for key in ("name", "description", "source"):
        if not isinstance(meta.get(key, ""), str):
            raise ModelError(f"{path}: set.{key} = {meta[key]!r}: expected a string")
    return ParameterSet.from_dict(meta.get("name", name), data.get("parameters", {}), meta.get("description", ""),
                                  meta.get("source", ""), where=f"{path}: ")


def vehicle_folder(name_or_path: str | Path) -> Path:
    """The folder a vehicle name or path stands for (see :func:`load_vehicle`).

    ``"vehicles/NAME"`` is always the shipped set; a bare shipped name that is also a folder in
    the current directory is refused as ambiguous (the folder silently shadowed the set before);
    any other existing folder is a user's set.
    """
    text = str(name_or_path)
    path = Path(text)
    shipped = shipped_vehicles()
    short = text.removeprefix("vehicles/")
    if text.startswith("vehicles/") and short in shipped:
        path = None                                  # the documented spelling of a shipped set
    elif path.is_dir():
        if isinstance(name_or_path, str) and text in shipped:
            raise ModelError(f"vehicle {text!r} names both the shipped set and the folder {path.resolve()}; write "
                             f"'vehicles/{text}' for the shipped set or './{text}' for the folder")
    elif short in shipped:
        path = None
    else:
        raise ModelError(f"vehicle {text!r}: neither a directory with parameters.toml and topology.toml nor a "
                         f"shipped set ({', '.join(shipped)})" + did_you_mean(short, shipped))
    if path is None:
        path = Path(str(resources.files("vtcs") / "data" / "vehicles" / short))
    for f in ("parameters.toml", "topology.toml"):
        if not (path / f).is_file():
            raise FileNotFoundError(f"vehicle {text!r}: {path / f} not found")
    return path


def vehicle_files(name_or_path: str | Path) -> dict[str, Path]:
    """The files a vehicle is read from, by role (``"vehicle parameters.toml"``, ...), for
    result fingerprints (:mod:`vtcs.results.fingerprint`)."""
    folder = vehicle_folder(name_or_path)
    return {f"vehicle {f}": folder / f for f in ("parameters.toml", "topology.toml")}


def load_vehicle(name_or_path: str | Path) -> Vehicle:
    """Load a vehicle.

    Parameters
    ----------
    name_or_path : str or Path
        A shipped set (``"railhunt17"`` or ``"vehicles/railhunt17"``; see
        :func:`shipped_vehicles`) or a directory holding ``parameters.toml`` and
        ``topology.toml``.

    Returns
    -------
    Vehicle
    """
    path = vehicle_folder(name_or_path)
    params = read_parameter_file(path / "parameters.toml", path.name)
    topology = read_toml(path / "topology.toml")
    head = topology.get("vehicle", {})
    name = head.get("name", path.name) if isinstance(head, dict) else path.name
    if not isinstance(name, str):
        raise ModelError(f"{path / 'topology.toml'}: vehicle.name = {name!r}: expected a string")
    return Vehicle(name, params, topology, source=str(path / "topology.toml"))
