"""The comparison with the standards' reference cases: ``pantosim study standards --out DIR``
runs this module.

    /usr/bin/python3 -m pantosim.standards_study --out DIR [--cases cases/standards]
        [--docs docs/validation] [--no-figures] [--jobs N] [--quiet]

What it runs is data: ``cases/standards/study.toml`` names the cases, the EN 50318:2002 result
ranges and every variant (model alternatives and the sensitivity to each reconstructed input,
as ``--set`` overrides). Each run is ``pantosim.assess`` on a case with its overrides (the
standard statistics over the case's window, 20 Hz filter), on a thread pool (the runs release
the GIL).

It writes into DIR: ``report.md`` and ``index.html`` (one ``pantosim.document`` Document),
``runs.csv`` (every run's key statistics) and the figures as PNG and SVG under ``figures/``.
``--docs D`` also writes ``D/standards.md`` and the PNG figures into ``D/figures/``. The report
is byte-deterministic (fixed formats, no timings). Exit status: 0 ok, 2 bad input, 1 other.
"""

from __future__ import annotations

import sys
import time
import tomllib
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .document import Document, plain, to_html, to_markdown
from .studies.command import study_main

# ---- what study.toml asks for -------------------------------------------------------------------


@dataclass(frozen=True)
class Range:
    quantity: str
    statistic: str
    scale: float
    bounds: tuple[tuple[float, float], ...]  # one (low, high) per speed


@dataclass(frozen=True)
class Variant:
    group: str
    name: str
    reason: str
    overrides: tuple[str, ...]


@dataclass(frozen=True)
class Study:
    folder: Path
    en_cases: tuple[str, ...]
    en_speeds: tuple[float, ...]
    ranges: tuple[Range, ...]
    en_variants: tuple[Variant, ...]
    benchmark_cases: tuple[str, ...]
    benchmark_variants: tuple[Variant, ...]


class StudyFileError(Exception):
    """study.toml is missing or malformed (exit 2)."""


def _need(table: dict[str, Any], key: str, where: str) -> Any:
    if key not in table:
        raise StudyFileError(f"{where}: missing key \"{key}\"")
    return table[key]


def _variants(entries: list[dict[str, Any]], where: str) -> tuple[Variant, ...]:
    out = []
    for k, v in enumerate(entries):
        at = f"{where}[{k}]"
        overrides = _need(v, "set", at)
        if not isinstance(overrides, list) or not all(isinstance(s, str) for s in overrides):
            raise StudyFileError(f"{at}.set: a list of \"KEY=VALUE\" strings")
        out.append(Variant(str(v.get("group", "")), str(_need(v, "name", at)),
                           str(v.get("reason", "")), tuple(overrides)))
    return tuple(out)


def read_study(folder: Path) -> Study:
    path = folder / "study.toml"
    if not path.is_file():
        raise StudyFileError(f"{path}: no such file (the standards study's definition)")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as e:
        raise StudyFileError(f"{path}: {e}") from e
    en = _need(data, "en50318", str(path))
    speeds = tuple(float(s) for s in _need(en, "speeds_kmh", f"{path}: en50318"))
    ranges = []
    for k, r in enumerate(_need(en, "range", f"{path}: en50318")):
        at = f"{path}: en50318.range[{k}]"
        bounds = []
        for s in speeds:
            b = _need(r, f"at_{s:g}", at)
            if len(b) != 2 or not b[0] <= b[1]:
                raise StudyFileError(f"{at}.at_{s:g}: [low, high] with low <= high")
            bounds.append((float(b[0]), float(b[1])))
        ranges.append(Range(str(_need(r, "quantity", at)), str(_need(r, "statistic", at)),
                            float(r.get("scale", 1.0)), tuple(bounds)))
    cases = tuple(str(c) for c in _need(en, "cases", f"{path}: en50318"))
    if len(cases) != len(speeds):
        raise StudyFileError(f"{path}: en50318.cases and en50318.speeds_kmh differ in length")
    bench = _need(data, "benchmark", str(path))
    return Study(folder, cases, speeds, tuple(ranges),
                 _variants(en.get("variant", []), f"{path}: en50318.variant"),
                 tuple(str(c) for c in _need(bench, "cases", f"{path}: benchmark")),
                 _variants(bench.get("variant", []), f"{path}: benchmark.variant"))


