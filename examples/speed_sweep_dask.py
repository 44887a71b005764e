"""A speed sweep of Prototype #1 (thesis Figs 4.15-4.16) run on a local Dask cluster.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/speed_sweep_dask.py [OUT_DIR]

Starts dask.distributed.LocalCluster with two worker processes, runs one task per speed with
pantosim.sweep(..., executor=client), checks that the result equals the library's own
multi-threaded sweep bit for bit, and writes OUT_DIR/speed-sweep/{sweep.csv, sweep.json,
index.html, figures/sweep.png, figures/sweep.svg}. The same code runs on any Dask cluster whose
workers can read the case files at the same path (pass its address to Client()).
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import pantosim
from pantosim.report import build_report

CASE = Path(__file__).resolve().parents[1] / "cases" / "thesis" / "proto1-200.toml"
SPEEDS = "150:250:12.5"  # km/h, as `pantosim sweep --vary run.speed_kmh=150:250:12.5`


def main(out_dir: Path) -> None:
    from dask.distributed import Client, LocalCluster

    vary = {"run.speed_kmh": SPEEDS}
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        result = pantosim.sweep(str(CASE), vary, executor=client)
    local = pantosim.sweep(str(CASE), vary)
    assert result == local, "the Dask sweep differs from the local one"

    print(f"{'speed (km/h)':>12}  {'high (N)':>9}  {'low (N)':>8}  {'variation (%)':>13}")
    for speed, point in zip(result.values("run.speed_kmh"), result):
        if point.error:
            print(f"{speed:>12}  error: {point.error}")
            continue
        s = point.statistics[0]
        flag = "  loss of contact" if s.loss_of_contact else ""
        print(f"{speed:>12}  {s.max_n:9.1f}  {s.min_n:8.1f}  {s.percent_variation:13.1f}{flag}")

    target = out_dir / "speed-sweep"
    result.write(target)  # sweep.csv and sweep.json, as `pantosim sweep --out`
    print(f"wrote {build_report(target)}")


if __name__ == "__main__":  # required: Dask starts its workers by re-importing this module
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("pantosim-examples"))
