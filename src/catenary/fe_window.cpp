// The part of an FE line between two cuts, for a run's moving window (docs/fe-model.md,
// "Moving window"). The window keeps the line's mesh, DOF order and statics; only the DOFs
// strictly between the cuts stay free, numbered from the first of them.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "pantosim/catenary/line.hpp"

namespace pantosim {

namespace {

constexpr double kCutTolerance = 1e-9;  // m: a node this close to a cut is on it (held)
// Strength of the absorbing layer: the integral of c / (2 Z) over the layer, there and back,
// is 2 * (kLayerStrength / 3) / 2 = 10 for the profile (1 - s / L)^2.
constexpr double kLayerStrength = 30.0;
// m: spacing of the layer's dashpots, well below the shortest wave a catenary run resolves (about
// 6 m: 20 Hz at 120 m/s).
constexpr double kLayerSpacing = 1.0;

}  // namespace

FeLine fe_window(const FeLine& line, double start, double end, double absorbing) {
  const FeModel& full = line.model;
  const std::vector<double>& position = full.dof_position;
  const int i0 = static_cast<int>(
      std::upper_bound(position.begin(), position.end(), start + kCutTolerance) - position.begin());
  const int i1 = std::max(
      i0, static_cast<int>(std::lower_bound(position.begin(), position.end(), end - kCutTolerance) -
                           position.begin()));
  const auto map = [&](int dof) { return dof >= i0 && dof < i1 ? dof - i0 : -1; };
  const int n = i1 - i0;
  const int b = full.bandwidth;

  FeLine out;
  out.first_dof = i0;
  FeModel& m = out.model;
  m.catenary = full.catenary;
  m.fe = full.fe;
  m.num_dofs = n;
  m.bandwidth = b;
  m.contact_wires = full.contact_wires;
  m.wires = full.wires;
  for (FeWireMesh& wire : m.wires) {
    for (int& dof : wire.w_dof) dof = map(dof);
    for (int& dof : wire.r_dof) dof = map(dof);
  }
  m.elements = full.elements;
  for (FeElement& e : m.elements) {
    for (int& dof : e.dofs) dof = map(dof);
  }
  FeStatics& st = out.statics;
  const FeStatics& full_st = line.statics;
  for (size_t k = 0; k < full.droppers.size(); ++k) {
    FeDropper d = full.droppers[k];
    d.upper_dof = map(d.upper_dof);
    d.lower_dof = map(d.lower_dof);
    if (d.upper_dof < 0 && d.lower_dof < 0) continue;
    m.droppers.push_back(d);
    st.droppers.push_back(full_st.droppers[k]);
    out.dropper_origin.push_back(static_cast<int>(k));
  }
  m.supports = full.supports;
  for (FeSupport& s : m.supports) s.dof = map(s.dof);
  m.point_masses = full.point_masses;
  for (FePointMass& p : m.point_masses) p.dof = map(p.dof);
  m.registrations = full.registrations;
  for (FeRegistration& r : m.registrations) r.dof = map(r.dof);
  for (FeDamper damper : full.dampers) {
    damper.dof = map(damper.dof);
    if (damper.dof >= 0) m.dampers.push_back(damper);
  }
  for (int dof : full.static_held) {
    if (map(dof) >= 0) m.static_held.push_back(map(dof));
  }

  // The matrices: the block of the free DOFs (the held ones enter no equation of the run).
  m.wire_stiffness = full.wire_stiffness.block(i0, n);
  m.wire_mass = full.wire_mass.block(i0, n);
  m.gravity_load = full.gravity_load.segment(i0, n);
  m.dof_position.assign(position.begin() + i0, position.begin() + i1);
  m.dof_wire.assign(full.dof_wire.begin() + i0, full.dof_wire.begin() + i1);
  m.dof_is_rotation.assign(full.dof_is_rotation.begin() + i0, full.dof_is_rotation.begin() + i1);

  st.displacement = full_st.displacement.segment(i0, n);
  st.registrations = full_st.registrations;
  st.support_reactions = full_st.support_reactions;
  st.profile_error = full_st.profile_error;
  st.iterations = full_st.iterations;
  st.num_slack = full_st.num_slack;

  // The absorbing layers at the cuts that fall inside the line. Each node's share of the layer's
  // damping is gathered into dashpots about kLayerSpacing apart (the sum is unchanged): a
  // dashpot on every node would cost the step a scattered access per node.
  const bool cut_start = i0 > 0;
  const bool cut_end = i1 < full.num_dofs;
  for (size_t w = 0; w < m.wires.size(); ++w) {
    const FeWireMesh& wire = m.wires[w];
    const WireSpec& spec = m.catenary.wires[w];
    const double strength =
        kLayerStrength * std::sqrt(spec.tension * spec.linear_density) / absorbing;
    const size_t nodes = wire.x.size();
    double gathered = 0.0;  // N s/m not yet placed
    double from = 0.0;      // m, where it began
    for (size_t k = 0; k < nodes; ++k) {
      const int dof = wire.w_dof[k];
      if (dof < 0) continue;
      const double x = wire.x[k];
      double s = absorbing;
      if (cut_start) s = std::min(s, x - start);
      if (cut_end) s = std::min(s, end - x);
      if (!(s < absorbing)) continue;
      const double left = k > 0 ? wire.x[k - 1] : x;
      const double right = k + 1 < nodes ? wire.x[k + 1] : x;
      const double ramp = 1.0 - s / absorbing;
      if (gathered == 0.0) from = x;
      gathered += strength * 0.5 * (right - left) * ramp * ramp;
      // Place the dashpot here once it holds kLayerSpacing of wire, or where the layer ends.
      const bool last = k + 1 == nodes || wire.w_dof[k + 1] < 0 ||
                        !((cut_start && wire.x[k + 1] - start < absorbing) ||
                          (cut_end && end - wire.x[k + 1] < absorbing));
      if (x - from + 0.5 * (right - left) >= kLayerSpacing || last) {
        m.dampers.push_back({static_cast<int>(w), x, dof, gathered});
        gathered = 0.0;
      }
    }
  }
  std::stable_sort(m.dampers.begin(), m.dampers.end(),
                   [](const FeDamper& a, const FeDamper& c) { return a.position < c.position; });
  return out;
}

}  // namespace pantosim
