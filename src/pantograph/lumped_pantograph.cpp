// The lumped-mass pantograph of thesis Appendix B.1, generalised from two masses to a chain,
// with collector strips on a level or pitching head (docs/pantographs.md).
//
// State: displacements y_0..y_{n-1} from static equilibrium (base to head), then velocities,
// then (pitching head) the pitch angle theta and its rate. Stage i is joined to stage i-1 (to
// the fixed base for i = 0) by a spring k_i, a damper c_i, a one-way damper c1_i acting only
// while the relative velocity is negative, Coulomb friction F_c tanh(v / v_eps), a
// force-travel spring (its force change from the static operating point), and an optional
// stop: a penalty spring k_stop engaged when the relative travel leaves [stop_min, stop_max].
//
// Strip s sits d_s along the track from the head's centre; its displacement is
// y_s = y_head + d_s theta. Its contact force is F_s = k_s (y_s - y_wire) + F0_s, zero while
// negative (B.3 with the sign corrected, docs/sources.md#thesis-model), with F0_s its static
// share. The head is driven by -(sum F_s - F0), the pitch by -sum (F_s - F0_s) d_s: the uplift
// balances the static contact forces, so displacements are from equilibrium (constant forces
// drop out; where they act sets only the static link forces, which fix the operating point of
// force-travel springs).

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "pantosim/error.hpp"
#include "pantosim/pantograph/pantograph.hpp"

namespace pantosim {
namespace {

/// y(x) of a piecewise linear table (x ascending), extended linearly beyond its ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const size_t n = x.size();
  size_t i = 1;
  while (i + 1 < n && at > x[i]) ++i;
  const double t = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

/// A force-travel spring at its static operating point: force change F(s0 + d) - F(s0).
struct TableSpring {
  std::vector<double> travel;  ///< m, ascending
  std::vector<double> force;   ///< N
  double static_travel = 0.0;  ///< m, s0: F(s0) = the link's static force
  double static_force = 0.0;   ///< N

  double change(double deviation) const {
    return interpolate(travel, force, static_travel + deviation) - static_force;
  }
  /// N/m, the steepest segment (for the step check).
  double max_slope() const {
    double slope = 0.0;
    for (size_t i = 1; i < travel.size(); ++i) {
      slope = std::max(slope, (force[i] - force[i - 1]) / (travel[i] - travel[i - 1]));
    }
    return slope;
  }
};

struct Link {
  double stiffness;
  double damping;
  double one_way_damping;
  double stop_min;
  double stop_max;
  double friction;
  double friction_velocity;
  bool has_table;
  TableSpring table;
};

struct Strip {
  std::string name;
  double offset;        ///< m, d_s
  double stiffness;     ///< N/m, k_s
  double static_force;  ///< N, F0_s
};

class LumpedPantograph final : public Pantograph {
 public:
  LumpedPantograph(const PantographSpec& spec, const std::vector<Link>& links,
                   const std::vector<Strip>& strips, double uplift, double pitch_inertia)
      : uplift_(uplift),
        stop_stiffness_(spec.stop_stiffness),
        links_(links),
        strips_(strips),
        pitch_(spec.head.pitch),
        pitch_inertia_(pitch_inertia),
        pitch_stiffness_(spec.head.pitch_stiffness),
        pitch_damping_(spec.head.pitch_damping) {
    for (const PantographStageSpec& s : spec.stages) {
      mass_.push_back(s.mass);
      names_.push_back(s.name);
    }
    n_ = static_cast<int>(mass_.size());
    for (double m : mass_) inverse_mass_.push_back(1.0 / m);
    contact_stiffness_ = 0.0;
    for (const Strip& s : strips_) contact_stiffness_ += s.stiffness;
    max_rate_ = compute_max_rate();
    chain_only_ = true;
    for (const Link& link : links_) {
      if (std::isfinite(link.stop_min) || std::isfinite(link.stop_max) || link.friction != 0.0 ||
          link.has_table)
        chain_only_ = false;
    }
  }

