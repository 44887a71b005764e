"""The viewer in a real browser (headless Chromium through chromedriver): the page loads with no
console error, the slider and the play button move the pantographs, the force chart holds every
history sample raw and filtered, overlays and the sweep view render, and a 2 km FE run stays
responsive (time to first draw and per animation step printed). Screenshots of the page go to
PANTOSIM_SCREENSHOT_DIR when it is set (docs/figures/ for the docs; docs/viewer.md).

Run alone: ``ctest --preset release -L browser`` or
``PYTHONPATH=build/release/python PANTOSIM_CLI=build/release/bin/pantosim /usr/bin/python3 -m
pytest -m browser python/tests``. Skipped, with the reason, only where Chromium, chromedriver or
Selenium is missing (CI installs them: scripts/install-deps)."""

from __future__ import annotations

import csv
import json
import os
import subprocess
from collections import Counter
from pathlib import Path
from typing import Any

import pytest

import pantosim
from pantosim import viewer

import browser
from conftest import QUICK

pytestmark = pytest.mark.browser

#: Limits of "responsive" for the 2 km page on a CI machine (measured values: docs/viewer.md).
FIRST_DRAW_LIMIT_S = 20.0
STEP_LIMIT_MS = 100.0


@pytest.fixture(scope="module")
def driver():
    why = browser.missing()
    if why:
        pytest.skip(f"browser tests need Chromium: {why}")
    d = browser.chromium_driver()
    yield d
    d.quit()


