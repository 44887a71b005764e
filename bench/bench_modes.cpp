// Benchmark 1: the modes of the thesis baseline catenary (Table 4.1), case file -> specs done
// once outside the timed loop; inside it build_catenary() + compute_modes(), which every run and
// every sweep point pays before stepping. BM_FeModesBelow: `pantosim modes` on the 2015
// benchmark's FE catenary (8,800 unknowns), the eigensolve alone (the line built outside).

#include <benchmark/benchmark.h>

#include "pantosim/case/case.hpp"
#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/fe_modes.hpp"
#include "pantosim/catenary/line.hpp"
#include "pantosim/catenary/modes.hpp"

namespace {

/// The thesis run: baseline copper catenary, Prototype #1, 200 km/h.
const char* const kThesisCase = PANTOSIM_SOURCE_DIR "/cases/thesis/proto1-200.toml";

void BM_BaselineModes(benchmark::State& state) {
  const pantosim::Case c = pantosim::read_case(kThesisCase);
  int num_modes = 0;
  int num_candidates = 0;
  for (auto _ : state) {
    const pantosim::CatenaryModel model = pantosim::build_catenary(c.catenary);
    const pantosim::ModalBasis modes = pantosim::compute_modes(model);
    benchmark::DoNotOptimize(modes.omega.data());
    num_modes = modes.num_modes();
    num_candidates = modes.num_candidates;
  }
  state.counters["modes_kept"] = num_modes;       // N, 20 for the thesis
  state.counters["eigenpairs"] = num_candidates;  // W M = 2 x 20 of the full problem
}
BENCHMARK(BM_BaselineModes)->Unit(benchmark::kMicrosecond);

// Arg: the highest frequency, Hz (5: 43 modes; 20, the command's default: 278 modes).
void BM_FeModesBelow(benchmark::State& state) {
  const pantosim::Case c =
      pantosim::read_case(PANTOSIM_SOURCE_DIR "/cases/standards/benchmark-2015-320.toml");
  const pantosim::CatenaryLine line = pantosim::build_line(c.catenary);
  const double max_hz = static_cast<double>(state.range(0));
  int modes = 0;
  int restarts = 0;
  for (auto _ : state) {
    const pantosim::FeModes m =
        pantosim::compute_fe_modes_below(line.fe()->model, line.fe()->statics, max_hz);
    benchmark::DoNotOptimize(m.omega.data());
    modes = m.num_modes();
    restarts = m.iterations;
  }
  state.counters["modes"] = modes;
  state.counters["lanczos_restarts"] = restarts;
}
BENCHMARK(BM_FeModesBelow)->Arg(5)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
