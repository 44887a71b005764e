"""Prototype #1 against Prototype #2 under the baseline copper catenary at 200 km/h (thesis
Fig. 4.21): both contact forces on one axis, and their statistics side by side.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/compare_pantographs.py [OUT_DIR]

Writes OUT_DIR/compare-pantographs.png and .svg (default: ./pantosim-examples).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pantosim
from pantosim import plot

THESIS = Path(__file__).resolve().parents[1] / "cases" / "thesis"


def main(out_dir: Path) -> None:
    runs = []
    for name in ("proto1-200.toml", "proto2-200.toml"):
        case = pantosim.read_case(THESIS / name)
        runs.append((case, pantosim.run_case(case)))

    print(f"{'pantograph':<36} {'high (N)':>9} {'low (N)':>8} {'mean (N)':>9} {'variation (%)':>14}")
    for case, result in runs:
        s = result.statistics[0]
        print(f"{case.pantographs[0].name:<36} {s.max_n:9.1f} {s.min_n:8.1f} {s.mean_n:9.1f} "
              f"{s.percent_variation:14.1f}")

    labels = [case.pantographs[0].name for case, _ in runs]
    fig = plot.contact_force_overlay(runs, labels=labels, axis="position")
    for path in plot.save(fig, out_dir / "compare-pantographs"):
        print(f"wrote {path}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("pantosim-examples"))
