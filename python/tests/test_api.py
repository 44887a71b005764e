"""The Python API: specs from dicts and attributes, arrays, errors, pickling, the GIL."""

from __future__ import annotations

import copy
import math
import pickle
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import pantosim
from pantosim import _pantosim

SPEC_CLASSES = [
    pantosim.Placement, pantosim.WireSpec, pantosim.SupportSpec, pantosim.DropperSpec,
    pantosim.PointMassSpec, pantosim.ModalSpec, pantosim.FeSpec, pantosim.SpanSpec,
    pantosim.CatenarySpec, pantosim.PantographStageSpec, pantosim.PantographSpec,
    pantosim.StatisticsWindow, pantosim.RunConfig,
]


def test_bindings_match_visit_fields() -> None:
    # Every case key of every spec has an attribute named as its C++ member, and every listed
    # member is reached by a key (python/src/bind_specs*.cpp against visit_fields()).
    assert _pantosim._binding_drift == []


@pytest.mark.parametrize("cls", SPEC_CLASSES)
def test_spec_dict_round_trip(cls) -> None:
    spec = cls()
    d = spec.to_dict()
    assert [f["key"] for f in cls.fields()] == list(d)
    assert cls.from_dict(d) == spec
    assert pickle.loads(pickle.dumps(spec)) == spec
    assert copy.deepcopy(spec) == spec
    assert repr(spec).startswith(cls.__name__ + "(")


def test_case_keys_and_units(proto1: Path) -> None:
    case = pantosim.read_case(proto1)
    run = case.run
    assert run.speed == pytest.approx(200 / 3.6)  # SI attribute
    assert run.to_dict()["speed_kmh"] == 200.0  # case-file units, shown without rounding noise
    assert pantosim.RunConfig.from_dict(run.to_dict()) == run  # exact round trip
    assert case.catenary.wires[1].tension == 28000.0
    assert case.catenary.supports[0].placement.span_boundaries is True
    assert case.catenary.droppers[0].placement.per_span == 6
    # The dict of the whole case makes the same case.
    again = pantosim.Case.from_dict(case.to_dict())
    assert again == case
    assert pantosim.run_case(again).statistics[0] == pantosim.run_case(case).statistics[0]


def test_attribute_edits_act_in_place(proto1: Path) -> None:
    case = pantosim.read_case(proto1)
    case.catenary.wires[1].tension = 30000.0
    case.run.window.x_max = 150.0
    case.pantographs[0].stages[1].mass = 14.0
    assert case.catenary.wires[1].tension == 30000.0
    assert case.run.window.x_max == 150.0
    assert case.pantographs[0].stages[1].mass == 14.0
    same = pantosim.read_case(proto1, {"catenary.wires[1].tension_n": 30000.0,
                                       "run.window.x_max_m": 150.0,
                                       "pantographs[0].stages[1].mass_kg": 14.0})
    assert case == same


def test_specs_from_keywords_and_dicts() -> None:
    wire = pantosim.WireSpec(name="contact", tension=28000.0, linear_density=2.378)
    assert wire == pantosim.WireSpec.from_dict(
        {"name": "contact", "tension_n": 28000, "linear_density_kg_m": 2.378})
    with pytest.raises(TypeError, match="unexpected keyword argument 'tension_n'"):
        pantosim.WireSpec(tension_n=1.0)
    catenary = pantosim.CatenarySpec.from_dict({
        "spans": {"count": 1, "length_m": 50.0},
        "wires": [{"name": "contact", "tension_n": 10000.0, "linear_density_kg_m": 1.0}],
        "modal": {"sine_terms": 10, "num_modes": 4},
    })
    assert catenary.spans.count == 1 and len(catenary.wires) == 1
    model = pantosim.build_catenary(catenary)
    modes = pantosim.compute_modes(model)
    # A taut string: f_m = (m / 2L) sqrt(T / rho).
    expected = [m / (2 * 50.0) * math.sqrt(10000.0) for m in range(1, 5)]
    assert modes.frequencies_hz == pytest.approx(expected, rel=1e-9)


def test_dict_errors_name_the_key() -> None:
    with pytest.raises(pantosim.InputError) as e:
        pantosim.CatenarySpec.from_dict({"wires": [{"name": "a"}, {"tension_n": "high"}]}, "catenary")
    assert e.value.key == "catenary.wires[1].tension_n"
    assert e.value.valid == "expected a number"
    with pytest.raises(pantosim.InputError, match="unknown key; valid keys in run: speed_kmh"):
        pantosim.RunConfig.from_dict({"speed": 200}, "run")
    with pytest.raises(pantosim.InputError, match="expected an integer"):
        pantosim.ModalSpec.from_dict({"sine_terms": 20.0})
    with pytest.raises(pantosim.InputError, match="expected true or false"):
        pantosim.Placement.from_dict({"at_span_boundaries": 1})


