"""The runs a study asks for, and the one runner that makes them.

An experiment names its runs as values (``PointRun``, ``FullRun``, ``SpeedSweep``: a case file
of the study's folder and overrides in the --set grammar); the runner makes each distinct run
once and hands back a mapping from run to result:

    PointRun    ContactStatistics of the first pantograph (a one-point library sweep,
                ``pantosim.run_point``, on the runner's thread pool; the runs release the GIL)
    FullRun     (Case, CaseResult): histories, snapshots and modes, for figures (thread pool)
    SpeedSweep  first-pantograph ContactStatistics per speed, None where a point failed
                (``pantosim.sweep`` on the library's own threads, one sweep after another)

Results are the library's and do not depend on the number of threads.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import available_cpus, parse_override, read_case, run_case, run_point, sweep


@dataclass(frozen=True)
class PointRun:
    """A run of which the first pantograph's statistics are kept."""

    case: str  # file name in the study's folder
    overrides: tuple[str, ...] = ()


@dataclass(frozen=True)
class FullRun:
    """A run kept whole (for figures, histories and modes)."""

    case: str
    overrides: tuple[str, ...] = ()


@dataclass(frozen=True)
class SpeedSweep:
    """The same case at several speeds (km/h)."""

    case: str
    speeds_kmh: tuple[float, ...]
    overrides: tuple[str, ...] = ()


Run = PointRun | FullRun | SpeedSweep


class RunResults:
    """The result of every run, looked up by the run that asked for it."""

    def __init__(self, results: dict[Run, Any]):
        self._results = results

    def __contains__(self, run: Run) -> bool:
        return run in self._results

    def statistics(self, run: PointRun | FullRun) -> Any:
        """ContactStatistics of the first pantograph of a point or a full run."""
        result = self._results[run]
        return result[1].statistics[0] if isinstance(run, FullRun) else result

    def full(self, run: FullRun) -> tuple[Any, Any]:
        """(Case, CaseResult) of a full run."""
        return self._results[run]

    def sweep(self, run: SpeedSweep) -> list[Any]:
        """ContactStatistics per speed (None where the point failed)."""
        return self._results[run]


class Runner:
    """Runs cases of one folder: point and full runs on a thread pool of ``jobs`` threads,
    sweeps on as many library threads. ``jobs`` 0 means every CPU the process may run on."""

    def __init__(self, folder: Path, jobs: int, quiet: bool):
        self.folder = folder
        self.jobs = jobs if jobs > 0 else available_cpus()
        self.quiet = quiet
        self._started = time.perf_counter()

    def log(self, message: str) -> None:
        """A progress line on stderr, with the seconds since the runner started."""
        if not self.quiet:
            print(f"pantosim study: {time.perf_counter() - self._started:6.1f} s  {message}",
                  file=sys.stderr, flush=True)

    def path(self, case: str) -> str:
        return os.fspath(self.folder / case)

    def run_all(self, runs: Iterable[Run]) -> RunResults:
        """Make every distinct run once; point and full runs first, then the sweeps."""
        distinct = list(dict.fromkeys(runs))
        single = [r for r in distinct if not isinstance(r, SpeedSweep)]
        sweeps = [r for r in distinct if isinstance(r, SpeedSweep)]
        results: dict[Run, Any] = {}
        self.log(f"{len(single)} runs on {self.jobs} threads")
        with ThreadPoolExecutor(max_workers=self.jobs) as pool:
            futures = {r: pool.submit(self._run_point if isinstance(r, PointRun) else self._run_full, r)
                       for r in single}
            results.update((r, f.result()) for r, f in futures.items())
        self.log(f"{len(sweeps)} speed sweeps ({sum(len(s.speeds_kmh) for s in sweeps)} points)")
        for s in sweeps:
            results[s] = self._run_sweep(s)
        self.log("runs done")
        return RunResults(results)

    def _run_point(self, run: PointRun) -> Any:
        pairs = [(o.key, o.value) for o in map(parse_override, run.overrides)]
        point = run_point(self.path(run.case), pairs, [])
        if point.error:
            raise RuntimeError(f"{run.case} {list(run.overrides)}: {point.error}")
        return point.statistics[0]

    def _run_full(self, run: FullRun) -> tuple[Any, Any]:
        case = read_case(self.path(run.case), list(run.overrides))
        return case, run_case(case)

    def _run_sweep(self, run: SpeedSweep) -> list[Any]:
        result = sweep(self.path(run.case), {"run.speed_kmh": list(run.speeds_kmh)},
                       overrides=list(run.overrides), threads=self.jobs)
        return [p.statistics[0] if not p.error and p.statistics else None for p in result.points]