# ---- runs ---------------------------------------------------------------------------------------


@dataclass
class Run:
    case: str
    variant: str  # "" = the case as it is
    overrides: tuple[str, ...]
    pantographs: list[dict[str, float]] = field(default_factory=list)  # per pantograph
    names: list[str] = field(default_factory=list)
    arms: list[tuple[float, float, float, float, float]] = field(default_factory=list)
    seconds: float = 0.0


def statistic(stats: Any, name: str) -> float:
    value = getattr(stats, name)
    return float(value.value) if hasattr(value, "value") else float(value)


_KEYS = ("static_uplift", "mean", "std", "statistical_max", "statistical_min", "max_filtered",
         "min_filtered", "max_raw", "min_raw", "max_support_uplift", "loss_of_contact_percent",
         "nq_percent")


def execute(folder: Path, run: Run) -> Run:
    import pantosim

    start = time.perf_counter()
    case = pantosim.read_case(folder / run.case, list(run.overrides))
    if not run.variant:
        arms = pantosim.statics(case).registrations
        run.arms = [(a.reaction, a.angle, a.stiffness, a.mass, a.pull_off) for a in arms]
    assessment = pantosim.assess(case)
    for p in assessment.pantographs:
        run.names.append(p.name)
        run.pantographs.append({k: statistic(p.statistics, k) for k in _KEYS})
    run.seconds = time.perf_counter() - start
    return run


def plan(study: Study) -> list[Run]:
    runs = [Run(c, "", ()) for c in study.en_cases]
    runs += [Run(c, v.name, v.overrides) for v in study.en_variants for c in study.en_cases]
    runs += [Run(c, "", ()) for c in study.benchmark_cases]
    runs += [Run(c, v.name, v.overrides) for v in study.benchmark_variants
             for c in study.benchmark_cases]
    return runs


# ---- the report ---------------------------------------------------------------------------------


def f1(x: float) -> str:
    text = f"{x:.1f}"
    return "0.0" if text == "-0.0" else text


def inside(value: float, bounds: tuple[float, float]) -> bool:
    # The ranges are printed to the nearest newton (or millimetre, or percent): a value that
    # rounds onto a bound at one decimal is taken as it prints.
    v = round(value, 1)
    return bounds[0] <= v <= bounds[1]


def ranged(r: Range, stats: dict[str, float]) -> float:
    return stats[r.statistic] * r.scale


CHOSEN_WHEN = [
    "The EN 50318:2002 pantograph force. Earlier versions of these cases ran a constant 70 N "
    "(a static force for new lines, borrowed), so their mean force sat far below the "
    "110 – 120 N range by construction. Those versions also ran a 120 N variant, to see how "
    "the results scale with the force; its results were seen. The 115 N now used was chosen "
    "afterwards by an argument that does not depend on any result: with a constant uplift "
    "the mean contact force over a window equals the uplift (the line's mean reaction balances "
    "it), so the reference runs must have used a force inside the mean-force range, and its "
    "centre is the unbiased choice. The mean-force row is therefore met by construction and "
    "is no evidence; the other rows are.",
    "The steady arm. The source gives only a vertical stiffness of 300 N/m, flagged as doubtful. "
    "Before any run with the arm model, the arm data (1.0 m, 1.0 kg) and a ±0.2 m stagger "
    "were chosen as usual values; they give a pull-off of 4 T s / L = 267 N and a geometric "
    "stiffness near H / l ≈ 270 N/m, the order of the source's value (the static solution's "
    "own figure is given with the results below). Earlier versions modelled the arm as the "
    "300 N/m spring with no mass; that model is run here as a variant, unchanged.",
    "The variants and their factors (study.toml) were written down before this study's first "
    "run, each with its reason, and none was dropped or retuned after seeing a result. Two were "
    "added after the first run, so that the reconstructions by omission have one too: a "
    "pre-sag of L/1000 and the 2015 benchmark's dropper mass. The frequencies of the damping "
    "(1 and 20 Hz) have no variant of their own; the damping rows scale both coefficients.",
    "The 2015 benchmark's steady arms (1.1 m, 1.0 kg, ±0.2 m stagger, held registration) were "
    "chosen the same way, before any run with them; its uplift is its pantograph's aerodynamic "
    "law (cases/pantographs/benchmark-2015.toml), unchanged by this study.",
]

