"""pantosim: dynamic interaction of railway pantographs and overhead contact lines.

The library's data flow, one free function per arrow, names as in C++, the same for both
catenary methods (catenary.method = "modal" or "fe")::

    case = pantosim.read_case("cases/thesis/proto1-200.toml")        # or default_case()
    line = pantosim.build_line(case.catenary)                          # CatenaryLine: modes or FE statics
    result = pantosim.simulate(line, case.pantographs, case.run)       # SimulationResult
    stats = pantosim.contact_statistics(result.pantographs[0], case.run.window)

step by step: ``model = pantosim.prepare_run(line, case.pantographs, case.run)``,
``data = pantosim.make_run_data(model)``, ``pantosim.step(model, data)`` until
``pantosim.run_done(model, data)``; or all at once: ``pantosim.run_case(case)`` -> CaseResult,
``pantosim.assess(case)`` -> Assessment (``pantosim assess``). Parameter studies:
``pantosim.sweep(case_file, {"run.speed_kmh": [150, 175, 200]}, out=DIR, resume=True)``.
Figures and reports: ``pantosim.plot`` (``python3 -m pantosim.plot RESULTS_DIR``); the
interactive page: ``pantosim.view(DIRS, out=None)`` (``pantosim view``, docs/viewer.md).

Units are SI inside (m, kg, N, s, rad/s); case-file keys carry their unit (speed_kmh in km/h).
Bad input raises pantosim.InputError (a ValueError) with the library's message and its
key, value, valid, file and line; a run that leaves the physical domain raises
pantosim.SimulationError (a RuntimeError). See docs/python.md.
"""

from __future__ import annotations

import os as _os
from typing import Any as _Any

from . import _pantosim
from ._pantosim import (  # noqa: F401  (re-exported API)
    AerodynamicSpec,
    Assessment,
    Case,
    CaseResult,
    ComparedFolder,
    ComparedGroup,
    ComparedStatistic,
    Comparison,
    CompareTolerance,
    CaseSource,
    CatenaryLine,
    CatenaryModel,
    CatenarySpec,
    ContactStatistics,
    ControlSpec,
    ControllerSensors,
    Criterion,
    Diagnostic,
    DropperSpec,
    FeDropperStatics,
    FeLine,
    FeModel,
    FeModes,
    FeRegistrationStatics,
    FeSpec,
    FeStatics,
    ForceExtremum,
    FourierLagrangeMatrices,
    HeadSpec,
    InputError,
    IntegratorConfig,
    IrregularitySpec,
    LineStatics,
    LossOfContactEvent,
    ModalBasis,
    ModalLine,
    ModalSpec,
    MovingPantograph,
    OutputFile,
    OverlapSpec,
    Override,
    Pantograph,
    PantographAssessment,
    PantographHistory,
    PantographSpec,
    PantographStageSpec,
    Placement,
    PointMass,
    PointMassSpec,
    PointSpring,
    RayleighDamping,
    RunConfig,
    RunData,
    RunModel,
    RunStatistics,
    Separation,
    SimulationError,
    SimulationResult,
    SourceLocation,
    SpanSpec,
    SpreadStatistic,
    StaggerSpec,
    StandardStatistics,
    StaticsDropper,
    StaticsRegistration,
    StaticsSag,
    StaticsSupport,
    StatisticsWindow,
    SteadyArmSpec,
    StepCheck,
    StitchSpec,
    StripLateral,
    StripSpec,
    SupportSpec,
    SweepPoint,
    SweepSpread,
    UpliftRecord,
    Vary,
    Verdict,
    WearSpec,
    WireSnapshot,
    WireSpec,
    assemble_fourier_lagrange,
    assess,
    assess_output_files,
    assess_result,
    assessment_json,
    available_cpus,
    bare_wire_frequency_hz,
    build_case_line,
    case_diagnostics,
    build_catenary,
    build_fe_model,
    build_line,
    builtin_case_files,
    case_statics,
    check_case,
    check_step,
    check_sweep,
    compare_results,
    compared_statistics,
    comparison_json,
    compute_fe_modes,
    compute_fe_modes_below,
    compute_modes,
    contact_statistics,
    default_case,
    filtered_contact_force,
    expand_layout,
    fe_mode_shapes_csv,
    fe_modes_json,
    format_value,
    history_csv,
    kRk4StabilityLimit,
    lateral_statistics,
    line_statics,
    load_case,
    make_pantograph,
    make_pantographs,
    make_run_data,
    mode_shapes_csv,
    modes_csv,
    modes_json,
    parse_case,
    parse_compare_tolerance,
    parse_override,
    parse_vary,
    place_points,
    prepare_run,
    rayleigh_damping,
    rayleigh_damping_ratio,
    read_case,
    run_case,
    run_data_file,
    run_done,
    run_output_files,
    run_stored_sweep,
    run_time,
    simulate,
    snapshots_csv,
    solve_fe_statics,
    statics_csv,
    spread_csv,
    statics_json,
    statics_output_files,
    step,
    summary_json,
    sweep_csv,
    sweep_data_file,
    sweep_grid,
    sweep_json,
    sweep_output_files,
    sweep_spread,
    thesis_prototype_1,
    thesis_prototype_2,
    toml_value,
    view_snapshot_overrides,
    write_file_atomic,
    write_output_files,
)
from .comparison import compare  # noqa: F401
from .study import SweepResult, run_point, sweep  # noqa: F401
from .viewer import ViewError, view  # noqa: F401

