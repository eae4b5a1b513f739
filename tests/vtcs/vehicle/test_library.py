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


def _edit(folder, name, old, new):
    params = folder / "parameters.toml"
    head, tail = params.read_text().split(f'[parameters."{name}"]', 1)
    assert old in tail.split("[parameters.", 1)[0]
    params.write_text(head + f'[parameters."{name}"]' + tail.replace(old, new, 1))


def test_a_parameter_in_a_multiple_unit_gives_the_same_vehicle(tmp_path):
    # issue 19: `unit = "kN/mm"` was ignored, the number used as N/m; 1.08 kN/mm is 1.08e6 N/m
    shutil.copytree(vehicle_folder("crh_trailer"), tmp_path / "car")
    si = vtcs.load_vehicle(tmp_path / "car").parameters.value("primary.k_z")
    _edit(tmp_path / "car", "primary.k_z", f"value = {si!r}", f"value = {si / 1e6!r}")
    _edit(tmp_path / "car", "primary.k_z", 'unit = "N/m"', 'unit = "kN/mm"')
    car = vtcs.load_vehicle(tmp_path / "car")
    assert car.parameters.value("primary.k_z") == pytest.approx(si, rel=1e-15)
    assert "kN/mm" in car.parameters["primary.k_z"].source


@pytest.mark.parametrize("unit", ["kg", "N s/m", "m"])
def test_a_parameter_of_the_wrong_kind_is_refused_where_it_is_used(tmp_path, unit):
    # a stiffness written with a mass unit: the element's key k needs N/m
    shutil.copytree(vehicle_folder("crh_trailer"), tmp_path / "car")
    _edit(tmp_path / "car", "primary.k_z", 'unit = "N/m"', f'unit = "{unit}"')
    with pytest.raises(ModelError, match=r"element primary_w1_L.k\[2\] = 'primary.k_z' is in .*; k needs N/m"):
        vtcs.load_vehicle(tmp_path / "car")


def test_a_quoted_boolean_is_refused_not_read_for_its_truthiness(tmp_path):
    # issue 19: mirror_y = "false" behaved like true (a non-empty string)
    shutil.copytree(vehicle_folder("crh_trailer"), tmp_path / "car")
    topo = tmp_path / "car" / "topology.toml"
    topo.write_text(topo.read_text().replace("mirror_y = true", 'mirror_y = "false"', 1))
    with pytest.raises(ModelError, match=r"elements\[0\] \(primary_w1\).mirror_y = 'false': expected true or false"):
        vtcs.load_vehicle(tmp_path / "car")
