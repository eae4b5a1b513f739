"""Loading vehicle sets: shipped names, user folders, no folder shadowing a shipped set."""

import shutil

import pytest

import vtcs
from vtcs.errors import ModelError
from vtcs.vehicle import vehicle_files, vehicle_folder


def test_a_folder_named_like_a_shipped_set_is_refused_as_ambiguous(tmp_path, monkeypatch):
    # issue 19: a folder ./railhunt17 in the working directory silently replaced the shipped set
    shutil.copytree(vehicle_folder("railhunt17"), tmp_path / "railhunt17")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ModelError, match=r"names both the shipped set and the folder .*'vehicles/railhunt17'"):
        vtcs.load_vehicle("railhunt17")
    shipped = vtcs.load_vehicle("vehicles/railhunt17")
    mine = vtcs.load_vehicle("./railhunt17")
    assert shipped.source == str(vehicle_folder("vehicles/railhunt17") / "topology.toml")
    assert mine.source == "railhunt17/topology.toml"     # the folder given, relative to the working directory


def test_vehicle_files_are_the_two_files_read():
    files = vehicle_files("crh_trailer")
    assert sorted(files) == ["vehicle parameters.toml", "vehicle topology.toml"]
    assert all(p.is_file() and p.parent == vehicle_folder("crh_trailer") for p in files.values())
    with pytest.raises(ModelError, match="did you mean 'crh_trailer'"):
        vehicle_files("crh_trailr")
