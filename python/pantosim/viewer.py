"""The interactive viewer: one self-contained ``view.html`` for pantosim result folders.

``pantosim view DIR [DIR ...] [--out FILE]``, ``pantosim run CASE --out DIR --view`` and, from
Python, ``pantosim.view(dirs, out=None)`` write the same page (docs/viewer.md):

- an animation of the wires from the snapshots, each pantograph and its strips moving along,
  play/pause, a time slider, the whole line or a window following a pantograph;
- the contact force against position, raw and 0-20 Hz filtered (the zero-phase Butterworth of
  the standard statistics, computed by the library: ``pantosim.filtered_contact_force``), the
  statistics window shaded, spans, droppers and supports marked, cursors at the pantographs'
  positions linked to the animation (a click on the force chart moves the animation there);
- several folders overlaid (two pantographs, two speeds, before/after) with a legend;
- for a sweep folder (``pantosim sweep --out``), every statistic against the swept keys;
- the statistics and the case's inputs as tables (differences between folders marked).

The page carries its data and the vendored uPlot (third_party/uplot: pinned version, licence
kept beside it) inline; a Content-Security-Policy forbids it any network access, so it opens
from the file system with no server. The force histories are never decimated; snapshots are
thinned (in space, then in time) only beyond ``SNAPSHOT_BUDGET`` wire values, and the page says
so. The file is written atomically (the library's ``write_file_atomic``).
"""

from __future__ import annotations

import argparse
import base64
import json
import math
import os
import sys
import tomllib
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from . import _pantosim
from .results import RunResults

#: Most wire values (frames x wires x points, over every folder) a page carries.
SNAPSHOT_BUDGET = 2_500_000
#: Snapshots finer than this many points per wire are thinned first (in space) when over budget.
MAX_POINTS = 1001
#: The filter of the standard statistics (docs/statistics.md): 0-20 Hz, 4th order per pass.
CUTOFF_HZ = 20.0
FILTER_ORDER = 4
#: File name of the page next to the results.
PAGE_NAME = "view.html"

#: The statistics of a sweep point (the "contact" object of each pantograph), in page order.
SWEEP_STATISTICS: tuple[tuple[str, str, float], ...] = (
    ("max_n", "maximum force (N)", 1.0),
    ("min_n", "minimum force (N)", 1.0),
    ("mean_n", "mean force (N)", 1.0),
    ("std_n", "standard deviation (N)", 1.0),
    ("percent_variation", "variation (%)", 1.0),
    ("loss_fraction", "loss of contact (% of the window)", 100.0),
    ("loss_events", "loss-of-contact events", 1.0),
    ("x_max_m", "position of the maximum (m)", 1.0),
    ("x_min_m", "position of the minimum (m)", 1.0),
    ("static_uplift_n", "static uplift F0 (N)", 1.0),
)


class ViewError(ValueError):
    """A folder that is not a complete pantosim result, or an output path that cannot be
    written. The message names the path and what would be valid."""


# ---- public entry points ------------------------------------------------------------------------


def view(
    dirs: str | os.PathLike[str] | Iterable[str | os.PathLike[str]],
    out: str | os.PathLike[str] | None = None,
) -> Path:
    """Write the interactive page of result folders and return its path.

    ``dirs``: one folder or several (overlaid), each written by ``pantosim run --out`` (or
    ``pantosim.write_run_outputs``) or ``pantosim sweep --out`` (or ``pantosim.sweep(...,
    out=DIR)``). ``out``: the page; default ``DIR/view.html`` for one folder, ``./view.html``
    for several. Raises ViewError (a ValueError) for a missing or incomplete folder or an
    unwritable ``out``; nothing is written then.
    """
    folders = [Path(dirs)] if isinstance(dirs, (str, os.PathLike)) else [Path(d) for d in dirs]
    if not folders:
        raise ViewError("no results folder given")
    target = Path(out) if out is not None else default_output(folders)
    check_output(target)
    text = page_html(folders)
    _pantosim.write_file_atomic(os.fspath(target), text)
    return target


