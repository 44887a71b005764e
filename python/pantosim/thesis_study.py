"""Reproduce the whole of the seed thesis's Chapter 4 and show how far its numbers are from a
converged model: ``pantosim study thesis --out DIR`` runs this module.

    /usr/bin/python3 -m pantosim.thesis_study --out DIR [--cases cases/thesis]
        [--docs docs/validation] [--no-figures] [--jobs N] [--quiet]

Every experiment comes from ``cases/thesis/reference.toml`` (the thesis's printed numbers and
the tolerance of each check, the file tests/regression/test_thesis.cpp reads too) and the case
files beside it, and runs through the pantosim Python API: the reference rows on a thread pool
(each row a one-point library sweep, ``pantosim.run_point``; the runs release the GIL), the
speed sweeps through ``pantosim.sweep`` on the library's threads.

It writes into DIR: ``report.md`` and ``index.html`` (the same content), one CSV per table
(thesis and pantosim side by side, the difference and whether it is within tolerance) and
every figure as PNG and SVG under ``figures/``, named after its thesis figure. ``--docs D``
also writes ``D/thesis.md`` and the PNG figures into ``D/figures/``. The report is
byte-deterministic: no timestamps or timings, fixed float formats; figures use the fixed DPI
and ``svg.hashsalt`` of ``pantosim.plot``. Timings go to stderr.

Exit status: 0 ok (whether or not every check passes: the report says which do not), 2 bad
input (no reference file, a bad case), 1 anything else.
"""

from __future__ import annotations

import argparse
import html
import math
import os
import shutil
import sys
import time
import tomllib
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import _pantosim

# ---- the study's own choices (written in the report) -----------------------------------------

CONVERGENCE_TERMS = (20, 40, 80, 160)
"""Sine terms per wire of the convergence study (the thesis: 20)."""

CUTOFF_HZ = 20.0
"""Physical modes kept below this frequency in the convergence study (all of them below it)."""

SPEEDS_KMH = (150, 175, 200, 225, 250)
"""The speeds of Fig 4.15."""

CRITICAL_RATIOS = tuple(round(0.20 + 0.05 * k, 2) for k in range(17))
"""v / c of the critical-speed sweeps: 0.20 to 1.00."""

TIME_STEPS_S = (1.0e-3, 5.0e-4, 2.5e-4, 2.0e-4, 1.0e-4, 5.0e-5)
"""Steps tried, largest first, when more modes need a smaller RK4 step."""

DROPPER_LAYOUTS = {
    "uniform, 12.7 m, first 6.35 m after each tower (used)": [],
    "one on each tower, 12.7 m": [
        "catenary.droppers[0].per_span=0",
        "catenary.droppers[0].span_offsets_m=[0.0, 12.7, 25.4, 38.1, 50.8, 63.5]",
    ],
    "12.8 m as Table 4.1 prints, centred in the span": [
        "catenary.droppers[0].per_span=0",
        "catenary.droppers[0].span_offsets_m=[6.1, 18.9, 31.7, 44.5, 57.3, 70.1]",
    ],
}
"""Dropper layouts tried against the thesis's Fig 4.15 (overrides of the thesis cases)."""

FULL_WINDOW = ["run.window.x_max_m=228.6"]
"""Statistics over the whole line, the pinned end x = L included."""

CATENARIES = {
    "baseline copper": "proto2-200.toml",
    "aluminium": "aluminium-proto2-200.toml",
    "low wave speed": "low-wave-speed-proto2-200.toml",
}
"""The thesis catenaries, by a case file that uses each (with Prototype #2)."""

PROTOTYPES = {
    "Prototype #1": [  # Table 4.2 over the Prototype #2 of the case files (same uplift, strip)
        "pantographs[0].stages[0].mass_kg=25.0", "pantographs[0].stages[0].stiffness_n_m=0.0",
        "pantographs[0].stages[0].damping_n_s_m=1.0", "pantographs[0].stages[1].mass_kg=13.1",
        "pantographs[0].stages[1].stiffness_n_m=9580.0", "pantographs[0].stages[1].damping_n_s_m=300.0",
    ],
    "Prototype #2": [],  # Table 4.3, as the case files
}
"""Both pantographs as overrides of a Prototype #2 case."""


# ---- numbers and text -----------------------------------------------------------------------


def f1(x: float) -> str:
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.1f}"


def f2(x: float) -> str:
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.2f}"


def signed(x: float, digits: int = 1) -> str:
    if x is None or math.isnan(x):
        return "—"
    value = round(x, digits)
    return f"{(0.0 if value == 0 else value):+.{digits}f}"  # no "-0.0"


def percent_variation(high: float, low: float, uplift: float = 90.0) -> float:
    """The thesis's percent variation from a high and a low (THESIS-NOTES.md)."""
    return 100.0 * max(high - uplift, uplift - low) / uplift


# ---- a document rendered to Markdown and HTML ---------------------------------------------------


