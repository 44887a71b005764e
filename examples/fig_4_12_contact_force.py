"""Thesis Fig. 4.12: contact force of Prototype #1 at 200 km/h under the baseline copper
catenary (cases/thesis/proto1-200.toml), with the static uplift, the statistics window and any
loss of contact marked.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/fig_4_12_contact_force.py [OUT_DIR]

Writes OUT_DIR/fig-4-12.png and .svg (default: ./pantosim-examples) and prints the statistics.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pantosim
from pantosim import plot

CASE = Path(__file__).resolve().parents[1] / "cases" / "thesis" / "proto1-200.toml"


def main(out_dir: Path) -> None:
    case = pantosim.read_case(CASE)
    result = pantosim.run_case(case)
    stats = result.statistics[0]
    print(f"{case.pantographs[0].name} at {case.run.to_dict()['speed_kmh']:g} km/h:")
    print(f"  high {stats.max_n:.1f} N at x = {stats.x_max_m:.1f} m, low {stats.min_n:.1f} N at "
          f"x = {stats.x_min_m:.1f} m, variation {stats.percent_variation:.1f} %, "
          f"loss of contact: {'yes' if stats.loss_of_contact else 'no'}")
    fig = plot.contact_force((case, result))
    for path in plot.save(fig, out_dir / "fig-4-12"):
        print(f"  wrote {path}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("pantosim-examples"))
