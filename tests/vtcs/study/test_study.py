"""Parametric studies: designs, resumable study files, executors (incl. Dask)."""

import h5py
import numpy as np
import pytest

from vtcs.errors import CaseError
from vtcs.results import read_attrs
from vtcs.cases import load_case
from vtcs.study import run_study
from vtcs.study.points import design_points

STUDY = """
[study]
name = "t"
design = "{design}"

[vehicle]
name = "single_wheelset"

[critical_speed]
range_kmh = [5.0, 1500.0]
tol_kmh = 0.01

[[study.parameters]]
name = "conicity"
lower = 0.05
upper = 0.3
count = 3

[[study.parameters]]
name = ["k_y", "k_yaw"]
label = "both springs"
lower = 5.0e5
upper = 1.5e6
step = 5.0e5

[[study.figures]]
title = "SBP"
file = "sbp.png"
parameters = ["conicity"]
"""


def study(tmp_path, design="one_at_a_time", text=STUDY):
    p = tmp_path / "study.toml"
    p.write_text(text.replace("{design}", design))
    return load_case(p)


def points(case):
    return [p for v in case.variants_resolved() for p in design_points(v)]


def test_designs(tmp_path):
    oat = points(study(tmp_path))
    assert len(oat) == 3 + 3
    assert oat[3].values == (("k_y", 5.0e5), ("k_yaw", 5.0e5))   # varied together
    grid = points(study(tmp_path, "grid"))
    assert len(grid) == 9


def test_sbp_study_matches_direct_computation_and_resumes(tmp_path):
    import vtcs

    spec = study(tmp_path)
    res = run_study(spec, tmp_path / "out", executor="serial", progress=False)
    assert res.computed == 6 and not res.failures
    x, y = res.curve("conicity")
    ws = vtcs.load_vehicle("single_wheelset")
    for xi, yi in zip(x, y):
        direct = vtcs.stability.critical_speed(ws.with_parameters(conicity=xi), (5 / 3.6, 1500 / 3.6),
                                               tol=0.01 / 3.6).speed
        assert yi == pytest.approx(direct, abs=0.01 / 3.6)
    # higher conicity lowers the critical speed of the restrained wheelset (Wickens 2003, ch. 2)
    assert np.all(np.diff(y) < 0)
    again = run_study(spec, tmp_path / "out", executor="serial", progress=False)
    assert again.computed == 0 and again.records == res.records
    attrs = read_attrs(res.path)
    assert attrs["kind"] == "study" and "single_wheelset" in attrs["case_toml"]
    with h5py.File(res.path) as h5:
        assert h5["points/speed"].attrs["units"] == "m/s"
    assert (tmp_path / "out" / "sbp.png").exists() or res.plot(tmp_path / "out")


def test_interrupted_study_keeps_finished_points(tmp_path, monkeypatch):
    from vtcs.study import executors

    spec = study(tmp_path)

    def stop_after_two(function, items, workers, scheduler):
        for i, item in enumerate(items):
            if i == 2:
                raise KeyboardInterrupt
            yield item, function(item)

    monkeypatch.setitem(executors.EXECUTORS, "flaky", stop_after_two)
    with pytest.raises(KeyboardInterrupt):
        run_study(spec, tmp_path / "out", executor="flaky", progress=False)
    resumed = run_study(spec, tmp_path / "out", executor="serial", progress=False)
    assert resumed.computed == 4 and len(resumed.records) == 6


def test_changed_settings_run_again_and_the_old_file_is_kept(tmp_path, capsys):
    first = run_study(study(tmp_path), tmp_path / "out", executor="serial", progress=False)
    changed = study(tmp_path, text=STUDY.replace("tol_kmh = 0.01", "tol_kmh = 0.1"))
    with pytest.raises(CaseError, match=r"other inputs \(the case settings changed\); not mixed .* --restart"):
        run_study(changed, tmp_path / "out", executor="serial", progress=False)
    capsys.readouterr()
    again = run_study(changed, tmp_path / "out", executor="serial", progress=False, restart=True)
    assert again.computed == 6
    assert "--restart: moved to study.stale-" in capsys.readouterr().err
    kept = list((tmp_path / "out").glob("study.stale-*.h5"))
    assert len(kept) == 1 and "tol_kmh = 0.01" in read_attrs(kept[0])["case_toml"] and first.computed == 6
    assert "tol_kmh = 0.1" in read_attrs(again.path)["case_toml"]