  int num_states() const override { return 2 * n_ + (pitch_ ? 2 : 0); }
  int num_bodies() const override { return n_; }
  const std::string& body_name(int i) const override { return names_[static_cast<size_t>(i)]; }
  int num_strips() const override { return static_cast<int>(strips_.size()); }
  double strip_offset(int s) const override { return strips_[static_cast<size_t>(s)].offset; }
  std::string strip_name(int s) const override { return strips_[static_cast<size_t>(s)].name; }
  double static_strip_force(int s) const override {
    return strips_[static_cast<size_t>(s)].static_force;
  }
  double static_uplift() const override { return uplift_; }
  double contact_stiffness() const override { return contact_stiffness_; }
  double head_mass() const override { return mass_.back(); }
  double max_rate() const override { return max_rate_; }

  void initial_state(std::span<double> state) const override {
    for (double& v : state) v = 0.0;
  }

  double strip_displacement(std::span<const double> state, int s) const override {
    const double head = state[static_cast<size_t>(n_ - 1)];
    return pitch_
               ? head + strips_[static_cast<size_t>(s)].offset * state[static_cast<size_t>(2 * n_)]
               : head;
  }

  double contact_force(std::span<const double> state, int s, double wire_height,
                       double /*wire_velocity*/) const override {
    const Strip& strip = strips_[static_cast<size_t>(s)];
    const double force =
        strip.stiffness * (strip_displacement(state, s) - wire_height) + strip.static_force;
    return force > 0.0 ? force : 0.0;
  }

  void derivative(std::span<const double> state, std::span<const double> strip_forces,
                  const PantographInput& input, std::span<double> rate) const override {
    const double* y = state.data();
    const double* v = state.data() + n_;
    double* dy = rate.data();
    double* dv = rate.data() + n_;
    if (chain_only_) {
      link_forces<true>(y, v, dy, dv);
    } else {
      link_forces<false>(y, v, dy, dv);
    }
    // The strips: their forces less their static shares drive the head (and its pitch).
    double total = strip_forces[0];
    for (size_t s = 1; s < strips_.size(); ++s) total += strip_forces[s];
    dv[n_ - 1] -= total - uplift_;
    // Actuators (zero for a passive pantograph: skipped, so that results stay bit for bit).
    if (input.frame_force != 0.0) dv[0] += input.frame_force;
    if (input.head_force != 0.0) {
      dv[n_ - 1] += input.head_force;
      if (n_ > 1) dv[n_ - 2] -= input.head_force;
    }
    for (int i = 0; i < n_; ++i) dv[i] *= inverse_mass_[static_cast<size_t>(i)];
    if (pitch_) {
      const double theta = state[static_cast<size_t>(2 * n_)];
      const double omega = state[static_cast<size_t>(2 * n_ + 1)];
      double moment = -pitch_stiffness_ * theta - pitch_damping_ * omega;
      for (size_t s = 0; s < strips_.size(); ++s) {
        moment -= (strip_forces[s] - strips_[s].static_force) * strips_[s].offset;
      }
      rate[static_cast<size_t>(2 * n_)] = omega;
      rate[static_cast<size_t>(2 * n_ + 1)] = moment / pitch_inertia_;
    }
  }

  double body_displacement(std::span<const double> state, int i) const override {
    return state[static_cast<size_t>(i)];
  }
  double body_velocity(std::span<const double> state, int i) const override {
    return state[static_cast<size_t>(n_ + i)];
  }

 private:
  // Every link's force (upward positive on stage i, the opposite on the stage below) into dv,
  // dy = v. kChain: the links are springs and dampers alone (chain_only_), and the tests for
  // stops, friction and force-travel tables are left out; the rest is the same operations.
  template <bool kChain>
  void link_forces(const double* y, const double* v, double* dy, double* dv) const {
    for (int i = 0; i < n_; ++i) {
      dy[i] = v[i];
      dv[i] = 0.0;
    }
    for (int i = 0; i < n_; ++i) {
      const Link& link = links_[static_cast<size_t>(i)];
      const double travel = y[i] - (i > 0 ? y[i - 1] : 0.0);
      const double travel_rate = v[i] - (i > 0 ? v[i - 1] : 0.0);
      double force = link.stiffness * travel + link.damping * travel_rate;
      // min(rate, 0) rather than a branch on the rate's sign: it changes sign at every swing.
      force += link.one_way_damping * std::min(travel_rate, 0.0);
      if constexpr (!kChain) {
        if (travel > link.stop_max) force += stop_stiffness_ * (travel - link.stop_max);
        if (travel < link.stop_min) force += stop_stiffness_ * (travel - link.stop_min);
        // Friction and force-travel springs only where given, so that a link without them
        // computes exactly what it always did.
        if (link.friction != 0.0)
          force += link.friction * std::tanh(travel_rate / link.friction_velocity);
        if (link.has_table) force += link.table.change(travel);
      }
      dv[i] -= force;
      if (i > 0) dv[i - 1] += force;
    }
  }