EN_INPUTS = [
    ["spans, tensions, densities, EI, dropper positions", "as docs/sources.md (EN 50318 inputs)",
     "L"],
    ["dropper stiffness 100 kN/m, tension only", "as given", "L"],
    ["messenger support 50 kN/m", "as given", "L"],
    ["steady arm", "hinged arm 1.0 m, 1.0 kg, wire held at its design height; ±0.2 m stagger "
     "(pull-off 267 N)", "R (the source: 300 N/m, doubtful)"],
    ["encumbrance 1.2 m", "R (the 2015 benchmark's)", "not found"],
    ["pre-sag 0, dropper and clamp masses none", "R (by omission)", "not found"],
    ["damping \"0.5 %\"", "Rayleigh, ζ = 0.005 at 1 and 20 Hz (R: how it is applied)", "L"],
    ["pantograph masses, springs, dampers", "as given", "M"],
    ["pantograph force", "115 N constant: the centre of the mean-force range (R)", "not found"],
    ["contact stiffness 50 kN/m", "R", "not found"],
]


def _find(runs: list[Run], case: str, variant: str) -> Run:
    for r in runs:
        if r.case == case and r.variant == variant:
            return r
    raise KeyError((case, variant))


def build_report(study: Study, runs: list[Run]) -> Document:
    doc = Document("pantosim: validation against the standards' reference cases")
    doc.heading(1, "Validation against the standards' reference cases")
    doc.paragraph(
        "Cases: `cases/standards/`; what is run and compared: `cases/standards/study.toml`. "
        "Method: finite elements (docs/fe-model.md). Statistics: the standard statistics of "
        "docs/statistics.md (`pantosim assess`): contact force low-pass filtered to 20 Hz "
        "(4th-order Butterworth, zero phase), Fm and σ over the case's window, Fm ± 3σ, "
        "extremes of the filtered force (\"actual\" maximum and minimum), maximum uplift at the "
        "supports in the window, loss of contact (raw force zero). Source grades (H, M, L, ?) "
        "are those of docs/sources.md; R marks a reconstruction made by pantosim.")
    doc.heading(2, "Regenerate")
    doc.code("pantosim study standards --out out/standards --docs docs/validation", "sh")
    doc.paragraph(
        "This page is written by that command, byte for byte (a test compares it with the "
        "committed one). One run is `pantosim assess CASE --set ...` with the overrides of its "
        "variant, so any row can be rerun alone. The key statistics of the cases as they are "
        "are also pinned by `tests/regression/test_standards.cpp` against "
        "`cases/standards/reference.toml`.")

    doc.heading(2, "What was chosen when")
    doc.bullets(CHOSEN_WHEN)

    # ---- EN 50318 ----
    doc.heading(2, "EN 50318:2002 reference model — comparison with the reference ranges")
    doc.paragraph(
        "**Read this first.** The reference ranges are grade M; **every catenary input is grade "
        "L** (one derivative public source) and several inputs are reconstructions. The "
        "comparison shows where the model sits; it is not a validation to EN 50318.")
    doc.table(["input", "value used", "grade"], EN_INPUTS)
    base = [_find(runs, c, "") for c in study.en_cases]
    header = ["quantity"]
    for s in study.en_speeds:
        header += [f"range {s:g} km/h", f"pantosim {s:g}", "in range"]
    rows = []
    counts = [0 for _ in study.en_speeds]
    for rg in study.ranges:
        row = [rg.quantity]
        for k, run in enumerate(base):
            value = ranged(rg, run.pantographs[0])
            ok = inside(value, rg.bounds[k])
            counts[k] += ok
            low, high = rg.bounds[k]
            row += [f"{low:g}" if low == high else f"{low:g} – {high:g}", f1(value),
                    "yes" if ok else "no"]
        rows.append(row)
    doc.table(header, rows)
    doc.paragraph(
        "In range: " + ", ".join(
            f"{counts[k]} of {len(study.ranges)} quantities at {s:g} km/h"
            for k, s in enumerate(study.en_speeds)) +
        " (the mean force by construction). Raw-force extremes for reference: " + ", ".join(
            f"{s:g} km/h {f1(base[k].pantographs[0]['max_raw'])} / "
            f"{f1(base[k].pantographs[0]['min_raw'])} N"
            for k, s in enumerate(study.en_speeds)) + ".")
    doc.paragraph(_arm_statics("The steady arms of the case", base[0]))
    doc.figure("standards-en50318-ranges",
               "EN 50318:2002 ranges (bars) and pantosim's values (dots) at each speed, "
               "for the case and every variant (grey).")

    def variant_rows(group: str) -> list[list[str]]:
        out = [["as in the case", *[_cells(r.pantographs[0]) for r in base]]]
        for v in study.en_variants:
            if v.group != group:
                continue
            out.append([plain(v.name), *[_cells(_find(runs, c, v.name).pantographs[0])
                                         for c in study.en_cases]])
        return out

    cols = ["variant", *[f"{s:g} km/h: Fm / σ / max / min (N), uplift (mm), loss (%)"
                         for s in study.en_speeds]]
    doc.heading(3, "Steady-arm models, registration and line ends")
    doc.paragraph(
        "The case as it is against the other models, each on its own; the rows count in the "
        "range table only as the case states them.")
    doc.table(cols, variant_rows("model"))
    doc.paragraph(_range_counts(study, runs, "model"))
    doc.heading(3, "Sensitivity to the reconstructed inputs")
    doc.paragraph(
        "One input changed at a time (the reason for each factor is in study.toml). These runs "
        "show how the results move; none of them is proposed as the model.")
    doc.table(cols, variant_rows("sensitivity"))
    doc.paragraph(_range_counts(study, runs, "sensitivity"))
    same = [v.name for v in study.en_variants
            if all(_find(runs, c, v.name).pantographs == _find(runs, c, "").pantographs
                   for c in study.en_cases)]
    if same:
        doc.paragraph(
            "Identical to the case in every statistic: " + "; ".join(plain(n) for n in same) +
            ". In this model that input does not enter the dynamics (an encumbrance changes "
            "only the droppers' lengths, and the droppers' stiffness is given per dropper, "
            "with no dropper mass).")
    doc.paragraph(_largest_effects(study, runs))

    # ---- benchmark ----
    doc.heading(2, "2015 benchmark — results (no reference ranges compared)")
    doc.paragraph(
        "Catenary inputs H except the span count (10), the steady arms and stagger (R: 1.1 m, "
        "1.0 kg, ±0.2 m, held registration) and the damping (R); pantograph masses and "
        "stiffnesses M, its damping and contact stiffness R; the uplift is 70 N plus the "
        "aerodynamic 0.00097 v² N (v in km/h), the EN 50367 AC target mean force, so the "
        "mean-force criterion is met by construction. The benchmark's result tables were not "
        "found: these are results, not a comparison.")
    doc.paragraph(_arm_statics("The steady arms of the benchmark runs",
                               _find(runs, study.benchmark_cases[0], "")))
    bench_header = ["quantity"]
    columns: list[tuple[Run, int]] = []
    for c in study.benchmark_cases:
        run = _find(runs, c, "")
        for p, name in enumerate(run.names):
            columns.append((run, p))
            label = c.removesuffix(".toml")
            bench_header.append(label if len(run.names) == 1 else f"{label}: {plain(name)}")
    quantities = [("applied uplift (N)", "static_uplift", 1.0), ("mean Fm (N)", "mean", 1.0),
                  ("σ (N)", "std", 1.0), ("Fm + 3σ (N)", "statistical_max", 1.0),
                  ("Fm − 3σ (N)", "statistical_min", 1.0),
                  ("max, filtered (N)", "max_filtered", 1.0),
                  ("min, filtered (N)", "min_filtered", 1.0), ("max, raw (N)", "max_raw", 1.0),
                  ("min, raw (N)", "min_raw", 1.0),
                  ("max uplift at support (mm)", "max_support_uplift", 1000.0),
                  ("loss of contact (%)", "loss_of_contact_percent", 1.0),
                  ("NQ, arcs ≥ 5 ms (%)", "nq_percent", 1.0)]
    rows = [[q, *[(f"{run.pantographs[p][key] * scale:.2f}" if key.endswith("percent") else
                   f1(run.pantographs[p][key] * scale)) for run, p in columns]]
            for q, key, scale in quantities]
    doc.table(bench_header, rows)
    doc.paragraph("Each variant against the runs as they are: Fm / σ / max / min (N), uplift "
                  "(mm), loss (%).")
    vrows = [["as in the case", *[_cells(run.pantographs[p]) for run, p in columns]]]
    for v in study.benchmark_variants:
        cells = []
        for c in study.benchmark_cases:
            run = _find(runs, c, v.name)
            cells += [_cells(s) for s in run.pantographs]
        vrows.append([plain(v.name), *cells])
    doc.table(["variant", *bench_header[1:]], vrows)
    doc.figure("standards-benchmark-variants",
               "2015 benchmark: σ and the filtered maximum of each pantograph, as the runs "
               "are and for each variant.")

    doc.heading(2, "Cross-method check (thesis baseline, FE against modal)")
    doc.paragraph(
        "Not part of this study's runs: `tests/fe/test_fe_cross_method.cpp` compares the two "
        "catenary methods on the thesis baseline (first 20 natural frequencies within 1 %, the "
        "20 Hz low-passed contact force of Proto #2 at 150 km/h within 0.15 σ RMS and the "
        "mean forces within 0.5 N); docs/fe-model.md gives the figures it measures.")
    return doc


