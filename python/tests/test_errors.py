"""Bad input raises pantosim.InputError carrying the library's message, key and line."""

from __future__ import annotations

import pickle
import subprocess
from pathlib import Path

import pytest

import pantosim

BAD_CASE = """\
description = "one wire with a negative tension"

[catenary]
name = "bad"

[catenary.spans]
count = 1
length_m = 50.0

[[catenary.wires]]
name = "contact"
tension_n = -5.0
linear_density_kg_m = 1.0

[[pantographs]]
name = "p"
static_uplift_n = 90.0
contact_stiffness_n_m = 80000.0

[[pantographs.stages]]
name = "head"
mass_kg = 10.0
stiffness_n_m = 1000.0

[run]
speed_kmh = 100.0
"""


@pytest.fixture()
def bad_case(tmp_path: Path) -> Path:
    path = tmp_path / "bad.toml"
    path.write_text(BAD_CASE)
    return path


def test_input_error_from_the_library(bad_case: Path) -> None:
    case = pantosim.read_case(bad_case)
    with pytest.raises(pantosim.InputError) as caught:
        pantosim.run_case(case)
    e = caught.value
    assert isinstance(e, ValueError)
    assert e.key == "catenary.wires[0].tension_n"
    assert e.file == str(bad_case)
    assert e.line == 12  # the line of tension_n in BAD_CASE
    assert e.value == "-5"
    assert str(e).startswith(f"{bad_case}:12: catenary.wires[0].tension_n = -5: ")
    assert e.valid in str(e)
    # Attributes survive pickling (errors cross process boundaries in executors).
    again = pickle.loads(pickle.dumps(e))
    assert (again.key, again.line, str(again)) == (e.key, e.line, str(e))


def test_message_equals_cli(cli: str, bad_case: Path) -> None:
    done = subprocess.run([cli, "run", str(bad_case), "--quiet"], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 2
    with pytest.raises(pantosim.InputError) as caught:
        pantosim.run_case(pantosim.read_case(bad_case))
    assert done.stderr == f"pantosim: error: {caught.value}\n"


def test_reader_errors(bad_case: Path) -> None:
    with pytest.raises(pantosim.InputError) as caught:
        pantosim.read_case(bad_case, {"run.speeed_kmh": 3})
    assert caught.value.key.startswith("run.speeed_kmh")
    with pytest.raises(pantosim.InputError) as caught:
        pantosim.parse_case("[run]\nspeed_kmh = 'fast'\n", "inline.toml")
    assert caught.value.file == "inline.toml" and caught.value.line == 2
    with pytest.raises(pantosim.InputError):
        pantosim.parse_override("no equals sign")


def test_simulation_error_type() -> None:
    assert issubclass(pantosim.SimulationError, RuntimeError)
    assert issubclass(pantosim.InputError, ValueError)