  // Largest |eigenvalue| of the linear system with every element engaged (stops, one-way
  // dampers, the friction's regularisation as a damper F_c / v_eps, the steepest segment of a
  // force-travel spring) and the wire held at every strip.
  double compute_max_rate() const {
    const int d = n_ + (pitch_ ? 1 : 0);  // degrees of freedom
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(d, d);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(d, d);
    Eigen::VectorXd mass(d);
    for (int i = 0; i < n_; ++i) mass(i) = mass_[static_cast<size_t>(i)];
    for (int i = 0; i < n_; ++i) {
      const Link& link = links_[static_cast<size_t>(i)];
      const bool has_stop = std::isfinite(link.stop_min) || std::isfinite(link.stop_max);
      const double k = link.stiffness + (has_stop ? stop_stiffness_ : 0.0) +
                       (link.has_table ? link.table.max_slope() : 0.0);
      const double c = link.damping + link.one_way_damping +
                       (link.friction > 0.0 ? link.friction / link.friction_velocity : 0.0);
      K(i, i) += k;
      C(i, i) += c;
      if (i > 0) {
        K(i - 1, i - 1) += k;
        K(i, i - 1) -= k;
        K(i - 1, i) -= k;
        C(i - 1, i - 1) += c;
        C(i, i - 1) -= c;
        C(i - 1, i) -= c;
      }
    }
    // Strip springs: displacement y_s = y_head + d_s theta.
    const int h = n_ - 1;
    for (const Strip& s : strips_) {
      K(h, h) += s.stiffness;
      if (pitch_) {
        K(h, n_) += s.stiffness * s.offset;
        K(n_, h) += s.stiffness * s.offset;
        K(n_, n_) += s.stiffness * s.offset * s.offset;
      }
    }
    if (pitch_) {
      mass(n_) = pitch_inertia_;
      K(n_, n_) += pitch_stiffness_;
      C(n_, n_) += pitch_damping_;
    }
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * d, 2 * d);
    A.topRightCorner(d, d).setIdentity();
    for (int i = 0; i < d; ++i) {
      A.block(d + i, 0, 1, d) = -K.row(i) / mass(i);
      A.block(d + i, d, 1, d) = -C.row(i) / mass(i);
    }
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
    return solver.eigenvalues().cwiseAbs().maxCoeff();
  }

