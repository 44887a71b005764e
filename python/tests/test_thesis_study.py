"""`pantosim study thesis`: the committed report docs/validation/thesis.md is what the study
writes today, byte for byte ("no diff when nothing changed"), and the command's errors."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from pantosim import thesis_study

ROOT = Path(__file__).resolve().parents[2]
CASES = Path(os.environ.get("PANTOSIM_CASES_DIR", ROOT / "cases"))
COMMITTED = ROOT / "docs" / "validation" / "thesis.md"


def test_report_equals_the_committed_one_byte_for_byte(tmp_path: Path) -> None:
    # Figures are skipped (--no-figures); the report's text does not depend on them.
    code = thesis_study.main(["--out", str(tmp_path), "--cases", str(CASES / "thesis"),
                              "--no-figures", "--quiet"])
    assert code == 0
    produced = (tmp_path / "report.md").read_bytes()
    assert COMMITTED.is_file(), "docs/validation/thesis.md is missing"
    assert produced == COMMITTED.read_bytes(), (
        "docs/validation/thesis.md is out of date; regenerate it with "
        "`pantosim study thesis --out out/thesis --docs docs/validation`")
    html = (tmp_path / "index.html").read_text(encoding="utf-8")
    assert "Figure 4.15" in html and "<table>" in html
    assert (tmp_path / "checks.csv").read_text(encoding="utf-8").startswith("table,row,quantity")
    assert "OUTSIDE" not in (tmp_path / "checks.csv").read_text(encoding="utf-8")


def test_missing_reference_file_is_an_input_error(tmp_path: Path) -> None:
    assert thesis_study.main(["--out", str(tmp_path / "out"), "--cases", str(tmp_path),
                              "--no-figures", "--quiet"]) == 2


@pytest.mark.skipif("PANTOSIM_CLI" not in os.environ, reason="needs the pantosim command line")
def test_command_line_checks_its_input(tmp_path: Path) -> None:
    cli = os.environ["PANTOSIM_CLI"]
    bad = subprocess.run([cli, "study", "thesis", "--out", str(tmp_path / "o"), "--cases", str(tmp_path)],
                         capture_output=True, text=True)
    assert bad.returncode == 2
    assert "reference.toml" in bad.stderr
    unknown = subprocess.run([cli, "study", "nothing", "--out", str(tmp_path / "o")],
                             capture_output=True, text=True)
    assert unknown.returncode == 2
