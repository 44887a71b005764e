// Entry point of pantosim_bench; the benchmarks themselves live in the other bench/*.cpp files.
// See bench/README.md for what each one measures and the figures measured.

#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