  int n_ = 0;
  double uplift_;
  double contact_stiffness_ = 0.0;
  double stop_stiffness_;
  std::vector<double> mass_;
  std::vector<double> inverse_mass_;  ///< 1/kg: the rates multiply (a division is long)
  std::vector<std::string> names_;
  std::vector<Link> links_;
  std::vector<Strip> strips_;
  bool pitch_;
  double pitch_inertia_;
  double pitch_stiffness_;
  double pitch_damping_;
  double max_rate_ = 0.0;
  bool chain_only_ = false;  ///< links of springs and dampers alone (link_forces<true>)
};

void require(bool ok, const std::string& key, double value, const char* valid) {
  if (!ok) throw InputError(key, format_value(value), valid);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

/// The aerodynamic force of `law` at `speed` (key names the law's table for errors).
double aerodynamic_force(const AerodynamicSpec& law, double speed, const std::string& key) {
  if (law.law == "none") return 0.0;
  if (law.law == "quadratic") {
    require(std::isfinite(law.c1), key + ".c1_n_per_kmh", law.c1 / 3.6, "must be a finite number");
    require(std::isfinite(law.c2), key + ".c2_n_per_kmh2", law.c2 / 12.96,
            "must be a finite number");
    return law.c1 * speed + law.c2 * speed * speed;
  }
  if (law.law == "table") {
    const auto& v = law.speeds;
    if (v.size() < 2 || v.size() != law.forces.size()) {
      throw InputError(key + ".speeds_kmh",
                       fmt::format("{} speeds, {} forces", v.size(), law.forces.size()),
                       "give at least two speeds and one force per speed (forces_n)");
    }
    for (size_t i = 0; i < v.size(); ++i) {
      require(finite_non_negative(v[i]) && (i == 0 || v[i] > v[i - 1]),
              fmt::format("{}.speeds_kmh[{}]", key, i), 3.6 * v[i],
              "speeds must be finite, >= 0 and ascending");
      require(std::isfinite(law.forces[i]), fmt::format("{}.forces_n[{}]", key, i), law.forces[i],
              "must be a finite number");
    }
    if (!(speed >= v.front() - 1e-9 && speed <= v.back() + 1e-9)) {
      throw InputError(
          key + ".speeds_kmh",
          fmt::format("{} .. {}", format_value(3.6 * v.front()), format_value(3.6 * v.back())),
          fmt::format("the run's speed, {} km/h, lies outside the table: extend it",
                      format_value(3.6 * speed)));
    }
    return interpolate(v, law.forces, std::clamp(speed, v.front(), v.back()));
  }
  throw InputError(key + ".law", '"' + law.law + '"',
                   "must be \"none\", \"quadratic\" or \"table\"");
}

/// The static contact force of each strip on a level rigid wire: equal penetration on a level
/// head; on a pitching head, penetration a + b d_s with no moment about the centre (the lever
/// rule for two strips).
std::vector<double> static_shares(const std::vector<Strip>& strips, bool pitch, double total,
                                  const std::string& key) {
  double sk = 0.0, skd = 0.0, skd2 = 0.0;
  for (const Strip& s : strips) {
    sk += s.stiffness;
    skd += s.stiffness * s.offset;
    skd2 += s.stiffness * s.offset * s.offset;
  }
  std::vector<double> out;
  if (!pitch) {
    for (const Strip& s : strips)
      out.push_back(strips.size() == 1 ? total : total * s.stiffness / sk);
    return out;
  }
  const double det = sk * skd2 - skd * skd;
  if (!(det > 1e-12 * sk * skd2)) {
    throw InputError(key + ".strips", fmt::format("{} strip(s)", strips.size()),
                     "a pitching head needs at least two strips at different offsets");
  }
  // [sk skd; skd skd2] [a; b] = [total; 0]
  const double a = total * skd2 / det;
  const double b = -total * skd / det;
  for (const Strip& s : strips) out.push_back(s.stiffness * (a + b * s.offset));
  return out;
}

}  // namespace

AppliedUplift applied_uplift(const PantographSpec& spec, double speed, const std::string& key) {
  AppliedUplift u;
  if (spec.direction != "knuckle-leading" && spec.direction != "knuckle-trailing") {
    throw InputError(key + ".direction", '"' + spec.direction + '"',
                     "must be \"knuckle-leading\" or \"knuckle-trailing\"");
  }
  u.direction = spec.direction;
  u.static_force = spec.static_uplift;
  const bool trailing =
      spec.direction == "knuckle-trailing" && spec.aerodynamic_trailing.law != "none";
  const AerodynamicSpec& law = trailing ? spec.aerodynamic_trailing : spec.aerodynamic;
  u.law = law.law;
  u.aerodynamic_force =
      aerodynamic_force(law, speed, key + (trailing ? ".aerodynamic_trailing" : ".aerodynamic"));
  if (!trailing && spec.aerodynamic_trailing.law != "none") {
    aerodynamic_force(spec.aerodynamic_trailing, speed,
                      key + ".aerodynamic_trailing");  // checked too
  }
  return u;
}

std::unique_ptr<Pantograph> make_pantograph(const PantographSpec& spec, const std::string& key,
                                            double speed) {
  if (spec.stages.empty()) {
    throw InputError(key + ".stages", "[]",
                     "give at least one stage ([[...stages]]), base to head");
  }
  if (spec.stages.size() > 50) {
    throw InputError(key + ".stages", std::to_string(spec.stages.size()), "at most 50 stages");
  }
  require(finite_positive(spec.static_uplift), key + ".static_uplift_n", spec.static_uplift,
          "must be a finite number > 0");
  require(finite_positive(spec.contact_stiffness), key + ".contact_stiffness_n_m",
          spec.contact_stiffness, "must be a finite number > 0");
  require(finite_positive(spec.stop_stiffness), key + ".stop_stiffness_n_m", spec.stop_stiffness,
          "must be a finite number > 0");
  require(finite_non_negative(spec.offset), key + ".offset_m", spec.offset,
          "must be a finite number >= 0");
  const AppliedUplift uplift = applied_uplift(spec, speed, key);
  require(uplift.total() > 0.0, key + ".static_uplift_n", spec.static_uplift,
          fmt::format("with the aerodynamic force at this speed ({} N) the uplift must be > 0",
                      format_value(uplift.aerodynamic_force))
              .c_str());
  const size_t n = spec.stages.size();

  // Where the aerodynamic force acts: its shares per stage, all on the head by default.
  std::vector<double> shares(n, 0.0);
  shares.back() = 1.0;
  if (!spec.aerodynamic_shares.empty()) {
    if (spec.aerodynamic_shares.size() != n) {
      throw InputError(key + ".aerodynamic_shares",
                       fmt::format("{} values", spec.aerodynamic_shares.size()),
                       fmt::format("one share per stage ({}), base to head", n));
    }
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
      require(finite_non_negative(spec.aerodynamic_shares[i]),
              fmt::format("{}.aerodynamic_shares[{}]", key, i), spec.aerodynamic_shares[i],
              "must be a finite number >= 0");
      sum += spec.aerodynamic_shares[i];
    }
    require(std::abs(sum - 1.0) <= 1e-9, key + ".aerodynamic_shares", sum,
            "the shares must sum to 1");
    shares = spec.aerodynamic_shares;
  }

