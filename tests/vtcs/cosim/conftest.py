"""Shared pieces of the co-simulation tests."""

import pytest

import vtcs
from track.profiles import rail_60e1
from vtcs.contact import s1002
from vtcs.cosim import WheelsetContactModel

#: a short run case: the rigid CRH trailer, coarse contact, fast track, no irregularity, one floor output
RIGID_CAR_CASE = """
[vehicle]
name = "crh_trailer"

[contact]
n_strips = 10
n_cells = 10
table_half_width_mm = 8.0

[track]
elements_per_bay = 2
rotational_mass_scale = 2.0

[irregularity]
spectrum = "none"

[[outputs]]
name = "floor_mid"
body = "carbody"
point = [0.0, 1.0, 0.89]
"""


def _run_section(distance_m: float, speed_kmh: float = 300.0, settle_m: float = 10.0, **more) -> str:
    lines = [f"speed_kmh = {speed_kmh!r}", f"distance_m = {distance_m!r}", f"settle_m = {settle_m!r}"]
    return "\n[run]\n" + "\n".join(lines + [f"{k} = {v!r}" for k, v in more.items()]) + "\n"


@pytest.fixture(scope="session")
def rigid_car_case():
    """``rigid_car_case(title, extra)``: the text of :data:`RIGID_CAR_CASE` with a title and further
    tables; ``rigid_car_case.run(distance_m, speed_kmh=300, settle_m=10, **keys)`` is the text of a
    short ``[run]`` table."""
    def make(title: str, extra: str) -> str:
        return f'title = "{title}"\n' + RIGID_CAR_CASE + extra
    make.run = _run_section
    return make


@pytest.fixture(scope="module")
def car():
    """The CRH-type trailer (rigid carbody)."""
    return vtcs.load_vehicle("crh_trailer")


@pytest.fixture(scope="module")
def s1002_contact(car):
    """``s1002_contact(**options)``: S1002 on 60E1 1:40, standard gauge, the car's wheel radius,
    ``WheelsetContactModel.build`` options (discretisation, grid) added."""
    def build(**options):
        w, r = s1002(), rail_60e1()
        return WheelsetContactModel.build(w, w, r, r, gauge=1.435, inclination=1 / 40, flange_back=1.360,
                                          r0=car.parameters.value("w1.r0"), E=2.1e11, nu=0.28, mu=0.3, **options)
    return build
