"""Case files: one model of the input of every analysis (``docs/case-format.md``).

A case file (TOML) has shared sections -- ``[vehicle]``, ``[contact]``, ``[track]``,
``[irregularity]``, ``[route]``, ``[[outputs]]`` -- one section per analysis -- ``[run]``,
``[root_locus]``, ``[critical_speed]``, ``[bifurcation]`` -- optionally a ``[study]`` that sweeps
one of them, and ``[[variants]]``: each a name and tables merged over the base case by the one merge
rule of :func:`merge_tables`. :func:`load_case` reads and validates a file (unknown keys are errors
with "did you mean", keys of the earlier formats say where they moved); :meth:`Case.variants_resolved`
gives every variant as a complete :class:`Case`.
"""

from .analyses import (
    BifurcationSpec,
    BruteForceSpec,
    CriticalSpeedSpec,
    OutputSpec,
    PathFollowingSpec,
    RootLocusSpec,
    RunSpec,
    SpeedGrid,
)
from .case import ANALYSIS_SECTIONS, Case, case_from_table, load_case, merge_tables
from .contact import ContactSpec
from .files import read_toml
from .study import FigureSpec, MetricSpec, ParameterRange, StudySpec
from .track import IrregularitySpec, TrackSpec
from .vehicle import FlexibleSpec, VehicleSpec

__all__ = ["ANALYSIS_SECTIONS", "BifurcationSpec", "BruteForceSpec", "Case", "ContactSpec", "CriticalSpeedSpec",
           "FigureSpec", "FlexibleSpec", "IrregularitySpec", "MetricSpec", "OutputSpec", "ParameterRange",
           "PathFollowingSpec", "RootLocusSpec", "RunSpec", "SpeedGrid", "StudySpec", "TrackSpec", "VehicleSpec",
           "case_from_table", "load_case", "merge_tables", "read_toml"]
