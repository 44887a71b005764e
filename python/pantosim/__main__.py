"""``python3 -m pantosim plot RESULTS_DIR [...]``: the same as ``python3 -m pantosim.plot``."""

from __future__ import annotations

import sys

from .plot import main as _plot_main

USAGE = "usage: python3 -m pantosim plot RESULTS_DIR [--out DIR] [--formats png,svg] [--quiet]"


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if not args or args[0] in ("-h", "--help"):
        print(USAGE)
        return 0 if args else 2
    if args[0] != "plot":
        print(f"pantosim: error: unknown command {args[0]!r}\n{USAGE}", file=sys.stderr)
        return 2
    return _plot_main(args[1:])


if __name__ == "__main__":
    sys.exit(main())