def test_modes_as_arrays(quick_run) -> None:
    _, result = quick_run
    modes = result.modes
    n = modes.num_modes()
    assert modes.omega.shape == (n,) and modes.modal_mass.shape == (n,)
    assert modes.coefficients.shape == (modes.num_wires * modes.sine_terms, n)
    assert not modes.omega.flags.writeable
    assert modes.frequencies_hz == pytest.approx(modes.omega / (2 * math.pi))
    x = modes.shape_positions()
    assert len(x) == 16 * modes.sine_terms + 1 and x[0] == 0 and x[-1] == pytest.approx(modes.length)
    shapes = modes.shapes()
    assert shapes.shape == (n, modes.num_wires, len(x))
    assert np.max(np.abs(shapes), axis=(1, 2)) == pytest.approx(np.ones(n))  # the normalisation
    assert modes.shape(0, 1, x[10:12]) == pytest.approx(shapes[0, 1, 10:12])
    with pytest.raises(IndexError):
        modes.frequency_hz(n)


def test_history_as_arrays(quick_run) -> None:
    case, result = quick_run
    h = result.simulation.pantographs[0]
    n = h.num_samples()
    for name in ("time", "position", "contact_force", "wire_height", "in_contact"):
        assert getattr(h, name).shape == (n,)
    assert h.body_displacement.shape == (len(h.body_names), n) == (2, n)
    assert h.body_names == ["frame", "head"]
    assert h.in_contact.dtype == bool
    assert h.contact_force[0] == case.pantographs[0].static_uplift
    df = h.to_dataframe()
    assert list(df.columns) == ["t_s", "x_m", "contact_force_n", "wire_height_m", "frame_m",
                                "head_m", "in_contact"]
    assert len(df) == n
    snaps = result.simulation.snapshots
    assert len(snaps) > 0
    assert snaps[0].wire_displacement.shape == (2, len(result.simulation.snapshot_positions))


def test_statistics_pickle_and_compare(quick_run) -> None:
    _, result = quick_run
    stats = result.statistics[0]
    assert pickle.loads(pickle.dumps(stats)) == stats
    assert pantosim.ContactStatistics.from_dict(stats.to_dict()) == stats


def test_overrides_forms(proto1: Path) -> None:
    forms = [
        {"run.speed_kmh": 225},
        ["run.speed_kmh=225"],
        [("run.speed_kmh", 225)],
        [pantosim.Override("run.speed_kmh", 225)],
        "run.speed_kmh=225",
    ]
    speeds = {pantosim.read_case(proto1, f).run.speed for f in forms}
    assert speeds == {225 / 3.6}
    assert pantosim.toml_value([1, 2.5, True, "messenger"]) == "[1, 2.5, true, messenger]"
    assert pantosim.toml_value(1e-5) == "1e-05"


def test_run_case_releases_the_gil(proto1: Path) -> None:
    # While a run holds no GIL, this thread keeps counting; were the GIL held for the whole
    # run, the count would stop until it ends.
    case = pantosim.read_case(proto1, {"run.time_step_s": 2.5e-4})
    count = 0
    done = threading.Event()

    def work() -> None:
        pantosim.run_case(case)
        done.set()

    start = time.perf_counter()
    worker = threading.Thread(target=work)
    worker.start()
    while not done.is_set():
        count += 1
    worker.join()
    elapsed = time.perf_counter() - start
    assert elapsed > 0.02, "the run was too short to tell"
    assert count > 1000


def test_progress_callback(proto1: Path) -> None:
    seen: list[float] = []
    pantosim.run_case(pantosim.read_case(proto1, {"run.end_m": 30.0}), progress=seen.append)
    assert seen and seen == sorted(seen) and 0 < seen[-1] <= 1.0

    def stop(_: float) -> None:
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        pantosim.run_case(pantosim.read_case(proto1), progress=stop)


def test_builtin_default_case() -> None:
    default = pantosim.default_case()
    assert default.source == "<built-in default>"
    names = [name for name, _ in pantosim.builtin_case_files()]
    assert names[0] == "proto1-200.toml"
