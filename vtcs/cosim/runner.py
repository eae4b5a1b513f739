"""``vtcs run``: build and run every variant of a run case, then post-process."""

from __future__ import annotations

import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..cases import Case, load_case
from ..errors import CaseError
from .result_file import parts_folder, read_parts

__all__ = ["VariantRun", "build_route_contact", "build_simulation", "contact_model", "finished_run", "run_case_file",
           "run_fingerprint", "run_variants", "table_cache_folder"]

KMH = 1 / 3.6
#: route position [m] of the vehicle centre at the start of a run
START_M = 50.0
#: contact slots per wheel on a route with turnouts (the hollow-worn S1002 touches stock and switch
#: rail in up to four places at some No. 18 sections; plain line needs three)
ROUTE_SLOTS = 4


@dataclass(frozen=True)
class VariantRun:
    """A finished variant: its case, result, the equivalent conicity of its profiles, how its file
    came to be (``"written"``, ``"resumed"`` from a checkpoint, or ``"reused"``) and the wall time
    [s] this command spent on it."""

    case: Case
    result: object
    conicity_3mm: float
    path: Path
    origin: str = "written"
    wall_s: float = 0.0


def _vehicle(case: Case, out_dir: Path):
    from ..vehicle import load_vehicle
    from .carbody import build_carbody, mesh_origin_for

    v = load_vehicle(case.vehicle_source())
    if case.vehicle.parameters:
        v = v.with_parameters(**case.vehicle.parameters)
    flex = case.vehicle.flexible
    if flex is None:
        return v
    path = Path(flex.modal_body) if Path(flex.modal_body).is_absolute() else out_dir / flex.modal_body
    if not path.exists():
        if not flex.build:
            raise FileNotFoundError(f"[vehicle.flexible] modal_body = {flex.modal_body!r}: {path} not found "
                                    f"(set build = \"diamond_carbody\" to build it there)")
        path.parent.mkdir(parents=True, exist_ok=True)
        build_carbody(path, element_size=flex.element_size, spring_span=2 * v.parameters.value("c.half_width"))
    from fem_modes import ModalBody

    body = ModalBody.load(path)
    p = v.parameters
    anchor = (p.value("c.half_length"), p.value("c.half_width"), p.value("secondary.h"))
    # the front-left air spring of the FE body (largest x, y > 0) sits on the vehicle's air spring
    springs = [int(n) for n in body.provenance.get("air_springs", [])] or list(body.interface_nodes[:4])
    coords = {n: body.node_coords[np.flatnonzero(body.node_labels == n)[0]] for n in springs}
    front_left = max(coords, key=lambda n: (coords[n][0], coords[n][1]))
    origin = mesh_origin_for(body, front_left, anchor)
    return v.with_flexible_body(flex.body, str(path), flex.modes, list(origin), flex.node_tolerance)


def contact_model(case: Case, r0: float):
    """The plain-line :class:`~vtcs.cosim.wheel_rail.WheelsetContactModel` of a case's ``[contact]``
    and the nominal wheel radius ``r0`` [m] (four contact slots per wheel on a route with turnouts)."""
    return case.contact.wheelset_model(r0, max_contacts=ROUTE_SLOTS if case.route and case.route.turnouts else 3)


def run_variants(path: str | Path) -> list[Case]:
    """The variants of the case file at ``path``, each resolved; the case must have a ``[run]``."""
    case = load_case(path)
    if case.run is None:
        raise CaseError(f"{path}: no [run] section; vtcs run co-simulates a case's [run] (the analyses here: "
                        f"{', '.join(case.analyses) or 'a [study] only: vtcs study'})")
    return case.variants_resolved()