__version__ = "0.2.0"


def write_run_outputs(out_dir: str | _os.PathLike[str], case: Case, result: CaseResult,
                      formats: str | list[str] = "csv", assessment: Assessment | None = None) -> None:
    """Write the files of ``pantosim run --out DIR [--format LIST]`` for a run made in Python.

    With "csv": ``history.csv``, ``snapshots.csv``, ``modes.csv`` and ``modes-shapes.csv``
    (modal) or ``statics.csv`` (FE); with "mat" ``results.mat`` (MATLAB v7.3), with "hdf5"
    ``results.h5``; then ``case.toml`` and ``summary.json`` (last), with the library's own
    writers, so that the directory is the same as the command line writes and
    ``python3 -m pantosim.plot`` reads it. With an ``assessment`` (``pantosim.assess`` of the
    same case), the files of ``pantosim assess --out DIR`` (assessment.json too).
    """
    files = (run_output_files(case, result, formats) if assessment is None
             else assess_output_files(case, result, assessment, formats))
    write_output_files(_os.fspath(out_dir), files)


def statics(case: str | _os.PathLike[str] | Case, overrides: _Any = None) -> LineStatics:
    """The static design of an FE line (``pantosim statics CASE``): dropper lengths and forces,
    support and steady-arm reactions, every wire's static and design heights, the sag per span
    against the cable formula. ``case``: a Case, or a case file or a catenary file alone (read
    with ``overrides``). Raises InputError for a modal catenary (no statics)."""
    if not isinstance(case, Case):
        case = read_case(case, overrides, require_pantographs=False)
    return case_statics(case)


def write_statics_outputs(out_dir: str | _os.PathLike[str], statics: LineStatics) -> None:
    """Write the files of ``pantosim statics --out DIR`` (droppers.csv, registrations.csv,
    supports.csv, sag.csv, heights.csv, statics.json) for a LineStatics."""
    write_output_files(_os.fspath(out_dir), statics_output_files(statics))


def _history_to_dataframe(self: PantographHistory) -> _Any:
    """The history as a pandas DataFrame, columns as in history.csv.

    t_s (s), x_m (m), contact_force_n (N), wire_height_m (m), one ``<body>_m`` column per body
    (m, base to head) and in_contact (bool). Needs pandas.
    """
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - pandas is optional
        raise ImportError("PantographHistory.to_dataframe() needs pandas") from e
    columns: dict[str, _Any] = {
        "t_s": self.time,
        "x_m": self.position,
        "contact_force_n": self.contact_force,
        "wire_height_m": self.wire_height,
    }
    bodies = self.body_displacement
    for i, name in enumerate(self.body_names):
        columns[f"{name}_m"] = bodies[i]
    columns["in_contact"] = self.in_contact
    return pd.DataFrame(columns)


PantographHistory.to_dataframe = _history_to_dataframe  # type: ignore[attr-defined]

__all__ = [
    name
    for name, value in globals().items()
    if not name.startswith("_") and name != "annotations" and not isinstance(value, type(_os))
]
