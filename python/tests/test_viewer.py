"""pantosim.view / `pantosim view` / `pantosim run --view` without a browser: the page is one
self-contained file that carries every history sample and the filtered force of the standard
statistics, the same from Python and the command line; bad folders and outputs are refused with
one clear line and nothing written. (The page in a browser: test_viewer_browser.py.)"""

from __future__ import annotations

import base64
import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import pantosim
from pantosim import viewer
from pantosim.results import RunResults

from conftest import QUICK


def embedded(page: Path) -> dict:
    text = page.read_text(encoding="utf-8")
    m = re.search(r'<script type="application/json" id="pantosim-data">(.*?)</script>', text, re.S)
    assert m, "no data in the page"
    return json.loads(m.group(1))


def f32(b64: str) -> np.ndarray:
    return np.frombuffer(base64.b64decode(b64), dtype="<f4")


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory: pytest.TempPathFactory, proto1: Path) -> Path:
    out = tmp_path_factory.mktemp("sweep")
    pantosim.sweep(str(proto1), {"run.speed_kmh": [150, 200]}, overrides=QUICK, out=out)
    return out


def test_the_page_is_self_contained(quick_results_dir: Path, tmp_path: Path) -> None:
    page = pantosim.view(quick_results_dir, out=tmp_path / "view.html")
    text = page.read_text(encoding="utf-8")
    # Nothing is loaded from elsewhere, and the browser is told to load nothing.
    assert not re.search(r"<script[^>]+src=|<link[^>]+href=|<img[^>]+src=\"(?!data:)", text)
    assert "default-src 'none'" in text and "connect-src 'none'" in text
    assert "uPlot (v1.6.32)" in text  # the vendored library, inlined
    # Deterministic: the same folder gives the same bytes.
    again = pantosim.view(quick_results_dir, out=tmp_path / "again.html")
    assert again.read_bytes() == page.read_bytes()


def test_the_page_holds_every_sample_and_the_statistics_filter(quick_results_dir: Path, quick_run, tmp_path: Path) -> None:
    case, result = quick_run
    data = embedded(pantosim.view(quick_results_dir, out=tmp_path / "view.html"))
    (run,) = data["runs"]
    history = result.simulation.pantographs[0]
    p = run["pantographs"][0]
    assert p["num_samples"] == len(history.time)
    np.testing.assert_array_equal(f32(p["force"]), np.asarray(history.contact_force, dtype="<f4"))
    # The filtered force is the library's filter of the standard statistics: its mean and sigma
    # over the window are those pantosim assess reports (the window of the case, x <= 50 m).
    stats = pantosim.assess(case).pantographs[0].statistics
    filtered = pantosim.filtered_contact_force(history.time, history.contact_force)
    np.testing.assert_array_equal(f32(p["filtered"]), filtered.astype("<f4"))
    x = np.asarray(history.position)
    inside = x <= case.run.window.x_max  # the case's window: x <= 50 m from the start
    assert inside.sum() == stats.num_samples
    assert filtered[inside].mean() == pytest.approx(stats.mean, rel=1e-12)
    assert filtered[inside].std() == pytest.approx(stats.std, rel=1e-12)
    assert filtered[inside].max() == pytest.approx(stats.max_filtered.value, rel=1e-12)
    # Frames: every snapshot of the run, with the pantographs' positions.
    frames = run["frames"]
    assert len(frames["times"]) == len(result.simulation.snapshots)
    assert frames["num_points"] == len(result.simulation.snapshot_positions)
    # The layout of summary.json: the thesis baseline's 3 spans, 2 towers, 18 droppers.
    assert len(run["layout"]["span_boundaries_m"]) == 4
    assert len(run["layout"]["supports"]) == 2 and len(run["layout"]["droppers"]) == 18
    # The inputs table: the resolved case, key by key.
    inputs = dict(run["inputs"])
    assert inputs["run.speed_kmh"] == "200.0" and inputs["catenary.wires[1].name"] == '"contact"'


def test_the_fast_snapshot_reader_reads_what_the_results_reader_reads(quick_results_dir: Path) -> None:
    frames = viewer._read_frames(quick_results_dir / "snapshots.csv")
    snaps = RunResults.load(quick_results_dir).snapshots
    np.testing.assert_array_equal(frames.times, [s.time for s in snaps])
    np.testing.assert_array_equal(frames.positions, snaps[0].positions)
    assert list(frames.wires) == list(snaps[0].wires)
    for w, block in frames.wires.items():
        np.testing.assert_array_equal(block, np.stack([s.wires[w] for s in snaps]))
    np.testing.assert_array_equal(frames.pantograph_x, [s.pantograph_positions for s in snaps])


