#!/usr/bin/env python3
"""Before/after timing of two builds of pantosim_bench in one sitting.

Runs the two binaries in alternation (A B, B A, A B, ...) so that both see the same state of
the machine and neither always runs first, each round with Google Benchmark's repetitions, and
prints a Markdown table: per benchmark the median over all rounds of each binary's
per-iteration wall time, the ratio after / before, and the range and median of the rounds' own
ratios (the spread shows the noise; compare a binary with itself to see it alone), and each
binary's fastest time. Benchmarks only one binary has are listed apart. On a machine whose
speed swings within seconds, many short rounds (--rounds 20 --repetitions 1 --min-time 0.2)
follow the swings more closely than a few long ones.

    bench/compare_binaries.py BEFORE_BIN AFTER_BIN [--filter REGEX] [--rounds 3]
        [--repetitions 3] [--min-time SECONDS] [--env NAME=VALUE ...]
        [--after-env NAME=VALUE ...] [--taskset CPU]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def run_once(binary: str, regex: str, repetitions: int, min_time: float | None,
             env: dict[str, str], cpu: str | None) -> dict[str, list[float]]:
    """Per-iteration wall time (ns) of every repetition of every benchmark, by name."""
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        command = [binary, f"--benchmark_filter={regex}",
                   f"--benchmark_repetitions={repetitions}",
                   f"--benchmark_out={out.name}", "--benchmark_out_format=json"]
        if min_time is not None:  # a benchmark's own MinTime() still wins
            command.append(f"--benchmark_min_time={min_time}")
        if cpu is not None:
            command = ["taskset", "-c", cpu] + command
        subprocess.run(command, check=True, env=env, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        data = json.load(open(out.name))
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    times: dict[str, list[float]] = {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        times.setdefault(b["run_name"], []).append(b["real_time"] * scale[b["time_unit"]])
    return times


def show(ns: float) -> str:
    for unit, factor in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= factor:
            return f"{ns / factor:.3g} {unit}"
    return f"{ns:.3g} ns"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--filter", default=".", help="benchmark regex (default: all)")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--min-time", type=float, default=None,
                        help="seconds per repetition (Google Benchmark's --benchmark_min_time)")
    parser.add_argument("--env", action="append", default=[], help="NAME=VALUE for both runs")
    parser.add_argument("--after-env", action="append", default=[],
                        help="NAME=VALUE for the after binary only (e.g. its benchmark case)")
    parser.add_argument("--taskset", default=None, help="CPU list for taskset -c")
    args = parser.parse_args(argv)
    env = dict(os.environ)
    for item in args.env:
        name, _, value = item.partition("=")
        env[name] = value
    after_env = dict(env)
    for item in args.after_env:
        name, _, value = item.partition("=")
        after_env[name] = value
    before: dict[str, list[float]] = {}
    after: dict[str, list[float]] = {}
    ratios: dict[str, list[float]] = {}
    runs = ((args.before, before, env), (args.after, after, after_env))
    for r in range(args.rounds):
        # A B, then B A: whichever runs first in a round (after a pause, a build, the other
        # binary) is not always the same one.
        medians: list[dict[str, float]] = [{}, {}]
        for k in ((0, 1) if r % 2 == 0 else (1, 0)):
            binary, into, binary_env = runs[k]
            for name, values in run_once(binary, args.filter, args.repetitions, args.min_time,
                                         binary_env, args.taskset).items():
                into.setdefault(name, []).extend(values)
                medians[k][name] = statistics.median(values)
        for name, b in medians[0].items():
            if name in medians[1]:
                ratios.setdefault(name, []).append(medians[1][name] / b)
        print(f"round {r + 1} of {args.rounds} done", file=sys.stderr)
    print("| benchmark | before (median) | after (median) | after / before | per-round ratios "
          "| fastest, before / after |")
    print("|---|---|---|---|---|---|")
    for name in before:
        if name not in after:
            continue
        b = statistics.median(before[name])
        a = statistics.median(after[name])
        spread = sorted(ratios.get(name, []))
        rounds = f"{spread[0]:.3f} .. {spread[-1]:.3f}, median {statistics.median(spread):.3f}"
        fastest = f"{show(min(before[name]))} / {show(min(after[name]))}"
        print(f"| `{name}` | {show(b)} | {show(a)} | {a / b:.3f} | {rounds} | {fastest} |")
    only_before = [n for n in before if n not in after]
    only_after = [n for n in after if n not in before]
    if only_before:
        print("\nOnly before: " + ", ".join(f"`{n}`" for n in only_before))
    if only_after:
        print("\nOnly after: " + ", ".join(f"`{n}`" for n in only_after))
    return 0


if __name__ == "__main__":
    sys.exit(main())
