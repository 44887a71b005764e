"""Line features from Python: statics of an FE line equal to ``pantosim statics``, the expanded
layout helpers, per-wire forces through an overlap, the lateral contact on a staggered line, and
the spread of a Monte Carlo sweep over seeds."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import pantosim


def test_statics_equal_the_command_line(cases_dir: Path, cli: str, tmp_path: Path) -> None:
    case = cases_dir / "examples" / "staggered.toml"
    statics = pantosim.statics(case)
    assert len(statics.droppers) == 90
    assert len(statics.registrations) == 9
    assert all(abs(r.height) < 1e-9 for r in statics.registrations)
    out = subprocess.run([cli, "statics", str(case), "--json"], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == json.loads(pantosim.statics_json(statics))
    pantosim.write_statics_outputs(tmp_path, statics)
    assert (tmp_path / "statics.json").read_text() == pantosim.statics_json(statics)
    # A catenary file alone reads too.
    alone = pantosim.statics(cases_dir / "standards" / "benchmark-2015-catenary.toml")
    assert len(alone.droppers) == 90 and not alone.registrations


def test_statics_of_a_modal_case_raise_naming_the_method(proto1: Path) -> None:
    with pytest.raises(pantosim.InputError) as e:
        pantosim.statics(proto1)
    assert e.value.key == "catenary.method"


def test_expand_layout_names_the_sections_and_stitch_wires(cases_dir: Path) -> None:
    overlap = pantosim.read_case(cases_dir / "examples" / "overlap.toml")
    wires = [w.name for w in pantosim.expand_layout(overlap.catenary).wires]
    assert wires == ["messenger", "contact", "messenger #2", "contact #2"]
    stitched = pantosim.read_case(cases_dir / "examples" / "stitched.toml")
    names = [w.name for w in pantosim.expand_layout(stitched.catenary).wires]
    assert names[:2] == ["messenger", "contact"]
    assert names[2:] == [f"messenger stitch {k}" for k in range(1, 10)]


def test_overlap_forces_per_wire_sum_to_the_total(cases_dir: Path) -> None:
    case = pantosim.read_case(cases_dir / "examples" / "overlap.toml", {"run.end_m": 350.0})
    result = pantosim.run_case(case)
    h = result.simulation.pantographs[0]
    assert h.wire_names == ["contact", "contact #2"]
    forces = h.wire_force
    assert forces.shape == (2, h.num_samples())
    np.testing.assert_allclose(forces.sum(axis=0), h.contact_force, rtol=0, atol=1e-9)
    assert np.min(forces, axis=0).max() > 0.2 * h.static_uplift  # both wires carry it somewhere


def test_lateral_contact_on_a_staggered_line(cases_dir: Path) -> None:
    case = pantosim.read_case(cases_dir / "examples" / "staggered.toml")
    result = pantosim.run_case(case)
    h = result.simulation.pantographs[0]
    lateral = h.lateral_position
    assert lateral.shape == (1, h.num_samples())
    assert np.abs(lateral).max() <= 0.2 + 1e-12
    stats = result.lateral[0][0]
    assert stats.within_width  # +-0.2 m within a 1.0 m working width
    assert stats.working_width == 1.0
    assert len(stats.edges) == len(stats.work) + 1 == 21
    summary = json.loads(pantosim.summary_json(case, result))
    assert summary["pantographs"][0]["lateral"][0]["range_m"] == pytest.approx(stats.range)


def test_monte_carlo_spread_over_seeds(proto1: Path, tmp_path: Path) -> None:
    case_file = tmp_path / "irregular.toml"
    case_file.write_text(
        f"include = ['{proto1}']\n"
        "[[catenary.irregularities]]\nrms_m = 0.002\nmin_wavelength_m = 2.0\nmax_wavelength_m = 20.0\n"
    )
    sweep = pantosim.sweep(case_file, {"catenary.irregularities[0].seed": [1, 2, 3, 4, 5]})
    spread = sweep.spread("catenary.irregularities[0].seed")
    assert len(spread) == 1 and spread[0].num_points == 5
    stds = [p.statistics[0].std_n for p in sweep.points]
    s = {st.name: st for st in spread[0].statistics}["std_n"]
    assert s.mean == pytest.approx(np.mean(stds))
    assert s.std == pytest.approx(np.std(stds, ddof=1))
    assert s.median == pytest.approx(np.median(stds))
    assert s.p95 == pytest.approx(np.percentile(stds, 95))
    assert len(set(stds)) == 5  # every seed a different line
    frame = sweep.spread_dataframe("catenary.irregularities[0].seed")
    assert list(frame.columns[:3]) == ["pantograph", "statistic", "n"]


def test_moving_window_runs_from_python_as_from_the_command_line(cases_dir: Path, cli: str) -> None:
    # The 2 km example's moving window on 18 spans: the same statistics as `pantosim run`, and the
    # window (FeSpec.moving_window_*) settable on the spec itself.
    case_file = cases_dir / "examples" / "long-line-2km.toml"
    set_ = {"catenary.spans.count": 18, "run.end_m": 990.0, "run.window.x_min_m": 385.0,
            "run.window.x_max_m": 605.0}
    case = pantosim.read_case(case_file, set_)
    assert case.catenary.fe.moving_window_ahead == 350.0
    assert case.catenary.fe.moving_window_behind == 250.0
    assert case.catenary.fe.moving_window_absorbing == 100.0
    windowed = pantosim.run_case(case)
    assert windowed.run_statistics.factorizations > 9  # the window moved
    args = [cli, "run", str(case_file), "--json"]
    for key, value in set_.items():
        args += ["--set", f"{key}={value}"]
    out = json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout)
    for s, p in zip(windowed.statistics, out["pantographs"]):
        assert s.max_n == p["contact"]["max_n"] and s.std_n == p["contact"]["std_n"]
    case.catenary.fe.moving_window_ahead = 0.0
    case.catenary.fe.moving_window_behind = 0.0
    whole = pantosim.run_case(case)
    assert whole.run_statistics.factorizations == 1
    for w, s in zip(whole.statistics, windowed.statistics):
        assert abs(s.std_n - w.std_n) <= 0.01 * w.std_n


def test_two_threads_give_the_same_run_bit_for_bit(cases_dir: Path) -> None:
    # RunConfig.threads (case key run.threads) shares the FE step between two threads; the
    # histories are the same to the last bit.
    case = pantosim.read_case(cases_dir / "standards" / "benchmark-2015-320.toml",
                              {"run.end_m": 120.0, "run.window.x_min_m": 20.0,
                               "run.window.x_max_m": 120.0})
    assert case.run.threads == 1
    one = pantosim.run_case(case)
    case.run.threads = 2
    two = pantosim.run_case(case)
    assert one.run_statistics.team_steps == 0
    # The run chooses per stretch of steps whether the second thread pays; it measures the first
    # 20 steps with it, whatever it finds (with two CPUs to run on; with one it makes no team).
    if len(os.sched_getaffinity(0)) >= 2:
        assert 20 <= two.run_statistics.team_steps <= two.run_statistics.steps
    else:
        assert two.run_statistics.team_steps == 0
    for h1, h2 in zip(one.simulation.pantographs, two.simulation.pantographs):
        assert np.array_equal(np.asarray(h1.contact_force), np.asarray(h2.contact_force))
        assert np.array_equal(np.asarray(h1.wire_height), np.asarray(h2.wire_height))
    case.run.threads = 0
    with pytest.raises(pantosim.InputError) as e:
        pantosim.run_case(case)
    assert e.value.key == "run.threads"