def default_output(folders: Sequence[Path]) -> Path:
    """``DIR/view.html`` for one folder, ``./view.html`` for several."""
    return folders[0] / PAGE_NAME if len(folders) == 1 else Path(PAGE_NAME)


def check_output(target: Path) -> None:
    """The page must go into an existing directory and not be a directory itself."""
    if target.is_dir():
        raise ViewError(f"--out = {target}: a file path for the page, not a directory")
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise ViewError(f"--out = {target}: a file in an existing directory ({parent} does not exist)")


def page_html(folders: Sequence[Path]) -> str:
    """The whole page for these folders (deterministic: the same folders give the same text)."""
    data = page_data(folders)
    title = "pantosim view: " + ", ".join(item["label"] for item in data["runs"] + data["sweeps"])
    return _render(title, data)


def page_data(folders: Sequence[Path]) -> dict[str, Any]:
    """The data the page shows: {"version", "runs": [...], "sweeps": [...], "notes": [...]}."""
    kinds = [_folder_kind(d) for d in folders]
    labels = _labels(folders)
    run_dirs = [d for d, k in zip(folders, kinds) if k == "run"]
    budget = SNAPSHOT_BUDGET // max(1, len(run_dirs))
    runs, sweeps = [], []
    for d, kind, label in zip(folders, kinds, labels):
        if kind == "run":
            runs.append(_run_data(d, label, budget))
        else:
            sweeps.append(_sweep_data(d, label))
    from . import __version__

    return {"version": __version__, "runs": runs, "sweeps": sweeps}


# ---- folders ------------------------------------------------------------------------------------


def _folder_kind(d: Path) -> str:
    """"run" or "sweep"; ViewError for anything else."""
    if not d.exists():
        raise ViewError(f"{d}: no such folder")
    if not d.is_dir():
        raise ViewError(f"{d}: a results folder (of pantosim run --out or sweep --out), not a file")
    if (d / "summary.json").is_file():
        return "run"
    if (d / "sweep.json").is_file():
        return "sweep"
    if (d / "history.csv").is_file():
        raise ViewError(
            f"{d}: incomplete run results (history.csv but no summary.json, which pantosim "
            "writes last); run the case again with --out"
        )
    if (d / "points").is_dir():
        raise ViewError(
            f"{d}: unfinished sweep (points/ but no sweep.json); finish it with "
            "`pantosim sweep ... --out DIR --resume`"
        )
    raise ViewError(
        f"{d}: not a pantosim results folder (no summary.json or sweep.json); write one with "
        "`pantosim run CASE --out DIR` or `pantosim sweep CASE --vary ... --out DIR`"
    )


def _labels(folders: Sequence[Path]) -> list[str]:
    """Each folder's legend label: the shortest tail of its path that tells it from the others
    (its name, with as many parent folders as needed; numbered if even the paths agree)."""
    parts = [Path(os.path.abspath(d)).parts[1:] for d in folders]  # without the root
    depth = 1
    while True:
        labels = ["/".join(p[-depth:]) or "/" for p in parts]
        if len(set(labels)) == len(labels) or depth >= max(len(p) for p in parts):
            break
        depth += 1
    repeated = {label for label in labels if labels.count(label) > 1}
    return [f"{label} ({i + 1})" if label in repeated else label for i, label in enumerate(labels)]


