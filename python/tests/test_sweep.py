"""Sweeps: the library's threads, a concurrent.futures executor and a Dask cluster agree."""

from __future__ import annotations

import json
import logging
import pickle
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

import pantosim

from conftest import QUICK

VARY = {"run.speed_kmh": [150, 200, 250]}


@pytest.fixture(scope="module")
def local(proto1: Path) -> pantosim.SweepResult:
    return pantosim.sweep(str(proto1), VARY, overrides=QUICK)


def test_grid_order_and_values(local: pantosim.SweepResult, proto1: Path) -> None:
    assert local.keys == ["run.speed_kmh"]
    assert local.values("run.speed_kmh") == [150, 200, 250]
    assert not local.errors
    # Each point equals a single run of the same case.
    for point, speed in zip(local, [150, 200, 250]):
        case = pantosim.read_case(proto1, {**QUICK, "run.speed_kmh": speed})
        assert point.statistics == pantosim.run_case(case).statistics


def test_two_keys_first_slowest(proto1: Path) -> None:
    result = pantosim.sweep(str(proto1), ["run.speed_kmh=150:200:50", "catenary.modal.damping_ratio=0.01,0.02"],
                            overrides=QUICK, threads=2)
    got = [(p.overrides[0].value, p.overrides[1].value) for p in result]
    assert got == [("150", "0.01"), ("150", "0.02"), ("200", "0.01"), ("200", "0.02")]


def test_thread_executor_equals_local(local: pantosim.SweepResult, proto1: Path) -> None:
    with ThreadPoolExecutor(max_workers=2) as pool:
        remote = pantosim.sweep(str(proto1), VARY, executor=pool, overrides=QUICK)
    assert remote == local
    assert remote.to_json() == local.to_json()


def test_default_case_on_an_executor() -> None:
    vary = {"run.speed_kmh": [180, 200]}
    local = pantosim.sweep(None, vary, overrides=QUICK)
    with ThreadPoolExecutor(max_workers=2) as pool:
        assert pantosim.sweep(None, vary, executor=pool, overrides=QUICK) == local
        source = pantosim.CaseSource(None, QUICK)
        assert pantosim.sweep(source, vary, executor=pool) == local
    assert not local.errors


def test_points_pickle(local: pantosim.SweepResult) -> None:
    assert pickle.loads(pickle.dumps(local.points)) == local.points


def test_failed_point_carries_its_error(proto1: Path) -> None:
    # A speed the pantograph cannot be checked at fails while running, not while reading.
    result = pantosim.sweep(str(proto1), {"run.time_step_s": [1e-3, 1.0]}, overrides=QUICK)
    assert result[0].error == "" and result[1].error
    assert result.column("max_n")[1] is None


def test_bad_key_raises_before_running(proto1: Path) -> None:
    with pytest.raises(pantosim.InputError):
        pantosim.sweep(str(proto1), {"run.no_such_key": [1, 2]})


def test_files_and_dataframe(local: pantosim.SweepResult, tmp_path: Path) -> None:
    local.write(tmp_path)
    assert json.loads((tmp_path / "sweep.json").read_text()) == json.loads(local.to_json())
    assert (tmp_path / "sweep.csv").read_text() == local.to_csv()
    df = local.to_dataframe()
    assert list(df["run.speed_kmh"]) == [150, 200, 250]
    assert list(df["max_n"]) == local.column("max_n")


CLUSTER_START_S = 60


def test_dask_cluster_equals_local(local: pantosim.SweepResult, proto1: Path) -> None:
    distributed = pytest.importorskip("distributed")

    def start() -> object:
        return distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                        dashboard_address=None, silence_logs=logging.ERROR)

    # Time-boxed: a cluster that does not come up fails the test rather than hanging it.
    starter = ThreadPoolExecutor(max_workers=1)
    try:
        cluster = starter.submit(start).result(timeout=CLUSTER_START_S)
    except TimeoutError:
        pytest.fail(f"the Dask LocalCluster did not start within {CLUSTER_START_S} s")
    finally:
        starter.shutdown(wait=False)
    try:
        with distributed.Client(cluster, timeout="60s") as client:
            remote = pantosim.sweep(str(proto1), VARY, executor=client, overrides=QUICK)
    finally:
        cluster.close()
    assert remote == local
    assert remote.to_json() == local.to_json()


def test_all_cores_means_the_cpus_of_the_affinity_set() -> None:
    # threads=0 / --jobs 0 workers: the CPUs the process may run on, as the OS reports them.
    import os

    assert pantosim.available_cpus() == len(os.sched_getaffinity(0))
