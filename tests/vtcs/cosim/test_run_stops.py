"""A run that cannot go on ends with its own status and message, and keeps what was computed:
a wheel off its contact table is a derailment (not ``complete``), the CLI says "stopped" (exit 3)."""

import h5py
import pytest

from vtcs.cli import main
from vtcs.errors import DerailmentError


@pytest.mark.slow
def test_a_wheel_off_its_table_ends_the_run_as_derailed(tmp_path, capsys, rigid_car_case):
    # issue 19: a wheelset 232 mm off the track was only flagged and the run ended `complete`. A table
    # of +-0.5 mm under a hollow-worn wheel on an irregular track makes the wheels leave it at once.
    from vtcs.cosim.runner import run_case_file

    text = rigid_car_case("off the table", rigid_car_case.run(40.0)).replace("table_half_width_mm = 8.0", "table_half_width_mm = 0.5")
    text = text.replace('spectrum = "none"', 'spectrum = "china-ballastless"\nseed = 3')
    case = tmp_path / "case.toml"
    case.write_text(text)
    with pytest.raises(DerailmentError, match=r"derailed at t = .* s: the (left|right) wheel of wheelset\d left the "
                                              r"contact table at wheelset y = .* mm .*table_half_width_mm") as err:
        run_case_file(case, tmp_path / "out", progress=False)
    assert str(tmp_path / "out" / "run.h5") in str(err.value)
    with h5py.File(tmp_path / "out" / "run.h5") as h5:
        assert h5.attrs["status"] == "derailed" and h5["time"].shape[0] > 0
        t_stop = float(str(err.value).split("t = ", 1)[1].split(" s", 1)[0])
        assert h5["time"][-1] >= t_stop
    assert main(["run", str(case), "-o", str(tmp_path / "out2")]) == 3
    assert "vtcs: stopped: derailed at t = " in capsys.readouterr().err
