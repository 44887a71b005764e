// The time-step loop must not allocate (house habit 1): count operator new during step()
// (the counting allocator: tests/support/allocation_counter.hpp).

#include <gtest/gtest.h>

#include "pantosim/simulation/simulate.hpp"
#include "support/allocation_counter.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

TEST(NoAllocation, SteppingTwoPantographsWithSnapshotsAllocatesNothing) {
  const CatenaryModel model = build_catenary(test::thesis_baseline());
  const ModalBasis modes = compute_modes(model);
  PantographSpec trailing = thesis_prototype_2();
  trailing.offset = 60.0;
  const auto pantographs = make_pantographs({thesis_prototype_1(), trailing});
  RunConfig run;
  run.speed = 250 / 3.6;  // with loss of contact, so every branch runs
  run.snapshot_interval = 0.1;
  run.output_interval = 2e-3;
  SimulationData data = prepare_simulation(model, modes, pantographs, run);
  test::allocations::start();
  while (!data.done()) step(modes, pantographs, data);
  test::allocations::stop();
  EXPECT_EQ(test::allocations::count(), 0);
  EXPECT_GT(data.result.snapshots.size(), 30u);
}

}  // namespace
}  // namespace pantosim