def test_a_vehicle_file_edited_in_place_is_not_reused(tmp_path, capsys):
    # issue 19 probe: a value in the study's own vehicle folder changed (there: the carbody mass) and
    # `vtcs study` reused every point (the key hashed the vehicle's name); now it runs them again
    import shutil

    from vtcs.vehicle import vehicle_folder

    shutil.copytree(vehicle_folder("single_wheelset"), tmp_path / "ws")
    text = STUDY.replace('name = "single_wheelset"', 'name = "ws"')
    first = run_study(study(tmp_path, text=text), tmp_path / "out", executor="serial", progress=False)
    params = tmp_path / "ws" / "parameters.toml"
    body = params.read_text()
    head, tail = body.split("[parameters.k_y]", 1)
    value = tail.split("value = ", 1)[1].split("\n", 1)[0]
    params.write_text(head + "[parameters.k_y]" + tail.replace(f"value = {value}", f"value = {2 * float(value)}", 1))
    with pytest.raises(CaseError) as refused:
        run_study(study(tmp_path, text=text), tmp_path / "out", executor="serial", progress=False)
    assert "the run: vehicle parameters.toml changed" in str(refused.value) and str(params) in str(refused.value)
    second = run_study(study(tmp_path, text=text), tmp_path / "out", executor="serial", progress=False, restart=True)
    assert second.computed == 6
    assert second.records != first.records
    assert run_study(study(tmp_path, text=text), tmp_path / "out", executor="serial", progress=False).computed == 0


def test_points_without_sbp_are_recorded_not_raised(tmp_path):
    text = STUDY.replace("range_kmh = [5.0, 1500.0]", "range_kmh = [5.0, 20.0]")
    res = run_study(study(tmp_path, text=text), tmp_path / "out", executor="serial", progress=False)
    assert len(res.without_sbp) == 6 and not res.failures
    assert all("no instability" in e for e in res.without_sbp.values())


def test_points_that_cannot_be_built_stop_the_study_before_it_starts(tmp_path):
    text = STUDY.replace("lower = 0.05\nupper = 0.3", "lower = -0.3\nupper = 0.3")
    with pytest.raises(CaseError, match=r"1 of 6 points cannot run"):   # -0.3 is outside [0, 1]
        study(tmp_path, text=text)
    assert not (tmp_path / "out" / "study.h5").exists()


@pytest.mark.slow
def test_process_pool_and_dask_give_the_serial_result(tmp_path):
    from distributed import Client, LocalCluster

    spec = study(tmp_path)
    serial = run_study(spec, tmp_path / "serial", executor="serial", progress=False)
    pool = run_study(spec, tmp_path / "pool", executor="process", workers=2, progress=False)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        dask = run_study(spec, tmp_path / "dask", executor="dask", scheduler=client, progress=False)
    for other in (pool, dask):
        assert other.records.keys() == serial.records.keys()
        for k in serial.records:
            assert other.records[k]["speed"] == pytest.approx(serial.records[k]["speed"], rel=1e-12)


@pytest.mark.parametrize("change, message", [
    (("count = 3", "count = 1"), "need at least 2 samples"),
    (("count = 3", "count = 3\nstep = 0.1"), "one of 'count' or 'step', not both"),
    (('parameters = ["conicity"]', 'parameters = ["conicty"]'), "did you mean 'conicity'"),
    (('design = "{design}"', 'design = "random"'), "expected one of one_at_a_time, grid"),
    (("lower = 0.05", "lower = 0.5"), "lower = 0.5 must be below upper"),
])
def test_bad_study_files(tmp_path, change, message):
    with pytest.raises(CaseError, match=message):
        study(tmp_path, text=STUDY.replace(*change))