def _run_data(d: Path, label: str, budget: int) -> dict[str, Any]:
    try:
        # Everything but the snapshots (read below, faster) and the mode shapes (not shown).
        texts = {n: (d / n).read_text(encoding="utf-8") for n in ("summary.json", "history.csv", "case.toml") if (d / n).is_file()}
        r = RunResults.from_texts(texts)
        r.directory = d
        snapshots = _read_frames(d / "snapshots.csv")
    except (OSError, ValueError, KeyError, IndexError) as e:
        raise ViewError(f"{d}: cannot read the results: {e}") from e
    summary = r.summary
    notes: list[str] = []
    if not r.histories:
        raise ViewError(f"{d}: history.csv is missing or empty; run the case again with --out")
    catenary = summary.get("catenary", {})
    wires = list(catenary.get("wires") or r.wire_names)
    layout = summary.get("layout")
    if not isinstance(layout, dict):
        layout = {"span_boundaries_m": r.span_boundaries.tolist(), "supports": [], "droppers": []}
        notes.append("summary.json has no layout (an older pantosim): spans from case.toml, no droppers or supports marked")
    entries = summary.get("pantographs", [])
    pantographs = [_pantograph_data(h, entries[i] if i < len(entries) else {}, notes) for i, h in enumerate(r.histories)]
    windows = [p["window"] for p in pantographs if p["window"]]
    span = (min(w["t_min"] for w in windows), max(w["t_max"] for w in windows)) if windows else None
    frames = _frames_data(snapshots, wires, budget, span, notes)
    if frames is None:
        notes.append(
            "no snapshots in this folder: the wires are not animated (run with --view, or set "
            "run.snapshot_interval_s)"
        )
    return {
        "label": label,
        "case": summary.get("case", ""),
        "title": r.title,
        "catenary": {k: catenary.get(k) for k in ("name", "length_m", "num_spans", "contact_wire", "wave_speed_m_s")},
        "run": summary.get("run", {}),
        "wires": wires,
        "contact_wire": catenary.get("contact_wire", wires[-1] if wires else ""),
        "layout": layout,
        "pantographs": pantographs,
        "frames": frames,
        "inputs": _flatten_case(r.case_text),
        "notes": notes,
    }


def _pantograph_data(h: Any, entry: dict[str, Any], notes: list[str]) -> dict[str, Any]:
    n = len(h.time)
    stats = h.statistics or {}
    filtered = None
    if n > 1:
        try:
            filtered = _pantosim.filtered_contact_force(h.time, h.contact_force, CUTOFF_HZ, FILTER_ORDER)
        except ValueError as e:  # InputError: sampled too coarsely for a 20 Hz filter
            notes.append(f"{h.name}: no filtered force ({e})")
    window = None
    if "window_start_s" in stats and "window_end_s" in stats and n > 0:
        t0, t1 = float(stats["window_start_s"]), float(stats["window_end_s"])
        window = {
            "t_min": t0,
            "t_max": t1,
            "x_min": float(np.interp(t0, h.time, h.position)),
            "x_max": float(np.interp(t1, h.time, h.position)),
        }
    head_name = list(h.bodies)[-1] if h.bodies else None
    head = h.bodies[head_name] if head_name else h.wire_height
    uplift = entry.get("uplift", {})
    return {
        "name": h.name,
        "offset_m": float(entry.get("offset_m", h.offset) or 0.0),
        "static_uplift_n": _finite(uplift.get("total_n", h.static_uplift)),
        "strips": [
            {"name": s.get("name", ""), "offset_m": float(s.get("offset_m", 0.0))} for s in entry.get("strips", [])
        ],
        "num_samples": n,
        "time": _f32(h.time),
        "position": _f32(h.position),
        "force": _f32(h.contact_force),
        "filtered": _f32(filtered) if filtered is not None else None,
        "head": _f32(head),
        "wire_height": _f32(h.wire_height),
        "head_body": head_name or "wire",
        "window": window,
        "statistics": {k: v for k, v in stats.items() if not isinstance(v, (list, dict))},
        "loss_events": len(stats.get("loss_events", [])),
    }


class Frames:
    """snapshots.csv as arrays: every frame's time, the sample points, each wire's displacement
    (frames x points, m) and the pantographs' positions (frames x pantographs, m)."""

    def __init__(self, times: np.ndarray, positions: np.ndarray, wires: dict[str, np.ndarray], pantograph_x: np.ndarray):
        self.times, self.positions, self.wires, self.pantograph_x = times, positions, wires, pantograph_x