@pytest.fixture(scope="module")
def shots(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Where screenshots go: PANTOSIM_SCREENSHOT_DIR, else a scratch folder."""
    chosen = os.environ.get("PANTOSIM_SCREENSHOT_DIR")
    if chosen:
        Path(chosen).mkdir(parents=True, exist_ok=True)
        return Path(chosen)
    return tmp_path_factory.mktemp("screenshots")


def two_pantograph_case(tmp: Path, proto1: Path) -> Path:
    """The thesis baseline with two Prototype #1 pantographs 20 m apart."""
    thesis = proto1.parent
    text = f"""include = [{json.dumps(str(thesis / "baseline-copper.toml"))}]

[[pantographs]]
file = {json.dumps(str(thesis / "prototype-1.toml"))}
name = "leading"

[[pantographs]]
file = {json.dumps(str(thesis / "prototype-1.toml"))}
name = "trailing"
offset_m = 20.0

[run]
speed_kmh = 200.0
time_step_s = 1.0e-3
"""
    path = tmp / "two-pantographs.toml"
    path.write_text(text)
    return path


def run_folder(tmp: Path, name: str, case_file: Path, extra: dict[str, Any]) -> Path:
    """A short run with the frames `run --view` asks for."""
    overrides = {k: v for k, v in QUICK.items() if k != "run.snapshot_interval_s"} | extra
    case = pantosim.read_case(case_file, overrides)
    frames = [(o.key, o.value) for o in pantosim.view_snapshot_overrides(case)]
    case = pantosim.read_case(case_file, list(overrides.items()) + frames)
    out = tmp / name
    pantosim.write_run_outputs(out, case, pantosim.run_case(case))
    return out


@pytest.fixture(scope="module")
def folders(tmp_path_factory: pytest.TempPathFactory, proto1: Path) -> dict[str, Path]:
    tmp = tmp_path_factory.mktemp("viewer-browser")
    case = two_pantograph_case(tmp, proto1)
    out = {
        "run": run_folder(tmp, "run-200", case, {}),
        "slow": run_folder(tmp, "run-150", case, {"run.speed_kmh": 150.0}),
    }
    sweep = tmp / "sweep"
    pantosim.sweep(str(proto1), {"run.speed_kmh": [150, 175, 200]}, overrides=QUICK, out=sweep)
    out["sweep"] = sweep
    return out


def history_rows(folder: Path) -> Counter[str]:
    """Rows of history.csv per pantograph, counted from the file itself."""
    with open(folder / "history.csv", newline="") as f:
        return Counter(row["pantograph"] for row in csv.DictReader(f))


def frame_positions(folder: Path) -> dict[float, list[float]]:
    """Each snapshot time's pantograph positions, from snapshots.csv itself."""
    out: dict[float, list[float]] = {}
    with open(folder / "snapshots.csv", newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = [i for i, h in enumerate(header) if h.startswith("pantograph_")]
        for row in reader:
            out.setdefault(float(row[0]), [float(row[i]) for i in cols])
    return out


# ---- the checks (also run against broken pages below, to show that they fail) ------------------


def check_loads(driver: Any, page: Path) -> dict[str, Any]:
    """The page becomes ready, with no page error and no SEVERE browser log entry."""
    loaded = browser.open_page(driver, page)
    severe = [e for e in loaded["log"] if e.get("level") == "SEVERE"]
    assert not severe, f"browser console errors: {severe}"
    assert not loaded["errors"], f"page errors: {loaded['errors']}"
    assert loaded["ready"], "the viewer never said it was ready"
    return loaded


def check_slider_moves(driver: Any, folder: Path) -> None:
    """Dragging the slider by keyboard moves every pantograph to its snapshot position, and the
    drawn pantograph moves across the chart."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    state = "return window.pantosimView"
    first = driver.execute_script(state + ".drawn.map(d => ({...d}))")
    slider = driver.find_element(By.ID, "time-slider")
    slider.click()  # to the middle of the track: a frame near the middle
    slider.send_keys(Keys.END)
    count = driver.execute_script(state + ".frameCount")
    frame = int(driver.find_element(By.ID, "animation").get_attribute("data-frame"))
    assert frame == count - 1, f"the slider went to frame {frame}, not the last ({count - 1})"
    t = float(driver.find_element(By.ID, "animation").get_attribute("data-time"))
    shown = [float(v) for v in driver.find_element(By.ID, "animation").get_attribute("data-pantograph-x").split(",")]
    positions = frame_positions(folder)
    expected = positions[min(positions, key=lambda s: abs(s - t))]
    assert shown == pytest.approx(expected, abs=1e-3), "pantographs not where the snapshot puts them"
    after = driver.execute_script(state + ".drawn")
    assert after and first, "no pantograph was drawn"
    for a, b in zip(first, after):
        assert b["frame"] == frame, "the pantograph was not redrawn for the new frame"
        assert b["x_m"] > a["x_m"] + 1.0, f"the pantograph did not move along the line: {a} -> {b}"
        if a["px"] is not None and b["px"] is not None:
            assert b["px"] > a["px"] + 5, f"the drawn pantograph did not move: {a} -> {b}"


# ---- the tests -------------------------------------------------------------------------------


def test_a_run_loads_and_its_slider_moves_the_pantographs(driver, folders) -> None:
    page = viewer.view(folders["run"])
    check_loads(driver, page)
    check_slider_moves(driver, folders["run"])
    # Every history sample is in the force chart, raw and filtered.
    rows = history_rows(folders["run"])
    counts = driver.execute_script("return window.pantosimView.forceCounts()")
    assert [c["pantograph"] for c in counts] == list(rows)
    for c in counts:
        assert c["raw"] == rows[c["pantograph"]]
        assert c["filtered"] == rows[c["pantograph"]]
    wires = driver.execute_script("return window.pantosimView.wireCharts()")
    assert [w["wire"] for w in wires] == ["messenger", "contact"]
    # The header names the case by its file name; the full path is only the tooltip.
    from selenium.webdriver.common.by import By

    case_path = json.loads((folders["run"] / "summary.json").read_text(encoding="utf-8"))["case"]
    line = driver.find_element(By.CSS_SELECTOR, "header p.sub")
    assert Path(case_path).name in line.text
    if Path(case_path).is_absolute():
        assert str(Path(case_path).parent) not in line.text
    assert line.get_attribute("title") == case_path


def test_play_advances_the_animation(driver, folders) -> None:
    from selenium.webdriver.common.by import By

    page = viewer.view(folders["run"])
    check_loads(driver, page)
    driver.find_element(By.ID, "play").click()
    driver.implicitly_wait(0)
    import time

    # Playing moves the frame on by itself; on a loaded machine the browser draws fewer frames
    # per second, so wait for ten of them up to 10 s instead of counting those of one second.
    animation = driver.find_element(By.ID, "animation")
    waited = 0.0
    while int(animation.get_attribute("data-frame")) <= 10 and waited < 10.0:
        time.sleep(0.1)
        waited += 0.1
    driver.find_element(By.ID, "play").click()  # pause
    frame = int(animation.get_attribute("data-frame"))
    assert frame > 10, f"{waited:.1f} s of play showed only {frame} frames"
    assert driver.find_element(By.ID, "animation").get_attribute("data-playing") == "0"


def test_two_folders_overlay_with_a_legend(driver, folders, shots) -> None:
    from selenium.webdriver.common.by import By

    page = viewer.view([folders["run"], folders["slow"]], out=folders["run"].parent / "overlay.html")
    check_loads(driver, page)
    counts = driver.execute_script("return window.pantosimView.forceCounts()")
    assert len(counts) == 4  # two folders x two pantographs
    for folder in (folders["run"], folders["slow"]):
        rows = history_rows(folder)
        mine = [c for c in counts if c["run"] == str(folder)]
        assert [c["raw"] for c in mine] == [rows[c["pantograph"]] for c in mine]
        assert [c["filtered"] for c in mine] == [rows[c["pantograph"]] for c in mine]
    legend = driver.find_element(By.ID, "force-chart").text
    for folder in (folders["run"], folders["slow"]):
        assert f"{folder.name}: " in legend  # each folder by its name
    wires = driver.execute_script("return window.pantosimView.wireCharts()")
    assert all(w["series"] == 2 for w in wires)
    driver.execute_script("window.pantosimView.setFrame(Math.floor(window.pantosimView.frameCount * 0.6))")
    driver.save_screenshot(str(shots / "viewer-overlay.png"))


def test_a_sweep_plots_every_statistic_against_its_key(driver, folders, shots) -> None:
    from selenium.webdriver.common.by import By

    page = viewer.view(folders["sweep"])
    check_loads(driver, page)
    charts = driver.execute_script("return window.pantosimView.sweepCharts")
    assert [c["statistic"] for c in charts] == [key for key, _, _ in viewer.SWEEP_STATISTICS]
    for c in charts:
        assert c["points"] == 3, c  # three speeds, one pantograph
    section = driver.find_element(By.ID, "sweep-0")
    driver.execute_script("arguments[0].scrollIntoView()", section)
    section.screenshot(str(shots / "viewer-sweep.png"))


def test_a_2km_fe_run_stays_responsive(driver, cli, cases_dir, tmp_path, shots) -> None:
    """cases/examples/long-line-2km.toml (36 spans, two pantographs, ~45 000 steps) through
    `pantosim run --view`: time to first draw and to step the animation."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    out = tmp_path / "2km"
    subprocess.run([cli, "run", str(cases_dir / "examples" / "long-line-2km.toml"), "--out", str(out), "--view", "--quiet"], check=True)
    page = out / "view.html"
    size_mb = page.stat().st_size / 1e6
    loaded = check_loads(driver, page)
    rows = history_rows(out)
    counts = driver.execute_script("return window.pantosimView.forceCounts()")
    assert [(c["raw"], c["filtered"]) for c in counts] == [(rows[c["pantograph"]],) * 2 for c in counts]
    steps = driver.execute_script("return window.pantosimView.stepTiming(200)")
    Select(driver.find_element(By.ID, "follow")).select_by_index(1)  # follow the leading pantograph
    follow = driver.execute_script("return window.pantosimView.stepTiming(200)")
    Select(driver.find_element(By.ID, "follow")).select_by_index(0)  # the whole line again
    first_draw_s = loaded["timings"]["first_draw_ms"] / 1000
    print(
        f"\n2 km FE run: view.html {size_mb:.1f} MB, {sum(rows.values())} history rows; "
        f"first draw {first_draw_s:.2f} s; animation step median {steps['median_ms']:.1f} ms "
        f"(max {steps['max_ms']:.1f} ms), following a pantograph {follow['median_ms']:.1f} ms"
    )
    assert first_draw_s < FIRST_DRAW_LIMIT_S
    assert steps["median_ms"] < STEP_LIMIT_MS
    assert follow["median_ms"] < STEP_LIMIT_MS
    driver.execute_script("window.pantosimView.setFrame(Math.floor(window.pantosimView.frameCount * 0.45))")
    check_slider_moves(driver, out)
    driver.execute_script("window.pantosimView.setFrame(Math.floor(window.pantosimView.frameCount * 0.45))")
    # Tall enough to show the wires and the force chart in one picture (docs, README).
    driver.set_window_size(browser.WINDOW[0], 1750)
    driver.save_screenshot(str(shots / "viewer-2km.png"))
    driver.set_window_size(*browser.WINDOW)


# ---- the checks fail on a broken page ----------------------------------------------------------


def broken_page(page: Path, tmp: Path, name: str, old: str, new: str) -> Path:
    text = page.read_text(encoding="utf-8")
    assert old in text, f"{old!r} not in the page"
    out = tmp / name
    out.write_text(text.replace(old, new, 1), encoding="utf-8")
    return out


def test_the_checks_fail_on_a_page_that_errors(driver, folders, tmp_path) -> None:
    page = viewer.view(folders["run"], out=tmp_path / "good.html")
    bad = broken_page(page, tmp_path, "throws.html", "setFrame(0);\n  state.timings.build_ms", "setFrame(0); null.x;\n  state.timings.build_ms")
    with pytest.raises(AssertionError):
        check_loads(driver, bad)


def test_the_checks_fail_when_the_animation_does_not_move(driver, folders, tmp_path) -> None:
    page = viewer.view(folders["run"], out=tmp_path / "good.html")
    bad = broken_page(page, tmp_path, "frozen.html", "    state.frame = i;\n", "    i = 0;\n    state.frame = i;\n")
    check_loads(driver, bad)
    with pytest.raises(AssertionError):
        check_slider_moves(driver, folders["run"])