@pytest.mark.parametrize("lower, message", [(-0.05, r"cannot run, e.g. .*conicity = -0.05"), (0.0, None)])
def test_points_outside_the_bounds_are_refused_when_the_study_is_loaded(tmp_path, lower, message):
    # issue 19: a range starting below 0 failed point by point after the study had started
    text = STUDY.replace("lower = 0.05", f"lower = {lower}")
    if message is None:
        assert len(points(study(tmp_path, text=text))) == 6
    else:
        with pytest.raises(CaseError, match=message):
            study(tmp_path, text=text)


def test_several_study_files_on_one_figure(tmp_path, capsys):
    from vtcs.cli import main
    from vtcs.study import StudyResult

    a = run_study(study(tmp_path), tmp_path / "a", executor="serial", progress=False)
    (tmp_path / "b").mkdir()
    b = run_study(study(tmp_path / "b", text=STUDY.replace('name = "t"', 'name = "u"').replace(
        "range_kmh = [5.0, 1500.0]", "range_kmh = [5.0, 1400.0]")), tmp_path / "b", executor="serial", progress=False)
    opened = StudyResult.open(a.path)
    assert opened.records == a.records and opened.spec.name == "t"
    assert np.array_equal(opened.table()["conicity"], a.table()["conicity"], equal_nan=True)
    fig = tmp_path / "both.png"
    assert main(["compare", str(a.path), str(b.path), "--metric", "speed", "--against", "conicity", "-o",
                 str(fig)]) == 0
    assert fig.stat().st_size > 10_000
    assert main(["compare", str(a.path), "--metric", "sped", "--against", "conicity"]) == 2
    assert "--metric 'sped' is not a column of this study; did you mean 'speed'" in capsys.readouterr().err


def test_variants_are_crossed_with_the_design(tmp_path):
    text = STUDY + '\n[[variants]]\nname = "soft"\nvehicle = { parameters = { k_y = 4.0e5 } }\n' \
                   '\n[[variants]]\nname = "stiff"\nvehicle = { parameters = { k_y = 2.0e6 } }\n'
    case = study(tmp_path, text=text)
    pts = points(case)
    assert len(pts) == 2 * 6 and {p.variant for p in pts} == {"soft", "stiff"}
    res = run_study(case, tmp_path / "out", executor="serial", progress=False)
    table = res.table()
    assert sorted(set(table["variant"])) == ["soft", "stiff"]
    soft = res.curve("conicity", variant="soft")[1]
    stiff = res.curve("conicity", variant="stiff")[1]
    assert not np.array_equal(soft, stiff)        # the variant's override reached its points


def test_extend_keeps_the_points_of_a_study_that_differs_only_in_its_design(tmp_path):
    first = run_study(study(tmp_path), tmp_path / "out", executor="serial", progress=False)
    more = study(tmp_path, text=STUDY.replace("count = 3", "count = 5"))      # 0.05..0.3 in 5: 3 new values
    with pytest.raises(CaseError, match=r"--extend keeps its points"):
        run_study(more, tmp_path / "out", executor="serial", progress=False)
    extended = run_study(more, tmp_path / "out", executor="serial", progress=False, extend=True)
    assert len(extended.records) == 5 + 3 + len(first.records) - 6 and extended.computed == 2
    for key, rec in first.records.items():
        assert extended.records[key] == rec               # kept as computed
    other = study(tmp_path, text=STUDY.replace("count = 3", "count = 5").replace("tol_kmh = 0.01", "tol_kmh = 0.1"))
    with pytest.raises(CaseError, match=r"--extend needs the same case apart from the design"):
        run_study(other, tmp_path / "out", executor="serial", progress=False, extend=True)
