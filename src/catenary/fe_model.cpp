// Meshing and assembly of the finite-element catenary (docs/fe-model.md, "Model").

#include "pantosim/catenary/fe_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pantosim/catenary/layout.hpp"
#include "pantosim/error.hpp"

namespace pantosim {
namespace {

constexpr double kSnap = 1e-6;  // m: points closer than this share a node

// Element stiffness: bending EI (Hermite) plus geometric (string) stiffness T int w'^2.
Eigen::Matrix4d element_stiffness(double ei, double tension, double h) {
  Eigen::Matrix4d kb;
  kb << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h * h, -6 * h, 2 * h * h, -12, -6 * h, 12, -6 * h, 6 * h,
      2 * h * h, -6 * h, 4 * h * h;
  Eigen::Matrix4d kg;
  kg << 36, 3 * h, -36, 3 * h, 3 * h, 4 * h * h, -3 * h, -h * h, -36, -3 * h, 36, -3 * h, 3 * h,
      -h * h, -3 * h, 4 * h * h;
  return (ei / (h * h * h)) * kb + (tension / (30.0 * h)) * kg;
}

// Element mass: consistent Hermite, or HRZ-lumped (diagonal of the consistent one scaled so
// that the translational masses add up to rho h: rho h / 2 and rho h^3 / 78).
Eigen::Matrix4d element_mass(double rho, double h, bool lumped) {
  Eigen::Matrix4d m;
  if (lumped) {
    m.setZero();
    m(0, 0) = m(2, 2) = rho * h / 2.0;
    m(1, 1) = m(3, 3) = rho * h * h * h / 78.0;
    return m;
  }
  m << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h * h, 13 * h, -3 * h * h, 54, 13 * h, 156, -22 * h,
      -13 * h, -3 * h * h, -22 * h, 4 * h * h;
  return (rho * h / 420.0) * m;
}

}  // namespace

std::array<double, 4> hermite_shape(double xi, double h) {
  const double x2 = xi * xi;
  const double x3 = x2 * xi;
  return {1.0 - 3.0 * x2 + 2.0 * x3, h * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, h * (x3 - x2)};
}

int FeModel::element_at(int wire, double x) const {
  const FeWireMesh& m = wires[static_cast<size_t>(wire)];
  const auto it = std::upper_bound(m.x.begin(), m.x.end(), x);
  int k = static_cast<int>(it - m.x.begin()) - 1;
  k = std::clamp(k, 0, m.num_elements - 1);
  return m.first_element + k;
}

int FeModel::node_at(int wire, double x) const {
  const FeWireMesh& m = wires[static_cast<size_t>(wire)];
  const auto it = std::lower_bound(m.x.begin(), m.x.end(), x - kSnap);
  if (it == m.x.end() || std::abs(*it - x) > kSnap) return -1;
  return static_cast<int>(it - m.x.begin());
}

RayleighDamping rayleigh_damping(const FeSpec& fe) {
  RayleighDamping d;
  if (std::isnan(fe.damping_ratio) || fe.damping_frequencies.size() != 2) {
    d.alpha = fe.rayleigh_mass;
    d.beta = fe.rayleigh_stiffness;
    return d;
  }
  const double w1 = 2.0 * std::numbers::pi * fe.damping_frequencies[0];
  const double w2 = 2.0 * std::numbers::pi * fe.damping_frequencies[1];
  d.alpha = 2.0 * fe.damping_ratio * w1 * w2 / (w1 + w2);
  d.beta = 2.0 * fe.damping_ratio / (w1 + w2);
  d.from_ratio = true;
  return d;
}

double rayleigh_damping_ratio(double alpha, double beta, double frequency_hz) {
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  return alpha / (2.0 * w) + beta * w / 2.0;
}

FeModel build_fe_model(const CatenarySpec& input) {
  const CatenarySpec spec = expand_layout(input);
  FeModel model;
  {
    CatenarySpec fe_spec = spec;
    fe_spec.method = "fe";  // FE rules, whatever method the spec names
    model.catenary = build_catenary(fe_spec);
  }
  model.fe = spec.fe;
  const RayleighDamping damping = rayleigh_damping(spec.fe);  // damping_ratio -> a, b
  model.fe.rayleigh_mass = damping.alpha;
  model.fe.rayleigh_stiffness = damping.beta;
  const CatenaryModel& cat = model.catenary;
  const double L = cat.length;
  const int W = cat.num_wires();

  // Wire extents, end conditions and design lines.
  model.wires.resize(static_cast<size_t>(W));
  for (int w = 0; w < W; ++w) {
    const WireSpec& ws = cat.wires[static_cast<size_t>(w)];
    FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    const std::string key = fmt::format("catenary.wires[{}]", w);
    m.start = std::isnan(ws.start) ? 0.0 : ws.start;
    m.end = std::isnan(ws.end) ? L : ws.end;
    const auto kind = [&](const std::string& condition, const std::string& attached, double x,
                          const std::string& condition_key) {
      if (!attached.empty()) return std::string("attached");
      if (!condition.empty()) return condition;
      const bool at_line_end = x <= kSnap || x >= L - kSnap;
      if (!at_line_end || model.fe.line_ends == "anchored") return std::string("anchored");
      if (!(ws.tension > 0.0)) {
        throw InputError("catenary.fe.line_ends", "\"absorbing\"",
                         fmt::format("wire \"{}\" has no tension, so no impedance to match; give "
                                     "it {} = \"anchored\" or \"free\"",
                                     ws.name, condition_key));
      }
      return std::string("absorbing");
    };
    m.start_kind =
        kind(ws.start_condition, ws.start_attached_to, m.start, key + ".start_condition");
    m.end_kind = kind(ws.end_condition, ws.end_attached_to, m.end, key + ".end_condition");
    if (ws.profile_positions.empty()) {
      m.datum = {{m.start}, {ws.height}};
    } else {
      m.datum = {ws.profile_positions, ws.profile_heights};
    }
  }
  // A wire tied to another shares its w there: the design lines must meet.
  for (int w = 0; w < W; ++w) {
    const WireSpec& ws = cat.wires[static_cast<size_t>(w)];
    const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    for (int end = 0; end < 2; ++end) {
      const std::string& to = end == 0 ? ws.start_attached_to : ws.end_attached_to;
      if (to.empty()) continue;
      const double x = end == 0 ? m.start : m.end;
      const int other = cat.wire_index(to);
      const double gap = m.datum(x) - model.wires[static_cast<size_t>(other)].datum(x);
      if (std::abs(gap) > 1e-9) {
        throw InputError(
            fmt::format("catenary.wires[{}].{}", w,
                        end == 0 ? "start_attached_to" : "end_attached_to"),
            '"' + to + '"',
            fmt::format("the end at x = {} m is {} m from the design line of \"{}\"; a tied end "
                        "must start on it (give the same height_m or profile)",
                        format_value(x), format_value(gap), to));
      }
    }
  }

  // Registrations (steady arms), expanded.
  for (size_t i = 0; i < spec.steady_arms.size(); ++i) {
    const SteadyArmSpec& a = spec.steady_arms[i];
    const int wire = a.wire.empty() ? cat.contact_wire : cat.wire_index(a.wire);
    const FeWireMesh& m = model.wires[static_cast<size_t>(wire)];
    for (double x : place_points(a.placement, cat.span_boundaries,
                                 fmt::format("catenary.steady_arms[{}]", i))) {
      if (x < m.start - 1e-9 || x > m.end + 1e-9) continue;  // off a partial wire (checked)
      FeRegistration r;
      r.wire = wire;
      r.position = x;
      r.arm = a.model == "arm";
      r.held = a.registration == "held";
      r.length = a.length;
      r.mass = a.mass;
      r.inertia = a.inertia > 0.0 ? a.inertia : a.mass * a.length * a.length / 3.0;
      r.pull_off = a.pull_off;
      r.stiffness = a.stiffness;
      r.family = static_cast<int>(i);
      if (r.arm && r.pull_off == 0.0) {
        // The pull-off force from the stagger: the tension times the change of the wire's
        // lateral slope at the arm (4 T s / L for a zig-zag of +-s over spans L).
        const PiecewiseLinear& lateral = cat.geometry[static_cast<size_t>(wire)].lateral;
        const std::string key = fmt::format("catenary.steady_arms[{}].pull_off_n", i);
        if (lateral.empty()) {
          throw InputError(key, "0",
                           fmt::format("give the pull-off force, or a [[catenary.stagger]] for "
                                       "wire \"{}\" to compute it from",
                                       cat.wires[static_cast<size_t>(wire)].name));
        }
        r.pull_off = cat.wires[static_cast<size_t>(wire)].tension *
                     std::abs(lateral.slope_right(x) - lateral.slope_left(x));
        if (!(r.pull_off > 0.0)) {
          throw InputError(key, "0",
                           fmt::format("the stagger of wire \"{}\" does not turn at x = {} m, so "
                                       "it gives no pull-off force: give pull_off_n",
                                       cat.wires[static_cast<size_t>(wire)].name, format_value(x)));
        }
      }
      model.registrations.push_back(r);
    }
  }

  // Breakpoints: span boundaries, wire ends, every point element, every knot of a design line;
  // merged within kSnap.
  std::vector<double> breaks = cat.span_boundaries;
  for (const FeWireMesh& m : model.wires) {
    breaks.push_back(m.start);
    breaks.push_back(m.end);
    for (double x : m.datum.x) {
      if (x > m.start && x < m.end) breaks.push_back(x);
    }
  }
  for (const PointSpring& s : cat.supports) breaks.push_back(s.position);
  for (const PointSpring& d : cat.droppers) breaks.push_back(d.position);
  for (const PointMass& p : cat.point_masses) breaks.push_back(p.position);
  for (const FeRegistration& r : model.registrations) breaks.push_back(r.position);
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> points;
  for (double x : breaks) {
    if (points.empty() || x - points.back() > kSnap) points.push_back(x);
  }
  // Stations: each interval cut into equal elements no longer than element_length.
  // Counted before any is stored, so that an oversized mesh is refused before it is made.
  const double hmax = model.fe.element_length;
  const auto elements_between = [hmax](double a, double b) {
    return std::max(1.0, std::ceil((b - a) / hmax - 1e-9));
  };
  double num_stations = 1.0;
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    num_stations += elements_between(points[k], points[k + 1]);
  }
  if (num_stations * W > static_cast<double>(kMaxFeNodes)) {
    throw InputError("catenary.fe.element_length_m", format_value(hmax),
                     fmt::format("gives {} stations along the line for {} wire{}; at most {} "
                                 "nodes (stations x wires): use longer elements or a shorter line",
                                 format_value(num_stations), W, W == 1 ? "" : "s", kMaxFeNodes));
  }
  std::vector<double> stations{points.front()};
  stations.reserve(static_cast<size_t>(num_stations));
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    const double a = points[k];
    const double b = points[k + 1];
    const int count = static_cast<int>(elements_between(a, b));
    for (int e = 1; e < count; ++e) stations.push_back(a + (b - a) * e / count);
    stations.push_back(b);
  }
  const auto station_of = [&](double x) {
    const auto it = std::lower_bound(stations.begin(), stations.end(), x - kSnap);
    return static_cast<int>(it - stations.begin());
  };

  // DOFs numbered station by station (wires in order within a station), so that every matrix
  // is banded with a small bandwidth. An anchored end has no w DOF; a free or absorbing end
  // has one; an attached end takes the w DOF of the wire it is tied to (filled in below).
  constexpr int kAttached = -2;
  std::vector<int> first_station(static_cast<size_t>(W));
  std::vector<int> last_station(static_cast<size_t>(W));
  for (int w = 0; w < W; ++w) {
    FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    first_station[static_cast<size_t>(w)] = station_of(m.start);
    last_station[static_cast<size_t>(w)] = station_of(m.end);
    m.start = stations[static_cast<size_t>(first_station[static_cast<size_t>(w)])];
    m.end = stations[static_cast<size_t>(last_station[static_cast<size_t>(w)])];
    if (m.datum.x.size() == 1) m.datum.x.front() = m.start;
  }
  int n = 0;
  for (int s = 0; s < static_cast<int>(stations.size()); ++s) {
    for (int w = 0; w < W; ++w) {
      const int a = first_station[static_cast<size_t>(w)];
      const int b = last_station[static_cast<size_t>(w)];
      if (s < a || s > b) continue;
      FeWireMesh& m = model.wires[static_cast<size_t>(w)];
      const double x = stations[static_cast<size_t>(s)];
      m.x.push_back(x);
      const std::string& kind = s == a ? m.start_kind : s == b ? m.end_kind : std::string();
      if (kind == "anchored") {
        m.w_dof.push_back(-1);
      } else if (kind == "attached") {
        m.w_dof.push_back(kAttached);
      } else {
        m.w_dof.push_back(n);
        model.dof_position.push_back(x);
        model.dof_wire.push_back(w);
        model.dof_is_rotation.push_back(0);
        ++n;
      }
      m.r_dof.push_back(n);
      model.dof_position.push_back(x);
      model.dof_wire.push_back(w);
      model.dof_is_rotation.push_back(1);
      ++n;
    }
  }
  model.num_dofs = n;
  for (int w = 0; w < W; ++w) {
    FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    const WireSpec& ws = cat.wires[static_cast<size_t>(w)];
    for (int end = 0; end < 2; ++end) {
      const size_t node = end == 0 ? 0 : m.x.size() - 1;
      if (m.w_dof[node] != kAttached) continue;
      const int other = cat.wire_index(end == 0 ? ws.start_attached_to : ws.end_attached_to);
      const int k = model.node_at(other, m.x[node]);
      m.w_dof[node] =
          k < 0 ? -1 : model.wires[static_cast<size_t>(other)].w_dof[static_cast<size_t>(k)];
    }
  }

  // Elements.
  for (int w = 0; w < W; ++w) {
    FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    m.first_element = static_cast<int>(model.elements.size());
    m.num_elements = static_cast<int>(m.x.size()) - 1;
    for (int k = 0; k + 1 < static_cast<int>(m.x.size()); ++k) {
      FeElement e;
      e.wire = w;
      e.x0 = m.x[static_cast<size_t>(k)];
      e.length = m.x[static_cast<size_t>(k + 1)] - e.x0;
      e.dofs = {m.w_dof[static_cast<size_t>(k)], m.r_dof[static_cast<size_t>(k)],
                m.w_dof[static_cast<size_t>(k + 1)], m.r_dof[static_cast<size_t>(k + 1)]};
      model.elements.push_back(e);
    }
  }

  const auto w_dof_at = [&](int wire, double x) {
    const int node = model.node_at(wire, x);
    return node < 0 ? -1 : model.wires[static_cast<size_t>(wire)].w_dof[static_cast<size_t>(node)];
  };

  // Point elements at their nodes, with their FE properties from their family.
  for (const PointSpring& s : cat.supports) {
    model.supports.push_back({s.wire_a, s.position, w_dof_at(s.wire_a, s.position), s.stiffness});
  }
  for (const PointMass& p : cat.point_masses) {
    model.point_masses.push_back({p.wire, p.position, w_dof_at(p.wire, p.position), p.mass});
  }
  for (const PointSpring& ps : cat.droppers) {
    const DropperSpec& d = spec.droppers[static_cast<size_t>(ps.family)];
    FeDropper fd;
    fd.upper_wire = ps.wire_a;
    fd.lower_wire = ps.wire_b;
    fd.position = ps.position;
    fd.upper_dof = w_dof_at(ps.wire_a, ps.position);
    fd.lower_dof = w_dof_at(ps.wire_b, ps.position);
    fd.stiffness = d.axial_stiffness > 0.0 ? 0.0 : d.stiffness;
    fd.axial_stiffness = d.axial_stiffness;
    fd.slack = d.slack;
    fd.compression_stiffness = d.compression_stiffness;
    fd.linear_density = d.linear_density;
    fd.family = ps.family;
    model.droppers.push_back(fd);
  }
  for (FeRegistration& r : model.registrations) {
    r.dof = w_dof_at(r.wire, r.position);
    // A spring's mass is a point mass with its weight (the plain model); an arm's mass acts
    // at the wire through its inertia, its weight is in the arm's angle (fe_statics.cpp).
    if (!r.arm && r.mass > 0.0) model.point_masses.push_back({r.wire, r.position, r.dof, r.mass});
  }
  // Absorbing ends: a damper matched to the wire's impedance, and held in the statics.
  for (int w = 0; w < W; ++w) {
    const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    const WireSpec& ws = cat.wires[static_cast<size_t>(w)];
    for (int end = 0; end < 2; ++end) {
      if ((end == 0 ? m.start_kind : m.end_kind) != "absorbing") continue;
      const size_t node = end == 0 ? 0 : m.x.size() - 1;
      const int dof = m.w_dof[node];
      model.dampers.push_back({w, m.x[node], dof, std::sqrt(ws.tension * ws.linear_density)});
      model.static_held.push_back(dof);
    }
  }
  const auto by_position = [](const auto& a, const auto& b) { return a.position < b.position; };
  std::stable_sort(model.droppers.begin(), model.droppers.end(), by_position);
  std::stable_sort(model.point_masses.begin(), model.point_masses.end(), by_position);
  std::stable_sort(model.registrations.begin(), model.registrations.end(), by_position);
  std::stable_sort(model.dampers.begin(), model.dampers.end(), by_position);

  model.contact_wires.push_back(cat.contact_wire);
  for (int w = 0; w < W; ++w) {
    if (w != cat.contact_wire && cat.wires[static_cast<size_t>(w)].contact)
      model.contact_wires.push_back(w);
  }

  // Bandwidth over elements and droppers.
  int b = 0;
  for (const FeElement& e : model.elements) {
    int lo = n;
    int hi = -1;
    for (int d : e.dofs) {
      if (d < 0) continue;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    if (hi >= 0) b = std::max(b, hi - lo);
  }
  for (const FeDropper& d : model.droppers) {
    if (d.upper_dof >= 0 && d.lower_dof >= 0) b = std::max(b, std::abs(d.upper_dof - d.lower_dof));
  }
  model.bandwidth = b;

  // Wear: the remaining fraction of each wire's section at each element's middle.
  std::vector<std::vector<const WearSpec*>> wear(static_cast<size_t>(W));
  for (const WearSpec& ws : spec.wear) {
    const int wire = ws.wire.empty() ? cat.contact_wire : cat.wire_index(ws.wire);
    wear[static_cast<size_t>(wire)].push_back(&ws);
  }
  const auto remaining = [&](int wire, double x) {
    double r = 1.0;
    for (const WearSpec* ws : wear[static_cast<size_t>(wire)])
      r *= PiecewiseLinear{ws->positions, ws->remaining}(x);
    return r;
  };

  // Assembly of wires, supports and point masses; gravity on wires and point masses.
  const bool lumped = model.fe.mass_matrix == "lumped";
  const double g = model.fe.gravity;
  model.wire_stiffness = BandedMatrix(n, b);
  model.wire_mass = BandedMatrix(n, b);
  model.gravity_load = Eigen::VectorXd::Zero(n);
  for (const FeElement& e : model.elements) {
    const WireSpec& ws = cat.wires[static_cast<size_t>(e.wire)];
    const double h = e.length;
    const double r =
        wear[static_cast<size_t>(e.wire)].empty() ? 1.0 : remaining(e.wire, e.x0 + 0.5 * h);
    const double rho = ws.linear_density * r;
    const Eigen::Matrix4d ke = element_stiffness(ws.bending_stiffness * r * r, ws.tension, h);
    const Eigen::Matrix4d me = element_mass(rho, h, lumped);
    const double q = -rho * g;  // N/m, downward
    const double fe[4] = {q * h / 2.0, q * h * h / 12.0, q * h / 2.0, -q * h * h / 12.0};
    for (int row = 0; row < 4; ++row) {
      const int i = e.dofs[static_cast<size_t>(row)];
      if (i < 0) continue;
      model.gravity_load(i) += fe[row];
      for (int c = 0; c <= row; ++c) {
        const int j = e.dofs[static_cast<size_t>(c)];
        if (j < 0) continue;
        model.wire_stiffness.add(i, j, ke(row, c));
        if (me(row, c) != 0.0) model.wire_mass.add(i, j, me(row, c));
      }
    }
  }
  // The tension's pull at each kink of a design line: w is measured from the line, whose
  // kinks the wire does not have, so T (slope right - slope left) acts on w there.
  for (int w = 0; w < W; ++w) {
    const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    const double tension = cat.wires[static_cast<size_t>(w)].tension;
    for (double x : m.datum.x) {
      if (!(x > m.start + kSnap && x < m.end - kSnap)) continue;
      const int dof = w_dof_at(w, x);
      if (dof >= 0)
        model.gravity_load(dof) += tension * (m.datum.slope_right(x) - m.datum.slope_left(x));
    }
  }
  for (const FeSupport& s : model.supports) {
    if (s.dof >= 0) model.wire_stiffness.add(s.dof, s.dof, s.stiffness);
  }
  for (const FePointMass& p : model.point_masses) {
    if (p.dof < 0) continue;
    model.wire_mass.add(p.dof, p.dof, p.mass);
    model.gravity_load(p.dof) -= p.mass * g;
  }
  return model;
}

}  // namespace pantosim
