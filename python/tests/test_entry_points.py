"""Every public entry point of a run, on one modal and one FE case, agrees with run_case() and
with the command line: Python is the library, whatever the catenary method.

The FE case is the 2015 benchmark shortened to four spans (the pantograph runs 120 m); the
modal case is the quick Prototype #1 run. Equality is exact: every path runs the same library
code on the same inputs.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import pantosim

from conftest import QUICK

FE_QUICK = {
    "catenary.spans.count": 4,
    "run.end_m": 120.0,
    "run.window.x_min_m": 55.0,
    "run.window.x_max_m": 110.0,
    "run.output_interval_s": 1.0e-3,
}


def histories_equal(a: pantosim.SimulationResult, b: pantosim.SimulationResult) -> None:
    assert len(a.pantographs) == len(b.pantographs)
    for x, y in zip(a.pantographs, b.pantographs, strict=True):
        for name in ("time", "position", "contact_force", "wire_height", "in_contact"):
            np.testing.assert_array_equal(getattr(x, name), getattr(y, name), err_msg=name)
        np.testing.assert_array_equal(x.body_displacement, y.body_displacement)
    assert len(a.snapshots) == len(b.snapshots)
    for x, y in zip(a.snapshots, b.snapshots, strict=True):
        np.testing.assert_array_equal(x.wire_displacement, y.wire_displacement)


@pytest.fixture(scope="module", params=["modal", "fe"])
def run(request: pytest.FixtureRequest, cases_dir: Path):
    """(case file, overrides, case, run_case result) of a quick run by each method."""
    if request.param == "modal":
        path, overrides = cases_dir / "thesis" / "proto1-200.toml", QUICK
    else:
        path, overrides = cases_dir / "standards" / "benchmark-2015-320.toml", FE_QUICK
    case = pantosim.read_case(path, overrides)
    assert case.catenary.method == request.param
    return path, overrides, case, pantosim.run_case(case)


def test_the_line_is_built_by_the_case_method(run) -> None:
    _, _, case, result = run
    line = pantosim.build_line(case.catenary)
    assert line.method == case.catenary.method == result.line.method
    assert pantosim.build_case_line(case).method == line.method
    if line.method == "modal":
        assert line.fe is None and result.modes is not None
        assert line.modal.modes.frequencies_hz == pytest.approx(result.modes.frequencies_hz, rel=0)
    else:
        assert line.modal is None and result.modes is None
        assert line.fe.model.num_dofs > 0


def test_simulate_and_the_step_loop_equal_run_case(run) -> None:
    _, _, case, result = run
    line = pantosim.build_line(case.catenary)
    histories_equal(pantosim.simulate(line, case.pantographs, case.run), result.simulation)
    model = pantosim.prepare_run(line, case.pantographs, case.run)
    assert model.method == case.catenary.method
    assert model.integrator.scheme == ("rk4" if model.method == "modal" else "hht")
    data = pantosim.make_run_data(model)
    while not pantosim.run_done(model, data):
        pantosim.step(model, data)
    assert data.step_index == model.num_steps == result.simulation.num_steps
    histories_equal(data.result, result.simulation)
    assert data.statistics.steps == result.run_statistics.steps
    for h, s in zip(data.result.pantographs, result.statistics, strict=True):
        assert pantosim.contact_statistics(h, case.run.window) == s


def test_the_fe_statics_and_modes_are_reachable(run) -> None:
    _, _, case, result = run
    if case.catenary.method != "fe":
        pytest.skip("finite-element entry points")
    model = pantosim.build_fe_model(case.catenary)
    statics = pantosim.solve_fe_statics(model)
    assert model.num_dofs == result.line.fe.model.num_dofs
    np.testing.assert_array_equal(statics.displacement, result.line.fe.statics.displacement)
    lengths = [d.length for d in statics.droppers]
    assert lengths == [d.length for d in result.line.fe.statics.droppers]
    assert all(d.taut for d in statics.droppers)
    modes = pantosim.compute_fe_modes(model, statics, 4)
    assert np.all(np.diff(modes.frequencies_hz) >= 0) and modes.frequencies_hz[0] > 0
    # Every mode up to a frequency, counted: as many as listed, and capped with the count kept.
    below = pantosim.compute_fe_modes_below(model, statics, 2.0 * modes.frequencies_hz[3])
    assert below.max_hz == 2.0 * modes.frequencies_hz[3]
    assert below.modes_below == len(below.omega) > 4
    capped = pantosim.compute_fe_modes_below(model, statics, below.max_hz, max_modes=4)
    assert len(capped.omega) == 4 and capped.modes_below == below.modes_below
    np.testing.assert_allclose(capped.frequencies_hz, modes.frequencies_hz, rtol=1e-10)


def test_assess_equals_the_command_line(run, cli: str) -> None:
    path, overrides, case, result = run
    assessment = pantosim.assess(case)
    sets = [a for k, v in overrides.items() for a in ("--set", f"{k}={pantosim.toml_value(v)}")]
    done = subprocess.run([cli, "assess", str(path), *sets, "--json"], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert pantosim.assessment_json(case, assessment) == done.stdout
    assert len(assessment.pantographs) == len(result.statistics)
    assert json.loads(done.stdout)["pass"] == assessment.passed


def test_stored_sweep_and_resume_equal_the_sweep(run, tmp_path: Path) -> None:
    path, overrides, _, _ = run
    vary = {"run.speed_kmh": [150, 200]}
    plain = pantosim.sweep(str(path), vary, overrides=overrides)
    stored = pantosim.sweep(str(path), vary, overrides=overrides, out=tmp_path / "s")
    assert stored == plain
    assert (tmp_path / "s" / "sweep.json").read_text() == plain.to_json()
    # A resumed sweep whose points are all stored runs none and gives the same result.
    (tmp_path / "s" / "points" / "0001.json").unlink()
    resumed = pantosim.sweep(str(path), vary, overrides=overrides, out=tmp_path / "s", resume=True)
    assert resumed == plain
    # Each point is the run of its case.
    case = pantosim.read_case(path, {**overrides, "run.speed_kmh": 200})
    assert plain.points[1].statistics == pantosim.run_case(case).statistics
    frame = plain.to_dataframe()
    assert list(frame["max_n"]) == plain.column("max_n")


def test_every_pantograph_is_in_the_sweep_table(cases_dir: Path) -> None:
    result = pantosim.sweep(str(cases_dir / "examples" / "two-pantographs.toml"),
                            {"run.speed_kmh": [150]}, overrides={"run.end_m": 100.0})
    assert result.num_pantographs == 2
    frame = result.to_dataframe()
    assert frame["max_n_1"][0] == result.points[0].statistics[1].max_n
    assert frame["max_n"][0] == result.points[0].statistics[0].max_n


def test_the_old_integrator_keys_name_their_new_place(cases_dir: Path) -> None:
    path = cases_dir / "standards" / "benchmark-2015-320.toml"
    with pytest.raises(pantosim.InputError) as e:
        pantosim.read_case(path, {"catenary.fe.integrator": "newmark"})
    assert e.value.key == "catenary.fe.integrator"
    assert "run.integrator.scheme" in str(e.value)