def _arm_statics(what: str, run: Run) -> str:
    if not run.arms:
        return f"{what}: none."
    import math

    reaction, angle, stiffness, mass, pull_off = run.arms[len(run.arms) // 2]
    return (f"{what} (`pantosim statics`, the middle one of {len(run.arms)}): pull-off "
            f"{f1(pull_off)} N, static reaction {f1(reaction)} N, angle "
            f"{f1(math.degrees(angle))}° below the horizontal, vertical stiffness "
            f"{f1(stiffness)} N/m and mass {mass:.3f} kg at the wire.")


def _cells(s: dict[str, float]) -> str:
    return (f"{f1(s['mean'])} / {f1(s['std'])} / {f1(s['max_filtered'])} / "
            f"{f1(s['min_filtered'])}, {f1(s['max_support_uplift'] * 1000.0)}, "
            f"{s['loss_of_contact_percent']:.1f}")


def _range_counts(study: Study, runs: list[Run], group: str) -> str:
    parts = []
    for v in study.en_variants:
        if v.group != group:
            continue
        counts = []
        for k, c in enumerate(study.en_cases):
            stats = _find(runs, c, v.name).pantographs[0]
            counts.append(sum(inside(ranged(r, stats), r.bounds[k]) for r in study.ranges))
        parts.append(f"{plain(v.name)}: {' and '.join(str(n) for n in counts)}")
    speeds = " and ".join(f"{s:g}" for s in study.en_speeds)
    return (f"Quantities in range (of {len(study.ranges)}, at {speeds} km/h) — "
            + "; ".join(parts) + ".")


def _largest_effects(study: Study, runs: list[Run]) -> str:
    # The variant that moves σ and the filtered maximum most, at each speed (relative to the
    # case as it is).
    parts = []
    for k, c in enumerate(study.en_cases):
        base = _find(runs, c, "").pantographs[0]
        for key, label in (("std", "σ"), ("max_filtered", "the filtered maximum")):
            best = max((v for v in study.en_variants if v.group == "sensitivity"),
                       key=lambda v: abs(_find(runs, c, v.name).pantographs[0][key] - base[key]))
            moved = _find(runs, c, best.name).pantographs[0][key] - base[key]
            parts.append(f"at {study.en_speeds[k]:g} km/h {label} moves most with "
                         f"{plain(best.name)} ({moved:+.1f} N)")
    return "Largest effects: " + "; ".join(parts) + "."


# ---- figures ------------------------------------------------------------------------------------


def write_figures(study: Study, runs: list[Run], folder: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    from . import plot

    paths = []
    n = len(study.ranges)
    fig = plot.new_figure((7.5, 0.9 + 0.55 * n))
    axes = fig.subplots(1, len(study.en_speeds), sharey=True)
    for k, ax in enumerate(axes):
        for i, rg in enumerate(study.ranges):
            low, high = rg.bounds[k]
            span = max(high - low, 1e-9)
            y = n - 1 - i
            ax.barh(y, 1.0, left=0.0, height=0.5, color="#c8e6c9", edgecolor="#2e7d32")
            for v in study.en_variants:
                val = ranged(rg, _find(runs, study.en_cases[k], v.name).pantographs[0])
                ax.plot((val - low) / span if span > 1e-9 else 0.5, y, "o", ms=3, color="0.6")
            val = ranged(rg, _find(runs, study.en_cases[k], "").pantographs[0])
            x = (val - low) / span if high > low else (0.5 if val == low else 1.5)
            ax.plot(x, y, "o", ms=6, color="#c62828")
            ax.annotate(f1(val), (x, y), xytext=(4, 4), textcoords="offset points", fontsize=7)
        ax.set_yticks(range(n), [r.quantity for r in reversed(study.ranges)])
        ax.set_title(f"{study.en_speeds[k]:g} km/h")
        ax.set_xlim(-2.0, 3.0)
    fig.supxlabel("position in the range (0 = low bound, 1 = high bound; a zero-width range "
                  "at 0.5)", fontsize=8)
    fig.tight_layout()
    paths += plot.save(fig, folder / "standards-en50318-ranges")

    fig = plot.new_figure((7.5, 3.2))
    axes = fig.subplots(1, 2)
    names = ["as in the case", *[v.name for v in study.benchmark_variants]]
    for ax, key, label in zip(axes, ("std", "max_filtered"), ("σ (N)", "max, filtered (N)")):
        labels = []
        for c in study.benchmark_cases:
            for p, _ in enumerate(_find(runs, c, "").names):
                labels.append(f"{c.removesuffix('.toml').removeprefix('benchmark-2015-')}/{p}")
        width = 0.8 / len(names)
        for j, variant in enumerate(["", *[v.name for v in study.benchmark_variants]]):
            values = [s[key] for c in study.benchmark_cases
                      for s in _find(runs, c, variant).pantographs]
            ax.bar([i + j * width for i in range(len(values))], values, width,
                   label=names[j])
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(labels))], labels, fontsize=7)
        ax.set_ylabel(label)
    axes[0].legend(fontsize=6, loc="lower left")
    fig.tight_layout()
    paths += plot.save(fig, folder / "standards-benchmark-variants")
    return paths