  std::vector<Link> links;
  for (size_t i = 0; i < n; ++i) {
    const PantographStageSpec& s = spec.stages[i];
    const std::string sk = fmt::format("{}.stages[{}]", key, i);
    require(finite_positive(s.mass), sk + ".mass_kg", s.mass, "must be a finite number > 0");
    require(finite_non_negative(s.stiffness), sk + ".stiffness_n_m", s.stiffness,
            "must be a finite number >= 0");
    require(finite_non_negative(s.damping), sk + ".damping_n_s_m", s.damping,
            "must be a finite number >= 0");
    require(finite_non_negative(s.one_way_damping), sk + ".one_way_damping_n_s_m",
            s.one_way_damping, "must be a finite number >= 0");
    require(!std::isnan(s.stop_min) && s.stop_min <= 0.0, sk + ".stop_min_m", s.stop_min,
            "must be <= 0 (the static position lies between the stops); -inf = no stop");
    require(!std::isnan(s.stop_max) && s.stop_max >= 0.0, sk + ".stop_max_m", s.stop_max,
            "must be >= 0 (the static position lies between the stops); inf = no stop");
    require(finite_non_negative(s.friction), sk + ".friction_n", s.friction,
            "must be a finite number >= 0");
    require(finite_positive(s.friction_velocity), sk + ".friction_velocity_m_s",
            s.friction_velocity, "must be a finite number > 0");
    Link link{s.stiffness,         s.damping,  s.one_way_damping,
              s.stop_min,          s.stop_max, s.friction,
              s.friction_velocity, false,      {}};
    if (!s.spring_travels.empty() || !s.spring_forces.empty()) {
      if (s.spring_travels.size() < 2 || s.spring_travels.size() != s.spring_forces.size()) {
        throw InputError(
            sk + ".spring_travels_m",
            fmt::format("{} travels, {} forces", s.spring_travels.size(), s.spring_forces.size()),
            "give at least two travels and one force per travel (spring_forces_n)");
      }
      for (size_t j = 0; j < s.spring_travels.size(); ++j) {
        require(std::isfinite(s.spring_travels[j]) &&
                    (j == 0 || s.spring_travels[j] > s.spring_travels[j - 1]),
                fmt::format("{}.spring_travels_m[{}]", sk, j), s.spring_travels[j],
                "travels must be finite and ascending");
        require(std::isfinite(s.spring_forces[j]) &&
                    (j == 0 || s.spring_forces[j] > s.spring_forces[j - 1]),
                fmt::format("{}.spring_forces_n[{}]", sk, j), s.spring_forces[j],
                "forces must be finite and increasing with the travel");
      }
      // The link's static force: the uplift less the aerodynamic force acting above it.
      double above = 0.0;
      for (size_t j = i; j < n; ++j) above += shares[j] * uplift.aerodynamic_force;
      const double static_force = uplift.total() - above;
      const auto& f = s.spring_forces;
      if (!(static_force >= f.front() && static_force <= f.back())) {
        throw InputError(sk + ".spring_forces_n",
                         fmt::format("{} .. {}", format_value(f.front()), format_value(f.back())),
                         fmt::format("the link's static force, {} N, must lie within the table",
                                     format_value(static_force)));
      }
      link.has_table = true;
      link.table.travel = s.spring_travels;
      link.table.force = f;
      link.table.static_travel = interpolate(f, s.spring_travels, static_force);
      link.table.static_force = static_force;
    }
    links.push_back(std::move(link));
  }

