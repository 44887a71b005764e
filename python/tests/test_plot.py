"""Figures and reports: every plot writes a non-empty image of the expected size, output is
deterministic, and the report links every figure."""

from __future__ import annotations

import re
import struct
import subprocess
import sys
from pathlib import Path

import pytest

import pantosim
from pantosim import plot
from pantosim.report import build_report
from pantosim.results import RunResults, SweepData

from conftest import QUICK


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", data[16:24])


def expected_pixels(size: tuple[float, float]) -> tuple[int, int]:
    return round(size[0] * plot.DPI), round(size[1] * plot.DPI)


@pytest.fixture(scope="module")
def results(quick_results_dir: Path) -> RunResults:
    return RunResults.load(quick_results_dir)


@pytest.fixture(scope="module")
def sweep_result(proto1: Path) -> pantosim.SweepResult:
    return pantosim.sweep(str(proto1), {"run.speed_kmh": [150, 200]}, overrides=QUICK)


def test_reader(results: RunResults, quick_run) -> None:
    case, result = quick_run
    assert not results.missing
    h = results.histories[0]
    assert list(h.bodies) == ["frame", "head"]
    assert (h.contact_force == result.simulation.pantographs[0].contact_force).all()
    assert h.static_uplift == 90.0
    assert len(results.snapshots) == len(result.simulation.snapshots)
    assert sorted(results.mode_shapes) == [1, 2, 3, 4, 5]
    assert results.span_boundaries.tolist() == pytest.approx([0, 76.2, 152.4, 228.6])
    # In memory, from the same writers: the same contents.
    direct = RunResults.from_run(case, result)
    assert direct.summary == results.summary
    assert (direct.histories[0].wire_height == h.wire_height).all()


def figures_of(results: RunResults, sweep_result) -> list[tuple[str, object, tuple[float, float]]]:
    out = []
    for k, fig in enumerate(plot.mode_shapes(results)):
        out.append((f"modes-{k}", fig, plot.PAGE_SIZE))
    for k, fig in enumerate(plot.wire_snapshots(results)):
        out.append((f"snapshots-{k}", fig, plot.PAGE_SIZE))
    out.append(("displacements", plot.displacement_history(results), plot.WIDE_SIZE))
    out.append(("force", plot.contact_force(results), plot.WIDE_SIZE))
    out.append(("overlay", plot.contact_force_overlay([results, results], labels=["a", "b"]), plot.WIDE_SIZE))
    out.append(("sweep", plot.sweep_chart(sweep_result), plot.SWEEP_SIZE))
    return out


def test_every_plot_writes_an_image_of_its_size(results: RunResults, sweep_result, tmp_path: Path) -> None:
    figures = figures_of(results, sweep_result)
    assert {name.split("-")[0] for name, _, _ in figures} == {
        "modes", "snapshots", "displacements", "force", "overlay", "sweep"}
    for name, fig, size in figures:
        png, svg = plot.save(fig, tmp_path / name)
        assert png_size(png) == expected_pixels(size), name
        assert svg.stat().st_size > 1000 and svg.read_text().lstrip().startswith("<?xml")


def test_output_is_deterministic(results: RunResults, tmp_path: Path) -> None:
    for k in range(2):
        plot.save(plot.contact_force(results), tmp_path / f"f{k}")
    for ext in ("png", "svg"):
        assert (tmp_path / f"f0.{ext}").read_bytes() == (tmp_path / f"f1.{ext}").read_bytes()
    assert "<dc:date>" not in (tmp_path / "f0.svg").read_text()


def test_inputs_in_all_forms(quick_results_dir: Path, quick_run) -> None:
    for source in (quick_results_dir, str(quick_results_dir), quick_run):
        assert plot.contact_force(source).get_size_inches().tolist() == list(plot.WIDE_SIZE)


def test_report_links_every_figure(quick_results_dir: Path, tmp_path: Path) -> None:
    index = build_report(quick_results_dir, tmp_path / "report")
    page = index.read_text()
    figures = sorted(p.name for p in (tmp_path / "report" / "figures").iterdir())
    assert figures, "no figures written"
    linked = set(re.findall(r'(?:src|href)="figures/([^"]+)"', page))
    assert linked == set(figures)
    stems = {f.rsplit(".", 1)[0] for f in figures}
    assert {"contact-force-0", "displacements-0", "mode-shapes-1-5", "snapshots-1"} <= stems
    assert "Resolved case" in page  # the case text
    assert "<table>" in page


def test_sweep_report(sweep_result, tmp_path: Path) -> None:
    sweep_result.write(tmp_path)
    index = build_report(tmp_path)
    assert (tmp_path / "figures" / "sweep.png").is_file()
    assert 'src="figures/sweep.svg"' in index.read_text()
    from_csv = SweepData.from_csv((tmp_path / "sweep.csv").read_text())
    from_json = SweepData.load(tmp_path)
    assert from_csv.values == from_json.values
    assert (from_csv.statistics["max_n"] == from_json.statistics["max_n"]).all()


def test_module_entry_point(quick_results_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "cli-report"
    done = subprocess.run([sys.executable, "-m", "pantosim.plot", str(quick_results_dir),
                           "--out", str(out), "--formats", "png"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == str(out / "index.html")
    assert not list((out / "figures").glob("*.svg"))
    bad = subprocess.run([sys.executable, "-m", "pantosim", "plot", str(tmp_path / "nothing")],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2
    assert bad.stderr.startswith("pantosim plot: error:")
