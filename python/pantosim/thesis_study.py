"""Reproduce the whole of the seed thesis's Chapter 4 and show how far its numbers are from a
converged model: ``pantosim study thesis --out DIR`` runs this module.

    /usr/bin/python3 -m pantosim.thesis_study --out DIR [--cases cases/thesis]
        [--docs docs/validation] [--no-figures] [--jobs N] [--quiet]

The study is ``pantosim.studies.thesis.THESIS_STUDY``: a table of experiment descriptions
(``pantosim.studies``) over ``cases/thesis/reference.toml`` (the thesis's printed numbers and
the tolerance of each check, the file tests/regression/test_thesis.cpp reads too) and the case
files beside it. One runner makes every run they ask for through the pantosim Python API: the
single runs on a thread pool (``pantosim.run_point``; the runs release the GIL), the speed
sweeps through ``pantosim.sweep`` on the library's threads.

It writes into DIR: ``report.md`` and ``index.html`` (one ``pantosim.document`` Document), one
CSV per table (thesis and pantosim side by side, the difference and whether it is within
tolerance) and every figure as PNG and SVG under ``figures/``, named after its thesis figure.
``--docs D`` also writes ``D/thesis.md`` and the PNG figures into ``D/figures/``. The report is
byte-deterministic: no timestamps or timings, fixed float formats; figures use the fixed DPI
and ``svg.hashsalt`` of ``pantosim.plot``. Timings go to stderr.

Exit status: 0 ok (whether or not every check passes: the report says which do not), 2 bad
input (no reference file, a bad reference file or case), 1 anything else.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

from .studies.command import study_main
from .studies.reference import ReferenceFileError
from .studies.thesis import run_study


def main(argv: Sequence[str] | None = None) -> int:
    return study_main(
        argv, name="thesis",
        description="Reproduce the thesis's Chapter 4 and report the differences.",
        default_cases="cases/thesis", cases_help="folder of the thesis case files and reference.toml",
        report="thesis.md", run_study=run_study, file_errors=(ReferenceFileError,))


if __name__ == "__main__":
    sys.exit(main())