def test_snapshots_over_the_budget_are_thinned_and_said_so(quick_results_dir: Path, tmp_path: Path, monkeypatch) -> None:
    results = RunResults.load(quick_results_dir)
    values = len(results.snapshots) * 2 * len(results.snapshots[0].positions)
    monkeypatch.setattr(viewer, "SNAPSHOT_BUDGET", values // 2)
    (run,) = embedded(pantosim.view(quick_results_dir, out=tmp_path / "view.html"))["runs"]
    frames = run["frames"]
    assert len(frames["times"]) * 2 * frames["num_points"] <= values // 2
    assert any("thinned" in n for n in run["notes"])
    # The force history is never thinned.
    assert run["pantographs"][0]["num_samples"] == len(results.histories[0].time)


def test_a_sweep_gives_every_statistic_of_every_point(sweep_dir: Path) -> None:
    data = embedded(pantosim.view(sweep_dir))
    (sweep,) = data["sweeps"]
    assert sweep["axes"] == [["run.speed_kmh"]]
    assert [p["values"]["run.speed_kmh"] for p in sweep["points"]] == [150, 200]
    stored = json.loads((sweep_dir / "sweep.json").read_text())["points"]
    for p, row in zip(sweep["points"], stored):
        assert p["statistics"][0]["max_n"] == row["max_n"]
        assert p["statistics"][0]["loss_fraction"] is not None
    assert (sweep_dir / "view.html").is_file()


def test_several_folders_go_into_one_page(quick_results_dir: Path, sweep_dir: Path, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    page = pantosim.view([quick_results_dir, sweep_dir])
    assert page == Path("view.html") and page.is_file()
    data = embedded(page)
    # Each folder is named by the shortest tail of its path that tells it from the others.
    assert [r["label"] for r in data["runs"]] == [quick_results_dir.name]
    assert [s["label"] for s in data["sweeps"]] == [sweep_dir.name]


def test_folder_labels_are_the_shortest_distinct_path_tails() -> None:
    from pantosim.viewer import _labels

    assert _labels([Path("/a/x/run"), Path("/a/y/run")]) == ["x/run", "y/run"]
    assert _labels([Path("/a/run-150"), Path("b/run-200")]) == ["run-150", "run-200"]
    assert _labels([Path("/a/run"), Path("/a/run")]) == ["a/run (1)", "a/run (2)"]


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda d: d / "absent", "no such folder"),
        (lambda d: d, "not a pantosim results folder"),
        (lambda d: (d / "history.csv").write_text("pantograph,t_s\n") and d, "incomplete run results"),
        (lambda d: (d / "points").mkdir() or d, "unfinished sweep"),
        (lambda d: (d / "file.txt").write_text("x") and d / "file.txt", "not a file"),
    ],
)
def test_a_folder_that_is_not_a_result_is_refused(tmp_path: Path, quick_results_dir: Path, make, message) -> None:
    bad = make(tmp_path)
    target = tmp_path / "page.html"
    with pytest.raises(pantosim.ViewError, match=message):
        pantosim.view([quick_results_dir, bad], out=target)
    assert not target.exists()


def test_an_existing_page_is_kept_when_the_view_fails(quick_results_dir: Path, tmp_path: Path) -> None:
    target = tmp_path / "view.html"
    target.write_text("before")
    with pytest.raises(pantosim.ViewError):
        pantosim.view([quick_results_dir, tmp_path / "absent"], out=target)
    assert target.read_text() == "before"
    assert [p.name for p in tmp_path.iterdir()] == ["view.html"]  # no temporary left


def test_an_output_that_cannot_be_written_is_refused(quick_results_dir: Path, tmp_path: Path) -> None:
    with pytest.raises(pantosim.ViewError, match="not a directory"):
        pantosim.view(quick_results_dir, out=tmp_path)
    with pytest.raises(pantosim.ViewError, match="existing directory"):
        pantosim.view(quick_results_dir, out=tmp_path / "no" / "view.html")


def test_view_snapshot_overrides_binds_the_library_rule(proto1: Path) -> None:
    case = pantosim.read_case(proto1, {"run.snapshot_interval_s": 0})
    (o,) = pantosim.view_snapshot_overrides(case)
    assert (o.key, float(o.value)) == ("run.snapshot_interval_s", pytest.approx(0.011))
    assert pantosim.view_snapshot_overrides(pantosim.read_case(proto1)) == []


# ---- the command line -------------------------------------------------------------------------


def test_the_command_line_writes_the_same_page(cli: str, quick_results_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "cli.html"
    done = subprocess.run([cli, "view", str(quick_results_dir), "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["view", str(out)]
    assert out.read_bytes() == pantosim.view(quick_results_dir, out=tmp_path / "py.html").read_bytes()


def test_the_command_line_refuses_a_folder_with_one_line(cli: str, tmp_path: Path) -> None:
    done = subprocess.run([cli, "view", str(tmp_path), "--out", str(tmp_path / "v.html")], capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.startswith("pantosim: error: ") and done.stderr.count("\n") == 1, done.stderr
    assert str(tmp_path) in done.stderr
    assert not (tmp_path / "v.html").exists()


def test_run_view_adds_frames_and_writes_the_page(cli: str, proto1: Path, tmp_path: Path) -> None:
    out = tmp_path / "run"
    sets = [a for k, v in QUICK.items() if k != "run.snapshot_interval_s" for a in ("--set", f"{k}={v}")]
    done = subprocess.run([cli, "run", str(proto1), *sets, "--set", "run.snapshot_interval_s=0", "--out", str(out), "--view"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "--view: the case has no snapshots; animating with --set run.snapshot_interval_s=" in done.stderr
    assert f"view               {out / 'view.html'}" in done.stdout
    (run,) = embedded(out / "view.html")["runs"]
    # 60 m at 200 km/h is 1.08 s: 400 frames would be 2.7 ms, rounded up to 3 steps of 1 ms.
    assert run["frames"]["times"][1] == pytest.approx(0.003)
    assert "\nsnapshot_interval_s = 0.003\n" in (out / "case.toml").read_text()  # in [run]