def _read_frames(path: Path) -> Frames | None:
    """snapshots.csv (report/writers.hpp: t_s, wire, x_m, displacement_m, pantograph_<i>_x_m; one
    row per frame, wire and point, in that order), with pandas' C reader when it is installed
    (a 2 km run's file is ~60 MB), else the results reader (pantosim.results)."""
    if not path.is_file():
        return None
    try:
        import pandas as pd
    except ImportError:
        pd = None
    if pd is None:
        snaps = RunResults.from_texts({"snapshots.csv": path.read_text(encoding="utf-8")}).snapshots
        if not snaps:
            return None
        return Frames(
            np.array([s.time for s in snaps]),
            np.asarray(snaps[0].positions, dtype=float),
            {w: np.stack([s.wires[w] for s in snaps]) for w in snaps[0].wires},
            np.array([s.pantograph_positions for s in snaps], dtype=float).reshape(len(snaps), -1),
        )
    table = pd.read_csv(path, dtype={"wire": str}, keep_default_na=False, na_values=[""], float_precision="round_trip")
    if table.empty or not {"t_s", "wire", "x_m", "displacement_m"} <= set(table.columns):
        return None
    t = table["t_s"].to_numpy(float)
    wire = table["wire"].to_numpy(object)
    starts = np.flatnonzero(np.r_[True, (t[1:] != t[:-1]) | (wire[1:] != wire[:-1])])
    names = list(dict.fromkeys(wire[starts[: len(starts)]]))
    num_points = (starts[1] if len(starts) > 1 else len(t)) - starts[0]
    if len(t) % (num_points * len(names)) != 0 or np.any(np.diff(np.r_[starts, len(t)]) != num_points):
        raise ValueError(f"{path}: every frame and wire must have the same points")
    num_frames = len(t) // (num_points * len(names))
    y = table["displacement_m"].to_numpy(float).reshape(num_frames, len(names), num_points)
    columns = [c for c in table.columns if c.startswith("pantograph_") and c.endswith("_x_m")]
    first_rows = np.arange(num_frames) * num_points * len(names)
    return Frames(
        t[first_rows],
        table["x_m"].to_numpy(float)[:num_points],
        {w: y[:, i, :] for i, w in enumerate(names)},
        table[columns].to_numpy(float)[first_rows] if columns else np.zeros((num_frames, 0)),
    )


def _frames_data(
    snaps: Frames | None, wires: list[str], budget: int, window: tuple[float, float] | None, notes: list[str]
) -> dict[str, Any] | None:
    """The snapshots as frames, thinned to `budget` wire values; each wire's range over all
    frames and over the frames in `window` (s: the statistics windows of the pantographs)."""
    if snaps is None or len(snaps.times) == 0:
        return None
    positions = snaps.positions
    names = [w for w in wires if w in snaps.wires] or list(snaps.wires)
    num_frames, num_points = len(snaps.times), len(positions)
    point_step, frame_step = 1, 1
    if num_frames * len(names) * num_points > budget and num_points > MAX_POINTS:
        point_step = math.ceil(num_points / MAX_POINTS)
    kept_points = math.ceil(num_points / point_step)
    while math.ceil(num_frames / frame_step) * len(names) * kept_points > budget:
        frame_step += 1
    if point_step > 1 or frame_step > 1:
        notes.append(
            f"snapshots thinned for the page: every {_ordinal(point_step)} of {num_points} points along the "
            f"line and every {_ordinal(frame_step)} of {num_frames} frames (the force histories are complete)"
        )
    idx = np.arange(0, num_points, point_step)
    times = snaps.times[::frame_step]
    data = {}
    ranges, window_ranges = {}, {}
    in_window = (times >= window[0] - 1e-9) & (times <= window[1] + 1e-9) if window else np.ones(len(times), bool)
    for w in names:
        block = snaps.wires[w][::frame_step][:, idx]
        data[w] = _f32(block.ravel())
        ranges[w] = _range(block)
        window_ranges[w] = _range(block[in_window]) if in_window.any() else ranges[w]
    pantograph_x = snaps.pantograph_x[::frame_step]
    return {
        "times": [float(t) for t in times],
        "positions": _f32(positions[idx]),
        "num_points": len(idx),
        "wires": data,
        "ranges_m": ranges,
        "window_ranges_m": window_ranges,
        "pantograph_x": _f32(pantograph_x.ravel()) if pantograph_x.size else None,
        "num_pantographs": pantograph_x.shape[1] if pantograph_x.ndim == 2 else 0,
        "source_frames": num_frames,
        "source_points": num_points,
    }