# ---- the command --------------------------------------------------------------------------------


def runs_csv(runs: list[Run]) -> str:
    lines = ["case,variant,pantograph," + ",".join(_KEYS)]
    for r in runs:
        for p, s in enumerate(r.pantographs):
            name = r.variant.replace('"', "'")
            lines.append(f"{r.case},\"{name}\",{p}," + ",".join(f"{s[k]:.10g}" for k in _KEYS))
    return "\n".join(lines) + "\n"


def _write(path: Path, text: str) -> None:
    import pantosim

    path.parent.mkdir(parents=True, exist_ok=True)
    pantosim.write_file_atomic(path, text)


def run_study(cases: Path, out: Path, docs: Path | None, figures: bool, jobs: int,
              quiet: bool) -> int:
    study = read_study(cases)
    runs = plan(study)
    import pantosim

    workers = jobs if jobs > 0 else pantosim.available_cpus()
    start = time.perf_counter()
    if not quiet:
        print(f"standards study: {len(runs)} runs on {workers} threads", file=sys.stderr)
    with ThreadPoolExecutor(max_workers=workers) as pool:
        done = list(pool.map(lambda r: execute(cases, r), runs))
    if not quiet:
        print(f"standards study: runs done in {time.perf_counter() - start:.1f} s",
              file=sys.stderr)
    doc = build_report(study, done)
    markdown = to_markdown(doc)
    _write(out / "report.md", markdown)
    _write(out / "index.html", to_html(doc))
    _write(out / "runs.csv", runs_csv(done))
    if figures:
        paths = write_figures(study, done, out / "figures")
        if docs is not None:
            for p in paths:
                if p.suffix == ".png":
                    _write_bytes(docs / "figures" / p.name, p.read_bytes())
    if docs is not None:
        _write(docs / "standards.md", markdown)
    return 0


def _write_bytes(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    tmp.replace(path)


def main(argv: Sequence[str] | None = None) -> int:
    return study_main(
        argv, name="standards",
        description="Run the standards' reference cases and their variants; write the report.",
        default_cases="cases/standards", cases_help="folder of the standards cases and study.toml",
        report="standards.md", run_study=run_study, file_errors=(StudyFileError,))


if __name__ == "__main__":
    sys.exit(main())