  // The strips: one at the centre when none is given.
  std::vector<Strip> strips;
  if (spec.strips.empty()) {
    strips.push_back({"strip", 0.0, spec.contact_stiffness, 0.0});
  }
  double share_sum = 0.0;
  for (size_t s = 0; s < spec.strips.size(); ++s) {
    const StripSpec& st = spec.strips[s];
    const std::string k = fmt::format("{}.strips[{}]", key, s);
    require(std::isfinite(st.offset) && std::abs(st.offset) <= 5.0, k + ".offset_m", st.offset,
            "must be a finite distance within 5 m of the head's centre");
    require(finite_non_negative(st.contact_stiffness), k + ".contact_stiffness_n_m",
            st.contact_stiffness, "must be a finite number >= 0 (0 = the pantograph's)");
    require(finite_non_negative(st.mass_share) && st.mass_share <= 1.0, k + ".mass_share",
            st.mass_share, "must be in [0, 1] (0 = an equal share)");
    share_sum += st.mass_share;
    strips.push_back({st.name.empty() ? fmt::format("strip {}", s + 1) : st.name, st.offset,
                      st.contact_stiffness > 0.0 ? st.contact_stiffness : spec.contact_stiffness,
                      0.0});
  }
  require(share_sum <= 1.0 + 1e-9, key + ".strips", share_sum,
          "the mass shares must sum to at most 1");

  // The head: level, or pitching with the strips' inertia.
  const HeadSpec& head = spec.head;
  require(finite_non_negative(head.working_width), key + ".head.working_width_m",
          head.working_width, "must be a finite number >= 0 (0 = not given)");
  double inertia = 0.0;
  if (head.pitch) {
    require(finite_non_negative(head.pitch_inertia), key + ".head.pitch_inertia_kg_m2",
            head.pitch_inertia, "must be a finite number >= 0 (0 = from the strips)");
    require(finite_non_negative(head.pitch_stiffness), key + ".head.pitch_stiffness_n_m_rad",
            head.pitch_stiffness, "must be a finite number >= 0");
    require(finite_non_negative(head.pitch_damping), key + ".head.pitch_damping_n_m_s_rad",
            head.pitch_damping, "must be a finite number >= 0");
    inertia = head.pitch_inertia;
    if (inertia == 0.0) {
      const double head_mass = spec.stages.back().mass;
      const size_t given = static_cast<size_t>(
          std::count_if(spec.strips.begin(), spec.strips.end(),
                        [](const StripSpec& st) { return st.mass_share > 0.0; }));
      const double rest = given < spec.strips.size()
                              ? (1.0 - share_sum) / static_cast<double>(spec.strips.size() - given)
                              : 0.0;
      for (size_t s = 0; s < spec.strips.size(); ++s) {
        const double share = spec.strips[s].mass_share > 0.0 ? spec.strips[s].mass_share : rest;
        inertia += share * head_mass * spec.strips[s].offset * spec.strips[s].offset;
      }
    }
    require(inertia > 0.0, key + ".head.pitch_inertia_kg_m2", inertia,
            "a pitching head needs an inertia: give pitch_inertia_kg_m2, or strips off the centre");
  }
  const std::vector<double> shares_static = static_shares(strips, head.pitch, uplift.total(), key);
  for (size_t s = 0; s < strips.size(); ++s) strips[s].static_force = shares_static[s];
  return std::make_unique<LumpedPantograph>(spec, links, strips, uplift.total(), inertia);
}

}  // namespace pantosim