# ---- sweeps -------------------------------------------------------------------------------------


def _sweep_data(d: Path, label: str) -> dict[str, Any]:
    try:
        obj = json.loads((d / "sweep.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise ViewError(f"{d / 'sweep.json'}: cannot read it: {e}") from e
    vary = obj.get("vary", [])
    keys = [v["key"] for v in vary]
    rows = obj.get("points", [])
    # The axes of the grid: each --vary key, and the zipped keys together as one.
    axes = [[v["key"]] for v in vary if not v.get("zip")]
    zipped = [v["key"] for v in vary if v.get("zip")]
    if zipped:
        axes.append(zipped)
    stored = _stored_points(d, len(rows))
    points = []
    for i, row in enumerate(rows):
        values = {k: row.get(k) for k in keys}
        error = row.get("error") or ""
        per_pantograph = stored[i] if stored[i] is not None else ([row] if not error else [])
        points.append(
            {
                "values": values,
                "error": error,
                "statistics": [_point_statistics(s) for s in per_pantograph],
            }
        )
    num_pantographs = max((len(p["statistics"]) for p in points), default=0)
    notes = []
    if any(s is None for s in stored) and rows:
        notes.append("points/ is missing or partial: statistics of the first pantograph only (sweep.json)")
    return {
        "label": label,
        "case": obj.get("case", ""),
        "overrides": obj.get("overrides", []),
        "keys": keys,
        "axes": axes,
        "points": points,
        "num_pantographs": num_pantographs,
        "statistics": [{"key": k, "label": text} for k, text, _ in SWEEP_STATISTICS],
        "notes": notes,
    }


def _stored_points(d: Path, count: int) -> list[list[dict[str, Any]] | None]:
    """Each grid point's statistics of every pantograph, from points/NNNN.json (None where the
    file is missing or unreadable)."""
    out: list[list[dict[str, Any]] | None] = [None] * count
    for i in range(count):
        p = d / "points" / _pantosim_point_name(i)
        try:
            out[i] = json.loads(p.read_text(encoding="utf-8")).get("statistics", [])
        except (OSError, ValueError):
            out[i] = None
    return out


def _pantosim_point_name(index: int) -> str:
    return f"{index:04d}.json"  # sweep_point_file_name() of report/writers.hpp


def _point_statistics(s: dict[str, Any]) -> dict[str, float | None]:
    out: dict[str, float | None] = {}
    for key, _, scale in SWEEP_STATISTICS:
        value = s.get(key)
        if key == "loss_events":
            value = len(value) if isinstance(value, list) else None
        out[key] = None if value is None or isinstance(value, bool) else _finite(float(value) * scale)
    return out


# ---- helpers ------------------------------------------------------------------------------------


def _range(values: np.ndarray) -> list[float]:
    finite = values[np.isfinite(values)]
    return [float(finite.min()), float(finite.max())] if finite.size else [0.0, 0.0]


def _f32(values: Any) -> str:
    """Little-endian float32 values as base64 (the page decodes them into a Float32Array)."""
    a = np.ascontiguousarray(np.asarray(values, dtype="<f4"))
    return base64.b64encode(a.tobytes()).decode("ascii")


def _finite(value: Any) -> float | None:
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def _ordinal(n: int) -> str:
    if n == 1:
        return "one"
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def _flatten_case(text: str) -> list[list[str]]:
    """The resolved case as [key, value] rows: dotted keys, arrays of tables indexed
    (``catenary.wires[1].tension_n``), values as TOML writes them."""
    if not text:
        return []
    try:
        table = tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        return []
    rows: list[list[str]] = []

    def walk(prefix: str, value: Any) -> None:
        if isinstance(value, dict):
            for k, v in value.items():
                walk(f"{prefix}.{k}" if prefix else k, v)
        elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            for i, v in enumerate(value):
                walk(f"{prefix}[{i}]", v)
        else:
            rows.append([prefix, _toml_text(value)])

    walk("", table)
    return rows


def _toml_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_text(v) for v in value) + "]"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ("nan" if math.isnan(value) else ("inf" if value > 0 else "-inf"))
    return str(value)


def _asset(*parts: str) -> str:
    """An asset of the page: the package's copy (build tree, install), else the source tree's."""
    here = Path(__file__).resolve().parent
    if parts[0] == "uplot":
        candidates = [here / "_vendor" / "uplot" / parts[1], here.parents[1] / "third_party" / "uplot" / parts[1]]
    else:
        candidates = [here / "viewer_assets" / parts[0]]
    for c in candidates:
        if c.is_file():
            return c.read_text(encoding="utf-8")
    raise ViewError(f"the viewer's asset {'/'.join(parts)} is missing (looked in {', '.join(map(str, candidates))})")


def _script_json(data: Any) -> str:
    """JSON safe inside <script>: no "</" (closes the element) and no U+2028/9."""
    text = json.dumps(data, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return text.replace("</", "<\\/").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")


def _render(title: str, data: dict[str, Any]) -> str:
    import html as _html

    csp = (
        "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
        "img-src data: blob:; connect-src 'none'"
    )
    return "".join(
        [
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n",
            f'<meta http-equiv="Content-Security-Policy" content="{csp}">\n',
            '<meta name="viewport" content="width=device-width, initial-scale=1">\n',
            f'<meta name="generator" content="pantosim {_html.escape(str(data["version"]))}">\n',
            f"<title>{_html.escape(title)}</title>\n",
            "<style>\n",
            _asset("uplot", "uPlot.min.css"),
            "\n",
            _asset("viewer.css"),
            "</style>\n</head>\n<body>\n",
            '<noscript>This page needs JavaScript (it draws the charts in the browser; nothing is fetched).</noscript>\n',
            '<div id="app"></div>\n',
            '<script type="application/json" id="pantosim-data">',
            _script_json(data),
            "</script>\n",
            "<script>\n",
            _asset("uplot", "uPlot.iife.min.js"),
            "\n</script>\n<script>\n",
            _asset("viewer.js"),
            "</script>\n</body>\n</html>\n",
        ]
    )


# ---- command line -------------------------------------------------------------------------------


def main(argv: Sequence[str] | None = None) -> int:
    """``python3 -m pantosim view DIR [DIR ...] [--out FILE] [--quiet]`` (``pantosim view``).

    Exit status 0 on success, 2 for a folder that is not a complete result or an unwritable
    ``--out`` (one line ``pantosim: error: ...``), 1 on any other error.
    """
    parser = argparse.ArgumentParser(
        prog="pantosim view",
        description="Write view.html, an interactive page of pantosim result folders "
        "(pantosim run --out, pantosim sweep --out) that opens without a server or network.",
    )
    parser.add_argument("results_dirs", metavar="RESULTS_DIR", nargs="+")
    parser.add_argument("--out", metavar="FILE", help="the page (default RESULTS_DIR/view.html; ./view.html for several)")
    parser.add_argument("--quiet", "-q", action="store_true", help="print nothing on success")
    args = parser.parse_args(argv)
    try:
        path = view(args.results_dirs, args.out)
    except ViewError as e:
        print(f"pantosim: error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - one line, as the C++ command line
        print(f"pantosim: error: {e}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(f"{'view':<19}{path}")
    return 0
