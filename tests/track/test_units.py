"""Units of parameter files: parsed, converted to SI and recorded, unknown ones refused."""

import math

import pytest

from track.parameters import ParameterSet
from track.units import UnitError, parse_unit


@pytest.mark.parametrize("text, factor, dim", [
    ("N/m", 1.0, (1, 0, -2)), ("kN/mm", 1e6, (1, 0, -2)), ("MN/m", 1e6, (1, 0, -2)), ("N s/m", 1.0, (1, 0, -1)),
    ("kN s/m", 1e3, (1, 0, -1)), ("kg m^2", 1.0, (1, 2, 0)), ("t", 1e3, (1, 0, 0)), ("g", 1e-3, (1, 0, 0)),
    ("N m/rad", 1.0, (1, 2, -2)), ("N m s/rad", 1.0, (1, 2, -1)), ("GPa", 1e9, (1, -1, -2)), ("1", 1.0, (0, 0, 0)),
    ("mm", 1e-3, (0, 1, 0)), ("km/h", 1 / 3.6, (0, 1, -1)), ("deg", math.pi / 180, (0, 0, 0)),
    ("N/m^3", 1.0, (1, -2, -2)), ("m^-1", 1.0, (0, -1, 0))])
def test_units_parse_to_factor_and_dimension(text, factor, dim):
    # factors: the SI prefixes (BIPM SI Brochure, 9th ed., table 7) and 1 deg = pi/180 rad
    u = parse_unit(text)
    assert u.factor == pytest.approx(factor, rel=1e-15) and u.dimension == dim


@pytest.mark.parametrize("text, match", [("kN/mmm", "unknown unit 'mmm'.*did you mean 'mm'"), (42, "expected a unit"),
                                         ("", "expected a unit"), ("N/m/s", "at most one '/'"),
                                         ("N/", "nothing after"), ("N^x", "unknown unit")])
def test_bad_unit_strings_are_refused(text, match):
    with pytest.raises(UnitError, match=match):
        parse_unit(text, "parameters.k.unit")


def test_a_multiple_is_converted_to_si_and_the_conversion_recorded():
    # issue 19: `unit = "kN/mm"` was accepted and ignored, the value used as N/m (a factor 1e6 off)
    table = {"k": {"value": 1.2, "unit": "kN/mm", "bounds": "(0, 5]", "source": "drawing 12"},
             "m": {"value": 28, "unit": "t"}, "E": {"value": 210, "unit": "GPa"}}
    ps = ParameterSet.from_dict("x", table)
    assert ps.value("k") == pytest.approx(1.2e6) and ps["k"].unit == "N/m"
    assert ps["k"].source == "drawing 12; given as 1.2 kN/mm"
    assert ps["k"].bounds.upper == pytest.approx(5e6)          # bounds are in the unit of the value
    assert ps.value("m") == 28e3 and ps["m"].unit == "kg" and ps.value("E") == 210e9
    again = ParameterSet.from_dict("x", ps.to_dict())          # round trip: SI in, SI out
    assert again.value("k") == ps.value("k") and again["k"].unit == "N/m"


def test_unknown_unit_in_a_parameter_file_names_the_parameter():
    with pytest.raises(ValueError, match=r"parameters.k.unit = 'kN/mn': unknown unit 'mn'"):
        ParameterSet.from_dict("x", {"k": {"value": 1.0, "unit": "kN/mn"}})
    with pytest.raises(ValueError, match=r"parameters.k.bounds = \['0', 'inf'\]: expected a string"):
        ParameterSet.from_dict("x", {"k": {"value": 1.0, "unit": "N/m", "bounds": ["0", "inf"]}})
