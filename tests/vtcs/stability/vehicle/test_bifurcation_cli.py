"""``vtcs bifurcation CASE.toml``: schema errors, bad input, a tiny run and its resume."""

import json
from pathlib import Path

import h5py
import numpy as np
import pytest

from vtcs.cases import load_case as load_bifurcation_case
from vtcs.cli import main
from vtcs.errors import CaseError
from vtcs.stability.brute_force import ATTRACTOR_KINDS
from vtcs.stability.vehicle_nonlinear import NonSmoothContactError
from vtcs.stability.vehicle_nonlinear.run_case import bifurcation_inputs

BASE = """
name = "tiny"
[vehicle]
name = "railhunt17"
[contact]
mu = 0.4
[bifurcation]
contact_model = "{model}"
[[variants]]
name = "linear"
"""
BRUTE = """
[bifurcation.brute_force]
speed_min_kmh = 200.0
speed_max_kmh = 300.0
speeds = 2
amplitudes_mm = [8.0]
sweeps = ["independent"]
max_time_s = 4.0
period_guess_s = 0.4
"""
PATH = """
[bifurcation.path_following]
speed_min_kmh = {lo}
speed_max_kmh = {hi}
start = "{start}"
max_points = 3
"""


def _case(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "case.toml"
    p.write_text(text)
    return p


def test_misspelt_key_and_choice_get_did_you_mean(tmp_path):
    with pytest.raises(CaseError, match=r"unknown key 'speed_max_kph'.*speed_max_kmh"):
        load_bifurcation_case(_case(tmp_path, BASE.format(model="conical") + BRUTE.replace("speed_max_kmh",
                                                                                          "speed_max_kph")))
    with pytest.raises(CaseError, match=r"bifurcation.contact_model = 'kp_fitt'.*did you mean 'kp_fit'"):
        load_bifurcation_case(_case(tmp_path, BASE.format(model="kp_fitt") + BRUTE))
    with pytest.raises(CaseError, match="nothing to do"):
        load_bifurcation_case(_case(tmp_path, BASE.format(model="conical")))
    with pytest.raises(CaseError, match=r"brute_force.integrator = 'scpy'.*did you mean 'scipy'"):
        load_bifurcation_case(_case(tmp_path, BASE.format(model="conical") + BRUTE + 'integrator = "scpy"\n'))


def test_integrator_key_does_not_change_the_inputs(tmp_path):
    """Stored runs stay reusable across integrators (same method and tolerances)."""
    a = load_bifurcation_case(_case(tmp_path, BASE.format(model="conical") + BRUTE))
    b = load_bifurcation_case(_case(tmp_path, BASE.format(model="conical") + BRUTE + 'integrator = "scipy"\n'))
    assert b.bifurcation.brute_force.integrator == "scipy" and a.bifurcation.brute_force.integrator == "auto"
    assert bifurcation_inputs(a.variants_resolved()[0]) == bifurcation_inputs(b.variants_resolved()[0])


def test_contact_is_the_one_contact_section(tmp_path):
    """The [contact] of a bifurcation case is that of every case (mm and 'a:b'); metres in a mm key, a
    bad inclination and a key of the earlier bifurcation format are errors naming the key (and where
    it moved)."""
    def with_contact(line):
        return _case(tmp_path, BASE.format(model="conical").replace("[contact]\n", f"[contact]\n{line}\n") + BRUTE)

    case = load_bifurcation_case(_case(tmp_path, BASE.format(model="conical") + BRUTE))
    assert (case.contact.gauge, case.contact.inclination_value, case.contact.mu) == (1.435, 1 / 40, 0.4)
    with pytest.raises(CaseError, match=r"contact.gauge_mm = 1.435: expected a gauge in mm"):
        load_bifurcation_case(with_contact("gauge_mm = 1.435"))
    with pytest.raises(CaseError, match=r"\[contact\] r0_mm -> the vehicle parameter w1.r0"):
        load_bifurcation_case(with_contact("r0_mm = 430.0"))
    with pytest.raises(CaseError, match=r"contact.inclination = '1/40': expected 'a:b'"):
        load_bifurcation_case(with_contact("inclination = '1/40'"))
    with pytest.raises(CaseError, match=r"unknown key 'muu'.*did you mean 'mu'"):
        load_bifurcation_case(with_contact("muu = 0.43"))


def test_non_smooth_contact_for_path_following_names_the_smooth_alternative(tmp_path):
    with pytest.raises(NonSmoothContactError, match=r"contact = 'online_kp_fastsim' is not smooth.*'spline'"):
        load_bifurcation_case(_case(tmp_path, BASE.format(model="online_kp_fastsim") + PATH.format(lo=100, hi=300, start="hopf")))
    # the CLI boundary prints it as one line and returns the user-error code
    assert main(["bifurcation", str(tmp_path / "case.toml"), "-o", str(tmp_path / "out")]) == 2


@pytest.mark.slow
def test_speed_range_without_instability_reports_least_damped_mode(tmp_path, capsys):
    case = _case(tmp_path, BASE.format(model="conical") + PATH.format(lo=36.0, hi=150.0, start="hopf"))
    assert main(["bifurcation", str(case), "-o", str(tmp_path / "out"), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "branch from hopf: no instability of the centred running in 10..41.6667 m/s (36..150 km/h)" in out
    assert "least damped mode at" in out and "damping ratio" in out
    summary = json.loads((tmp_path / "out" / "linear.json").read_text())
    assert "least damped mode" in summary["path_following"]["hopf"]["error"]


@pytest.mark.slow
def test_tiny_case_runs_writes_hdf5_and_resumes(tmp_path, capsys):
    case = _case(tmp_path, BASE.format(model="conical") + BRUTE + PATH.format(lo=100.0, hi=300.0, start="both"))
    out = tmp_path / "out"
    assert main(["bifurcation", str(case), "-o", str(out), "--executor", "serial"]) == 0
    first = capsys.readouterr().out
    assert "(2 jobs computed)" in first and "branch from hopf: lowest fold" in first
    assert "branch from brute_force: " in first
    with h5py.File(out / "linear.h5") as h5:
        assert h5.attrs["kind"] == "bifurcation"
        assert 'name = "tiny"' in h5.attrs["case_toml"]
    assert (out / "linear.png").stat().st_size > 10_000
    summary = json.loads((out / "linear.json").read_text())
    speeds = [r[0] for r in summary["brute_force"]["span 8 mm"]]
    assert speeds == pytest.approx([200.0, 300.0])
    assert main(["bifurcation", str(case), "-o", str(out), "--executor", "serial", "--quiet"]) == 0
    assert "(0 jobs computed)" in capsys.readouterr().out
    case.write_text(case.read_text().replace("speeds = 2", "speeds = 3"))
    assert main(["bifurcation", str(case), "-o", str(out), "--executor", "serial", "--quiet"]) == 0
    out_err = capsys.readouterr()
    assert "not reused (the case settings changed)" in out_err.err and "(3 jobs computed)" in out_err.out
    stale = list((out / "runs").glob("linear.stale-*.h5"))                  # kept aside, not mixed in
    assert len(stale) == 1 and len(h5py.File(stale[0])["points/key"]) == 2


class _Marker:
    """Unpickling this object creates a file: proof that a pickle was loaded."""

    def __init__(self, path):
        self.path = path

    def __reduce__(self):
        return (Path.touch, (Path(self.path),))


@pytest.mark.slow
def test_stored_runs_are_data_keyed_on_file_contents(tmp_path, capsys):
    # issue 19 probes: (1) a .pkl planted in the output folder ran code when the run resumed; (2) a
    # vehicle file edited in place (yaw damper) kept the old runs because the key hashed its name
    import pickle
    import shutil

    from vtcs.vehicle import vehicle_folder

    shutil.copytree(vehicle_folder("railhunt17"), tmp_path / "car")
    case = _case(tmp_path, BASE.format(model="conical").replace('"railhunt17"', f'"{tmp_path / "car"}"') + BRUTE)
    out = tmp_path / "out"
    runs = out / "runs"
    runs.mkdir(parents=True)
    marker = tmp_path / "code_ran"
    for name in ("linear.h5", "linear.h5.journal", "linear.pkl"):       # pickles where the store goes
        (runs / name).write_bytes(pickle.dumps(_Marker(marker)))
    assert main(["bifurcation", str(case), "-o", str(out), "--executor", "serial", "--quiet"]) == 0
    assert "(2 jobs computed)" in capsys.readouterr().out and not marker.exists()
    with h5py.File(runs / "linear.h5") as h5:              # data: a row per job, attractors as JSON text
        kinds = [json.loads(a)[0]["kind"] for a in h5["points/attractors"].asstr()[()]]
        assert h5["points/key"].shape == (2,) and all(k in ATTRACTOR_KINDS for k in kinds)
    assert list(runs.glob("linear.stale-*.h5"))            # the planted file moved aside, not loaded

    from vtcs.study.store import read_records

    records = read_records(runs / "linear.h5")
    key = max(records, key=lambda k: float(json.loads(k)["values"][1][1]))      # the 300 km/h run
    # a damaged record (attractors not JSON) is computed again, the other one reused
    with h5py.File(runs / "linear.h5", "a") as h5:
        keys = list(h5["points/key"].asstr()[()])
        data = h5["points/attractors"].asstr()[()].tolist()
        data[keys.index(key)] = '[{"kind": "periodic", "attr'
        del h5["points/attractors"]
        h5["points"].create_dataset("attractors", data=np.array(data, dtype=h5py.string_dtype()))
    assert main(["bifurcation", str(case), "-o", str(out), "--executor", "serial"]) == 0
    cap = capsys.readouterr()
    assert "(1 jobs computed)" in cap.out and "1 stored run(s) computed again: independent_8mm_300kmh" in cap.err

    params = tmp_path / "car" / "parameters.toml"
    params.write_text(params.read_text() + "\n")   # any edit of a file read is another input
    assert main(["bifurcation", str(case), "-o", str(out), "--executor", "serial"]) == 0
    cap = capsys.readouterr()
    assert "(2 jobs computed)" in cap.out and "the vehicle parameters.toml changed" in cap.err
    assert not marker.exists()


@pytest.mark.slow
def test_a_study_sweeps_the_bifurcation_analysis(tmp_path):
    """The bifurcation analysis is a registered analysis: a study varies the yaw damper and keeps the
    nonlinear critical speed of each point, equal to what vtcs bifurcation gives for that case."""
    from vtcs.study import run_study

    brute = BRUTE.replace("max_time_s = 4.0", "max_time_s = 30.0")      # long enough to reach the attractors
    text = BASE.format(model="conical") + brute + """
[study]
name = "nl"
analysis = "bifurcation"
[[study.parameters]]
name = "yaw_damper.c"
scale = [0.5, 1.0]
count = 2
"""
    case = load_bifurcation_case(_case(tmp_path, text))
    res = run_study(case, tmp_path / "study", executor="serial", progress=False)
    assert not res.failures and len(res.records) == 2
    by_value = {float(json.loads(k)["values"][0][1]): r["nonlinear_critical_speed"] for k, r in res.records.items()}
    # the point at the shipped value is the plain case: the same number as vtcs bifurcation's diagram
    from vtcs.stability.vehicle_nonlinear.run_case import run_bifurcation_case

    plain = load_bifurcation_case(_case(tmp_path, BASE.format(model="conical") + brute))
    (direct,) = run_bifurcation_case(plain, tmp_path / "direct", executor="serial", progress=False)
    shipped = plain.build_vehicle().parameters.value("yaw_damper.c")
    assert by_value[shipped] == direct.diagram.lowest_oscillating()
    # hunting at 300 km/h (above the 221 km/h Hopf point of this car on conical wheels) with either damper
    assert by_value[0.5 * shipped] <= by_value[shipped] <= 300 / 3.6 * (1 + 1e-12)   # the grid is km/h x 1/3.6