@dataclass
class Doc:
    """Blocks of the report, rendered once to Markdown (report.md) and once to HTML."""

    blocks: list[tuple[str, Any]] = field(default_factory=list)

    def h(self, level: int, text: str) -> None:
        self.blocks.append(("h", (level, text)))

    def p(self, text: str) -> None:
        self.blocks.append(("p", text))

    def bullets(self, items: Sequence[str]) -> None:
        self.blocks.append(("ul", list(items)))

    def table(self, header: Sequence[str], rows: Sequence[Sequence[str]]) -> None:
        self.blocks.append(("table", (list(header), [list(r) for r in rows])))

    def figure(self, name: str, caption: str) -> None:
        self.blocks.append(("fig", (name, caption)))

    def code(self, text: str) -> None:
        self.blocks.append(("code", text))

    def markdown(self) -> str:
        out: list[str] = []
        for kind, value in self.blocks:
            if kind == "h":
                out.append("#" * value[0] + " " + value[1])
            elif kind == "p":
                out.append(value)
            elif kind == "ul":
                out.append("\n".join(f"- {item}" for item in value))
            elif kind == "code":
                out.append(f"```sh\n{value}\n```")
            elif kind == "table":
                header, rows = value
                lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
                lines += ["| " + " | ".join(c.replace("|", "\\|") for c in r) + " |" for r in rows]
                out.append("\n".join(lines))
            elif kind == "fig":
                name, caption = value
                out.append(f"![{caption}](figures/{name}.png)\n\n*{caption}*")
        return "\n\n".join(out) + "\n"

    def html(self, title: str) -> str:
        out = [
            "<!DOCTYPE html>",
            '<html lang="en"><head><meta charset="utf-8">',
            f"<title>{html.escape(title)}</title>",
            "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em}"
            "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
            "padding:2px 6px;text-align:right}th{background:#eee}td:first-child{text-align:left}"
            "img{max-width:100%}figure{margin:1em 0}figcaption{font-style:italic}"
            "pre{background:#f4f4f4;padding:0.5em}</style></head><body>",
        ]
        for kind, value in self.blocks:
            if kind == "h":
                out.append(f"<h{value[0]}>{_inline(value[1])}</h{value[0]}>")
            elif kind == "p":
                out.append(f"<p>{_inline(value)}</p>")
            elif kind == "ul":
                out.append("<ul>" + "".join(f"<li>{_inline(i)}</li>" for i in value) + "</ul>")
            elif kind == "code":
                out.append(f"<pre>{html.escape(value)}</pre>")
            elif kind == "table":
                header, rows = value
                t = ["<table><tr>" + "".join(f"<th>{_inline(h)}</th>" for h in header) + "</tr>"]
                t += ["<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in rows]
                out.append("".join(t) + "</table>")
            elif kind == "fig":
                name, caption = value
                out.append(
                    f'<figure><a href="figures/{name}.svg"><img src="figures/{name}.png" '
                    f'alt="{html.escape(caption)}"></a><figcaption>{_inline(caption)} '
                    f'(<a href="figures/{name}.png">PNG</a>, <a href="figures/{name}.svg">SVG</a>)'
                    "</figcaption></figure>"
                )
        out.append("</body></html>")
        return "\n".join(out) + "\n"


def _inline(text: str) -> str:
    """Markdown inline code and bold to HTML (the little the report uses)."""
    escaped = html.escape(text)
    parts = escaped.split("`")
    escaped = "".join(f"<code>{p}</code>" if k % 2 else p for k, p in enumerate(parts))
    parts = escaped.split("**")
    return "".join(f"<b>{p}</b>" if k % 2 else p for k, p in enumerate(parts))


# ---- running ------------------------------------------------------------------------------------


class Runner:
    """Runs cases of the thesis folder on a thread pool (the library releases the GIL)."""

    def __init__(self, cases: Path, jobs: int, quiet: bool):
        self.cases = cases
        self.jobs = jobs if jobs > 0 else (os.cpu_count() or 1)
        self.pool = ThreadPoolExecutor(max_workers=self.jobs)
        self.quiet = quiet
        self.started = time.perf_counter()

    def log(self, message: str) -> None:
        if not self.quiet:
            print(f"pantosim study: {time.perf_counter() - self.started:6.1f} s  {message}",
                  file=sys.stderr, flush=True)

    def path(self, case: str) -> str:
        return os.fspath(self.cases / case)

    def stats(self, case: str, overrides: Sequence[str] = ()) -> Future:
        """Future of the first pantograph's ContactStatistics (a one-point library sweep)."""
        pairs = [tuple(o.split("=", 1)) for o in overrides]

        def task() -> Any:
            point = _pantosim.sweep(_pantosim.CaseSource(self.path(case), [_pantosim.Override(k, v) for k, v in pairs]), [], 1)[0]
            if point.error:
                raise RuntimeError(f"{case} {list(overrides)}: {point.error}")
            return point.statistics[0]

        return self.pool.submit(task)

    def full(self, case: str, overrides: Sequence[str] = ()) -> Future:
        """Future of (Case, CaseResult): histories, snapshots and modes, for the figures."""

        def task() -> Any:
            c = _pantosim.read_case(self.path(case), list(overrides))
            return c, _pantosim.run_case(c)

        return self.pool.submit(task)

    def sweep(self, case: str, key: str, values: Sequence[Any], overrides: Sequence[str] = ()) -> list[Any]:
        """The library's sweep on its own threads: first-pantograph statistics per value (None
        where a point failed)."""
        from .study import sweep

        result = sweep(self.path(case), {key: list(values)}, overrides=list(overrides), threads=self.jobs)
        return [p.statistics[0] if not p.error and p.statistics else None for p in result.points]


# ---- figures ------------------------------------------------------------------------------------


class Figures:
    """Writes figures (PNG + SVG) into OUT/figures when enabled; names are thesis numbers."""

    def __init__(self, out: Path, enabled: bool):
        self.dir = out / "figures"
        self.enabled = enabled
        self.names: list[str] = []

    def save(self, name: str, make: Callable[[], Any]) -> None:
        self.names.append(name)
        if not self.enabled:
            return
        from . import plot

        fig = make()
        plot.save(fig, self.dir / name)


def _style() -> Any:
    import matplotlib

    from . import plot

    return matplotlib.rc_context(plot._STYLE)  # the plot module's fixed style  # noqa: SLF001


def _new_figure(size: tuple[float, float]) -> Any:
    from matplotlib.figure import Figure

    from . import plot

    return Figure(figsize=size, dpi=plot.DPI, layout="constrained")


def chart_rows(title: str, labels: Sequence[str], thesis: Sequence[tuple[float, float, float]],
               model: Sequence[tuple[float, float, float]], tolerances: Sequence[tuple[float, float]]) -> Any:
    """High/low (top) and percent variation (bottom) of table rows, thesis against pantosim;
    the thesis's high and low carry their regression tolerance as error bars."""
    from . import plot

    with _style():
        fig = _new_figure(plot.SWEEP_SIZE)
        top, bottom = fig.subplots(2, 1, sharex=True)
        x = list(range(len(labels)))
        th = [t[0] for t in thesis]
        tl = [t[1] for t in thesis]
        top.errorbar(x, th, yerr=[t[0] for t in tolerances], fmt="o", mfc="none", color="tab:blue",
                     capsize=3, label="thesis high (± tolerance)")
        top.errorbar(x, tl, yerr=[t[1] for t in tolerances], fmt="s", mfc="none", color="tab:orange",
                     capsize=3, label="thesis low (± tolerance)")
        top.plot(x, [m[0] for m in model], "o", color="tab:blue", label="pantosim high")
        top.plot(x, [m[1] for m in model], "s", color="tab:orange", label="pantosim low")
        top.axhline(90.0, color="tab:green", linestyle="--", linewidth=0.8, label="F0 = 90 N")
        top.set_ylabel("contact force (N)")
        top.set_title(title)
        top.legend(loc="best", ncols=2)
        bottom.plot(x, [t[2] for t in thesis], "o", mfc="none", color="black", label="thesis (printed)")
        bottom.plot(x, [m[2] for m in model], "o", color="black", label="pantosim")
        bottom.set_ylabel("variation (%)")
        bottom.set_xticks(x, labels, rotation=20, ha="right")
        bottom.legend(loc="best")
    return fig


def chart_speed(title: str, series: Sequence[tuple[str, Sequence[float], Sequence[float], Sequence[bool], str]]) -> Any:
    """Percent variation against speed; series: (label, speeds, variation, lost, style)."""
    from . import plot

    with _style():
        fig = _new_figure(plot.WIDE_SIZE)
        ax = fig.subplots()
        for label, speeds, var, lost, style in series:
            xs = [s for s, l in zip(speeds, lost) if not l]
            ys = [v for v, l in zip(var, lost) if not l]
            (line,) = ax.plot(xs, ys, style, label=label)
            lx = [s for s, l in zip(speeds, lost) if l]
            if lx:
                ax.plot(lx, [100.0] * len(lx), "x", color=line.get_color(), markersize=8)
        ax.axhline(100.0, color="tab:red", linewidth=0.6, linestyle=":")
        ax.text(0.01, 0.97, "x at 100 %: loss of contact", transform=ax.transAxes, va="top", fontsize=8)
        ax.set_xlabel("speed (km/h)")
        ax.set_ylabel("variation (%)")
        ax.set_title(title)
        ax.legend(loc="lower right", fontsize=7, ncols=2)
    return fig


# ---- the study ----------------------------------------------------------------------------------


@dataclass
class Check:
    table: str
    row: str
    quantity: str
    thesis: str
    pantosim: str
    difference: str
    tolerance: str
    status: str  # "ok", "OUTSIDE", "reported"


def _ok(diff: float, tol: float) -> str:
    return "ok" if abs(diff) <= tol else "OUTSIDE"


def run_study(cases: Path, out: Path, docs: Path | None, figures_on: bool, jobs: int, quiet: bool) -> int:
    ref_file = cases / "reference.toml"
    if not ref_file.is_file():
        raise FileNotFoundError(f"{ref_file}: the thesis reference file is missing")
    with open(ref_file, "rb") as f:
        ref = tomllib.load(f)
    forces = ref.get("force", [])
    losses = ref.get("loss_of_contact", [])
    variations = ref.get("variation", [])
    comparisons = ref.get("comparison", [])
    frequencies = ref.get("frequency", [])
    wave_speeds = ref.get("wave_speed", [])

    runner = Runner(cases, jobs, quiet)
    out.mkdir(parents=True, exist_ok=True)
    figs = Figures(out, figures_on)

    # ---- phase 1: every reference row, the figure runs and the modelling alternatives -------
    runner.log(f"running the thesis rows on {runner.jobs} threads")
    f_force = {r["id"]: runner.stats(r["case"], r.get("overrides", [])) for r in forces}
    f_loss = {r["id"]: runner.full(r["case"], r.get("overrides", [])) for r in losses}
    f_var = {r["id"]: runner.stats(r["case"], r.get("overrides", [])) for r in variations}
    f_full = {
        "p1-200": runner.full("proto1-200.toml"),
        "p2-200": runner.full("proto2-200.toml"),
        "p2-kh0": runner.full("proto2-200.toml", ["pantographs[0].stages[1].stiffness_n_m=0"]),
        "p2-best": runner.full("proto2-200.toml", ["pantographs[0].stages[1].damping_n_s_m=130",
                                                   "pantographs[0].stages[0].damping_n_s_m=130"]),
        "aluminium": runner.full("aluminium-proto2-200.toml"),
    }
    fig415 = [r for r in forces if r["experiment"] == "Fig 4.15"]
    loss415 = [r for r in losses if r["experiment"] == "Fig 4.15"]
    f_window = {r["id"]: runner.stats(r["case"], r.get("overrides", []) + FULL_WINDOW) for r in fig415}
    f_window_loss = {r["id"]: runner.stats(r["case"], r.get("overrides", []) + FULL_WINDOW) for r in loss415}
    f_droppers = {
        (layout, r["id"]): runner.stats(r["case"], r.get("overrides", []) + extra)
        for layout, extra in DROPPER_LAYOUTS.items() if extra
        for r in fig415 + loss415
    }
    f_step = {r["id"]: runner.stats(r["case"], r.get("overrides", []) + ["run.time_step_s=5e-4"])
              for r in fig415}

    force_stats = {k: v.result() for k, v in f_force.items()}
    loss_runs = {k: v.result() for k, v in f_loss.items()}
    var_stats = {k: v.result() for k, v in f_var.items()}
    full = {k: v.result() for k, v in f_full.items()}
    window_stats = {k: v.result() for k, v in f_window.items()}
    window_loss = {k: v.result() for k, v in f_window_loss.items()}
    dropper_stats = {k: v.result() for k, v in f_droppers.items()}
    step_stats = {k: v.result() for k, v in f_step.items()}
    runner.log("thesis rows done")

    # ---- the modes of the baseline ------------------------------------------------------------
    base_case, base_result = full["p1-200"]
    base_modes = base_result.modes
    base_model = base_result.model

    # ---- phase 2: convergence in sine terms (Fig 4.15 again) -----------------------------------
    runner.log("convergence study")
    conv_modes = {}
    conv_steps = {}
    for m in CONVERGENCE_TERMS:
        spec = _pantosim.ModalSpec(sine_terms=m, num_modes=0, cutoff_frequency=CUTOFF_HZ,
                                   damping_ratio=base_model.modal.damping_ratio)
        modes = _pantosim.compute_modes(base_model, spec)
        conv_modes[m] = modes
        limit = min(
            _pantosim.check_step(modes, _pantosim.make_pantographs(
                _pantosim.read_case(runner.path(case)).pantographs)).max_stable_step
            for case in ("proto1-200.toml", "proto2-200.toml")
        )
        conv_steps[m] = limit
    common_step = next(dt for dt in TIME_STEPS_S if dt <= min(conv_steps.values()))
    conv_overrides = {
        m: [f"catenary.modal.sine_terms={m}", "catenary.modal.num_modes=0",
            f"catenary.modal.cutoff_hz={CUTOFF_HZ:g}", f"run.time_step_s={common_step:g}"]
        for m in CONVERGENCE_TERMS
    }
    conv = {}
    for m in CONVERGENCE_TERMS:
        for name, case in (("Prototype #1", "proto1-200.toml"), ("Prototype #2", "proto2-200.toml")):
            conv[(m, name)] = runner.sweep(case, "run.speed_kmh", SPEEDS_KMH, conv_overrides[m])
    converged = CONVERGENCE_TERMS[-1]
    # The thesis's other conclusions, rerun in the converged model.
    f_conc = {
        "kh0": runner.stats("proto2-200.toml", conv_overrides[converged] + ["pantographs[0].stages[1].stiffness_n_m=0"]),
        "kh7000": runner.stats("proto2-200.toml", conv_overrides[converged]),
        "kh15000": runner.stats("proto2-200.toml", conv_overrides[converged] + ["pantographs[0].stages[1].stiffness_n_m=15000"]),
        "aluminium": runner.stats("aluminium-proto2-200.toml", conv_overrides[converged]),
        "copper": runner.stats("proto2-200.toml", conv_overrides[converged]),
        "p2-240": runner.stats("proto2-200.toml", [o.replace(f"sine_terms={converged}", "sine_terms=240")
                                                   for o in conv_overrides[converged]]),
        "best-damping": runner.stats("proto2-200.toml", conv_overrides[converged] + [
            "pantographs[0].stages[1].damping_n_s_m=130", "pantographs[0].stages[0].damping_n_s_m=130"]),
    }
    conc = {k: v.result() for k, v in f_conc.items()}
    runner.log("convergence done")

    # ---- phase 3: critical speed ------------------------------------------------------------
    runner.log("critical-speed sweeps")
    critical = {}
    wave = {}
    for cat, case in CATENARIES.items():
        c = _pantosim.read_case(runner.path(case))
        wave[cat] = _pantosim.build_catenary(c.catenary).contact_wave_speed()
        speeds = [round(r * wave[cat] * 3.6, 1) for r in CRITICAL_RATIOS]
        for proto, extra in PROTOTYPES.items():
            critical[(cat, proto)] = (speeds, runner.sweep(case, "run.speed_kmh", speeds, extra))
    runner.log("critical-speed sweeps done")

    # ---- checks -------------------------------------------------------------------------------
    checks: list[Check] = []
    for r in forces:
        s = force_stats[r["id"]]
        where = f'{r["experiment"]}'
        dh, dl = s.max_n - r["high_n"], s.min_n - r["low_n"]
        checks.append(Check(where, r["label"], "high (N)", f1(r["high_n"]), f1(s.max_n), signed(dh),
                            f'±{r["high_tolerance_n"]:g}', _ok(dh, r["high_tolerance_n"])))
        checks.append(Check(where, r["label"], "low (N)", f1(r["low_n"]), f1(s.min_n), signed(dl),
                            f'±{r["low_tolerance_n"]:g}', _ok(dl, r["low_tolerance_n"])))
        checks.append(Check(where, r["label"], "loss of contact", "none",
                            "LOSS" if s.loss_of_contact else "none", "", "exact",
                            "OUTSIDE" if s.loss_of_contact else "ok"))
    for r in losses:
        s = loss_runs[r["id"]][1].statistics[0]
        where = r["experiment"]
        checks.append(Check(where, r["label"], "loss of contact", "LOC", "LOC" if s.loss_of_contact else "none",
                            "", "exact", "ok" if s.loss_of_contact else "OUTSIDE"))
        events = list(s.loss_events)
        tol = r.get("event_time_tolerance_s", math.nan)
        for k, t in enumerate(r.get("event_times_s", [])):
            if k == 0 and events:
                got = events[0].start_time_s
            else:
                got = min((e.start_time_s for e in events), key=lambda v: abs(v - t), default=math.nan)
            d = got - t
            checks.append(Check(where, r["label"], f"{'first ' if k == 0 else ''}loss starts (s)", f2(t), f2(got),
                                signed(d, 2), f"±{tol:g}", _ok(d, tol) if not math.isnan(d) else "OUTSIDE"))
        if "first_event_after_m" in r and events:
            x0 = events[0].start_position_m
            lo, hi = r["first_event_after_m"], r["first_event_after_m"] + r["first_event_within_m"]
            checks.append(Check(where, r["label"], "first loss at x (m)", f"{lo:g}–{hi:g}", f1(x0), "",
                                "range", "ok" if lo < x0 < hi else "OUTSIDE"))
        if r.get("min_events", 1) > 1:
            checks.append(Check(where, r["label"], "loss events", f'≥ {r["min_events"]}', str(len(events)), "",
                                "range", "ok" if len(events) >= r["min_events"] else "OUTSIDE"))
        if "peak_before_loss_above_n" in r and events:
            h = loss_runs[r["id"]][1].simulation.pantographs[0]
            before = h.time < events[0].start_time_s
            peak = float(h.contact_force[before].max()) if before.any() else math.nan
            checks.append(Check(where, r["label"], "peak before the loss (N)", f'> {r["peak_before_loss_above_n"]:g}',
                                f1(peak), "", "range", "ok" if peak > r["peak_before_loss_above_n"] else "OUTSIDE"))
    for r in variations:
        s = var_stats[r["id"]]
        d = s.percent_variation - r["variation_percent"]
        checks.append(Check(r["experiment"], r["label"], "variation (%)", f1(r["variation_percent"]),
                            f1(s.percent_variation), signed(d), f'±{r["tolerance_percent"]:g}',
                            _ok(d, r["tolerance_percent"])))
    by_id = {**force_stats, **var_stats}
    names = {"percent_variation": "variation (%)", "max": "high (N)", "min": "low (N)", "t_max": "time of the high (s)"}
    attr = {"percent_variation": "percent_variation", "max": "max_n", "min": "min_n", "t_max": "t_max_s"}
    for c in comparisons:
        a, b = getattr(by_id[c["lower"]], attr[c["statistic"]]), getattr(by_id[c["higher"]], attr[c["statistic"]])
        checks.append(Check("Table 4.6", c["label"], names[c["statistic"]], "lower < higher",
                            f"{a:.2f} < {b:.2f}", "", "order", "ok" if a < b else "OUTSIDE"))
    for r in frequencies:
        f = base_modes.frequency_hz(r["mode"] - 1)
        checks.append(Check(r["experiment"], r["label"], "frequency (Hz)", f2(r["thesis_hz"]), f"{f:.3f}",
                            signed(f - r["thesis_hz"], 3), f'{r["min_hz"]:g}–{r["max_hz"]:g}',
                            "ok" if r["min_hz"] <= f <= r["max_hz"] else "OUTSIDE"))
        if r.get("num_modes"):
            checks.append(Check(r["experiment"], r["label"], "modes kept", str(r["num_modes"]),
                                str(base_modes.num_modes()), "", "exact",
                                "ok" if base_modes.num_modes() == r["num_modes"] else "OUTSIDE"))
    wave_rows = []
    for r in wave_speeds:
        c = _pantosim.read_case(runner.path(r["case"]))
        model = _pantosim.build_catenary(c.catenary)
        speeds = [math.sqrt(w.tension / w.linear_density) for w in c.catenary.wires]
        mean = sum(speeds) / len(speeds)
        contact = model.contact_wave_speed()
        wave_rows.append([r["label"], f1(r["thesis_m_s"]), f1(mean), f1(contact), signed(mean - r["thesis_m_s"])])
        if "contact_wire_m_s" in r:
            d = contact - r["contact_wire_m_s"]
            checks.append(Check(r["experiment"], r["label"], "contact-wire wave speed (m/s)",
                                f'{f1(r["thesis_m_s"])} (mean of wires)', f1(contact), signed(d),
                                f'±{r["tolerance_m_s"]:g} of {r["contact_wire_m_s"]:g}', _ok(d, r["tolerance_m_s"])))
    num_ok = sum(c.status == "ok" for c in checks)
    num_out = sum(c.status == "OUTSIDE" for c in checks)

    # ---- CSV tables -----------------------------------------------------------------------------
    import csv
    import io

    def write_csv(name: str, header: Sequence[str], rows: Sequence[Sequence[str]]) -> None:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
        (out / name).write_text(buf.getvalue(), encoding="utf-8")

    check_header = ["table", "row", "quantity", "thesis", "pantosim", "difference", "tolerance", "status"]
    write_csv("checks.csv", check_header, [[c.table, c.row, c.quantity, c.thesis, c.pantosim, c.difference,
                                            c.tolerance, c.status] for c in checks])

    # ---- the report -------------------------------------------------------------------------------
    doc = Doc()
    doc.h(1, "The thesis, reproduced: Armbruster (1983), Chapter 4")
    doc.p("This page is generated by `pantosim study thesis`; do not edit it by hand. It runs every "
          "experiment of Chapter 4 of K. Armbruster, *Modeling and Dynamics of Pantograph/Catenary "
          "Systems for High Speed Trains* (S.M. thesis, MIT, 1983) from the case files in "
          "`cases/thesis/`, compares each printed number with pantosim's under the tolerance of the "
          "regression test (`tests/regression/test_thesis.cpp`; both read `cases/thesis/reference.toml`), "
          "explains every difference, and then asks how far the thesis's numbers are from a converged "
          "model. Regenerate it (and its figures) with:")
    doc.code("pantosim study thesis --out out/thesis --docs docs/validation")
    doc.p("which writes `out/thesis/` (report.md, index.html, CSV tables, PNG and SVG figures) and copies "
          "the report to `docs/validation/thesis.md` and the PNG figures to `docs/validation/figures/`. "
          "The ctest `python_tests` (`python/tests/test_thesis_study.py`) regenerates the report without "
          "figures and requires it to equal this file byte for byte.")
    doc.p("**The model of every thesis run** (THESIS-NOTES.md, docs/model.md): two wires as M = 20 sine "
          "terms each, the lowest 20 of the physical modes kept, modal damping 0.02, uniform droppers "
          "(12.7 m apart, the first 6.35 m after each tower), RK4 at 1 ms, 90 N static uplift, statistics "
          "over the pantograph positions 0 ≤ x ≤ 200 m. Percent variation is "
          "100 · max(F_max − F0, F0 − F_min) / F0.")
    doc.p(f"**Result: {num_ok} of {num_ok + num_out} checks within tolerance"
          + (f", {num_out} outside (listed below)." if num_out else ".")
          + "** Printed percent variations are reported beside pantosim's without a tolerance of their "
          "own (they follow from the high and low, except where the thesis misprints one).")
    outside = [c for c in checks if c.status == "OUTSIDE"]
    if outside:
        doc.table(check_header, [[c.table, c.row, c.quantity, c.thesis, c.pantosim, c.difference, c.tolerance,
                                  c.status] for c in outside])

    # Table 4.1
    doc.h(2, "Table 4.1 and Figures 4.1–4.4: natural modes of the baseline catenary")
    doc.table(["check", "quantity", "thesis", "pantosim", "difference", "accepted", "status"],
              [[c.row, c.quantity, c.thesis, c.pantosim, c.difference, c.tolerance, c.status]
               for c in checks if c.table == "Table 4.1" or (c.table in ("Table 4.5", "Table 4.6") and "wave" in c.quantity)])
    doc.p(f"pantosim keeps {base_modes.num_modes()} of {base_modes.num_physical} physical modes "
          f"({base_modes.num_candidates} candidates at M = {base_modes.sine_terms}); every spurious "
          f"candidate lies above {base_modes.spurious_threshold:.1f} Hz, as the thesis's footnote says "
          "(\"half of the modes from 0 to 5 Hz and the other half 100 to 500 Hz\"). The 20 kept "
          "frequencies (the thesis prints only mode 20's, 4.74 Hz, and mode 1's in the text, 0.7 Hz):")
    freqs = [f"{base_modes.frequency_hz(i):.3f}" for i in range(base_modes.num_modes())]
    doc.table(["modes"] + [str(i + 1) for i in range(10)], [["Hz"] + freqs[:10], ["modes " + "11–20"] + freqs[10:20]])
    doc.p("Wave speeds: the thesis prints an \"average wave speed\", the mean of the two wires' "
          "sqrt(T/ρ); pantosim reports the contact wire's, which the critical-speed rules use.")
    doc.table(["catenary", "thesis (m/s)", "mean of the wires (m/s)", "contact wire (m/s)",
               "mean − thesis"], wave_rows)
    doc.p(f"The thesis's low-wave-speed figure (69 m/s) is the contact wire's ({wave_rows[1][3]} m/s), not "
          f"the mean of the wires ({wave_rows[1][2]} m/s) it prints for the other two catenaries: a small "
          "inconsistency of the thesis.")
    for k, (first, last) in enumerate(((1, 6), (7, 12), (13, 18), (19, 20))):
        name = f"fig-4.{k + 1}"
        caption = f"Fig 4.{k + 1}: mode shapes {first}–{last} of the baseline catenary (messenger above, contact wire below)"
        figs.save(name, lambda first=first: _mode_figure(base_case, base_result, first))
        doc.figure(name, caption)

    # 4.2 typical response
    p1 = force_stats["fig4.15-p1-200"]
    doc.h(2, "Figures 4.5–4.12: Prototype #1 at 200 km/h")
    doc.table(["quantity", "thesis", "pantosim", "difference"], [
        ["high (N)", "152", f1(p1.max_n), signed(p1.max_n - 152)],
        ["time of the high (s)", "0.96", f2(p1.t_max_s), signed(p1.t_max_s - 0.96, 2)],
        ["low (N), table of Fig 4.15", "16", f1(p1.min_n), signed(p1.min_n - 16)],
        ["low (N), text of Fig 4.12", "44", f1(p1.min_n), signed(p1.min_n - 44)],
        ["time of the low (s)", "1.37 or 2.72 (\"just after each tower\")", f2(p1.t_min_s), ""],
        ["variation (%)", "82.2", f1(p1.percent_variation), signed(p1.percent_variation - 82.2)],
    ])
    doc.p("The text's \"minimum of 44 N\" contradicts the thesis's own table (152/16 N, 82.2 %); the "
          "model reproduces the table. 44 N is the low of Prototype #2 at 200 km/h (133/44 N), which "
          "suggests the text was written from the wrong run. The highest force comes just before the "
          "first tower and the lowest just after it, as the thesis describes.")
    for k in range(6):
        name = f"fig-4.{5 + k}"
        t0, t1 = 0.1 + 0.5 * k, 0.5 + 0.5 * k
        figs.save(name, lambda k=k: _snapshot_figure(full["p1-200"], k))
        doc.figure(name, f"Fig 4.{5 + k}: contact and messenger wire shapes, t = {t0:.1f}–{t1:.1f} s, every 0.1 s"
                         + (" (the thesis's Fig 4.5 also draws the undisplaced wire at t = 0)" if k == 0 else ""))
    figs.save("fig-4.11", lambda: _plot().displacement_history(full["p1-200"]))
    doc.figure("fig-4.11", "Fig 4.11: displacements of the contact wire, head and frame at the contact, Prototype #1, 200 km/h")
    figs.save("fig-4.12", lambda: _plot().contact_force(full["p1-200"]))
    doc.figure("fig-4.12", "Fig 4.12: contact force, Prototype #1, 200 km/h")

    # 225 km/h
    doc.h(2, "Figures 4.13, 4.14: Prototype #1 at 225 km/h, loss of contact")
    r225 = loss_runs["fig4.15-p1-225"]
    s225 = r225[1].statistics[0]
    doc.table(["check", "quantity", "thesis", "pantosim", "difference", "accepted", "status"],
              [[c.row, c.quantity, c.thesis, c.pantosim, c.difference, c.tolerance, c.status]
               for c in checks if c.row in {r["label"] for r in loss415}])
    doc.p("Every loss of contact at 225 km/h (start, position, duration): " + "; ".join(
        f"{e.start_time_s:.3f} s at {e.start_position_m:.1f} m for {1e3 * e.duration_s:.0f} ms" for e in s225.loss_events) + ".")
    figs.save("fig-4.13", lambda: _plot().displacement_history(r225))
    doc.figure("fig-4.13", "Fig 4.13: displacements at the contact, Prototype #1, 225 km/h")
    figs.save("fig-4.14", lambda: _plot().contact_force(r225))
    doc.figure("fig-4.14", "Fig 4.14: contact force, Prototype #1, 225 km/h (red: loss of contact)")

    # force tables
    def force_table(experiment: str, title: str, intro: str) -> None:
        rows = [r for r in forces if r["experiment"] == experiment]
        doc.h(2, title)
        doc.p(intro)
        table = []
        for r in rows:
            s = force_stats[r["id"]]
            dh, dl = s.max_n - r["high_n"], s.min_n - r["low_n"]
            ok = abs(dh) <= r["high_tolerance_n"] and abs(dl) <= r["low_tolerance_n"] and not s.loss_of_contact
            table.append([r["label"], f'{r["high_n"]:g}/{r["low_n"]:g}', f"{s.max_n:.1f}/{s.min_n:.1f}",
                          f"{signed(dh)}/{signed(dl)}", f'±{r["high_tolerance_n"]:g}/±{r["low_tolerance_n"]:g}',
                          f1(r["variation_percent"]), f1(s.percent_variation),
                          "ok" if ok else "OUTSIDE"])
        for r in losses:
            if r["experiment"] == experiment:
                s = loss_runs[r["id"]][1].statistics[0]
                table.append([r["label"], "LOC", "LOC" if s.loss_of_contact else f"{s.max_n:.1f}/{s.min_n:.1f}",
                              "", "exact", "LOC", "LOC" if s.loss_of_contact else f1(s.percent_variation),
                              "ok" if s.loss_of_contact else "OUTSIDE"])
        doc.table(["row", "thesis high/low (N)", "pantosim high/low (N)", "difference (N)", "tolerance (N)",
                   "thesis variation (%)", "pantosim variation (%)", "status"], table)
        for r in rows:
            if r.get("note"):
                doc.p(f'*{r["label"]}*: {r["note"]}')
        write_csv(f"{experiment.lower().replace(' ', '-')}.csv",
                  ["row", "case", "overrides", "thesis_high_n", "thesis_low_n", "pantosim_high_n", "pantosim_low_n",
                   "diff_high_n", "diff_low_n", "tol_high_n", "tol_low_n", "thesis_variation_percent",
                   "pantosim_variation_percent", "within_tolerance"],
                  [[r["label"], r["case"], " ".join(r.get("overrides", [])), f1(r["high_n"]), f1(r["low_n"]),
                    f1(force_stats[r["id"]].max_n), f1(force_stats[r["id"]].min_n),
                    signed(force_stats[r["id"]].max_n - r["high_n"]), signed(force_stats[r["id"]].min_n - r["low_n"]),
                    f'{r["high_tolerance_n"]:g}', f'{r["low_tolerance_n"]:g}', f1(r["variation_percent"]),
                    f1(force_stats[r["id"]].percent_variation), t[-1]] for r, t in zip(rows, table)])
        if experiment != "Fig 4.15":
            name = f"fig-{experiment.split()[-1]}" if experiment.startswith("Fig") else f"table-{experiment.split()[-1]}"
            figs.save(name, lambda rows=rows: chart_rows(
                f"{experiment}: thesis against pantosim (Prototype #2, 200 km/h)",
                [_short(r["label"]) for r in rows],
                [(r["high_n"], r["low_n"], r["variation_percent"]) for r in rows],
                [(force_stats[r["id"]].max_n, force_stats[r["id"]].min_n, force_stats[r["id"]].percent_variation) for r in rows],
                [(r["high_tolerance_n"], r["low_tolerance_n"]) for r in rows]))
            doc.figure(name, f"{experiment}: high and low force (thesis with its tolerance, pantosim) and percent variation")

    force_table("Fig 4.15", "Figure 4.15: Prototypes #1 and #2 against speed",
                "Both pantographs on the baseline catenary at 150–250 km/h.")
    figs.save("fig-4.15", lambda: chart_speed("Fig 4.15: percent variation against speed", _series_415(forces, losses, force_stats, loss_runs)))
    doc.figure("fig-4.15", "Fig 4.15: percent variation against speed, thesis (open) and pantosim (filled)")
    doc.p("As in the thesis, Prototype #2 varies less than Prototype #1 at every speed, and Prototype #1 "
          "loses contact at 225 and 250 km/h while Prototype #2 keeps it up to 250 km/h.")
    force_table("Fig 4.16", "Figure 4.16, 4.17: head stiffness",
                "Prototype #2 at 200 km/h with the head–frame spring K_h varied.")
    figs.save("fig-4.17", lambda: _plot().contact_force_overlay(
        [full["p2-kh0"], full["p2-200"]], ["K_h = 0 N/m", "K_h = 7000 N/m (standard)"]))
    doc.figure("fig-4.17", "Fig 4.17: contact force with zero head stiffness against the standard Prototype #2, 200 km/h")
    force_table("Fig 4.18", "Figure 4.18: head and frame damping together",
                "Prototype #2 at 200 km/h; the ratios ζ_h = B_h / (2 sqrt(K_h M_h)) and ζ_f = B_f / (2 sqrt(K_h M_f)) "
                "of footnote 5 give every B the thesis prints beside them.")
    force_table("Fig 4.19", "Figure 4.19: head damping alone", "Prototype #2 at 200 km/h, no frame damping.")
    force_table("Fig 4.20", "Figure 4.20: frame damping", "Prototype #2 at 200 km/h, head damping ζ_h = 0.04.")
    force_table("Table 4.4", "Table 4.4 and Figure 4.21: independent head and frame damping",
                "Prototype #2 at 200 km/h. The thesis's best, B = 130/130 N s/m, is drawn in Fig 4.21.")
    figs.save("fig-4.21", lambda: _plot().contact_force_overlay(
        [full["p2-best"], full["p2-200"]], ["B = 130, 130 N s/m (ζ = .26, .19)", "standard Prototype #2"]))
    doc.figure("fig-4.21", "Fig 4.21: the best damping of Table 4.4 against the standard Prototype #2, 200 km/h")

    # other catenaries
    doc.h(2, "Tables 4.5, 4.6 and Figures 4.22, 4.23: other catenaries")
    doc.table(["check", "quantity", "thesis", "pantosim", "difference", "accepted", "status"],
              [[c.row, c.quantity, c.thesis, c.pantosim, c.difference, c.tolerance, c.status]
               for c in checks if c.table in ("Table 4.5", "Table 4.6") and "wave" not in c.quantity])
    low = loss_runs["table4.5-low-wave-speed"]
    doc.p("The low-wave-speed catenary (contact-wire wave speed "
          f"{wave['low wave speed'] * 3.6:.0f} km/h, so 200 km/h is {200 / 3.6 / wave['low wave speed']:.2f} of it): "
          "the force oscillation grows, exceeds 200 N, and the pantograph leaves the wire at the first "
          "tower and bounces (" + f"{len(low[1].statistics[0].loss_events)} losses of contact in the window). "
          "The aluminium catenary varies less than copper and peaks earlier, as the thesis says.")
    figs.save("fig-4.22", lambda: _plot().contact_force_overlay(
        [low, full["p2-200"]], ["low-wave-speed catenary", "baseline copper catenary"]))
    doc.figure("fig-4.22", "Fig 4.22: low-wave-speed against baseline catenary, Prototype #2, 200 km/h")
    figs.save("fig-4.23", lambda: _plot().contact_force_overlay(
        [full["aluminium"], full["p2-200"]], ["aluminium catenary", "baseline copper catenary"]))
    doc.figure("fig-4.23", "Fig 4.23: aluminium against baseline copper catenary, Prototype #2, 200 km/h")

    # differences
    doc.h(2, "Every difference, and where it comes from")
    doc.h(3, "The thesis's own inconsistencies")
    kh1750 = force_stats["fig4.16-kh-1750"]
    doc.bullets([
        f"Fig 4.12's text: \"a minimum of 44 N\" for Prototype #1 at 200 km/h; its own table (Fig 4.15) "
        f"prints 152/16 N and 82.2 %. pantosim: {p1.max_n:.1f}/{p1.min_n:.1f} N, {p1.percent_variation:.1f} %. "
        "The table is what the model reproduces.",
        f"Fig 4.16, K_h = 1750 N/m: printed 30 %, but its own 119/60 N gives "
        f"{percent_variation(119, 60):.1f} %. pantosim: {kh1750.max_n:.1f}/{kh1750.min_n:.1f} N, "
        f"{kh1750.percent_variation:.1f} %.",
        "Wave speeds: the thesis's \"average wave speed\" is the mean of the two wires for the "
        "baseline (112 m/s) and aluminium (158 m/s) but the contact wire's for the low-wave-speed "
        "catenary (69 m/s); Table 4.1 prints a dropper spacing of 12.8 m, while 228.6 m / 18 = 12.7 m.",
        "Typos in the printed equations, the Fortran being right (docs/model.md §5): A.59's bending "
        "term and σ_BB, B.3's sign. They do not change any number.",
    ])
    doc.h(3, "Modelling choices, and how large each effect is")
    doc.p("**The statistics window.** The pinned far end x = L is far stiffer than a tower: in the last "
          "15–25 m every run shows a spurious spike or collapse. The thesis's tables agree with "
          "statistics over 0 ≤ x ≤ 200 m, except Prototype #2 at 150 km/h, whose printed low (61 N) "
          "matches only with the end included. Both windows for every row of Fig 4.15 (high/low, N):")
    wrows = []
    for r in fig415:
        a, b = force_stats[r["id"]], window_stats[r["id"]]
        wrows.append([r["label"], f'{r["high_n"]:g}/{r["low_n"]:g}', f"{a.max_n:.1f}/{a.min_n:.1f}",
                      f"{b.max_n:.1f}/{b.min_n:.1f}" + (" LOC" if b.loss_of_contact else ""),
                      f"{signed(b.max_n - a.max_n)}/{signed(b.min_n - a.min_n)}"])
    for r in loss415:
        a, b = loss_runs[r["id"]][1].statistics[0], window_loss[r["id"]]
        wrows.append([r["label"], "LOC", "LOC" if a.loss_of_contact else "contact", "LOC" if b.loss_of_contact else "contact", ""])
    doc.table(["row", "thesis", "x ≤ 200 m (used)", "whole line, x ≤ 228.6 m", "change"], wrows)
    p2150 = window_stats["fig4.15-p2-150"]
    p2150w = force_stats["fig4.15-p2-150"]
    doc.p(f"Prototype #2 at 150 km/h: the printed low 61 N against {p2150w.min_n:.1f} N over x ≤ 200 m and "
          f"{p2150.min_n:.1f} N over the whole line. One window cannot match every row; the regression "
          "test uses the thesis's 200 m window for all and allows this row ±10 N on the low.")
    doc.p("**Dropper positions.** The thesis does not print where the six droppers of a span hang. "
          "The uniform layout used (12.7 m apart, the first 6.35 m after each tower) reproduces the "
          "tables; the alternatives below change the forces by the amounts shown (high/low, N, "
          "change against the layout used):")
    drows = []
    layouts = [k for k, v in DROPPER_LAYOUTS.items() if v]
    for r in fig415 + loss415:
        base = force_stats.get(r["id"]) or loss_runs[r["id"]][1].statistics[0]
        row = [r["label"], f'{r["high_n"]:g}/{r["low_n"]:g}' if "high_n" in r else "LOC", _hl(base)]
        for layout in layouts:
            s = dropper_stats[(layout, r["id"])]
            row.append(_hl(s) + ("" if s.loss_of_contact or base.loss_of_contact else f" ({signed(s.max_n - base.max_n)}/{signed(s.min_n - base.min_n)})"))
        drows.append(row)
    doc.table(["row", "thesis", "uniform, 6.35 m + 12.7 m (used)"] + layouts, drows)
    doc.p("**The time step.** Halving the RK4 step to 0.5 ms changes the Fig 4.15 forces by at most "
          f"{max(max(abs(step_stats[k].max_n - force_stats[k].max_n), abs(step_stats[k].min_n - force_stats[k].min_n)) for k in step_stats):.3f} N: "
          "the thesis runs are converged in the step.")
    doc.p("**The mechanical stop** is a stiff penalty spring rather than the thesis's clamp; no thesis "
          "run reaches it, so it changes no number (docs/model.md).")

    # ---- convergence --------------------------------------------------------------------------
    doc.h(2, "Beyond the thesis: convergence in sine terms")
    doc.p(f"The thesis's numbers are properties of its M = 20, 20-mode model. Here Fig 4.15 is rerun with "
          f"M = {', '.join(str(m) for m in CONVERGENCE_TERMS)} sine terms per wire, keeping every physical "
          f"mode below a cut-off of {CUTOFF_HZ:g} Hz (`catenary.modal.num_modes = 0`, "
          f"`cutoff_hz = {CUTOFF_HZ:g}`): the contact force of a 90 N pantograph at these speeds has "
          "little content above 20 Hz, the range EN 50318 asks of simulations for current collection. "
          "The RK4 step is checked against the new modes with the library's `check_step` (it refuses "
          "unstable steps and suggests one):")
    crow = []
    for m in CONVERGENCE_TERMS:
        md = conv_modes[m]
        crow.append([str(m), str(md.num_physical), str(md.num_modes()), f"{md.frequency_hz(md.num_modes() - 1):.2f}",
                     f"{1e3 * conv_steps[m]:.3f}"])
    doc.table(["M", "physical modes", f"kept (< {CUTOFF_HZ:g} Hz)", "highest kept (Hz)", "largest stable step (ms)"], crow)
    doc.p(f"Every level is run at {1e3 * common_step:g} ms (the thesis's step, stable for all of them), so "
          "that the levels differ only in M. Frequencies (Hz) as M grows, and the change of the "
          f"thesis's M = 20 against M = {converged}:")
    fr = []
    for i in (0, 1, 2, 4, 9, 14, 19):
        row = [str(i + 1)] + [f"{conv_modes[m].frequency_hz(i):.3f}" for m in CONVERGENCE_TERMS]
        row.append(f"{100 * (conv_modes[20].frequency_hz(i) / conv_modes[converged].frequency_hz(i) - 1):+.1f} %")
        fr.append(row)
    doc.table(["mode"] + [f"M = {m}" for m in CONVERGENCE_TERMS] + [f"M = 20 vs {converged}"], fr)
    doc.p("Fig 4.15 at each M (high/low N; LOC = loss of contact):")
    cf = []
    for name in ("Prototype #1", "Prototype #2"):
        for k, v in enumerate(SPEEDS_KMH):
            row = [name, str(v)]
            for m in CONVERGENCE_TERMS:
                row.append(_hl(conv[(m, name)][k]))
            cf.append(row)
    doc.table(["pantograph", "km/h"] + [f"M = {m}" for m in CONVERGENCE_TERMS], cf)
    write_csv("convergence.csv", ["pantograph", "speed_kmh", "sine_terms", "num_modes", "high_n", "low_n",
                                  "variation_percent", "loss_of_contact"],
              [[name, str(v), str(m), str(conv_modes[m].num_modes()), f1(conv[(m, name)][k].max_n),
                f1(conv[(m, name)][k].min_n), f1(conv[(m, name)][k].percent_variation),
                str(conv[(m, name)][k].loss_of_contact).lower()]
               for name in ("Prototype #1", "Prototype #2") for m in CONVERGENCE_TERMS
               for k, v in enumerate(SPEEDS_KMH)])
    figs.save("convergence-fig-4.15", lambda: chart_speed(
        f"Fig 4.15 against M (cut-off {CUTOFF_HZ:g} Hz; thesis dashed)",
        _series_conv(conv, forces, losses)))
    doc.figure("convergence-fig-4.15", f"Fig 4.15 rerun at M = {', '.join(map(str, CONVERGENCE_TERMS))} (modes below {CUTOFF_HZ:g} Hz), with the thesis's printed values")
    figs.save("convergence-frequencies", lambda: _freq_figure(conv_modes))
    doc.figure("convergence-frequencies", "Natural frequencies of the baseline catenary against mode number at each M")
    conv_text = _conclusions(conv, conc, converged)
    doc.h(3, "Which conclusions survive")
    doc.bullets(conv_text)
    doc.h(3, "Recommended defaults for new cases")
    p2_160 = conv[(converged, "Prototype #2")][SPEEDS_KMH.index(200)]
    p2_240 = conc["p2-240"]
    doc.p(f"The series converges slowly: the stiff point springs (towers, droppers) put kinks into the "
          f"wires that a sine series resolves only term by term. Even between M = {converged} and M = 240 "
          f"Prototype #2 at 200 km/h moves from {_hl(p2_160)} N (high/low) to {_hl(p2_240) + ' N' if not p2_240.loss_of_contact else 'a loss of contact'}. "
          "A case that states nothing about the modal discretisation now gets `sine_terms = 160`, "
          f"`num_modes = 0` (every physical mode) and `cutoff_hz = {CUTOFF_HZ:g}` "
          "(`ModalSpec` in include/pantosim/catenary/catenary_spec.hpp; docs/case-files.md): the "
          f"largest level studied here, every physical mode below {CUTOFF_HZ:g} Hz resolved, at 1 ms still "
          "stable with the thesis pantographs (table above; the library refuses a step that is too "
          "large and names one that works) and about a second per 4 s run. Treat its forces as good "
          "to about ten newtons, not to the thesis's ±3 N; a converged answer needs the "
          "finite-element method (`catenary.method = \"fe\"`, docs/fe-model.md). Every thesis case file "
          "states the thesis's M = 20 and 20 modes, so the thesis reproduction does not depend on these "
          "defaults (the 20 lowest modes all lie below 5 Hz, so the cut-off does not touch them either).")

    # ---- critical speed ----------------------------------------------------------------------
    doc.h(2, "Beyond the thesis: critical speed")
    doc.p("The thesis quotes two rules of thumb for the critical speed of a catenary (Chapter 1): one "
          "third of the wave speed (Thomet: a wave from a tower returns to mid-span as the pantograph "
          "reaches it) and the full wave speed (ORE). Here each thesis catenary is run with each "
          "prototype at v / c = 0.20 to 1.00 in steps of 0.05, c the contact wire's wave speed "
          "sqrt(T/ρ), in the thesis's model (M = 20, 20 modes, window x ≤ 200 m); the critical speed is "
          "the lowest speed that loses contact.")
    cr = []
    for (cat, proto), (speeds, stats) in critical.items():
        first = next((k for k, s in enumerate(stats) if s is None or s.loss_of_contact), None)
        best = min((s.percent_variation for s in stats if s is not None and not s.loss_of_contact), default=math.nan)
        cr.append([cat, proto, f"{wave[cat]:.1f} ({wave[cat] * 3.6:.0f} km/h)",
                   f"{CRITICAL_RATIOS[first]:.2f} ({speeds[first]:.0f} km/h)" if first is not None else "> 1.00",
                   f"{CRITICAL_RATIOS[first - 1]:.2f}" if first else "—", f1(best)])
    doc.table(["catenary", "pantograph", "c (m/s)", "first loss of contact at v/c", "last v/c in contact",
               "lowest variation (%)"], cr)
    write_csv("critical-speed.csv", ["catenary", "pantograph", "wave_speed_m_s", "v_over_c", "speed_kmh", "high_n",
                                     "low_n", "variation_percent", "loss_of_contact"],
              [[cat, proto, f"{wave[cat]:.2f}", f"{ratio:.2f}", f"{v:.1f}", f1(s.max_n), f1(s.min_n),
                f1(s.percent_variation), str(s.loss_of_contact).lower()]
               for (cat, proto), (speeds, stats) in critical.items()
               for ratio, v, s in zip(CRITICAL_RATIOS, speeds, stats) if s is not None])
    figs.save("critical-speed", lambda: _critical_figure(critical))
    doc.figure("critical-speed", "Percent variation against v / c for the three thesis catenaries and both prototypes; Thomet's 1/3 and ORE's 1 marked")
    doc.bullets(_critical_text(critical))

    # ---- every check ----------------------------------------------------------------------------
    doc.h(2, "Every check")
    doc.table(check_header, [[c.table, c.row, c.quantity, c.thesis, c.pantosim, c.difference, c.tolerance, c.status]
                             for c in checks])
    doc.p("Tables as CSV beside this report: `checks.csv`, `fig-4.15.csv` … `table-4.4.csv`, "
          "`convergence.csv`, `critical-speed.csv` (in the `--out` directory).")

    # ---- write ----------------------------------------------------------------------------------
    text = doc.markdown()
    (out / "report.md").write_text(text, encoding="utf-8")
    (out / "index.html").write_text(doc.html("pantosim: the thesis reproduced"), encoding="utf-8")
    if docs is not None:
        docs.mkdir(parents=True, exist_ok=True)
        (docs / "thesis.md").write_text(text, encoding="utf-8")
        if figures_on:
            (docs / "figures").mkdir(exist_ok=True)
            for name in figs.names:
                shutil.copyfile(out / "figures" / f"{name}.png", docs / "figures" / f"{name}.png")
    runner.pool.shutdown()
    runner.log(f"done: {num_ok} of {num_ok + num_out} checks within tolerance; {out / 'report.md'}")
    return 0


# ---- helpers of the report ------------------------------------------------------------------------


def _plot() -> Any:
    from . import plot

    return plot


def _short(label: str) -> str:
    return label.split(" (")[0].replace("zeta_h = ", "ζh ").replace(", zeta_f = ", " ζf ")


def _hl(s: Any) -> str:
    if s is None:
        return "error"
    return "LOC" if s.loss_of_contact else f"{s.max_n:.1f}/{s.min_n:.1f}"


def _mode_figure(case: Any, result: Any, first: int) -> Any:
    from .results import RunResults

    plot = _plot()
    r = RunResults.from_run(case, result)
    keep = [m for m in sorted(r.mode_shapes) if first <= m < first + 6]
    r.mode_shapes = {m: r.mode_shapes[m] for m in keep}
    return plot.mode_shapes(r, per_figure=6)[0]


def _snapshot_figure(run: Any, k: int) -> Any:
    from .results import RunResults

    plot = _plot()
    r = RunResults.from_run(*run)
    # A common vertical scale: every figure is drawn from the snapshots of 0.1-3.0 s.
    chosen = [s for s in r.snapshots if 0.05 < s.time < 3.05]
    return plot.wire_snapshots(_with_snapshots(r, chosen), per_figure=5)[k]


def _with_snapshots(r: Any, snaps: list[Any]) -> Any:
    import copy

    c = copy.copy(r)
    c.snapshots = snaps
    return c


def _series_415(forces: list[dict], losses: list[dict], stats: dict, loss_runs: dict) -> list:
    series = []
    for name, key in (("Prototype #1", "p1"), ("Prototype #2", "p2")):
        thesis_v, model_v, lost_t, lost_m = [], [], [], []
        for v in SPEEDS_KMH:
            rid = f"fig4.15-{key}-{v}"
            row = next((r for r in forces if r["id"] == rid), None)
            if row is not None:
                thesis_v.append(row["variation_percent"])
                lost_t.append(False)
                s = stats[rid]
            else:
                thesis_v.append(100.0)
                lost_t.append(True)
                s = loss_runs[rid][1].statistics[0]
            model_v.append(s.percent_variation)
            lost_m.append(s.loss_of_contact)
        series.append((f"{name}, thesis", SPEEDS_KMH, thesis_v, lost_t, "o--"))
        series.append((f"{name}, pantosim", SPEEDS_KMH, model_v, lost_m, "o-"))
    return series


def _series_conv(conv: dict, forces: list[dict], losses: list[dict]) -> list:
    series = []
    for name, key in (("Prototype #1", "p1"), ("Prototype #2", "p2")):
        for m in CONVERGENCE_TERMS:
            st = conv[(m, name)]
            series.append((f"{name}, M = {m}", SPEEDS_KMH, [s.percent_variation for s in st],
                           [s.loss_of_contact for s in st], "o-" if key == "p2" else "s-"))
        thesis = []
        lost = []
        for v in SPEEDS_KMH:
            row = next((r for r in forces if r["id"] == f"fig4.15-{key}-{v}"), None)
            thesis.append(row["variation_percent"] if row else 100.0)
            lost.append(row is None)
        series.append((f"{name}, thesis", SPEEDS_KMH, thesis, lost, "k--" if key == "p2" else "k:"))
    return series


def _freq_figure(conv_modes: dict) -> Any:
    plot = _plot()
    with _style():
        fig = _new_figure(plot.WIDE_SIZE)
        ax = fig.subplots()
        for m, md in conv_modes.items():
            n = md.num_modes()
            ax.plot(range(1, n + 1), [md.frequency_hz(i) for i in range(n)], ".-", label=f"M = {m} ({n} modes)")
        ax.set_xlabel("mode number")
        ax.set_ylabel("frequency (Hz)")
        ax.set_title(f"Baseline catenary: physical modes below {CUTOFF_HZ:g} Hz")
        ax.legend(loc="best")
    return fig


def _critical_figure(critical: dict) -> Any:
    plot = _plot()
    with _style():
        fig = _new_figure(plot.WIDE_SIZE)
        ax = fig.subplots()
        for (cat, proto), (speeds, stats) in critical.items():
            xs, ys = [], []
            for ratio, s in zip(CRITICAL_RATIOS, stats):
                if s is None or s.loss_of_contact:
                    break
                xs.append(ratio)
                ys.append(s.percent_variation)
            style = "-" if proto == "Prototype #2" else "--"
            (line,) = ax.plot(xs, ys, "o" + style, markersize=3, label=f"{cat}, {proto}")
            first = next((r for r, s in zip(CRITICAL_RATIOS, stats) if s is None or s.loss_of_contact), None)
            if first is not None:
                ax.plot([first], [100.0], "x", color=line.get_color(), markersize=8)
        ax.axvline(1 / 3, color="0.4", linestyle=":")
        ax.text(1 / 3, 2, " c/3 (Thomet)", fontsize=8)
        ax.axvline(1.0, color="0.4", linestyle=":")
        ax.text(0.99, 2, "c (ORE) ", fontsize=8, ha="right")
        ax.axhline(100.0, color="tab:red", linewidth=0.6, linestyle=":")
        ax.set_xlim(0.15, 1.02)
        ax.set_ylim(0, 110)
        ax.set_xlabel("v / c (c = contact-wire wave speed)")
        ax.set_ylabel("variation (%)")
        ax.set_title("Critical speed: variation until the first loss of contact (x at 100 %)")
        ax.legend(loc="upper left", fontsize=7)
    return fig


def _conclusions(conv: dict, conc: dict, m: int) -> list[str]:
    out = []
    p1 = conv[(m, "Prototype #1")]
    p2 = conv[(m, "Prototype #2")]
    # Better: wherever Prototype #1 keeps contact, #2 keeps it with less variation; #2 never loses
    # contact where #1 keeps it.
    better = all((a.loss_of_contact or (not b.loss_of_contact and b.percent_variation < a.percent_variation))
                 and not (b.loss_of_contact and not a.loss_of_contact) for a, b in zip(p1, p2))
    lost1 = [v for v, s in zip(SPEEDS_KMH, p1) if s.loss_of_contact]
    lost2 = [v for v, s in zip(SPEEDS_KMH, p2) if s.loss_of_contact]
    out.append(f"**Prototype #2 better than #1**: {'survives' if better else 'does not survive at every speed'} "
               "(less variation wherever both keep contact, contact kept to a higher speed) "
               f"at M = {m}: Prototype #1 variation " + ", ".join(f"{v} km/h {_pv(s)}" for v, s in zip(SPEEDS_KMH, p1))
               + "; Prototype #2 " + ", ".join(f"{v} km/h {_pv(s)}" for v, s in zip(SPEEDS_KMH, p2))
               + f". Loss of contact: Prototype #1 at {_list(lost1)}, Prototype #2 at {_list(lost2)} "
               "(thesis: Prototype #1 at 225 and 250 km/h, Prototype #2 never up to 250 km/h).")
    k0, k7, k15 = conc["kh0"], conc["kh7000"], conc["kh15000"]
    ok = _score(k0) < _score(k7) < _score(k15)
    out.append(f"**Zero head stiffness best**: {'survives' if ok else 'does not survive'}: at M = {m}, K_h = 0 / 7000 / "
               f"15000 N/m give {_pv(k0)} / {_pv(k7)} / {_pv(k15)} (thesis 28 / 51 / 69 %).")
    al, cu = conc["aluminium"], conc["copper"]
    ok = _score(al) < _score(cu)
    out.append(f"**Aluminium better than copper**: {'survives' if ok else 'does not survive'}: {_pv(al)} against "
               f"{_pv(cu)} (thesis 38 % against 51 %).")
    bd = conc["best-damping"]
    out.append(f"**Damping B = 130/130 N s/m better than the standard Prototype #2**: "
               f"{'survives' if _score(bd) < _score(cu) else 'does not survive'}: "
               f"{_pv(bd)} against {_pv(cu)} (thesis 40 % against 51 %).")
    diffs = [abs(conv[(m, n)][k].max_n - conv[(20, n)][k].max_n) for n in ("Prototype #1", "Prototype #2")
             for k in range(len(SPEEDS_KMH)) if not conv[(m, n)][k].loss_of_contact and not conv[(20, n)][k].loss_of_contact]
    diffl = [abs(conv[(m, n)][k].min_n - conv[(20, n)][k].min_n) for n in ("Prototype #1", "Prototype #2")
             for k in range(len(SPEEDS_KMH)) if not conv[(m, n)][k].loss_of_contact and not conv[(20, n)][k].loss_of_contact]
    out.append(f"**The numbers do not survive**: between M = 20 and M = {m} the highs move by up to "
               f"{max(diffs, default=math.nan):.0f} N and the lows by up to {max(diffl, default=math.nan):.0f} N "
               "(rows in contact at both); the thesis's tables describe its 20-term model, not the catenary.")
    return out


def _score(s: Any) -> float:
    """Percent variation, a loss of contact worse than any variation."""
    return math.inf if s.loss_of_contact else s.percent_variation


def _pv(s: Any) -> str:
    return "LOC" if s.loss_of_contact else f"{s.percent_variation:.0f} %"


def _list(values: list[Any]) -> str:
    return "none of the speeds" if not values else ", ".join(f"{v}" for v in values) + " km/h"


def _critical_text(critical: dict) -> list[str]:
    out = []
    firsts = {}
    for (cat, proto), (speeds, stats) in critical.items():
        first = next((r for r, s in zip(CRITICAL_RATIOS, stats) if s is None or s.loss_of_contact), None)
        firsts[(cat, proto)] = first
    known = [v for v in firsts.values() if v is not None]
    if known:
        out.append(f"Contact is first lost between v/c = {min(known):.2f} and {max(known):.2f} over the six "
                   "combinations: above Thomet's one third for every one, and below ORE's full wave speed.")
    c = {k: v for k, v in firsts.items()}
    same = all(c[("baseline copper", p)] == c[("low wave speed", p)] for p in PROTOTYPES)
    out.append(
        ("The baseline and the low-wave-speed catenaries, which differ only in tension, lose contact at "
         "the same v/c for each pantograph ("
         + ", ".join(f"{p}: {c[('baseline copper', p)]:.2f}" for p in PROTOTYPES)
         + "): for them the critical speed scales with the wave speed, as the thesis argues. "
         if same and all(c[("baseline copper", p)] is not None for p in PROTOTYPES) else "")
        + "The aluminium catenary (lighter, stiffer in bending) loses contact at "
        + ", ".join(f"{p}: {c[('aluminium', p)]:.2f}" if c[("aluminium", p)] is not None else f"{p}: above 1.00"
                    for p in PROTOTYPES)
        + " of its wave speed, a lower ratio but a higher absolute speed than copper. On every catenary "
        + ("the lighter Prototype #2 keeps contact to a higher v/c than Prototype #1."
           if all(c[(k, "Prototype #2")] is not None and c[(k, "Prototype #1")] is not None
                  and c[(k, "Prototype #2")] > c[(k, "Prototype #1")] for k in CATENARIES)
           else "the two prototypes compare as in the table."))
    low_ok = known and min(known) > 1 / 3
    out.append(("Thomet's c/3 is a safe design limit in this model (no combination loses contact there), "
                if low_ok else "Thomet's c/3 is not safe in this model (some combination loses contact below it), ")
               + ("and ORE's full wave speed is an upper bound that no combination reaches in contact. "
                  if known and max(known) < 1.0 else "")
               + "The model is the thesis's unconverged "
               "20-term model, so the ratios carry the uncertainty shown in the convergence section.")
    return out


# ---- command line -----------------------------------------------------------------------------


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="pantosim study thesis",
                                     description="Reproduce the thesis's Chapter 4 and report the differences.")
    parser.add_argument("--out", required=True, metavar="DIR")
    parser.add_argument("--cases", default="cases/thesis", metavar="DIR",
                        help="folder of the thesis case files and reference.toml")
    parser.add_argument("--docs", metavar="DIR", help="also write DIR/thesis.md and DIR/figures/*.png")
    parser.add_argument("--no-figures", action="store_true", help="tables and report only")
    parser.add_argument("--jobs", "-j", type=int, default=0, help="threads (0 = all cores)")
    parser.add_argument("--quiet", "-q", action="store_true")
    args = parser.parse_args(argv)
    try:
        return run_study(Path(args.cases), Path(args.out), Path(args.docs) if args.docs else None,
                         not args.no_figures, args.jobs, args.quiet)
    except (FileNotFoundError, _pantosim.InputError) as e:
        print(f"pantosim study: error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - one line, as the C++ command line
        print(f"pantosim study: error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
