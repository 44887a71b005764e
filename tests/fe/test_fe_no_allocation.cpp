// The FE time step must not allocate (house habit 1), including the steps where droppers go
// slack or taut and the solver takes its low-rank updates: count operator new during fe_step()
// (the counting allocator: tests/support/allocation_counter.hpp).

#include <gtest/gtest.h>

#include "pantosim/simulation/fe_simulate.hpp"
#include "support/allocation_counter.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim {
namespace {

// One 55 m span, slack droppers, two pantographs pushing hard enough to slacken droppers.
CatenarySpec slack_span(const char* mass_matrix) {
  CatenarySpec c;
  c.method = "fe";
  c.contact_wire = "contact";
  c.spans.lengths = {55.0};
  WireSpec m{"messenger", 16000.0, 1.08, 131.7};
  m.height = 1.2;
  c.wires = {m, {"contact", 22000.0, 1.35, 195.0}};
  DropperSpec dr;
  dr.upper_wire = "messenger";
  dr.lower_wire = "contact";
  dr.axial_stiffness = 200e3;
  dr.slack = true;
  dr.linear_density = 0.117;
  dr.placement.span_offsets = {4.5, 10.25, 16.0, 21.75, 27.5, 33.25, 39.0, 44.75, 50.5};
  c.droppers = {dr};
  c.fe.element_length = 0.5;
  c.fe.rayleigh_mass = 0.0125;
  c.fe.rayleigh_stiffness = 1e-4;
  c.fe.mass_matrix = mass_matrix;
  return c;
}

TEST(FeNoAllocation, SteppingWithSlackDroppersTwoPantographsAndSnapshotsAllocatesNothing) {
  for (const char* mass : {"lumped", "consistent"}) {
    const FeModel model = build_fe_model(slack_span(mass));
    const FeStatics st = solve_fe_statics(model);
    PantographSpec trailing = test::one_mass(8.0, 2000.0, 100.0, 5e4, 250.0);
    trailing.offset = 20.0;
    const auto pantographs = make_pantographs({test::one_mass(8.0, 2000.0, 100.0, 5e4, 250.0), trailing});
    RunConfig run;
    run.speed = 100 / 3.6;
    run.time_step = 5e-4;
    run.output_interval = 1e-3;
    run.snapshot_interval = 0.1;
    FeSimulationData d = prepare_fe_simulation(model, st, pantographs, run);
    test::allocations::start();
    while (!d.done()) fe_step(model, pantographs, d);
    test::allocations::stop();
    EXPECT_EQ(test::allocations::count(), 0) << mass;
    EXPECT_EQ(d.statistics.factorizations, 1) << mass;
    EXPECT_GT(d.statistics.solver_updates, 2) << mass << ": no dropper changed state";
    EXPECT_GT(d.result.snapshots.size(), 15u) << mass;
  }
}

}  // namespace
}  // namespace pantosim
