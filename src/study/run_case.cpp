#include "pantosim/study/run_case.hpp"

#include <utility>

#include "pantosim/simulation/fe_simulate.hpp"

namespace pantosim {

namespace {

/// catenary.method = "fe": finite elements (docs/fe-model.md), no modes kept.
bool is_fe(const Case& c) { return c.catenary.method == "fe"; }

/// The finite-element line and its static equilibrium.
struct FeLine {
  FeModel model;
  FeStatics statics;
};

FeLine build_fe_line(const CatenarySpec& spec) {
  FeModel model = build_fe_model(spec);
  FeStatics statics = solve_fe_statics(model);
  return {std::move(model), std::move(statics)};
}

/// For the FE method the basis holds no modes; it only names the line for the reports.
ModalBasis empty_basis(const CatenaryModel& model) {
  ModalBasis basis;
  basis.length = model.length;
  basis.num_wires = model.num_wires();
  basis.contact_wire = model.contact_wire;
  return basis;
}

}  // namespace

void check_case(const Case& c) {
  with_location(c, [&c] {
    if (is_fe(c)) {
      const FeLine line = build_fe_line(c.catenary);
      // The run checks fe_simulate() makes before stepping, without a step.
      prepare_fe_simulation(line.model, line.statics, make_pantographs(c.pantographs), c.run);
      return;
    }
    const CatenaryModel model = build_catenary(c.catenary);
    const ModalBasis modes = compute_modes(model);
    // The run checks simulate() makes before stepping (speed, positions, step, output,
    // snapshots, window), without a step.
    prepare_simulation(model, modes, make_pantographs(c.pantographs), c.run);
  });
}

CaseResult run_case(const Case& c, const ProgressCallback& progress) {
  return with_location(c, [&c, &progress] {
    CaseResult r;
    if (is_fe(c)) {
      const FeLine line = build_fe_line(c.catenary);
      r.model = line.model.catenary;
      r.modes = empty_basis(r.model);
      r.simulation =
          fe_simulate(line.model, line.statics, make_pantographs(c.pantographs), c.run, progress);
    } else {
      r.model = build_catenary(c.catenary);
      r.modes = compute_modes(r.model);
      r.simulation = simulate(r.model, r.modes, make_pantographs(c.pantographs), c.run, progress);
    }
    r.statistics.reserve(r.simulation.pantographs.size());
    for (const PantographHistory& h : r.simulation.pantographs) {
      r.statistics.push_back(contact_statistics(h, c.run.window));
    }
    return r;
  });
}

}  // namespace pantosim
