"""Shared fixtures of the Python tests (run by ctest as python_tests, or by hand:
PYTHONPATH=build/release/python PANTOSIM_CLI=build/release/bin/pantosim \
/usr/bin/python3 -m pytest -q python/tests)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

import pantosim

REPO = Path(__file__).resolve().parents[2]

# Overrides that keep a thesis case quick to run and to plot: a short stretch of line, few
# modes, one snapshot a second.
QUICK = {
    "catenary.modal.num_modes": 5,
    "run.end_m": 60.0,
    "run.snapshot_interval_s": 0.25,
    "run.window.x_max_m": 50.0,
}


@pytest.fixture(scope="session")
def cases_dir() -> Path:
    return Path(os.environ.get("PANTOSIM_CASES_DIR", REPO / "cases"))


@pytest.fixture(scope="session")
def proto1(cases_dir: Path) -> Path:
    return cases_dir / "thesis" / "proto1-200.toml"


@pytest.fixture(scope="session")
def cli() -> str:
    """Path of the pantosim command line (PANTOSIM_CLI, set by ctest), or skip."""
    path = os.environ.get("PANTOSIM_CLI") or shutil.which("pantosim")
    if not path or not Path(path).is_file():
        pytest.skip("the pantosim command line is not built (PANTOSIM_CLI unset)")
    return path


@pytest.fixture(scope="session")
def quick_run(proto1: Path):
    """A short Prototype #1 run: (case, result)."""
    case = pantosim.read_case(proto1, QUICK)
    return case, pantosim.run_case(case)


@pytest.fixture(scope="session")
def quick_results_dir(tmp_path_factory: pytest.TempPathFactory, quick_run) -> Path:
    """A results directory of the quick run, written as `pantosim run --out` writes it."""
    out = tmp_path_factory.mktemp("quick-run")
    pantosim.write_run_outputs(out, *quick_run)
    return out
