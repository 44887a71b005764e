"""The command line of a study (``pantosim study thesis|standards``): the same options and the
same error handling for each, as the C++ command line reports errors (one line, exit 2 for bad
input, 1 for anything else)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from .. import InputError

#: run_study(cases, out, docs, figures, jobs, quiet) -> exit code
RunStudy = Callable[[Path, Path, "Path | None", bool, int, bool], int]


def study_main(argv: Sequence[str] | None, *, name: str, description: str, default_cases: str,
               cases_help: str, report: str, run_study: RunStudy,
               file_errors: tuple[type[Exception], ...] = ()) -> int:
    """Parse `argv` for the study `name`, run it, and turn its errors into one line on stderr.
    `report` names the Markdown file the study writes under --docs; `file_errors` are the
    study's own errors in its input files (reported like InputError, exit 2)."""
    parser = argparse.ArgumentParser(prog=f"pantosim study {name}", description=description)
    parser.add_argument("--out", required=True, metavar="DIR")
    parser.add_argument("--cases", default=default_cases, metavar="DIR", help=cases_help)
    parser.add_argument("--docs", metavar="DIR",
                        help=f"also write DIR/{report} and DIR/figures/*.png")
    parser.add_argument("--no-figures", action="store_true", help="tables and report only")
    parser.add_argument("--jobs", "-j", type=int, default=0, help="threads (0 = all cores)")
    parser.add_argument("--quiet", "-q", action="store_true")
    args = parser.parse_args(argv)
    try:
        return run_study(Path(args.cases), Path(args.out), Path(args.docs) if args.docs else None,
                         not args.no_figures, args.jobs, args.quiet)
    except (FileNotFoundError, InputError, *file_errors) as e:
        print(f"pantosim study: error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - one line, as the C++ command line
        print(f"pantosim study: error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