def build_simulation(case: Case, out_dir: Path, table_cache: Path | None = None):
    """The :class:`~vtcs.cosim.simulation.CoSimulation` of one variant and its profiles' conicity;
    the route's section tables are read from / stored in the folder ``table_cache`` if given."""
    import track
    from track.irregularity import generate, read_csv, spectrum

    from ..contact import equivalent_conicity
    from .simulation import CoSimulation, OutputPoint

    vehicle = _vehicle(case, out_dir)
    wheel, rail = case.contact.profiles()
    c = case.contact
    r0 = vehicle.parameters.value("w1.r0")
    contact = contact_model(case, r0)
    conicity = float(equivalent_conicity(wheel, rail, 0.003, gauge=c.gauge_mm * 1e-3, inclination=c.inclination_value,
                                         flange_back_distance=c.flange_back_mm * 1e-3, nominal_radius=r0))
    tm = track.SlabTrack.from_toml(case.track.name, elements_per_bay=case.track.elements_per_bay,
                                   rotational_mass_scale=case.track.rotational_mass_scale, n_slabs=case.track.n_slabs)
    if case.track.parameters:
        tm = tm.with_parameters(**case.track.parameters)
    irr = None
    length = case.run.distance_m + 200.0
    if case.irregularity.file:
        irr = read_csv(case.irregularity.file)
    elif case.irregularity.spectrum != "none":
        irr = generate(spectrum(case.irregularity.spectrum), length, seed=case.irregularity.seed,
                       band=tuple(case.irregularity.wavelength_m))
    outputs = [OutputPoint(o.name, o.body, tuple(o.point)) for o in case.outputs]
    route_contact, support = _route(case, contact, tm, table_cache)
    sim = CoSimulation(vehicle, contact, tm, case.run.speed_kmh * KMH, irregularity=irr, dt=case.run.dt,
                       outputs=outputs, start=START_M, route_contact=route_contact, support=support)
    return sim, conicity


def build_route_contact(case: Case, contact, table_cache: Path | None = None):
    """Contact tables along the case's route (None without turnouts) for the plain-line model ``contact``,
    with the section tables cached in the folder ``table_cache`` if given."""
    spec = case.route
    if spec is None or not spec.turnouts:
        return None
    from ..contact.table_cache import TableCache
    from .route_case import build_route
    from .route_contact import RouteContact

    route = build_route(spec, START_M, case.run.distance_m)
    return RouteContact.build(contact, route, tolerance=spec.station_tolerance_um * 1e-6, max_depth=spec.station_depth,
                              subdivide=spec.station_subdivide,
                              cache=None if table_cache is None else TableCache(table_cache))


def _route(case: Case, contact, track_model, table_cache: Path | None):
    """Contact tables along the case's route and its supports (None, None without turnouts)."""
    rc = build_route_contact(case, contact, table_cache)
    if rc is None:
        return None, None
    from .route_supports import route_supports

    return rc, route_supports(rc.route, track_model)


def table_cache_folder(case: Case, case_path: Path, override: Path | None = None) -> Path | None:
    """The table-cache folder of a run: ``override`` (``vtcs run --table-cache``), else the case's
    ``[route] table_cache`` relative to the case file's folder, else None (no cache)."""
    if override is not None:
        return Path(override)
    if case.route is None or not case.route.table_cache:
        return None
    folder = Path(case.route.table_cache).expanduser()
    return folder if folder.is_absolute() else Path(case_path).parent / folder


def run_fingerprint(case: Case, out_dir: Path):
    """The :class:`~vtcs.results.fingerprint.Fingerprint` of one variant: its resolved case, the code,
    and the content of every file it reads (:func:`vtcs.cases.inputs.case_files`)."""
    from ..cases.inputs import case_fingerprint

    return case_fingerprint(case, out_dir)


def finished_run(target: Path, case: Case, out_dir: Path | None = None):
    """The result in ``target`` and why it is or is not reused: ``(result, [])`` if it is a complete
    run of this very computation, else ``(None, reasons)``.

    The same computation: status ``"complete"`` and a stored input fingerprint equal to
    :func:`run_fingerprint` now (resolved case, code, the content of every file it reads);
    ``out_dir`` (default: the folder of ``target``) resolves a relative modal-body path.
    """
    from ..results import read_attrs
    from ..results.fingerprint import Fingerprint
    from .result import load_result

    if not target.is_file():
        return None, [f"{target} does not exist"]
    try:
        attrs = read_attrs(target)
    except OSError as err:
        return None, [f"{target} cannot be read ({err})"]
    if attrs.get("status") != "complete":
        return None, [f"{target} is not complete (status {attrs.get('status')!r})"]
    now = run_fingerprint(case, target.parent if out_dir is None else out_dir)
    changes = now.changes(Fingerprint.from_json(attrs.get("input_fingerprint", "")))
    return (load_result(target), []) if not changes else (None, changes)


def run_case_file(path: str | Path, out_dir: str | Path, progress: bool = True,
                  distance_m: float | None = None, table_cache: str | Path | None = None,
                  rerun: bool = False) -> list[VariantRun]:
    """Run every variant of the case at ``path``; ``out_dir/<variant>.h5`` per variant.

    ``distance_m`` overrides the case's distance (short demonstration runs); ``table_cache`` the
    case's ``[route] table_cache`` folder (:func:`table_cache_folder`). A variant whose file is
    already a complete run of the same inputs (:func:`finished_run`) is reused, and an unfinished one
    (interrupted, killed) of the same inputs continues from its last checkpoint
    (:mod:`.result_file`); ``rerun`` runs every variant again from the start.
    """
    from ..results import atomic_output

    out_dir = Path(out_dir)
    cases = run_variants(path)
    runs = []
    for case in cases:
        t_variant = time.perf_counter()
        if distance_m is not None:
            from dataclasses import replace

            if not distance_m > case.run.settle_m:
                raise CaseError(f"--distance {distance_m} m must exceed run.settle_m = {case.run.settle_m} m")
            case = replace(case, run=replace(case.run, distance_m=float(distance_m)))
        target = out_dir / f"{case.variant}.h5"
        done, why = (None, ["--rerun"]) if rerun else finished_run(target, case, out_dir)
        if done is None and progress and target.exists():
            print(f"{case.variant}: {target} not reused: {'; '.join(why)}", file=sys.stderr)
        if done is not None:
            if progress:
                print(f"{case.variant}: {target} is a complete run of this case; reused (--rerun runs it again)",
                      file=sys.stderr)
            runs.append(VariantRun(case, done, float(done.attrs["equivalent_conicity_3mm"]), target, "reused",
                                   time.perf_counter() - t_variant))
            continue
        t_build = time.perf_counter()
        if progress:
            print(f"{case.variant}: building vehicle, contact tables, track and static equilibrium (the first run in an "
                  f"environment also compiles the numba kernels, about 1-2 min; later runs load them from the cache)",
                  file=sys.stderr, flush=True)
        sim, conicity = build_simulation(case, out_dir, table_cache_folder(case, path, table_cache))
        if progress:
            print(f"{case.variant}: built in {time.perf_counter() - t_build:.1f} s", file=sys.stderr, flush=True)
        # after the build: a modal body built by it is an input of the run like a given one
        inputs = run_fingerprint(case, out_dir)
        attrs = {"variant": case.variant, "equivalent_conicity_3mm": conicity, "input_fingerprint": inputs.to_json()}
        resume, why_not = (None, "--rerun") if rerun else read_parts(target, inputs.digest, sim.channel_units())
        if progress and resume is not None:
            print(f"{case.variant}: resuming from t = {resume.t_end:.3f} s ({resume.parts} parts of an unfinished run "
                  f"in {parts_folder(target)})", file=sys.stderr)
        elif progress and parts_folder(target).exists():
            print(f"{case.variant}: not resumed ({why_not}); running from the start", file=sys.stderr)
        if sim.route_contact is not None:
            rc = sim.route_contact
            attrs.update(route_stations=int(rc.stations.size), route_tables=len(rc.tables),
                         route_tables_mb=rc.nbytes / 1e6, route_build_seconds=rc.build_seconds,
                         route_skipped_stations=len(rc.skipped), route_table_cache_hits=rc.cache_hits,
                         route_table_cache_misses=rc.cache_misses)
            if progress:
                print(f"{case.variant}: route contact {rc.stations.size} stations, {len(rc.tables)} tables "
                      f"({rc.nbytes / 1e6:.0f} MB; table cache {rc.cache_hits} hits, {rc.cache_misses} misses) "
                      f"in {rc.build_seconds:.1f} s", file=sys.stderr)
        res = sim.run(case.run.distance_m, path=target, output_dt=1.0 / case.run.output_rate_hz,
                      case_toml=case.to_toml(), attrs=attrs, progress=progress, resume=resume,
                      inputs_digest=inputs.digest, write_seconds=case.run.buffer_s)
        runs.append(VariantRun(case, res, conicity, target, "written" if resume is None else "resumed",
                               time.perf_counter() - t_variant))
    if cases[0].route is not None and cases[0].route.turnouts:
        from .passage_report import passage_report

        summary = passage_report(runs, out_dir)
    else:
        from .report import diamond_report

        summary = diamond_report(runs, out_dir)
    from .summary_units import summary_units

    summary["units"] = summary_units(summary)
    with atomic_output(out_dir / "summary.json") as tmp:
        tmp.write_text(json.dumps(summary, indent=2))
    from .runs_store import write_runs_store

    write_runs_store(runs, summary, out_dir / "runs.h5", load_case(path))
    return runs
